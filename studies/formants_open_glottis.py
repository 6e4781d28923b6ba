"""Which F1 the in-silico singers' sound carries: the closed-glottis F1 of their tracts (the
truth of ``subject.json``) against the tract loaded by an open glottis, and what two
estimates from the sound find.

Run the in-silico experiment and the analysis first (``snakemake --cores 2 insilico
stage_analysis``), then::

    OPENBLAS_NUM_THREADS=1 python studies/formants_open_glottis.py [--results results] [--gain 0]

The truth of a singer (``formants`` accuracy, docs/formants.md) is the lowest resonance of
her Webster tract closed at the glottis (``simulator.tract.resonances``). Her two-mass folds
(Ishizaka & Flanagan 1972) rest with a gap: their glottis is never closed, and an open glottis
of area ``A_g`` and depth ``d`` (the folds' thickness d1 + d2), a mass of air between the tract
and the constant subglottal pressure, adds ``A_g/d`` to the Webster stiffness at the glottal
node (``simulator.tract.resonances`` with ``glottal_stiffness_m``, the lip resistance as in the truth): a stiffer end,
a higher F1. Printed per singer and vowel (``name=value`` lines): the truth, F1 with the
glottis open at half, one and two times the folds' rest area, the sweep's pooled F1 and
Praat Burg's (``subject_formants``, as the formants rule), signed errors against the truth.

``--phase`` adds a second signature of the resonance from the same sound: the harmonics'
phases relative to the fundamental, ``ψ_k = arg(c_k c₁*^k)`` (independent of the time
origin), fall by about π as k·f0 sweeps up through a resonance; per vowel, the frequency of
the steepest fall of ψ_k along each harmonic k = 2..8 whose sweep spans the truth (a
diagnostic that uses the truth to pick the harmonics, not an estimator), the median over
the glides; the same on the synthetic cohort (no source-tract coupling) as the control.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from modallock.config import load_config
from modallock.formants.harmonics import frame_centres
from modallock.formants.subject import subject_formants
from modallock.simulator.model import load_vowel, variant_config
from modallock.simulator.tract import assemble, resonances

sys.path.insert(0, str(Path(__file__).parent))
from formants_accuracy import insilico_singers, synthetic_subjects  # noqa: E402

#: open-glottis areas, as multiples of the two-mass folds' rest area (at the glottal length)
AREA_MULTIPLES = (0.5, 1.0, 2.0)
#: the phase diagnostic: analysis step (s), window (periods), harmonics, and the least fall
#: counted (rad per unit of ln f; a resonance's π over its bandwidth falls far faster)
PHASE_STEP_S, PHASE_PERIODS, PHASE_HARMONICS, PHASE_MIN_SLOPE = 0.01, 4.0, 8, -3.0


def complex_harmonics(g) -> tuple[np.ndarray, np.ndarray]:
    """f0 (Hz) and the complex harmonic amplitudes (frames × PHASE_HARMONICS) of one glide."""
    fs = g.sample_rate_hz
    c, f0c = frame_centres(np.asarray(g.track_t, float), np.asarray(g.track_f0, float), PHASE_STEP_S, PHASE_PERIODS)
    st = g.start_s + np.arange(g.samples.size) / fs
    keep = (c - 0.5 * PHASE_PERIODS / f0c >= st[0]) & (c + 0.5 * PHASE_PERIODS / f0c <= st[-1])
    c, f0c = c[keep], f0c[keep]
    v = np.isfinite(g.track_f0)
    ph = 2 * np.pi * np.cumsum(np.interp(st, g.track_t[v], g.track_f0[v])) / fs
    k = np.arange(1, PHASE_HARMONICS + 1)
    out = np.zeros((c.size, k.size), complex)
    for i, (tc, f) in enumerate(zip(c, f0c)):
        h, ci = int(round(0.5 * PHASE_PERIODS * fs / f)), int(round((tc - g.start_s) * fs))
        idx = np.clip(np.arange(ci - h, ci + h + 1), 0, g.samples.size - 1)
        w = 0.5 + 0.5 * np.cos(np.pi * (idx - ci) / h)
        out[i] = (g.samples[idx] * w) @ np.exp(-1j * np.outer(ph[idx] - ph[ci], k))
    return f0c, out


def phase_fall_hz(glides, vowel: str, truth_hz: float) -> tuple[float, int]:
    """Median frequency (Hz) of the steepest fall of ψ_k over the harmonic sweeps spanning
    ``truth_hz``, and how many sweeps."""
    found = []
    for g in (g for g in glides if g.vowel == vowel):
        f0, ck = complex_harmonics(g)
        if f0.size < 20:
            continue
        psi = np.angle(ck * np.conj(ck[:, :1]) ** np.arange(1, PHASE_HARMONICS + 1))
        for k in range(2, PHASE_HARMONICS + 1):
            order = np.argsort(k * f0)
            f, u = (k * f0)[order], np.unwrap(psi[order, k - 1])
            if not f[0] < truth_hz < f[-1]:
                continue
            grid = np.linspace(np.log(f[0]), np.log(f[-1]), 60)
            smooth = np.convolve(np.interp(grid, np.log(f), u), np.ones(5) / 5, mode="same")
            slope = np.gradient(smooth, grid)[3:-3]
            j = int(np.argmin(slope))
            if slope[j] < PHASE_MIN_SLOPE:
                found.append(float(np.exp(grid[3:-3][j])))
    return (float(np.median(found)) if found else float("nan")), len(found)


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--results", type=Path, default=Path("results"))
    ap.add_argument("--gain", default="0")
    ap.add_argument("--phase", action="store_true")
    args = ap.parse_args(argv)
    config = load_config(args.results.parent / "config" / "config.yaml")
    sim = variant_config(config["simulator"], config["insilico"]["source"])
    theta, n_el, c = float(sim["tract"]["lip_resistance_theta"]), int(sim["n_elements"]), float(sim["sound_speed_m_s"])
    folds = config["simulator"]["two_mass"]
    rest_m2 = (
        float(folds["rest_area_cm2"]) * 1e-4 * float(folds["glottal_length_mm"]) / float(folds["reference_length_mm"])
    )
    depth_m = sum(float(d) for d in folds["thickness_mm"]) * 1e-3
    print(f"rest_area_cm2={rest_m2 * 1e4:.4f}")
    print(f"depth_mm={depth_m * 1e3:.2f}")
    errors: dict[str, list] = {}
    for rec, glides, truth in insilico_singers(args.results, config, args.gain):
        voice = json.loads((rec / "subject.json").read_text())["voice"]
        table = subject_formants(rec.name, glides, config["formants"], config["seed"])
        pooled = table[table["trial"].isna()].set_index(["vowel", "method"])["f1_hz"]
        for vowel, f1 in truth.items():
            fem = assemble(load_vowel(sim, vowel).scaled(voice["length_scale"][vowel]), n_el, c)
            closed = float(resonances(fem, theta, 1)[0][0])
            name = f"{rec.name}.{vowel}"
            print(f"{name}.truth_hz={f1:.1f}")
            print(f"{name}.closed_hz={closed:.1f}")
            for mult in AREA_MULTIPLES:
                loaded = float(resonances(fem, theta, 1, glottal_stiffness_m=mult * rest_m2 / depth_m)[0][0])
                print(f"{name}.open_{mult:g}x_rest_hz={loaded:.1f}")
                print(f"{name}.open_{mult:g}x_rest_shift_pct={100 * (loaded / f1 - 1):+.1f}")
                errors.setdefault(f"{vowel}.open_{mult:g}x_rest", []).append(100 * (loaded / f1 - 1))
            for method in ("sweep", "burg"):
                est = float(pooled.get((vowel, method), np.nan))
                print(f"{name}.{method}_hz={est:.1f}")
                print(f"{name}.{method}_error_pct={100 * (est / f1 - 1):+.1f}")
                errors.setdefault(f"{vowel}.{method}", []).append(100 * (est / f1 - 1))
            if args.phase:
                fall, n = phase_fall_hz(glides, vowel, f1)
                print(f"{name}.phase_fall_hz={fall:.1f}")
                print(f"{name}.phase_fall_error_pct={100 * (fall / f1 - 1):+.1f}")
                print(f"{name}.phase_fall_sweeps={n}")
    for key, vals in errors.items():
        print(f"insilico.{key}.median_signed_pct={np.nanmedian(vals):+.1f}")
    if args.phase:
        for folder, meta, glides, _ in synthetic_subjects(args.results, config):
            for vowel, formants in meta["formants_hz"].items():
                fall, n = phase_fall_hz(glides, vowel, formants[0])
                print(f"{folder.name}.{vowel}.phase_fall_error_pct={100 * (fall / formants[0] - 1):+.1f}")
                print(f"{folder.name}.{vowel}.phase_fall_sweeps={n}")


if __name__ == "__main__":
    main()
