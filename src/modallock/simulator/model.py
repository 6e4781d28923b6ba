"""The full vowel production model assembled from the config, and one simulation run.

:class:`VowelModel` holds the female fold parameters (scaled from the male ones), the
flow constants, the tract FEM of one area function and the damping controller;
:meth:`VowelModel.simulate` runs the compiled loop of :mod:`.loop` for a P(t) schedule.
All quantities are SI inside; the config gives millimetres and grams where that is
how the paper states them.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import numpy as np

from . import loop  # noqa: I001 - first: its cache check imports the interactive loop
from . import interactive
from .controls import DampingController
from .folds import FoldParameters
from .tract import (AreaFunction, TractFEM, assemble, crank_nicolson, modal_crank_nicolson, read_area_function,
                    resonances, wall_decay_rate, with_wall_loss)

AREA_DIR = Path(str(resources.files("modallock"))) / "data" / "area_functions"

#: The glottal sources (``simulator.source``): the paper's Eq. (Vout), a stiff flow source,
#: and the energy-consistent interactive source of :mod:`.interactive`.
SOURCES = ("paper", "interactive")


def deep_merge(base: dict, overrides: dict) -> dict:
    """``base`` with ``overrides`` merged in recursively (new dicts; the inputs are unchanged)."""
    out = dict(base)
    for key, value in overrides.items():
        out[key] = deep_merge(out[key], value) if isinstance(value, dict) and isinstance(out.get(key), dict) else value
    return out


#: Sections whose entries are named by the user (a variant may add new ones).
OPEN_SECTIONS = ("vowels", "glides")


def _check_override_keys(base: dict, overrides: dict, where: str) -> None:
    """Raise ``KeyError`` naming an override key that the ``simulator`` section does not have."""
    for key, value in overrides.items():
        if key not in base:
            if where.rsplit(".", 1)[-1] in OPEN_SECTIONS:
                continue
            raise KeyError(f"{where}.{key} is not a key of the simulator section (have: {', '.join(base)}); "
                           "fix config/config.yaml")
        if isinstance(value, dict) and isinstance(base[key], dict):
            _check_override_keys(base[key], value, f"{where}.{key}")


def variant_config(sim_cfg: dict, source: str) -> dict:
    """The ``simulator`` section for the variant ``source``.

    ``simulator.variants.<source>`` (when present) is merged onto the section, and
    ``source`` is set; the ``paper`` variant is the section as written.

    Raises
    ------
    KeyError
        If ``source`` is not one of :data:`SOURCES`, or an override names a key the
        section does not have (a typo would otherwise be ignored).
    """
    if source not in SOURCES:
        raise KeyError(f"simulator source {source!r} unknown (have: {', '.join(SOURCES)}); see simulator.sources")
    overrides = (sim_cfg.get("variants") or {}).get(source, {})
    _check_override_keys(sim_cfg, overrides, f"simulator.variants.{source}")
    out = deep_merge({k: v for k, v in sim_cfg.items() if k != "variants"}, overrides)
    out["source"] = source
    return out


class SimulationUnstable(RuntimeError):
    """The coupled model left its physical range (non-finite state, huge opening or pressure)."""


def female_parameters(fcfg: dict) -> FoldParameters:
    """Fold parameters from ``config['simulator']['folds']``: the male totals split by the
    configured fractions, scaled by ``M_f = λ^α M_m``, ``K_f = λ^{α−2} K_m``."""
    lam, alpha = fcfg["scale_lambda"], fcfg["scale_alpha"]
    mass_frac = np.asarray(fcfg["mass_fractions"], float)
    spring_frac = np.asarray(fcfg["spring_fractions"], float)
    for name, frac in (("mass_fractions", mass_frac), ("spring_fractions", spring_frac)):
        if abs(frac.sum() - 1.0) > 1e-9:
            raise ValueError(f"simulator.folds.{name} must sum to 1, got {frac.sum():.6f}")
    m_male = fcfg["male_total_mass_g"] * 1e-3 * mass_frac
    k_male = fcfg["male_spring_sum_n_m"] * spring_frac
    return FoldParameters(
        masses_kg=lam**alpha * m_male,
        springs_n_m=lam ** (alpha - 2) * k_male,
        length_m=float(fcfg["length_mm"]) * 1e-3,
        offset_m=float(fcfg["spring_offset_mm"]) * 1e-3,
        width_m=float(fcfg["width_mm"]) * 1e-3,
        h0_m=float(fcfg["h0_mm"]) * 1e-3,
        h1_m=float(fcfg["h1_mm"]) * 1e-3,
        g_m=float(fcfg["rest_opening_mm"]) * 1e-3,
        k_hertz=float(fcfg["hertz_n_m1_5"]),
    )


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

    def __init__(self, sim_cfg: dict, vowel: str, dt: float | None = None, theta: float | None = None,
                 area: AreaFunction | None = None):
        self.cfg = sim_cfg
        self.source = sim_cfg.get("source", "paper")
        if self.source not in SOURCES:
            raise KeyError(f"simulator.source must be one of {', '.join(SOURCES)}, got {self.source!r}")
        self.vowel = vowel
        #: Factor on the initial state (the chaos check runs the glide again with 1 + 1e-9).
        self.initial_scale = 1.0
        self.dt = float(dt if dt is not None else sim_cfg["dt_s"])
        self.rho = float(sim_cfg["air_density_kg_m3"])
        self.c = float(sim_cfg["sound_speed_m_s"])
        self.theta = float(theta if theta is not None else sim_cfg["tract"]["lip_resistance_theta"])
        self.folds = female_parameters(sim_cfg["folds"])
        fl = sim_cfg["flow"]
        self.p_sub = float(fl["subglottal_pressure_pa"])
        self.c_iner = float(fl["inertia_coefficient_kg_m4"])
        self.c_g = float(fl["loss_coefficient_pa_m2_s"])
        self.area = area if area is not None else load_vowel(sim_cfg, vowel)
        self.fem: TractFEM = assemble(self.area, int(sim_cfg["n_elements"]), self.c)
        # Inlet: Ψ_s(0) = −κ v_o with κ = h H1 / A(0) when the volume flow is matched
        # (the paper's Ψ_s(0) = −v_o, read with h H1 as the tract's inlet area), else κ = 1.
        self.inlet_gain = (self.folds.width_m * self.folds.h1_m / self.fem.area_glottis_m2
                           if sim_cfg["tract"]["inlet_volume_flow_matched"] else 1.0)
        self.cn = crank_nicolson(self.fem, self.theta, self.dt, self.inlet_gain)
        self.modal = modal_crank_nicolson(self.cn, self.fem.n_nodes)  # the same map, diagonalised
        #: Yielding-wall loss (simulator.tract.wall); resistance_over_mass_s = 0 is the paper's lossless wall.
        self.wall = dict(sim_cfg["tract"].get("wall") or {"closed_tract_resonance_hz": 0.0, "resistance_over_mass_s": 0.0})
        if self.wall["resistance_over_mass_s"] > 0.0:
            self.modal = with_wall_loss(self.modal, float(self.wall["closed_tract_resonance_hz"]),
                                        float(self.wall["resistance_over_mass_s"]))
        self.controller = DampingController.from_config(sim_cfg["damping_controller"])
        if self.source == "interactive":
            from .physics import modal_damping

            self.viscosity = float(fl["viscosity_pa_s"])
            self.kinetic_coefficient = float(fl["kinetic_coefficient"])
            self.damping = interactive.damping_array(sim_cfg["damping"], self.dt,
                                                     float(modal_damping(self.folds.mass, self.folds.stiffness)[1].max()))
        self.mass_inverse = np.linalg.inv(self.folds.mass)  # once here: no LAPACK call per run
        st = sim_cfg["stability"]
        self.opening_limit = st["opening_limit_mm"] * 1e-3
        self.pressure_limit = float(st["pressure_limit_pa"])

    def formants(self, n: int = 3) -> tuple[np.ndarray, np.ndarray]:
        """Resonances and bandwidths (Hz) of the tract with its lip resistance (F1 first);
        the bandwidths include the wall loss ``σ(f)/π`` of ``simulator.tract.wall``."""
        freq, bw = resonances(self.fem, self.theta, n)
        wall = wall_decay_rate(freq, float(self.wall["closed_tract_resonance_hz"]),
                               float(self.wall["resistance_over_mass_s"])) / np.pi
        return freq, bw + wall

    @property
    def f1_hz(self) -> float:
        """The paper's F1: lowest resonance of the discretised Webster operator with its BCs."""
        return float(self.formants(1)[0][0])

    def initial_state(self) -> np.ndarray:
        """Folds at rest, the superior ends displaced outwards by ``initial.displacement_mm``."""
        d = self.cfg["initial"]["displacement_mm"] * 1e-3
        return self.initial_scale * np.array([-d / 2, 0.0, d / 2, 0.0, 0.0, 0.0, 0.0, 0.0])

    def simulate(self, p_steps: np.ndarray, feedback: bool = True, controller: DampingController | None = None,
                 state: dict | None = None) -> SimulationResult:
        """Run the model over ``len(p_steps) − 1`` steps of ``dt`` (P given at every time level).

        Parameters
        ----------
        p_steps : ndarray
            P at ``t_0, t_1, …, t_n`` (dimensionless, > 0).
        feedback : bool
            Counter pressure on (``p_c = ρΨ_t(0)``) or off (``p_c = 0``).
        controller : DampingController, optional
            Overrides the configured β controller.
        state : dict, optional
            ``final_state`` of a previous run to continue from (keys ``x``, ``v``, ``psi``,
            ``pi``, ``beta_i``; ``y``, the tract's modal coordinates, when present).

        Raises
        ------
        SimulationUnstable
            Naming the time, the cause and the state when the run leaves its physical range.
        """
        p_steps = np.ascontiguousarray(p_steps, dtype=float)
        if p_steps.ndim != 1 or len(p_steps) < 2 or np.any(~(p_steps > 0)):
            raise ValueError("p_steps must be a 1-D array of at least 2 positive values")
        if self.source == "interactive":
            return self._simulate_interactive(p_steps, feedback, state)
        ctrl = (controller or self.controller).as_array(self.dt)
        fp = self.folds
        if state:
            x, v = state["x"].copy(), float(state["v"])
            y = (state["y"].copy() if "y" in state else self.modal.to_modal(state["psi"], state["pi"]))
            pi0 = float(state["pi"][0])
            ctrl[1] = state["beta_i"]
        else:
            x, v = self.initial_state(), 0.0
            y, pi0 = np.zeros(2 * self.modal.n_modes), 0.0
        y = np.ascontiguousarray(y)
        n = len(p_steps) - 1
        out = np.zeros((n, len(loop.OUT_COLUMNS)))
        status, step, v, beta_i = loop.run_loop(
            x, v, y, pi0, p_steps, bool(feedback), self.dt, self.rho, self.mass_inverse, fp.stiffness,
            fp.g_m, fp.h0_m, self.c_iner * fp.width_m * fp.h1_m, self.c_g, self.p_sub,
            0.5 * self.rho * fp.width_m * fp.length_m * fp.h1_m**2, fp.moment_area_m2, fp.k_hertz,
            self.modal.table, ctrl, self.opening_limit, self.pressure_limit, out,
        )
        self._raise_unstable(status, step, out, p_steps, x)
        psi, pi = self.modal.from_modal(y)
        final = {"x": x, "v": v, "y": y, "psi": psi, "pi": pi, "beta_i": float(beta_i)}
        time = self.dt * np.arange(1, n + 1)
        return SimulationResult(
            time_s=time, p=p_steps[1:], opening_m=out[:, 0], flow_velocity_m_s=out[:, 1],
            glottal_flow_m3_s=out[:, 1] * fp.width_m * fp.h1_m, lip_pressure_pa=out[:, 2],
            counter_pressure_pa=out[:, 3], beta_kg_s=out[:, 4], amplitude_m=out[:, 5], dt=self.dt,
            final_state=final,
        )

    def initial_flow(self, state: dict | None) -> float:
        """Volume flow (m³/s) at the start of an interactive run."""
        fp = self.folds
        return float(state["u"]) if state and "u" in state else (
            float(state["v"]) * fp.width_m * fp.h1_m if state else 0.0)

    def _simulate_interactive(self, p_steps: np.ndarray, feedback: bool, state: dict | None) -> SimulationResult:
        """:meth:`simulate` with the interactive source (:mod:`.interactive`)."""
        fp = self.folds
        if state:
            x = state["x"].copy()
            y = (state["y"].copy() if "y" in state else self.modal.to_modal(state["psi"], state["pi"]))
            pi0 = float(state["pi"][0])
        else:
            x, y, pi0 = self.initial_state(), np.zeros(2 * self.modal.n_modes), 0.0
        u = self.initial_flow(state)
        y = np.ascontiguousarray(y)
        n = len(p_steps) - 1
        out = np.zeros((n, len(loop.OUT_COLUMNS)))
        h, length = fp.width_m, fp.length_m
        status, step, u = interactive.run_loop(
            x, u, y, pi0, p_steps, bool(feedback), self.dt, self.rho, self.mass_inverse, fp.stiffness, fp.g_m,
            fp.h0_m, 6.0 * self.viscosity * length / h, self.rho * length / h,
            0.5 * self.kinetic_coefficient * self.rho / h**2, 1.0 / (h * fp.h1_m), self.p_sub,
            0.5 * self.rho * h * length * fp.h1_m**2, fp.moment_area_m2, fp.k_hertz, self.modal.table,
            self.damping, self.opening_limit, self.pressure_limit, out,
        )
        self._raise_unstable(status, step, out, p_steps, x)
        psi, pi = self.modal.from_modal(y)
        final = {"x": x, "v": u / (h * fp.h1_m), "u": u, "y": y, "psi": psi, "pi": pi, "beta_i": 0.0}
        return SimulationResult(
            time_s=self.dt * np.arange(1, n + 1), p=p_steps[1:], opening_m=out[:, 0], flow_velocity_m_s=out[:, 1],
            glottal_flow_m3_s=out[:, 1] * h * fp.h1_m, lip_pressure_pa=out[:, 2], counter_pressure_pa=out[:, 3],
            beta_kg_s=out[:, 4], amplitude_m=np.full(n, np.nan), dt=self.dt, final_state=final,
        )

    def _raise_unstable(self, status, step, out, p_steps, x) -> None:
        """Raise :class:`SimulationUnstable` for a failed loop ``status`` (no-op when OK)."""
        if status != loop.STATUS_OK:
            cause = {loop.STATUS_NONFINITE: "a non-finite state",
                     loop.STATUS_OPENING: f"an opening beyond {self.opening_limit * 1e3:g} mm",
                     loop.STATUS_PRESSURE: f"a counter pressure beyond {self.pressure_limit:g} Pa"}[status]
            t = (step + 1) * self.dt
            raise SimulationUnstable(
                f"simulation of vowel {self.vowel!r} went unstable at t = {t:.5f} s (step {step + 1}) with {cause}: "
                f"opening ΔW1 = {out[step, 0] * 1e3:.4g} mm, v_o = {out[step, 1]:.4g} m/s, "
                f"p_c = {out[step, 3]:.4g} Pa, β = {out[step, 4]:.4g} kg/s, P = {p_steps[step + 1]:.4g}, "
                f"fold state w = {np.array2string(x[:4] * 1e3, precision=4)} mm; "
                "lower simulator.flow.subglottal_pressure_pa, raise simulator.damping_controller.beta_min_kg_s "
                "or shorten simulator.dt_s"
            )
