"""Small real recordings for the analysis tests: a harmonic, voice-like signal with a known
f0 track per trial, written with soundfile in the recordings contract (independent of
the synthetic cohort of :mod:`modallock.synthetic`)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import soundfile as sf

from modallock.design import CONDITIONS
from modallock.stimuli import GlideSpec

FS = 16000
LEAD_IN_S = 0.5
PAUSE_S = 0.8
VOICE_LAG_S = 0.12


def true_f0(spec: GlideSpec, time_s: np.ndarray, behaviour: str = "pass") -> np.ndarray:
    """The test voice's f0 (Hz) at ``time_s`` s from the glide onset.

    ``pass``: the reference, 0.12 s late, with a 5 Hz vibrato of 20 cents;
    ``octave``: the same an octave up; ``static``: 290 Hz with a slow 40-cent wobble;
    ``narrow``: the reference's movement squeezed to a fifth of an octave around 290 Hz.
    """
    lagged = spec.f0_hz(time_s - VOICE_LAG_S)
    vibrato = 2.0 ** (20 / 1200 * np.sin(2 * np.pi * 5.0 * time_s))
    if behaviour == "pass":
        return lagged * vibrato
    if behaviour == "octave":
        return 2.0 * lagged * vibrato
    if behaviour == "static":
        return 290.0 * 2.0 ** (40 / 1200 * np.sin(2 * np.pi * 1.3 * time_s))
    if behaviour == "narrow":
        u = np.log2(lagged / spec.f_low_hz)  # 0..1 octave
        return 290.0 * 2.0 ** (0.2 * (u - 0.5)) * vibrato
    raise ValueError(behaviour)


def voice(f0_hz: np.ndarray, fs: int, amplitude: float = 0.3, rng=None) -> np.ndarray:
    """A harmonic complex (-6 dB/octave, harmonics below 5 kHz) following ``f0_hz`` per sample."""
    phase = 2 * np.pi * np.cumsum(f0_hz) / fs
    x = np.zeros_like(f0_hz)
    for k in range(1, 40):
        x += np.where(k * f0_hz < 5000.0, np.sin(k * phase) / k, 0.0)
    x *= amplitude / np.max(np.abs(x))
    if rng is not None:
        x += rng.normal(0.0, 0.002, x.size)
    return x


def write_recording(
    folder: Path, stimuli_cfg: dict, conditions=CONDITIONS, behaviour: str = "pass", fs: int = FS, seed: int = 0
) -> pd.DataFrame:
    """Write ``folder/session.wav`` + ``folder/trials.csv``; return trials with a truth column.

    Returns
    -------
    pandas.DataFrame
        ``trial, vowel, direction, speed, glide_onset_s`` (as written) and ``spec``.
    """
    rng = np.random.default_rng(seed)
    folder.mkdir(parents=True, exist_ok=True)
    rows, chunks, pos = [], [np.zeros(int(LEAD_IN_S * fs))], LEAD_IN_S
    for trial, c in enumerate(conditions, start=1):
        spec = GlideSpec.from_config(stimuli_cfg, c.direction, c.speed)
        n = int(round((spec.total_s + PAUSE_S) * fs))
        t = np.arange(n) / fs
        on = (t >= 0.1) & (t <= spec.total_s + 0.2)
        x = voice(true_f0(spec, t, behaviour), fs, rng=rng) * on
        chunks.append(x)
        rows.append(
            {
                "trial": trial,
                "vowel": c.vowel,
                "direction": c.direction,
                "speed": c.speed,
                "glide_onset_s": round(pos, 6),
                "spec": spec,
            }
        )
        pos += n / fs
    chunks.append(np.zeros(int(0.5 * fs)))
    sf.write(folder / "session.wav", np.concatenate(chunks), fs, subtype="PCM_16")
    table = pd.DataFrame(rows)
    table.drop(columns="spec").to_csv(folder / "trials.csv", index=False)
    return table


@pytest.fixture
def make_recording(config):
    """``make_recording(folder, behaviour='pass', conditions=CONDITIONS)`` -> trials table."""

    def make(folder, behaviour="pass", conditions=CONDITIONS, fs=FS, seed=0):
        return write_recording(Path(folder), config["stimuli"], conditions, behaviour, fs, seed)

    return make


@pytest.fixture(scope="session")
def passing_recording(tmp_path_factory, config) -> Path:
    """A prototype folder with one passing glide per condition (copy it before changing it)."""
    folder = tmp_path_factory.mktemp("prototype") / "R01"
    write_recording(folder, config["stimuli"])
    return folder


@pytest.fixture
def copy_recording(passing_recording):
    """``copy_recording(dest)`` copies the passing prototype recording to ``dest``."""
    import shutil

    def copy(dest):
        shutil.copytree(passing_recording, dest)
        return Path(dest)

    return copy


@pytest.fixture
def recording(tmp_path, copy_recording):
    """A copy of the passing prototype as ``recordings/R01`` in a temporary folder."""
    return copy_recording(tmp_path / "recordings" / "R01")


def split_into_trial_files(session_folder: Path, folder: Path, before_s: float = 0.3, length_s: float = 4.2) -> Path:
    """The `file` layout: one WAV per trial cut from a session, glide_onset_s in that file."""
    x, fs = sf.read(session_folder / "session.wav")
    trials = pd.read_csv(session_folder / "trials.csv")
    (folder / "takes").mkdir(parents=True)
    rows = []
    for row in trials.itertuples(index=False):
        i0 = int(round((row.glide_onset_s - before_s) * fs))
        name = f"takes/trial{row.trial:02d}.wav"
        sf.write(folder / name, x[i0 : i0 + int(length_s * fs)], fs)
        rows.append({**row._asdict(), "glide_onset_s": before_s, "file": name})
    pd.DataFrame(rows).to_csv(folder / "trials.csv", index=False)
    return folder
