"""Benchmark of bringing a long recording in: memory of reading it, alignment accuracy and time.

Run from the project root::

    python perf/recording_intake.py [--minutes 40] [--repeats 3]

Prints (``name=value`` lines)
* the peak memory (tracemalloc, MB) of reading every glide window of a ``--minutes``
  long stereo 44.1 kHz 16-bit session the way the analysis does (the analysed channel of
  each window only) beside reading the whole file as the analysis did before (every
  channel as float64), and the file's size;
* the alignment errors of the loopback and the voice estimates on a 12-trial session
  shifted by known offsets and drifts (median and max over the grid), and the median
  time of one estimate.
"""

from __future__ import annotations

import argparse
import importlib.util
import tempfile
import time
import tracemalloc
from pathlib import Path

import numpy as np
import pandas as pd
import soundfile as sf

from modallock.analysis.alignment import align_subject
from modallock.analysis.recordings import load_recording
from modallock.config import load_config

ROOT = Path(__file__).resolve().parents[1]


def memory(minutes: float, config: dict, folder: Path) -> None:
    fs = 44100
    n = int(minutes * 60 * fs)
    onsets = np.arange(5.0, minutes * 60 - 10, 25.0)
    rng = np.random.default_rng(0)
    with sf.SoundFile(folder / "session.wav", "w", fs, 2, "PCM_16") as fh:
        for start in range(0, n, 1 << 20):
            m = min(1 << 20, n - start)
            fh.write(rng.normal(0, 0.01, (m, 2)))
    conds = [("a", "rise", "fast"), ("i", "fall", "slow")]
    pd.DataFrame(
        [
            {
                "trial": i + 1,
                "vowel": conds[i % 2][0],
                "direction": conds[i % 2][1],
                "speed": conds[i % 2][2],
                "glide_onset_s": round(o, 3),
            }
            for i, o in enumerate(onsets)
        ]
    ).to_csv(folder / "trials.csv", index=False)
    size_mb = (folder / "session.wav").stat().st_size / 1e6
    rec = load_recording(
        "M01", folder, {**config["recordings"], "channel": 1}, config["stimuli"], config["analysis"]["window"]
    )
    tracemalloc.start()
    with sf.SoundFile(str(folder / "session.wav")) as fh:
        total = 0
        for row in rec.trials.itertuples(index=False):
            x = rec.read_span(fh, int(row.window_start_s * fs), int(row.window_end_s * fs))
            total += x.size
    _, peak_new = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    tracemalloc.start()
    data, _ = sf.read(str(folder / "session.wav"), dtype="float64", always_2d=True)
    del data
    _, peak_old = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    print(f"recording_minutes={minutes:g}")
    print(f"recording_file_mb={size_mb:.0f}")
    print(f"glide_windows={len(rec.trials)}")
    print(f"peak_mb_windows_of_analysed_channel={peak_new / 1e6:.1f}")
    print(f"peak_mb_whole_file_all_channels_float64={peak_old / 1e6:.0f}")


def alignment(config: dict, repeats: int) -> None:
    from modallock.stimuli.session import schedule, session_playback
    from modallock.stimuli.sounds import GlideSpec, cue, reference_glide

    # the tests' synthetic session, read from its file (the tests are not a package on the path)
    spec = importlib.util.spec_from_file_location("test_alignment", ROOT / "tests" / "analysis" / "test_alignment.py")
    test_alignment = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(test_alignment)
    ORDER, make_recording = test_alignment.ORDER, test_alignment.make_recording

    fs = 16000
    stimuli_cfg = {**config["stimuli"], "sample_rate_hz": fs}
    trial_list = pd.DataFrame(
        [
            {"trial": i, "block": 1, "vowel": c.vowel, "direction": c.direction, "speed": c.speed}
            for i, c in enumerate(ORDER, start=1)
        ]
    )
    cues = {(v, d): cue(v, d, stimuli_cfg, ROOT) for v in ("a", "i") for d in ("rise", "fall")}
    glides = {
        (d, s): reference_glide(
            GlideSpec.from_config(stimuli_cfg, d, s), fs, stimuli_cfg["amplitude"], stimuli_cfg["glide"]["ramp_s"]
        )
        for d in ("rise", "fall")
        for s in ("fast", "slow")
    }
    play = session_playback(trial_list, cues, glides, stimuli_cfg, config["session"]).astype(np.float64)
    session = (play, schedule(trial_list, stimuli_cfg, config["session"]), stimuli_cfg)
    grid = [(o, d) for o in (0.3, 2.0, 7.5, 20.0) for d in (-100.0, 0.0, 100.0)]
    with tempfile.TemporaryDirectory() as tmp:
        wav = Path(tmp) / "playback.wav"
        sf.write(wav, play, fs, subtype="PCM_16")
        for method, sync in (("loopback", 1), ("voice", None)):
            err_o, err_d, times = [], [], []
            for k, (offset, drift) in enumerate(grid):
                folder = Path(tmp) / f"{method}{k}"
                make_recording(folder, session, offset, drift, loopback=sync is not None, seed=k)
                rec = {**config["recordings"], "align": True, "sync_channel": sync}
                for _ in range(repeats if k == 0 else 1):
                    t0 = time.perf_counter()
                    est, _ = align_subject("B", folder, wav if sync else None, rec, stimuli_cfg, config["analysis"])
                    times.append(time.perf_counter() - t0)
                err_o.append(abs(est["offset_s"].iloc[0] - offset))
                err_d.append(abs(est["drift_ppm"].iloc[0] - drift))
            print(f"{method}_offset_error_ms_median={1e3 * np.median(err_o):.3f}")
            print(f"{method}_offset_error_ms_max={1e3 * np.max(err_o):.3f}")
            print(f"{method}_drift_error_ppm_median={np.median(err_d):.2f}")
            print(f"{method}_drift_error_ppm_max={np.max(err_d):.2f}")
            print(f"{method}_estimate_s_median={np.median(times):.2f}")
    print(
        f"alignment_grid=offsets 0.3,2,7.5,20 s x drifts -100,0,+100 ppm; 12-trial session of "
        f"{len(play) / fs:.0f} s at {fs} Hz"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--minutes", type=float, default=40.0)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    config = load_config(ROOT / "config" / "config.yaml")
    with tempfile.TemporaryDirectory() as tmp:
        memory(args.minutes, config, Path(tmp))
    alignment(config, args.repeats)


if __name__ == "__main__":
    main()
