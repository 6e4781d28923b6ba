"""VocalTractLab itself: its API, the speaker file, the loaded voice and F1 of a tract shape.

The functions are pure but for :class:`VtlVoice`, which holds VTL's one global state (the
loaded speaker) for the length of a ``with`` block: the system edge.
"""

from __future__ import annotations

import re
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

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
