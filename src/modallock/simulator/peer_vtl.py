"""VocalTractLab as an independent peer of the simulator.

The functions are pure but for :class:`VtlVoice`, which holds VTL's one global state (the
loaded speaker) for the length of a ``with`` block: the system edge.

VocalTractLab 2.4 (P. Birkholz, vocaltractlab.de; its C API through the PyPI wrapper
``vocaltractlab-cython``) synthesises speech from a self-oscillating glottis model
coupled to a branched tube model of the tract in the time domain. Its "Triangular
glottis" (Birkholz, Kröger & Neuschaefer-Rube 2011, "Synthesis of breathy, normal, and
pressed phonation using a two-mass model with a triangular glottis", Interspeech 2011)
is a two-mass model driven by the transglottal pressure, so the tract's pressure acts
back on the folds -- the source-tract coupling that modal locking needs -- in a model
built and tuned by others than this project's simulator.

A *run* commands F0 (the glottis model's control parameter, its target frequency, the
analogue of the paper's ``f̃0``) from ``f_low_hz`` up to ``f_high_hz`` and back down,
linear in time over ``duration_s`` each way, after ``settle_s`` at ``f_low_hz``; the tract
shape and every other glottis parameter stay constant. The output is Praat's cc pitch
(:func:`modallock.analysis.pitch.pitch_track`) of the radiated sound; each direction is
one glide of :func:`modallock.simulator.jumps.analyse_glide`, with the commanded F0 as
``f̃0`` and F1 from VTL's own transfer function of the tract shape.

Frames where Praat's period spans several oscillation cycles (f0 below
``subharmonic_ratio`` times the command: VTL's folds pass through a period-doubled or
-tripled, irregular stretch when f0 leaves F1) are flagged ``subharmonic`` and left out
of ``f0_hz`` (kept as ``f0_praat_hz``): the jump analysis is about the oscillation's
frequency, not about its subharmonic period.
"""

from __future__ import annotations

import re
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from modallock.analysis.pitch import pitch_track
from modallock.simulator.jumps import JUMP_COLUMNS, analyse_glide

#: Columns of a VTL trajectory CSV (one row per Praat frame of one direction).
TRAJECTORY_COLUMNS = (
    "glide",
    "run",
    "vowel",
    "direction",
    "feedback",
    "time_s",
    "run_time_s",
    "f_tilde_hz",
    "f0_praat_hz",
    "subharmonic",
    "f0_hz",
    "f1_hz",
)
#: Columns of ``vtl/summary.csv`` (one row per run); see :func:`run_summary`.
SUMMARY_COLUMNS = (
    "run",
    "vowel",
    "duration_s",
    "f1_hz",
    "rise_switch_f_tilde_hz",
    "fall_switch_f_tilde_hz",
    "hysteresis_hz",
    "plateau_f0_min_hz",
    "plateau_f0_max_hz",
    "plateau_f0_over_f1",
    "plateau_f_tilde_low_hz",
    "plateau_f_tilde_high_hz",
    "phi_u_hz",
    "phi_d_hz",
    "rise_gap_low_hz",
    "rise_gap_high_hz",
    "subharmonic_s",
)
#: Columns of ``vtl/jumps.csv``: those of ``jumps.csv`` and ``source`` (once, should
#: ``jumps.csv`` itself gain it).
VTL_JUMP_COLUMNS = (*JUMP_COLUMNS, *(() if "source" in JUMP_COLUMNS else ("source",)))

PEER_MISSING = (
    "VocalTractLab is not installed: the peer runs need the optional extra "
    "(python3 -m pip install -e '.[peer]', which installs vocaltractlab-cython)"
)


def vtl_api():
    """The VocalTractLab API module (``vocaltractlab_cython``), or an ImportError saying how to install it."""
    try:
        import vocaltractlab_cython as vtl
        import vocaltractlab_cython.VocalTractLabApi as api
    except ImportError as exc:  # the optional extra
        raise ImportError(PEER_MISSING) from exc
    return vtl, api


def select_glottis_model(speaker_xml: str, model: str, source: str = "speaker file") -> str:
    """The speaker file's text with ``model`` as its selected glottis model.

    VTL synthesises with the glottis model whose ``<glottis_model>`` element carries
    ``selected="1"``; the shipped JD3 speaker selects the "Geometric glottis".

    Raises
    ------
    ValueError
        If the speaker file has no glottis model of that name (the message lists those it has).
    """
    pattern = re.compile(r'(<glottis_model\s+type=")([^"]+)("\s+selected=")([01])(")')
    found = [m.group(2) for m in pattern.finditer(speaker_xml)]
    if model not in found:
        raise ValueError(
            f"{source}: no glottis model {model!r} (it has {found}); set simulator.vtl.glottis_model to one of them"
        )
    return pattern.sub(
        lambda m: m.group(1) + m.group(2) + m.group(3) + ("1" if m.group(2) == model else "0") + m.group(5), speaker_xml
    )


def speaker_path(speaker: str) -> Path:
    """Path of a speaker file: a file path as given, or a speaker shipped with VTL (``JD3``)."""
    given = Path(speaker)
    if given.suffix == ".speaker" and given.is_file():
        return given
    vtl, _ = vtl_api()
    shipped = Path(vtl.DEFAULT_SPEAKER_PATH).parent / f"{speaker}.speaker"
    if not shipped.is_file():
        raise FileNotFoundError(
            f"simulator.vtl.speaker: {speaker!r} is neither a .speaker file nor a speaker "
            f"shipped with VocalTractLab ({shipped.parent}); give a path to a .speaker file"
        )
    return shipped


def speaker_shapes(speaker_xml: str, glottis_model: str) -> tuple[list[str], list[str]]:
    """Names of the tract shapes and of ``glottis_model``'s shapes in a speaker file's text."""
    tract_part, _, glottis_part = speaker_xml.partition("<glottis_models>")
    names = re.compile(r'<shape\s+name="([^"]+)"')
    model = re.search(
        r'<glottis_model\s+type="' + re.escape(glottis_model) + r'".*?</glottis_model>', glottis_part, re.S
    )
    return names.findall(tract_part), names.findall(model.group(0)) if model else []


def check_run(run: str, run_cfg: dict, vtl_cfg: dict, speaker_xml: str) -> None:
    """Raise ValueError naming the config key if a run's shapes or range do not fit the speaker."""
    tract_shapes, glottis_shapes = speaker_shapes(speaker_xml, vtl_cfg["glottis_model"])
    if str(run_cfg["tract_shape"]) not in tract_shapes:
        raise ValueError(
            f"simulator.vtl.runs.{run}.tract_shape: the speaker {vtl_cfg['speaker']} has no tract "
            f"shape {run_cfg['tract_shape']!r}; it has {', '.join(tract_shapes)}"
        )
    if vtl_cfg["glottis_shape"] not in glottis_shapes:
        raise ValueError(
            f"simulator.vtl.glottis_shape: the {vtl_cfg['glottis_model']!r} of {vtl_cfg['speaker']} "
            f"has no shape {vtl_cfg['glottis_shape']!r}; it has {', '.join(glottis_shapes)}"
        )
    if not run_cfg["f_high_hz"] > run_cfg["f_low_hz"]:
        raise ValueError(
            f"simulator.vtl.runs.{run}: f_high_hz ({run_cfg['f_high_hz']}) must be above f_low_hz "
            f"({run_cfg['f_low_hz']}); a run rises from f_low_hz to f_high_hz and falls back"
        )


@dataclass
class VtlVoice:
    """VTL initialised with a speaker whose glottis model is the configured one."""

    speaker: str
    glottis_model: str

    def __enter__(self) -> VtlVoice:
        vtl, api = vtl_api()
        path = speaker_path(self.speaker)
        text = select_glottis_model(path.read_text(), self.glottis_model, str(path))
        # VTL reads the speaker at initialisation only; an ASCII temp path (VTL needs one)
        with tempfile.TemporaryDirectory(prefix="modallock_vtl_") as tmp:
            chosen = Path(tmp) / path.name
            chosen.write_text(text)
            api._close()  # the wrapper initialises the default speaker at import
            api._initialize(str(chosen))
        self.constants = vtl.get_constants()
        return self

    def __exit__(self, *exc) -> None:
        _, api = vtl_api()
        api._close()
        api._initialize(api.DEFAULT_SPEAKER_PATH)  # the state the wrapper's import leaves

    @property
    def sample_rate_hz(self) -> int:
        return int(self.constants["sr_audio"])

    @property
    def frame_rate_hz(self) -> float:
        """Rate of the control frames (Hz): one tract and glottis state per ``n_samples_per_state`` samples."""
        return self.constants["sr_audio"] / self.constants["n_samples_per_state"]

    def tract(self, shape: str) -> np.ndarray:
        """Tract parameters of a shape of the speaker (e.g. ``"2"`` for [ø], ``"a"``)."""
        vtl, _ = vtl_api()
        return vtl.get_shape(shape, "tract")

    def glottis(self, shape: str) -> np.ndarray:
        """Control parameters (F0, PR, ...) of a shape of the selected glottis model."""
        vtl, _ = vtl_api()
        return vtl.get_shape(shape, "glottis")

    def glottis_param_names(self) -> list[str]:
        vtl, _ = vtl_api()
        return [p["name"] for p in vtl.get_param_info("glottis")]

    def f1_hz(self, tract: np.ndarray, n_samples: int, search_hz: tuple[float, float]) -> float:
        """F1 (Hz): the lowest peak of VTL's volume-velocity transfer function in ``search_hz``."""
        vtl, _ = vtl_api()
        mag = vtl.tract_state_to_transfer_function(tract, n_spectrum_samples=int(n_samples), save_phase_spectrum=False)[
            "magnitude_spectrum"
        ]
        return first_peak_hz(mag, self.sample_rate_hz, search_hz)

    def synthesize(self, tract: np.ndarray, glottis: np.ndarray) -> np.ndarray:
        """Audio (full scale 1, at :attr:`sample_rate_hz`) of the frames (one row of parameters each)."""
        vtl, _ = vtl_api()
        return vtl.synth_block(
            np.ascontiguousarray(tract, float),
            np.ascontiguousarray(glottis, float),
            int(self.constants["n_samples_per_state"]),
        )


def first_peak_hz(magnitude: np.ndarray, sample_rate_hz: float, search_hz: tuple[float, float]) -> float:
    """Frequency (Hz) of the lowest local maximum of a magnitude spectrum within ``search_hz``.

    ``magnitude`` is sampled at ``k · sample_rate_hz / len(magnitude)``; the peak is refined
    by a parabola through the log magnitudes of its bin and its neighbours.

    Raises
    ------
    ValueError
        If there is no local maximum in the range.
    """
    m = np.asarray(magnitude, float)
    df = sample_rate_hz / len(m)
    k = np.arange(1, len(m) // 2 - 1)
    is_peak = (m[k] > m[k - 1]) & (m[k] >= m[k + 1]) & (k * df >= search_hz[0]) & (k * df <= search_hz[1])
    if not is_peak.any():
        raise ValueError(f"no resonance of the transfer function between {search_hz[0]:g} and {search_hz[1]:g} Hz")
    i = int(k[is_peak][0])
    a, b, c = np.log(m[i - 1 : i + 2])
    shift = 0.5 * (a - c) / (a - 2 * b + c) if a - 2 * b + c != 0 else 0.0
    return float((i + shift) * df)


def glide_commands(
    f_low_hz: float, f_high_hz: float, duration_s: float, settle_s: float, frame_rate_hz: float
) -> pd.DataFrame:
    """Commanded F0 of a run, one row per VTL control frame.

    ``settle_s`` at ``f_low_hz``, then linear up to ``f_high_hz`` over ``duration_s`` and
    linear back down over ``duration_s``.

    Returns
    -------
    pandas.DataFrame
        ``time_s`` (s, frame times from 0), ``f_tilde_hz`` (commanded F0, Hz), ``phase``
        (``settle``, ``rise`` or ``fall``; the top frame belongs to the rise).
    """
    n_settle = int(round(settle_s * frame_rate_hz))
    n = int(round(duration_s * frame_rate_hz))
    if n < 2:
        raise ValueError(f"a glide of {duration_s} s has fewer than two VTL frames ({frame_rate_hz:.1f} Hz)")
    rise = np.linspace(f_low_hz, f_high_hz, n + 1)
    fall = np.linspace(f_high_hz, f_low_hz, n + 1)[1:]
    f = np.concatenate([np.full(n_settle, float(f_low_hz)), rise, fall])
    phase = np.array(["settle"] * n_settle + ["rise"] * (n + 1) + ["fall"] * n)
    return pd.DataFrame({"time_s": np.arange(len(f)) / frame_rate_hz, "f_tilde_hz": f, "phase": phase})


def glottis_frames(commands: pd.DataFrame, glottis_shape: np.ndarray, names: list[str]) -> np.ndarray:
    """Glottis parameters of every frame: the shape's values with F0 set to the command."""
    frames = np.tile(np.asarray(glottis_shape, float), (len(commands), 1))
    frames[:, names.index("F0")] = commands["f_tilde_hz"].to_numpy(float)
    return frames


def f0_trajectory(
    audio: np.ndarray,
    sample_rate_hz: float,
    commands: pd.DataFrame,
    run: str,
    vowel: str,
    f1_hz: float,
    pitch_cfg: dict,
    subharmonic_ratio: float,
) -> pd.DataFrame:
    """Praat cc f0 of a run's audio, split into its rising and falling glides.

    Parameters
    ----------
    audio : numpy.ndarray
        The run's sound (full scale 1), sample 0 at the first control frame.
    commands : pandas.DataFrame
        :func:`glide_commands` of the run.
    run, vowel : str
        Run name (glides are ``<run>_rise`` and ``<run>_fall``) and tract shape.
    f1_hz : float
        F1 of the tract shape (Hz).
    pitch_cfg : dict
        ``config['simulator']['vtl']['pitch']`` (the keys of ``config['analysis']['pitch']``).
    subharmonic_ratio : float
        Frames with Praat f0 below this fraction of the commanded F0 are ``subharmonic``.

    Returns
    -------
    pandas.DataFrame
        :data:`TRAJECTORY_COLUMNS`; ``time_s`` from the start of each glide, ``run_time_s``
        from the start of the run, ``f_tilde_hz`` the commanded F0 at the frame.
    """
    t, f0 = pitch_track(audio, sample_rate_hz, 0.0, pitch_cfg)
    tc = commands["time_s"].to_numpy(float)
    command = np.interp(t, tc, commands["f_tilde_hz"].to_numpy(float))
    phase_idx = np.clip(np.searchsorted(tc, t, side="right") - 1, 0, len(tc) - 1)
    phase = commands["phase"].to_numpy()[phase_idx]
    sub = np.isfinite(f0) & (f0 < subharmonic_ratio * command)
    parts = []
    for direction in ("rise", "fall"):
        keep = phase == direction
        start = tc[np.flatnonzero(commands["phase"].to_numpy() == direction)[0]]
        parts.append(
            pd.DataFrame(
                {
                    "glide": f"{run}_{direction}",
                    "run": run,
                    "vowel": vowel,
                    "direction": direction,
                    "feedback": True,
                    "time_s": t[keep] - start,
                    "run_time_s": t[keep],
                    "f_tilde_hz": command[keep],
                    "f0_praat_hz": f0[keep],
                    "subharmonic": sub[keep],
                    "f0_hz": np.where(sub[keep], np.nan, f0[keep]),
                    "f1_hz": f1_hz,
                }
            )
        )
    return pd.concat(parts, ignore_index=True)[list(TRAJECTORY_COLUMNS)]


def jump_rows(traj: pd.DataFrame, jumps_cfg: dict) -> list[dict]:
    """Rows of ``jumps.csv`` (its columns plus ``source`` = ``vtl``), one per glide of the trajectory."""
    rows = []
    for _, glide in traj.groupby("glide", sort=False):
        row = analyse_glide(glide.reset_index(drop=True), float(glide["f1_hz"].iloc[0]), jumps_cfg)
        row["source"] = "vtl"
        rows.append(row)
    return rows


def jumps_table(rows: list[dict]) -> pd.DataFrame:
    """``vtl/jumps.csv``: the columns of ``jumps.csv`` and ``source``."""
    return pd.DataFrame(rows, columns=list(VTL_JUMP_COLUMNS))


def run_summary(traj: pd.DataFrame, jumps: pd.DataFrame, lock_tolerance: float) -> dict:
    """One row of ``vtl/summary.csv``: the hysteresis and the F1 plateau of a run.

    The branches are told apart by ``split`` = the midpoint of the falling glide's first
    jump (of the rising glide's where the fall has none); on the run's voiced frames in
    time order, from the start of the rise:

    * ``rise_switch_f_tilde_hz``: the command at the last frame below ``split`` before f0
      first exceeds it -- the end of the lower branch (on a fast glide f0 may reach the
      upper branch only after the top of the command, on the way down);
    * ``fall_switch_f_tilde_hz``: the command at the last frame of the falling glide above
      ``split`` -- the end of the upper branch; ``hysteresis_hz`` = rise − fall switch;
    * the plateau: the frames back from the end of the lower branch with
      ``|f0/F1 − 1| <= lock_tolerance`` -- their f0 range, median f0 over F1 and the
      commands they span;
    * ``phi_u_hz``, ``phi_d_hz``: the paper's φ read literally, the range of the command
      over which f0 stays locked (within ``lock_tolerance`` of F1): the plateau's span on
      the rise; on the fall the span of the frames from the first one within the
      tolerance after the end of the upper branch (f0 may slide through the gap first)
      for as long as f0 stays within it;
    * ``rise_gap_*``: the widest interval of f0 between F1·(1 − lock_tolerance) and the
      first frame above ``split`` that no frame up to that one visits;
    * ``subharmonic_s``: the time on frames flagged subharmonic, both glides.

    Everything but ``f1_hz``, ``duration_s`` and ``subharmonic_s`` is NaN for a run
    without a jump.
    """
    run = traj["run"].iloc[0]
    f1 = float(traj["f1_hz"].iloc[0])
    traj = traj.sort_values("run_time_s", kind="stable").reset_index(drop=True)
    row = {k: np.nan for k in SUMMARY_COLUMNS}
    rise = traj[traj["direction"] == "rise"]
    row.update(
        run=run,
        vowel=traj["vowel"].iloc[0],
        f1_hz=f1,
        duration_s=float(rise["time_s"].iloc[-1] - rise["time_s"].iloc[0]),
    )
    step = float(np.median(np.diff(traj["run_time_s"])))
    row["subharmonic_s"] = float(traj["subharmonic"].sum() * step)
    j = jumps.set_index("glide")
    jumped = [j.loc[g] for g in (f"{run}_fall", f"{run}_rise") if j.loc[g, "n_jumps"] > 0]
    if not jumped:
        return row
    split = 0.5 * (jumped[0]["jump_from_hz"] + jumped[0]["jump_to_hz"])
    v = traj[np.isfinite(traj["f0_hz"])]
    f, ft, falling = v["f0_hz"].to_numpy(), v["f_tilde_hz"].to_numpy(), (v["direction"] == "fall").to_numpy()
    up = np.flatnonzero(f > split)
    if len(up) and up[0] > 0:
        end = up[0] - 1
        row["rise_switch_f_tilde_hz"] = float(ft[end])
        lo = end
        while lo > 0 and abs(f[lo - 1] / f1 - 1.0) <= lock_tolerance:
            lo -= 1
        if abs(f[end] / f1 - 1.0) <= lock_tolerance:
            on = f[lo : end + 1]
            row.update(
                plateau_f0_min_hz=float(on.min()),
                plateau_f0_max_hz=float(on.max()),
                plateau_f0_over_f1=float(np.median(on) / f1),
                plateau_f_tilde_low_hz=float(ft[lo]),
                plateau_f_tilde_high_hz=float(ft[end]),
                phi_u_hz=float(ft[end] - ft[lo]),
            )
        seen = f[: up[0] + 1]
        band = np.sort(seen[seen >= f1 * (1 - lock_tolerance)])
        if len(band) > 1:
            k = int(np.argmax(np.diff(band)))
            row.update(rise_gap_low_hz=float(band[k]), rise_gap_high_hz=float(band[k + 1]))
    upper_fall = np.flatnonzero((f > split) & falling)
    if len(upper_fall) and upper_fall[-1] < len(f) - 1:
        row["fall_switch_f_tilde_hz"] = float(ft[upper_fall[-1]])
        near = np.abs(f / f1 - 1.0) <= lock_tolerance
        arrive = np.flatnonzero(near[upper_fall[-1] + 1 :])
        if len(arrive):  # f0 slides through the gap in some frames, then stays near F1
            first = hi = upper_fall[-1] + 1 + int(arrive[0])
            while hi < len(f) - 1 and near[hi + 1]:
                hi += 1
            row["phi_d_hz"] = float(ft[first] - ft[hi])
    row["hysteresis_hz"] = row["rise_switch_f_tilde_hz"] - row["fall_switch_f_tilde_hz"]
    return row


@dataclass
class VtlRun:
    """Everything a run of VTL produced."""

    commands: pd.DataFrame
    audio: np.ndarray
    sample_rate_hz: int
    f1_hz: float
    trajectory: pd.DataFrame
    synthesis_cpu_s: float

    @property
    def real_time_factor(self) -> float:
        """Seconds of sound per CPU second of VTL's synthesis (Praat excluded)."""
        return self.audio.size / self.sample_rate_hz / self.synthesis_cpu_s


def run_vtl(run: str, run_cfg: dict, vtl_cfg: dict) -> VtlRun:
    """Synthesise one run with VTL and track its f0.

    Parameters
    ----------
    run : str
        Name of the run (``config['simulator']['vtl']['runs']`` key).
    run_cfg : dict
        That run: ``tract_shape``, ``f_low_hz``, ``f_high_hz``, ``duration_s`` (each way).
    vtl_cfg : dict
        ``config['simulator']['vtl']``.
    """
    check_run(run, run_cfg, vtl_cfg, speaker_path(vtl_cfg["speaker"]).read_text())
    with VtlVoice(vtl_cfg["speaker"], vtl_cfg["glottis_model"]) as voice:
        commands = glide_commands(
            run_cfg["f_low_hz"], run_cfg["f_high_hz"], run_cfg["duration_s"], vtl_cfg["settle_s"], voice.frame_rate_hz
        )
        tract = voice.tract(str(run_cfg["tract_shape"]))
        f1 = voice.f1_hz(tract, vtl_cfg["transfer_function_samples"], tuple(vtl_cfg["f1_search_hz"]))
        glottis = glottis_frames(commands, voice.glottis(vtl_cfg["glottis_shape"]), voice.glottis_param_names())
        c0 = time.process_time()
        audio = voice.synthesize(np.tile(tract, (len(commands), 1)), glottis)
        cpu = time.process_time() - c0
        fs = voice.sample_rate_hz
    traj = f0_trajectory(
        audio, fs, commands, run, str(run_cfg["tract_shape"]), f1, vtl_cfg["pitch"], vtl_cfg["subharmonic_ratio"]
    )
    return VtlRun(commands, audio, fs, f1, traj, cpu)


def real_time_factor(
    vtl_cfg: dict, tract_shape: str, f_low_hz: float, f_high_hz: float, duration_s: float, repeats: int = 3
) -> dict:
    """VTL's real-time factor on one rising glide of the commanded F0 (synthesis only, one core).

    Returns
    -------
    dict
        ``wall``, ``cpu``: seconds of sound per median wall / CPU second over ``repeats``
        syntheses; ``walls_s``, ``cpus_s``: the individual times (s); ``sound_s``: the
        length of the sound (s).
    """
    with VtlVoice(vtl_cfg["speaker"], vtl_cfg["glottis_model"]) as voice:
        commands = glide_commands(f_low_hz, f_high_hz, duration_s, 0.0, voice.frame_rate_hz)
        commands = commands[commands["phase"] == "rise"]
        tract = np.tile(voice.tract(tract_shape), (len(commands), 1))
        glottis = glottis_frames(commands, voice.glottis(vtl_cfg["glottis_shape"]), voice.glottis_param_names())
        walls, cpus = [], []
        for _ in range(repeats):
            w0, c0 = time.perf_counter(), time.process_time()
            audio = voice.synthesize(tract, glottis)
            walls.append(time.perf_counter() - w0)
            cpus.append(time.process_time() - c0)
        sound_s = audio.size / voice.sample_rate_hz
    return {
        "wall": sound_s / float(np.median(walls)),
        "cpu": sound_s / float(np.median(cpus)),
        "walls_s": walls,
        "cpus_s": cpus,
        "sound_s": sound_s,
    }
