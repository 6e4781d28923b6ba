"""Peak memory of each alignment path on a long recording (``recordings.align: true``).

Run from the project root::

    python perf/alignment_memory.py [--hours 2] [--sample-rate 48000] [--offset 3.0]
                                    [--playback-rate 44100] [--paths voice loopback]

Writes a ``--hours`` long stereo 16-bit session into a temporary folder: a harmonic voice
on channel 0 at every scheduled glide, ``--offset`` s late, and on channel 1 the loopback
of the playback (each reference glide at its place, ``--offset`` s late, plus noise); and
the playback itself (``stimuli/sessions/{subject}.wav``'s part: the reference glides at
their scheduled onsets, mono, ``--playback-rate``, so the loopback path also resamples).
Then runs ``align_subject`` once per path in a fresh Python process, ``voice``
(``sync_channel: null``) and ``loopback`` (``sync_channel: 1``), each process reporting its
own peak resident memory (``resource.getrusage(RUSAGE_SELF).ru_maxrss``). Prints
``name=value`` lines: the file's size, the trials, and per path the offset found and the
peak RSS (MB). Both paths read stretches or blocks only, so the peak should not grow with
the file's length (the whole channel as float64 would be ``hours * 3600 * rate * 8``
bytes: 2.8 GB for 2 hours at 48 kHz).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import pandas as pd
import soundfile as sf

from modallock.config import load_config
from modallock.stimuli.sounds import GlideSpec, reference_glide

ROOT = Path(__file__).resolve().parents[1]

CHILD = """
import json, resource, sys
from modallock.analysis.alignment import align_subject
from modallock.config import load_config
config = load_config({config!r})
rec = {{**config["recordings"], "align": True, "sync_channel": {sync!r}}}
est, _ = align_subject("M01", {folder!r}, {playback!r}, rec, config["stimuli"], config["analysis"])
print(json.dumps({{"offset_s": float(est["offset_s"].iloc[0]), "drift_ppm": float(est["drift_ppm"].iloc[0]),
                  "confidence": float(est["confidence"].iloc[0]),
                  "peak_kb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss}}))
"""
#: sync_channel per alignment path.
PATHS = {"voice": None, "loopback": 1}


def write_session(
    folder: Path, hours: float, fs: int, offset_s: float, config: dict, playback: Path, fs_play: int
) -> int:
    """A long stereo session (voice, loopback) and its playback; returns the number of trials."""
    conds = [("a", "rise", "fast"), ("i", "fall", "slow"), ("a", "fall", "fast"), ("i", "rise", "slow")]
    n = int(hours * 3600 * fs)
    # irregular gaps (10-14 s), as a session's cues and pauses make them: a strictly periodic
    # schedule would fit one trial off as well
    rng = np.random.default_rng(0)
    onsets = 5.0 + np.cumsum(rng.uniform(10.0, 14.0, int(hours * 3600 / 12.0)))
    onsets = onsets[onsets < hours * 3600 - 20]
    rows, spans, glides = [], [], {}
    for i, onset in enumerate(onsets):
        v, d, s = conds[i % len(conds)]
        spec = GlideSpec.from_config(config["stimuli"], d, s)
        total = spec.total_s
        rows.append({"trial": i + 1, "vowel": v, "direction": d, "speed": s, "glide_onset_s": round(onset, 3)})
        spans.append((int((onset + offset_s + 0.12) * fs), int((onset + offset_s + total) * fs)))
        for rate in (fs, fs_play):
            glides.setdefault((d, s, rate), 0.3 * reference_glide(spec, rate, 1.0, 0.01))
    pd.DataFrame(rows).to_csv(folder / "trials.csv", index=False)
    write_glides(playback, int(hours * 3600 * fs_play), fs_play, rows, glides, 0.0, rng)
    block = 1 << 20
    with sf.SoundFile(folder / "session.wav", "w", fs, 2, "PCM_16") as fh:
        for start in range(0, n, block):
            m = min(block, n - start)
            out = 0.001 * rng.standard_normal((m, 2))
            t = (start + np.arange(m)) / fs
            for a, b in spans:
                if b <= start or a >= start + m:
                    continue
                i0, i1 = max(a, start) - start, min(b, start + m) - start
                out[i0:i1, 0] += 0.3 * sum(np.sin(2 * np.pi * k * 250.0 * t[i0:i1]) / k for k in range(1, 6))
            add_glides(out[:, 1], start, fs, rows, glides, offset_s)
            fh.write(out)
    return len(rows)


def add_glides(out: np.ndarray, start: int, fs: int, rows: list, glides: dict, offset_s: float) -> None:
    """Add each row's reference glide (at ``fs``), ``offset_s`` after its onset, to the block ``out``
    that starts at sample ``start``."""
    for row in rows:
        g = glides[(row["direction"], row["speed"], fs)]
        a = int(round((row["glide_onset_s"] + offset_s) * fs))
        if a + g.size <= start or a >= start + out.size:
            continue
        i0, i1 = max(a, start), min(a + g.size, start + out.size)
        out[i0 - start : i1 - start] += g[i0 - a : i1 - a]


def write_glides(
    path: Path, n: int, fs: int, rows: list, glides: dict, offset_s: float, rng: np.random.Generator
) -> None:
    """A mono file of ``n`` samples: the reference glides at their onsets over a faint noise."""
    block = 1 << 20
    with sf.SoundFile(path, "w", fs, 1, "PCM_16") as fh:
        for start in range(0, n, block):
            out = 0.0005 * rng.standard_normal(min(block, n - start))
            add_glides(out, start, fs, rows, glides, offset_s)
            fh.write(out)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--hours", type=float, default=2.0)
    parser.add_argument("--sample-rate", type=int, default=48000)
    parser.add_argument("--offset", type=float, default=3.0)
    parser.add_argument("--playback-rate", type=int, default=44100)
    parser.add_argument("--paths", nargs="*", default=list(PATHS), choices=list(PATHS))
    args = parser.parse_args()
    config_path = ROOT / "config" / "config.yaml"
    config = load_config(config_path)
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp, "M01")
        folder.mkdir()
        playback = Path(tmp, "M01.wav")
        n_trials = write_session(
            folder, args.hours, args.sample_rate, args.offset, config, playback, args.playback_rate
        )
        print(f"recording_hours={args.hours:g}")
        print(f"recording_sample_rate_hz={args.sample_rate}")
        print(f"playback_sample_rate_hz={args.playback_rate}")
        print(f"recording_file_mb={(folder / 'session.wav').stat().st_size / 1e6:.0f}")
        print(f"trials={n_trials}")
        for name in args.paths:
            code = CHILD.format(
                config=str(config_path),
                folder=str(folder),
                sync=PATHS[name],
                playback=str(playback),
            )
            # the child imports this checkout's package, wherever modallock is installed
            env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
            proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=False, env=env)
            if proc.returncode:
                print(f"alignment_{name}_error={proc.stderr.strip().splitlines()[-1]}")
                continue
            found = json.loads(proc.stdout.strip().splitlines()[-1])
            print(f"alignment_{name}_offset_s={found['offset_s']:.4f} (true {args.offset:g})")
            print(f"alignment_{name}_drift_ppm={found['drift_ppm']:.2f} (true 0)")
            print(f"alignment_{name}_confidence={found['confidence']:.2f}")
            print(f"alignment_{name}_peak_rss_mb={found['peak_kb'] / 1024:.0f}")
            sys.stdout.flush()


if __name__ == "__main__":
    main()
