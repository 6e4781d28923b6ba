"""The full vowel production model assembled from the config, and one simulation run.

:class:`VowelModel` holds the fold parameters of its glottal source (``simulator.source``,
one of :data:`SOURCES`, :mod:`.sources`), the flow constants, the tract FEM of one area
function and the damping controller. :meth:`VowelModel.start` begins a resumable run
(:class:`ModelRun`, advanced over one P(t) piece after another with its state carried in
place); :meth:`VowelModel.simulate` is one such run over a whole P(t) schedule.
All quantities are SI inside; the config gives millimetres and grams where that is
how the paper states them.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import numpy as np

from ..config import OPEN_SECTIONS, deep_merge, variant_config  # noqa: F401 - part of this module's interface
from .controls import DampingController
from .folds import female_parameters  # noqa: F401 - part of this module's interface
from .sources import OUT_COLUMNS
from .sources import SOURCES as SOURCE_CLASSES
from .status import STATUS_OK, SimulationUnstable, failure_cause
from .tract import (
    AreaFunction,
    TractFEM,
    assemble,
    crank_nicolson,
    modal_crank_nicolson,
    read_area_function,
    resonances,
    wall_decay_rate,
    with_wall_loss,
)

AREA_DIR = Path(str(resources.files("modallock"))) / "data" / "area_functions"

#: The glottal sources (``simulator.source``): the paper's Eq. (Vout), a stiff flow source;
#: the energy-consistent interactive source over the paper's folds; Ishizaka & Flanagan's
#: two-mass folds with flow separation (:mod:`.sources`).
SOURCES = tuple(SOURCE_CLASSES)


def load_vowel(sim_cfg: dict, vowel: str, area_dir: str | Path = AREA_DIR) -> AreaFunction:
    """The area function of ``vowel`` as configured (``simulator.tract.vowels``), scaled."""
    vowels = sim_cfg["tract"]["vowels"]
    if vowel not in vowels:
        raise KeyError(f"vowel {vowel!r} not in simulator.tract.vowels (have: {', '.join(vowels)})")
    vcfg = vowels[vowel]
    area = read_area_function(Path(area_dir) / vcfg["file"], name=vowel)
    return area.scaled(vcfg.get("length_scale", 1.0), vcfg.get("area_scale", 1.0))


@dataclass
class SimulationResult:
    """Per-step output of a run (arrays of length n_steps, sampled every ``dt``).

    Attributes
    ----------
    time_s : ndarray
        Time of each sample (s), ``t_1 … t_n``.
    p : ndarray
        Pitch parameter P.
    opening_m : ndarray
        ΔW1, glottal opening at the superior end (m).
    flow_velocity_m_s : ndarray
        v_o (m/s); the volume flow is ``h H1 v_o``.
    glottal_flow_m3_s : ndarray
        Volume flow ``h H1 v_o`` (m³/s).
    lip_pressure_pa, counter_pressure_pa : ndarray
        ρΨ_t at the lips and at the glottis (Pa).
    beta_kg_s, amplitude_m : ndarray
        Damping β and the controller's envelope of ΔW1's amplitude.
    """

    time_s: np.ndarray
    p: np.ndarray
    opening_m: np.ndarray
    flow_velocity_m_s: np.ndarray
    glottal_flow_m3_s: np.ndarray
    lip_pressure_pa: np.ndarray
    counter_pressure_pa: np.ndarray
    beta_kg_s: np.ndarray
    amplitude_m: np.ndarray
    dt: float
    final_state: dict = field(default_factory=dict)

    @property
    def sample_rate_hz(self) -> float:
        return 1.0 / self.dt


class VowelModel:
    """The coupled folds–flow–tract model for one vowel (config section ``simulator``).

    Parameters
    ----------
    sim_cfg : dict
        ``config['simulator']``.
    vowel : str
        Key of ``simulator.tract.vowels``.
    dt : float, optional
        Time step (s); default ``simulator.dt_s``.
    theta : float, optional
        Lip resistance θ; default ``simulator.tract.lip_resistance_theta``.
    """

    def __init__(
        self,
        sim_cfg: dict,
        vowel: str,
        dt: float | None = None,
        theta: float | None = None,
        area: AreaFunction | None = None,
    ):
        self.cfg = sim_cfg
        self.source = sim_cfg.get("source", "paper")
        if self.source not in SOURCES:
            raise KeyError(f"simulator.source must be one of {', '.join(SOURCES)}, got {self.source!r}")
        source_class = SOURCE_CLASSES[self.source]
        self.vowel = vowel
        #: Factor on the initial state (the chaos check runs the glide again with 1 + 1e-9).
        self.initial_scale = 1.0
        self.dt = float(dt if dt is not None else sim_cfg["dt_s"])
        self.rho = float(sim_cfg["air_density_kg_m3"])
        self.c = float(sim_cfg["sound_speed_m_s"])
        self.theta = float(theta if theta is not None else sim_cfg["tract"]["lip_resistance_theta"])
        #: The folds of the source (the paper's wedge, or the two masses of :mod:`.sources.twomass`).
        self.folds = source_class.fold_parameters(sim_cfg)
        fl = sim_cfg["flow"]
        self.p_sub = float(fl["subglottal_pressure_pa"])
        self.c_iner = float(fl["inertia_coefficient_kg_m4"])
        self.c_g = float(fl["loss_coefficient_pa_m2_s"])
        self.area = area if area is not None else load_vowel(sim_cfg, vowel)
        self.fem: TractFEM = assemble(self.area, int(sim_cfg["n_elements"]), self.c)
        # Inlet: Ψ_s(0) = −κ v_o with κ = h H1 / A(0) when the volume flow is matched
        # (the paper's Ψ_s(0) = −v_o, read with h H1 as the tract's inlet area), else κ = 1.
        self.inlet_gain = (
            self.folds.width_m * self.folds.h1_m / self.fem.area_glottis_m2
            if sim_cfg["tract"]["inlet_volume_flow_matched"]
            else 1.0
        )
        self.cn = crank_nicolson(self.fem, self.theta, self.dt, self.inlet_gain)
        self.modal = modal_crank_nicolson(self.cn, self.fem.n_nodes)  # the same map, diagonalised
        #: Yielding-wall loss (simulator.tract.wall); resistance_over_mass_s = 0 is the paper's lossless wall.
        self.wall = dict(
            sim_cfg["tract"].get("wall") or {"closed_tract_resonance_hz": 0.0, "resistance_over_mass_s": 0.0}
        )
        if self.wall["resistance_over_mass_s"] > 0.0:
            self.modal = with_wall_loss(
                self.modal, float(self.wall["closed_tract_resonance_hz"]), float(self.wall["resistance_over_mass_s"])
            )
        self.controller = DampingController.from_config(sim_cfg["damping_controller"])
        self.mass_inverse = np.linalg.inv(self.folds.mass)  # once here: no LAPACK call per run
        st = sim_cfg["stability"]
        self.opening_limit = st["opening_limit_mm"] * 1e-3
        self.pressure_limit = float(st["pressure_limit_pa"])
        #: The glottal source: the loop's constants, state and step (:class:`.sources.base.GlottalSource`).
        self.glottis = source_class(self)

    def formants(self, n: int = 3) -> tuple[np.ndarray, np.ndarray]:
        """Resonances and bandwidths (Hz) of the tract with its lip resistance (F1 first);
        the bandwidths include the wall loss ``σ(f)/π`` of ``simulator.tract.wall``."""
        freq, bw = resonances(self.fem, self.theta, n)
        wall = (
            wall_decay_rate(
                freq, float(self.wall["closed_tract_resonance_hz"]), float(self.wall["resistance_over_mass_s"])
            )
            / np.pi
        )
        return freq, bw + wall

    @property
    def f1_hz(self) -> float:
        """The paper's F1: lowest resonance of the discretised Webster operator with its BCs."""
        return float(self.formants(1)[0][0])

    def initial_state(self) -> np.ndarray:
        """Folds at rest, the superior ends displaced outwards by ``initial.displacement_mm``."""
        d = self.cfg["initial"]["displacement_mm"] * 1e-3
        return self.initial_scale * np.array([-d / 2, 0.0, d / 2, 0.0, 0.0, 0.0, 0.0, 0.0])

    def start(
        self, feedback: bool = True, state: dict | None = None, controller: DampingController | None = None
    ) -> ModelRun:
        """A resumable run: at rest (the kick of ``simulator.initial``) or from ``state``.

        Parameters
        ----------
        feedback : bool
            Counter pressure on (``p_c = ρΨ_t(0)``) or off (``p_c = 0``).
        state : dict, optional
            ``final_state`` of a previous run to continue from.
        controller : DampingController, optional
            Overrides the configured β controller (the paper's source).
        """
        return ModelRun(self, feedback, state, controller)

    def simulate(
        self,
        p_steps: np.ndarray,
        feedback: bool = True,
        controller: DampingController | None = None,
        state: dict | None = None,
    ) -> SimulationResult:
        """Run the model over ``len(p_steps) − 1`` steps of ``dt`` (P given at every time level).

        Parameters
        ----------
        p_steps : ndarray
            P at ``t_0, t_1, …, t_n`` (dimensionless, > 0).
        feedback, state, controller
            As :meth:`start`; ``state`` holds the keys of a ``final_state`` (``x``, ``psi``,
            ``pi``, the flow ``v`` or ``u``, ``beta_i``; ``y``, the tract's modal
            coordinates, when present).

        Raises
        ------
        SimulationUnstable
            Naming the time, the cause and the state when the run leaves its physical range.
        """
        run = self.start(feedback, state, controller)
        p_steps = np.ascontiguousarray(p_steps, dtype=float)
        out = run.advance(p_steps)
        n = len(p_steps) - 1
        g = self.glottis
        return SimulationResult(
            time_s=self.dt * np.arange(1, n + 1),
            p=p_steps[1:],
            opening_m=out[:, 0],
            flow_velocity_m_s=out[:, 1],
            glottal_flow_m3_s=g.volume_flow(out),
            lip_pressure_pa=out[:, 2],
            counter_pressure_pa=out[:, 3],
            beta_kg_s=out[:, 4],
            amplitude_m=g.amplitude(out),
            dt=self.dt,
            final_state=run.final_state(),
        )


class ModelRun:
    """A run of a :class:`VowelModel` that continues from piece to piece of P(t).

    The loop state (folds, flow, the tract's modal coordinates, the damping's state) stays
    in place between the calls of :meth:`advance`, so a run advanced in pieces is the run
    over the whole schedule (the paper's amplitude controller restarts its envelope window
    at each piece; its integral part is carried).

    Attributes
    ----------
    steps_done : int
        Steps run so far.
    """

    def __init__(self, model: VowelModel, feedback: bool, state: dict | None, controller):
        self.model = model
        self.feedback = bool(feedback)
        g = model.glottis
        self.state = g.resume_state(state, controller) if state else g.initial_state(controller)
        self.steps_done = 0

    def advance(self, p_steps: np.ndarray) -> np.ndarray:
        """Advance over P at the ``n + 1`` time levels ``p_steps`` (the first is where the
        previous piece ended); return the output array (n x 6, :data:`.sources.OUT_COLUMNS`).

        Raises
        ------
        SimulationUnstable
            As :meth:`VowelModel.simulate`; after the first piece the time in the whole run is named too.
        """
        p_steps = np.ascontiguousarray(p_steps, dtype=float)
        if p_steps.ndim != 1 or len(p_steps) < 2 or np.any(~(p_steps > 0)):
            raise ValueError("p_steps must be a 1-D array of at least 2 positive values")
        n = len(p_steps) - 1
        out = np.zeros((n, len(OUT_COLUMNS)))
        status, step = self.model.glottis.advance(self.state, p_steps, self.feedback, out)
        if status != STATUS_OK:
            self._raise_unstable(status, step, out, p_steps)
        self.steps_done += n
        return out

    def final_state(self) -> dict:
        """The state to continue from (``SimulationResult.final_state``)."""
        return self.model.glottis.final_state(self.state)

    def _raise_unstable(self, status, step, out, p_steps) -> None:
        m = self.model
        cause = failure_cause(status, m.opening_limit, m.pressure_limit)
        t = (step + 1) * m.dt
        where = f" (at {(self.steps_done + step + 1) * m.dt:.4f} s of the run)" if self.steps_done else ""
        raise SimulationUnstable(
            f"simulation of vowel {m.vowel!r} went unstable at t = {t:.5f} s (step {step + 1}) with {cause}: "
            f"opening ΔW1 = {out[step, 0] * 1e3:.4g} mm, v_o = {out[step, 1]:.4g} m/s, "
            f"p_c = {out[step, 3]:.4g} Pa, β = {out[step, 4]:.4g} kg/s, P = {p_steps[step + 1]:.4g}, "
            f"{m.glottis.describe_state(self.state)}{where}; "
            "lower simulator.flow.subglottal_pressure_pa, raise simulator.damping_controller.beta_min_kg_s "
            "or shorten simulator.dt_s"
        )
