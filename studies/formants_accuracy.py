"""Accuracy and speed of the formants stage against known F1, per source.

Run the analysis first (``snakemake --cores 2 stage_analysis``), then::

    OPENBLAS_NUM_THREADS=1 python studies/formants_accuracy.py [--results results] [--vtl-cache DIR] [--no-vtl]
        [--conditional] [--no-model-spread] [--no-misfit] [--insilico-gain G [--only-insilico]] [--profile]

``--conditional`` gives each glide the interval conditional on the subject's pooled fit
(the bootstrap of the glide's blocks alone, as before the joint bootstrap), for comparison;
``--no-model-spread`` leaves out of every interval the alternative envelope models' spread
(``formants.model_spread``), ``--no-misfit`` the misfit shared across glides
(``formants.misfit``); with both, the bootstrap's interval alone.

Sources and their truth:

``synthetic``
    The default cohort (its recordings and Praat f0 tracks under ``results/``): F1 drawn
    per subject and vowel, in each ``subject.json``.
``vtl``
    VocalTractLab glides (``pip install -e '.[peer]'``): the JD3 speaker's vowel shapes
    (``VTL_SHAPES``), commanded F0 150 -> 450 -> 150 Hz, 2 s each way (two glides of 2 s per
    shape), Praat's cc f0 as in ``simulation_vtl``; F1 the lowest peak of VTL's transfer
    function of the shape. The audio is cached in ``--vtl-cache`` (VTL takes ~30 s a run).

Prints ``name=value`` lines: per source and method the median and 90th percentile of
|pooled F1 error| (%), the median |per-glide error| (%) and the 95 % interval's coverage;
the same restricted to the frames where f0 > 300 Hz (both methods see only those frames),
and how many times the sweep's median error is smaller than Burg's there; the median
CPU seconds per subject (one core: run with OPENBLAS_NUM_THREADS=1), reading the glides and
one ``subject_formants`` with both methods, as the rule's job does.

``--insilico-gain G`` adds the in-silico singers of that gain (after ``snakemake --cores 2
insilico``; F1 of their drawn tracts as the truth), ``--only-insilico`` leaves out the others.
``--profile`` prints, instead of the tables, each source's F1 profile
(:func:`modallock.formants.accuracy.f1_profile`): the RMS residual with F1 held at the truth
and at every semitone to half an octave either side, against the fit's own.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd

from modallock.config import load_config
from modallock.formants.accuracy import f1_profile
from modallock.formants.accuracy import vtl_glides as glides_of_run
from modallock.formants.stage import subject_glides
from modallock.formants.subject import GlideAudio, subject_formants

#: JD3's vowel shapes of the VTL set (German [a e i o u ø]).
VTL_SHAPES = ("a", "e", "i", "o", "u", "2")
VTL_RUN = {"f_low_hz": 150.0, "f_high_hz": 450.0, "duration_s": 2.0}
HIGH_F0_HZ = 300.0


def above(glides: list[GlideAudio], f0_hz: float) -> list[GlideAudio]:
    """The glides with their f0 track unvoiced wherever f0 <= ``f0_hz`` (both methods use only voiced frames)."""
    return [dataclasses.replace(g, track_f0=np.where(g.track_f0 > f0_hz, g.track_f0, np.nan)) for g in glides]


def synthetic_subjects(results: Path, config: dict):
    """The synthetic cohort's subjects with an f0 track: (folder, subject.json, glides, CPU s to read)."""
    syn_dir = Path(config["analysis"]["synthetic_recordings_dir"])
    syn_dir = syn_dir if syn_dir.is_absolute() else results.parent / syn_dir
    for folder in sorted(p for p in syn_dir.iterdir() if (p / "subject.json").is_file()):
        f0_csv = results / "f0" / f"{folder.name}.csv"
        if not f0_csv.is_file():
            continue
        meta = json.loads((folder / "subject.json").read_text())
        c0 = time.process_time()
        glides = subject_glides(
            folder.name,
            folder,
            config["recordings"],
            config["stimuli"],
            config["analysis"]["window"],
            config["analysis"]["exclusion"]["clip_level"],
            f0_csv,
        )
        yield folder, meta, glides, time.process_time() - c0


def synthetic_tables(results: Path, config: dict) -> tuple[list, list, list]:
    cfg = config["formants"]
    tables, highs, times = [], [], []
    for folder, meta, glides, read_s in synthetic_subjects(results, config):
        subject = folder.name
        c0 = time.process_time()
        both = subject_formants(subject, glides, cfg, config["seed"])  # the stage's work for a subject
        times.append({"read": read_s, "formants": time.process_time() - c0})
        speed = pd.read_csv(folder / "trials.csv").set_index("trial")["speed"]
        truth = {v: f[0] for v, f in meta["formants_hz"].items()}
        both["truth_hz"] = both["vowel"].map(truth)
        both["profile"] = meta["profile"]
        both["speed"] = both["trial"].map(speed)
        tables.append(both)
        high = subject_formants(subject, above(glides, HIGH_F0_HZ), cfg, config["seed"])
        high["truth_hz"] = high["vowel"].map(truth)
        high["profile"] = meta["profile"]
        highs.append(high)
        print(
            f"# {subject} ({meta['profile']}): cpu read {read_s:.2f} s, formants (sweep and Burg) "
            f"{times[-1]['formants']:.2f} s",
            file=sys.stderr,
        )
    return tables, highs, times


def insilico_singers(results: Path, config: dict, gain: str):
    """The in-silico singers of one gain (``results/insilico/g{gain}/``): (name, glides, F1 of
    their drawn tracts by vowel, from the Webster eigenproblem in ``subject.json``)."""
    folder = results / "insilico" / f"g{gain}"
    for rec in sorted((folder / "recordings").iterdir()):
        meta = json.loads((rec / "subject.json").read_text())
        glides = subject_glides(
            rec.name,
            rec,
            config["recordings"],
            config["stimuli"],
            config["analysis"]["window"],
            config["analysis"]["exclusion"]["clip_level"],
            folder / "f0" / f"{rec.name}.csv",
        )
        yield rec, glides, meta["voice"]["f1_hz"]


def insilico_tables(results: Path, config: dict, gain: str) -> tuple[list, list]:
    """The in-silico singers' tables, the F1 of their drawn tracts as the truth."""
    cfg = config["formants"]
    tables, highs = [], []
    for rec, glides, truth in insilico_singers(results, config, gain):
        tables.append(
            subject_formants(rec.name, glides, cfg, config["seed"]).assign(
                truth_hz=lambda d, truth=truth: d["vowel"].map(truth)
            )
        )
        highs.append(
            subject_formants(rec.name, above(glides, HIGH_F0_HZ), cfg, config["seed"]).assign(
                truth_hz=lambda d, truth=truth: d["vowel"].map(truth)
            )
        )
        print(f"# {rec.name}: F1 {truth}", file=sys.stderr)
    return tables, highs


def vtl_glides(config: dict, cache: Path) -> dict:
    """shape -> (F1 of the transfer function, [rise, fall] GlideAudio), synthesised once and cached."""
    from modallock.peer_vtl.glides import run_vtl

    cache.mkdir(parents=True, exist_ok=True)
    out = {}
    for shape in VTL_SHAPES:
        path = cache / f"vtl_{shape}.npz"
        if not path.is_file():
            run = run_vtl(f"formants_{shape}", {"tract_shape": shape, **VTL_RUN}, config["simulator"]["vtl"])
            tr = run.trajectory
            np.savez(
                path,
                audio=run.audio,
                fs=run.sample_rate_hz,
                f1=run.f1_hz,
                t=tr["run_time_s"].to_numpy(),
                f0=tr["f0_hz"].to_numpy(float),
                direction=tr["direction"].to_numpy().astype(str),
            )
        z = np.load(path)
        glides = glides_of_run(
            z["audio"],
            float(z["fs"]),
            shape,
            z["t"],
            z["f0"],
            z["direction"],
            config["analysis"]["exclusion"]["clip_level"],
        )
        out[shape] = (float(z["f1"]), glides)
    return out


def vtl_tables(config: dict, cache: Path) -> tuple[list, list]:
    tables, highs = [], []
    for f1, glides in vtl_glides(config, cache).values():
        for target, gl in ((tables, glides), (highs, above(glides, HIGH_F0_HZ))):
            t = subject_formants("vtl", gl, config["formants"], config["seed"])
            t["truth_hz"] = f1
            target.append(t)
    return tables, highs


def errors(table: pd.DataFrame) -> pd.DataFrame:
    t = table.copy()
    t["abs_err_pct"] = 100 * (t["f1_hz"] / t["truth_hz"] - 1).abs()
    t["covered"] = (t["f1_ci_low_hz"] <= t["truth_hz"]) & (t["truth_hz"] <= t["f1_ci_high_hz"])
    return t


def report(name: str, table: pd.DataFrame, high: pd.DataFrame) -> None:
    t, h = errors(table), errors(high)
    for method in ("sweep", "burg"):
        m = t[t["method"] == method]
        pooled, glide = m[m["trial"].isna()], m[m["trial"].notna()]
        print(f"{name}.pooled.{method}.n={pooled['f1_hz'].notna().sum()}")
        print(f"{name}.pooled.{method}.median_abs_error_pct={pooled['abs_err_pct'].median():.3f}")
        print(f"{name}.pooled.{method}.p90_abs_error_pct={pooled['abs_err_pct'].quantile(0.9):.3f}")
        print(f"{name}.pooled.{method}.max_abs_error_pct={pooled['abs_err_pct'].max():.3f}")
        print(f"{name}.pooled.{method}.ci95_coverage={pooled[pooled['f1_hz'].notna()]['covered'].mean():.3f}")
        print(f"{name}.glide.{method}.n={glide['f1_hz'].notna().sum()}")
        print(f"{name}.glide.{method}.no_estimate={glide['f1_hz'].isna().sum()}")
        print(f"{name}.glide.{method}.median_abs_error_pct={glide['abs_err_pct'].median():.3f}")
        est = glide[glide["f1_hz"].notna()]
        print(f"{name}.glide.{method}.ci95_coverage={est['covered'].mean():.3f}")
        if "speed" in glide:
            for speed, g in est.groupby("speed"):
                print(f"{name}.glide_{speed}.{method}.median_abs_error_pct={g['abs_err_pct'].median():.3f}")
                print(f"{name}.glide_{speed}.{method}.ci95_coverage={g['covered'].mean():.3f}")
        for vowel, g in pooled.groupby("vowel"):
            print(f"{name}.pooled_{vowel}.{method}.median_abs_error_pct={g['abs_err_pct'].median():.3f}")
        hp = h[(h["method"] == method) & h["trial"].isna()]
        print(f"{name}.f0_above_{HIGH_F0_HZ:.0f}.pooled.{method}.n={hp['f1_hz'].notna().sum()}")
        print(f"{name}.f0_above_{HIGH_F0_HZ:.0f}.pooled.{method}.median_abs_error_pct={hp['abs_err_pct'].median():.3f}")
        print(
            f"{name}.f0_above_{HIGH_F0_HZ:.0f}.pooled.{method}.p90_abs_error_pct={hp['abs_err_pct'].quantile(0.9):.3f}"
        )
    hp = h[h["trial"].isna()].groupby("method")["abs_err_pct"].median()
    print(f"{name}.f0_above_{HIGH_F0_HZ:.0f}.burg_over_sweep_median_error={hp['burg'] / hp['sweep']:.1f}")


#: F1 held at the truth times 2^(k/12), k = -6..6 (half an octave each way, in semitones)
PROFILE_STEPS = np.arange(-6, 7)


def profile(name: str, cases, cfg: dict) -> None:
    """Print, per case (label, glides, vowel, true F1), the pooled fit's F1 and RMS residual and
    the RMS with F1 held at the truth and at semitones around it (:func:`f1_profile`); then,
    per source, the median excess of the cost at the truth over the fit's own (%)."""
    excess = []
    for label, glides, vowel, truth in cases:
        prof = f1_profile(glides, vowel, cfg, list(truth * 2.0 ** (PROFILE_STEPS / 12.0)))
        if not prof:
            print(f"{name}.profile.{label}.{vowel}=no usable glide")
            continue
        est, grid = prof[0], prof[1:]
        at_truth = grid[list(PROFILE_STEPS).index(0)]["rms_db"]
        cost_excess = 100 * ((at_truth / est["rms_db"]) ** 2 - 1)
        excess.append(cost_excess)
        curve = " ".join(f"{g['rms_db'] - est['rms_db']:+.3f}" for g in grid)
        print(
            f"{name}.profile.{label}.{vowel}: f1 {est['f1_hz']:.1f} truth {truth:.1f} Hz, rms {est['rms_db']:.3f} dB, "
            f"at truth {cost_excess:+.2f} % cost; rms - fit's (dB) at truth x 2^(k/12), k = -6..6: {curve}"
        )
    if excess:
        print(f"{name}.profile.median_cost_excess_at_truth_pct={np.median(excess):.2f}")


def profiles(args, config: dict) -> None:
    """``--profile``: the F1 profiles of the synthetic cohort's passing subjects, the VTL set and,
    with ``--insilico-gain``, the in-silico singers (no accuracy tables)."""
    cfg = config["formants"]
    cases = []
    for folder, meta, glides, _ in synthetic_subjects(args.results, config):
        if meta["profile"] == "pass":
            cases += [(folder.name, glides, v, f[0]) for v, f in meta["formants_hz"].items()]
    profile("synthetic_pass", cases, cfg)
    if not args.no_vtl:
        profile("vtl", [("vtl", gl, shape, f1) for shape, (f1, gl) in vtl_glides(config, args.vtl_cache).items()], cfg)
    if args.insilico_gain is not None:
        cases = [
            (rec.name, glides, v, f1)
            for rec, glides, truth in insilico_singers(args.results, config, args.insilico_gain)
            for v, f1 in truth.items()
        ]
        profile(f"insilico_g{args.insilico_gain}", cases, cfg)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--results", type=Path, default=Path("results"))
    ap.add_argument("--config", type=Path, default=Path("config/config.yaml"))
    ap.add_argument("--vtl-cache", type=Path, default=Path("/tmp/modallock_formants_vtl"))
    ap.add_argument("--no-vtl", action="store_true")
    ap.add_argument("--conditional", action="store_true")
    ap.add_argument("--no-model-spread", action="store_true", help="leave out the alternative envelope models' spread")
    ap.add_argument(
        "--no-misfit",
        action="store_true",
        help="leave out the misfit shared across glides (formants.misfit.bands_per_octave 0)",
    )
    ap.add_argument(
        "--insilico-gain",
        help="also the in-silico singers of this gain label (after `snakemake --cores 2 insilico`), e.g. 0",
    )
    ap.add_argument("--only-insilico", action="store_true", help="skip the synthetic cohort and VTL")
    ap.add_argument(
        "--profile",
        action="store_true",
        help="only the F1 profiles: the RMS residual with F1 held at the truth and around it, per source",
    )
    args = ap.parse_args()
    if args.conditional:  # no pooled resamples reach the glides' bootstrap
        import modallock.formants.subject as subject_module

        subject_module.held_part = lambda steps, free: None
    config = load_config(args.config)
    if args.no_model_spread:
        config["formants"]["model_spread"].update(source_degrees=[], max_hz=[])
    if args.no_misfit:
        config["formants"]["misfit"]["bands_per_octave"] = 0
    if args.profile:
        profiles(args, config)
        return
    if args.insilico_gain is not None:
        it, ih = insilico_tables(args.results, config, args.insilico_gain)
        report(f"insilico_g{args.insilico_gain}", pd.concat(it, ignore_index=True), pd.concat(ih, ignore_index=True))
        if args.only_insilico:
            return
    if not (args.results / "f0").is_dir():
        sys.exit(f"{args.results / 'f0'} is missing; run `snakemake --cores 2 stage_analysis` first")
    tables, highs, times = synthetic_tables(args.results, config)
    table, high = pd.concat(tables, ignore_index=True), pd.concat(highs, ignore_index=True)
    passing = table["profile"] == "pass"
    report("synthetic_pass", table[passing], high[high["profile"] == "pass"])
    report("synthetic_all", table, high)
    t = pd.DataFrame(times)
    print(f"synthetic.subjects={len(t)}")
    for col in ("read", "formants"):
        print(f"speed.{col}_cpu_s_per_subject_median={t[col].median():.2f}")
    print(f"speed.total_cpu_s_per_subject_median={t.sum(axis=1).median():.2f}")
    print(f"speed.total_cpu_s_per_subject_max={t.sum(axis=1).max():.2f}")
    if not args.no_vtl:
        vt, vh = vtl_tables(config, args.vtl_cache)
        vt, vh = pd.concat(vt, ignore_index=True), pd.concat(vh, ignore_index=True)
        report("vtl", vt, vh)
        pooled = errors(vt[vt["trial"].isna()])
        for r in pooled.itertuples(index=False):
            print(f"vtl.{r.vowel}.{r.method}.f1_hz={r.f1_hz:.1f}")
        for shape, f1 in pooled.groupby("vowel")["truth_hz"].first().items():
            print(f"vtl.{shape}.truth_f1_hz={f1:.1f}")


if __name__ == "__main__":
    main()
