"""The loopback alignment (``recordings.sync_channel``) reads stretches, not whole channels:
its peak allocation stays below what the loopback channel alone costs as float64, and the
playback, at another rate than the recording, is resampled stretch by stretch to the same
samples as resampling it whole (``perf/alignment_memory.py`` measures 2-hour files)."""

from __future__ import annotations

import tracemalloc

import numpy as np
import pandas as pd
import pytest
import soundfile as sf
from scipy import signal

from modallock.analysis.alignment import align_subject, resampled_span
from modallock.stimuli.sounds import GlideSpec, reference_glide

from ..conftest import deep_update

CONDITIONS = [("a", "rise", "fast"), ("i", "fall", "slow"), ("a", "fall", "fast"), ("i", "rise", "slow")]


@pytest.mark.parametrize("fs_in, fs_out", [(44100, 48000), (22050, 16000), (16000, 44100)])
def test_a_resampled_stretch_is_the_stretch_of_the_whole_file_resampled(tmp_path, fs_in, fs_out):
    rng = np.random.default_rng(1)
    x = rng.uniform(-0.5, 0.5, 3 * fs_in)
    path = tmp_path / "x.wav"
    sf.write(path, x, fs_in, subtype="FLOAT")
    x = sf.read(path, dtype="float64")[0]
    from fractions import Fraction

    r = Fraction(fs_out, fs_in)
    whole = signal.resample_poly(x, r.numerator, r.denominator)
    with sf.SoundFile(path) as fh:
        for start, stop in [(0, 1000), (12345, 40000), (whole.size - 5000, whole.size)]:
            np.testing.assert_allclose(resampled_span(fh, fs_out, start, stop), whole[start:stop], atol=1e-12)


def write_loopback_session(folder, playback, stimuli_cfg, minutes, fs, fs_play, offset_s):
    """A mono-voice-less stereo session (noise on channel 0, the playback's loopback on channel 1,
    ``offset_s`` late) and the playback itself at ``fs_play``; trials every 10-14 s."""
    rng = np.random.default_rng(0)
    onsets = 5.0 + np.cumsum(rng.uniform(10.0, 14.0, int(minutes * 60 / 12)))
    onsets = onsets[onsets < minutes * 60 - 20]
    rows = [
        {"trial": i + 1, "vowel": v, "direction": d, "speed": s, "glide_onset_s": round(float(o), 3)}
        for i, (o, (v, d, s)) in enumerate(zip(onsets, CONDITIONS * len(onsets)))
    ]
    folder.mkdir(parents=True)
    pd.DataFrame(rows).to_csv(folder / "trials.csv", index=False)
    n_rec, n_play = int(minutes * 60 * fs), int(minutes * 60 * fs_play)
    loop, play = 0.001 * rng.standard_normal(n_rec), 0.0005 * rng.standard_normal(n_play)
    for row in rows:
        spec = GlideSpec.from_config(stimuli_cfg, row["direction"], row["speed"])
        for out, rate, shift in ((loop, fs, offset_s), (play, fs_play, 0.0)):
            g = 0.3 * reference_glide(spec, rate, 1.0, 0.01)
            a = int(round((row["glide_onset_s"] + shift) * rate))
            out[a : a + g.size] += g[: max(0, min(g.size, out.size - a))]
    sf.write(folder / "session.wav", np.column_stack([0.001 * rng.standard_normal(n_rec), loop]), fs, subtype="PCM_16")
    sf.write(playback, play, fs_play, subtype="PCM_16")
    return n_rec


def test_the_loopback_alignment_holds_stretches_not_the_channel(tmp_path, config):
    """Ten minutes at 16 kHz with offsets searched within 10 s: the coarse lag needs 44 s of the
    recording, each glide a few seconds. Before, the whole loopback channel (77 MB as float64)
    and its spectrogram (complex, every bin) were held at once."""
    fs, fs_play, offset_s = 16000, 22050, 2.5
    rec_cfg = deep_update(
        config["recordings"],
        {"align": True, "sync_channel": 1, "alignment": {"max_offset_s": 10.0, "template_s": 20.0}},
    )
    folder, playback = tmp_path / "M01", tmp_path / "M01.wav"
    n = write_loopback_session(folder, playback, config["stimuli"], 10.0, fs, fs_play, offset_s)
    tracemalloc.start()
    try:
        est, _ = align_subject("M01", folder, playback, rec_cfg, config["stimuli"], config["analysis"])
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    row = est.iloc[0]
    assert row.method == "loopback"
    assert abs(row.offset_s - offset_s) < 1e-4 and abs(row.drift_ppm) < 1.0, (row.offset_s, row.drift_ppm)
    assert peak < 0.5 * n * 8, f"peak {peak / 1e6:.1f} MB, the loopback channel alone {n * 8 / 1e6:.1f} MB"
