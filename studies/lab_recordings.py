"""Recordings as labs make them: the analysis of a virtual subject's recording with DC, hum or
a noise floor added, against the analysis of the clean recording.

Run from the project root::

    python studies/lab_recordings.py [--blocks 4] [--seed 4242]

Writes a ``pass`` virtual subject (``--blocks`` blocks of 24 trials) into a temporary
folder, adds each contamination of :func:`modallock.synthetic.lab.lab_cases` to a copy
and runs ``analyse_subject`` on it. Prints ``name=value`` lines per case: the fraction of
the clean recording's full glides whose DR is within 0.02 (``dr_agreement``), the number
of full glides, the schedule flags, whether the audio was conditioned, the noise floor,
DC and hum measured; a failed subject prints its message. ``control_highpass`` is the
clean recording high-passed (as a conditioned one is analysed): how much of a
disagreement comes from Praat's sensitivity alone. The figures before this intake were
measured at c550358 with a ``--before`` option this script had then (``git show
c550358:perf/lab_recordings.py``).

``--denoise METHOD ...`` (with ``--cases snr_20db floor_-40dbfs clean``) analyses instead
copies of each case first denoised as a phonetician's toolchain would for a stationary
floor, on the whole file (the experiment of docs/recordings.md, "The 20 dB floor"; none of
this is in the workflow): ``lowpass`` (zero-phase Butterworth of order 8 at three times
the 400 Hz pitch ceiling, 1200 Hz: the voice's first harmonics stay, most of a white
floor's band goes), ``boll`` (power spectral subtraction, Boll 1979, IEEE Trans. ASSP
27:113, the noise spectrum the mean of the quietest 10 % of 32 ms STFT frames, over-
subtraction 2 and spectral floor 0.02), ``boll4`` (over-subtraction 4, floor 0.01),
``berouti`` (the over-subtraction per frame from its SNR, 4 - 0.15 SNR within 1-4.75,
floor 0.02: Berouti, Schwartz & Makhoul 1979, ICASSP 208-211), each also ``+lowpass``.
``--by-glide`` prints, per case, which reference point of the DR moved and why: the
voiced frames lost inside the clean glide's (t_A, t_B) and the frame-by-frame f0
difference from the clean track (cents).
"""

from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
from pathlib import Path

import numpy as np
import soundfile as sf
from scipy import signal

from modallock.analysis.layout import RecordingError
from modallock.analysis.pitch import extract_f0
from modallock.analysis.recordings import load_recording
from modallock.analysis.subject import analyse_subject
from modallock.config import load_config
from modallock.stimuli.trials import make_trial_list
from modallock.synthetic import write_subject
from modallock.synthetic.lab import dr_agreement, lab_cases

ROOT = Path(__file__).resolve().parents[1]

#: Denoising experiments (``--denoise``): name -> (over-subtraction, spectral floor), None = none;
#: ``berouti`` takes the over-subtraction from each frame's SNR.
SUBTRACTION = {"none": None, "boll": (2.0, 0.02), "boll4": (4.0, 0.01), "berouti": ("snr", 0.02)}
LOWPASS_HZ = 1200.0
NOISE_PERCENTILE = 10.0
STFT_SAMPLES = 512


def spectral_subtraction(y: np.ndarray, fs: int, alpha, beta: float) -> np.ndarray:
    """Power spectral subtraction of a stationary floor (Boll 1979; Berouti et al. 1979 for ``alpha='snr'``)."""
    _, _, z = signal.stft(y, fs, nperseg=STFT_SAMPLES, noverlap=STFT_SAMPLES * 3 // 4)
    power = np.abs(z) ** 2
    energy = power.sum(axis=0)
    noise = power[:, energy <= np.percentile(energy, NOISE_PERCENTILE)].mean(axis=1, keepdims=True)
    if alpha == "snr":
        snr_db = 10 * np.log10(np.maximum(energy - noise.sum(), 1e-30) / noise.sum())
        alpha = np.clip(4.0 - 0.15 * snr_db, 1.0, 4.75)[None, :]
    gain = np.maximum(1 - alpha * noise / np.maximum(power, 1e-30), beta)
    _, out = signal.istft(z * np.sqrt(gain), fs, nperseg=STFT_SAMPLES, noverlap=STFT_SAMPLES * 3 // 4)
    return out[: y.size]


def denoised(y: np.ndarray, fs: int, method: str) -> np.ndarray:
    """``y`` denoised by ``method`` (``boll``, ``boll4``, ``berouti``, ``none``, each optionally ``+lowpass``)."""
    name, _, low = method.partition("+")
    sub = SUBTRACTION[name]
    out = y if sub is None else spectral_subtraction(y, fs, *sub)
    if low == "lowpass":
        out = signal.sosfiltfilt(signal.butter(8, LOWPASS_HZ, fs=fs, output="sos"), out)
    return np.clip(out, -1.0, 1.0)


def by_glide(name: str, base: dict, result: dict) -> None:
    """Which reference point of the DR moves, voiced frames lost, and the f0 difference (cents)."""
    c, g = base["glides"].set_index("trial"), result["glides"].set_index("trial")
    f0c, f0n = base["f0"], result["f0"]
    full = c[c["full"] & np.isfinite(c["dr"])].index
    moved = [t for t in full if not abs(g.loc[t, "dr"] - c.loc[t, "dr"]) <= 0.02]
    for label, trials in (("moved", moved), ("kept", [t for t in full if t not in moved])):
        lost, cents, shifts = [], [], {k: [] for k in ("t_A", "t_a", "t_b", "t_B")}
        for t in trials:
            a = f0c[f0c["trial"] == t].reset_index(drop=True)
            b = f0n[f0n["trial"] == t].reset_index(drop=True)
            inside = (a["time_s"] >= c.loc[t, "t_A"]) & (a["time_s"] <= c.loc[t, "t_B"])
            lost.append(int((inside & a["voiced"] & ~b["voiced"]).sum()))
            both = inside & a["voiced"] & b["voiced"]
            cents.append(float(np.median(1200 * np.abs(np.log2(b["f0_hz"][both] / a["f0_hz"][both])))))
            for k in shifts:
                shifts[k].append(abs(g.loc[t, k] - c.loc[t, k]))
        print(f"lab.{name}.{label}.n={len(trials)}")
        if trials:
            print(f"lab.{name}.{label}.voiced_frames_lost_median={np.median(lost):g}")
            print(f"lab.{name}.{label}.f0_diff_cents_median={np.median(cents):.1f}")
            for k, v in shifts.items():
                print(f"lab.{name}.{label}.{k}_moved_over_20ms={int(np.sum(np.asarray(v) > 0.02))}")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--blocks", type=int, default=4)
    ap.add_argument("--seed", type=int, default=4242)
    ap.add_argument("--cases", nargs="*", default=None)
    ap.add_argument("--denoise", nargs="*", default=None, help="denoising experiments, e.g. boll4+lowpass")
    ap.add_argument("--by-glide", action="store_true", help="which reference point moves, and why")
    args = ap.parse_args()
    cfg = load_config(ROOT / "config" / "config.yaml")
    a = cfg["analysis"]
    with tempfile.TemporaryDirectory() as tmp:
        clean = Path(tmp, "clean", "S")
        write_subject(clean, make_trial_list(args.blocks, args.seed), "pass", args.seed, cfg)
        x, fs = sf.read(clean / "session.wav")
        base_result = analyse_subject("S", clean, "real", cfg["recordings"], cfg["stimuli"], a)
        base = base_result["glides"]
        print(f"lab.clean.n_full={int(base['full'].sum())}")
        cases = lab_cases(x, fs, args.seed)
        cases["clean"] = x
        if args.denoise:
            cases = {
                f"{name}.{m}": denoised(cases[name], fs, m)
                for m in args.denoise
                for name in cases
                if not args.cases or name in args.cases
            }
        if args.before is None and not args.denoise:
            from modallock.analysis.conditioning import highpassed

            cases["control_highpass"] = highpassed(x, fs, a["voicing"])
        for name, y in cases.items():
            if name == "clean" or (args.cases and not args.denoise and name not in args.cases):
                continue
            folder = Path(tmp, name, "S")
            folder.mkdir(parents=True)
            shutil.copy(clean / "trials.csv", folder / "trials.csv")
            sf.write(folder / "session.wav", y, fs, subtype="FLOAT" if args.denoise else "PCM_16")
            if args.before is None and not args.denoise:
                rec = load_recording("S", folder, cfg["recordings"], cfg["stimuli"], a["window"])
                _, audio = extract_f0(rec, {}, voice_cfg=a["schedule_check"], voicing_cfg=a["voicing"])
                found = next(iter(audio.attrs["recording"].values()))
                print(f"lab.{name}.conditioned={found['conditioned']}")
                print(f"lab.{name}.noise_floor_dbfs={found['noise_floor_dbfs']:.1f}")
                print(f"lab.{name}.dc={found['dc']:.4f}")
                print(f"lab.{name}.hum_dbfs={found['hum_dbfs']:.1f}")
            try:
                result = analyse_subject("S", folder, "real", cfg["recordings"], cfg["stimuli"], a)
            except RecordingError as exc:
                print(f"lab.{name}.error={exc}")
                continue
            share, n = dr_agreement(base, result["glides"])
            print(f"lab.{name}.dr_agreement={share:.3f}")
            print(f"lab.{name}.n_compared={n}")
            print(f"lab.{name}.n_full={int(result['glides']['full'].sum())}")
            print(f"lab.{name}.schedule_flags={int((result['diagnostics']['schedule_flag'] != '').sum())}")
            if args.by_glide:
                by_glide(name, base_result, result)
            sys.stdout.flush()


if __name__ == "__main__":
    main()
