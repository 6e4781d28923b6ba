"""One subject's F1 table: per glide and pooled per vowel, by the sweep fit and by Praat's Burg.

A glide with too little to estimate from gets a row with an empty estimate and the
reason, checked in this order: fewer than ``min_frames`` analysis frames voiced over their
whole window (``too few voiced frames``), more than ``max_clipped_fraction`` of its samples
at full scale (``clipped``: clipping flattens the loud harmonics), fewer than
``min_frames`` frames with ``min_harmonics`` harmonics above the noise floor (``no
harmonics above the noise floor``). The other glides, and the other subjects, go on.
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy.stats import norm

from .bootstrap import bootstrap_steps, held_part, percentile_f1
from .burg import burg_track, voiced_at
from .envelope import EnvelopeFit, EnvelopeProblem, Rows, fit_envelope, rows_from_frames, tract_levels
from .harmonics import HarmonicFrames, harmonic_levels
from .misfit import misfit_variance

FORMANT_COLUMNS = (
    "subject",
    "vowel",
    "trial",
    "method",
    "f1_hz",
    "b1_hz",
    "f1_ci_low_hz",
    "f1_ci_high_hz",
    "f1_model_sd_hz",
    "f1_misfit_sd_hz",
    "n_frames",
    "reason",
)
METHODS = ("sweep", "burg")
#: Mixed into the seeds so that the bootstrap's draws differ from every other stage's.
SEED_SALT = 0xF1F1


@dataclass
class GlideAudio:
    """One glide's audio and its Praat f0 track (times on the audio's axis)."""

    trial: int
    vowel: str
    samples: np.ndarray
    sample_rate_hz: float
    start_s: float
    track_t: np.ndarray
    track_f0: np.ndarray
    clipped_fraction: float = 0.0


@dataclass
class _Prepared:
    glide: GlideAudio
    frames: HarmonicFrames
    usable: np.ndarray
    reason: str


def subject_rng(seed: int, subject: str, *more: int) -> np.random.Generator:
    """The bootstrap generator of a subject (and of one of its glides with ``more``)."""
    return np.random.default_rng([SEED_SALT, int(seed), zlib.crc32(subject.encode()), *map(int, more)])


def prepare_glide(glide: GlideAudio, cfg: dict) -> _Prepared:
    """Harmonic levels of a glide and the reason it cannot be used ('' if it can)."""
    frames = harmonic_levels(
        glide.samples,
        glide.sample_rate_hz,
        glide.start_s,
        glide.track_t,
        glide.track_f0,
        float(cfg["frame_step_s"]),
        float(cfg["n_periods"]),
        float(cfg["max_hz"]),
    )
    usable = (
        frames.usable(float(cfg["max_hz"]), float(cfg["floor_margin_db"]))
        if frames.n_frames
        else np.zeros((0, 0), bool)
    )
    min_frames, min_harm = int(cfg["min_frames"]), int(cfg["min_harmonics"])
    rich = usable.sum(axis=1) >= min_harm if usable.size else np.zeros(frames.n_frames, bool)
    usable = usable & rich[:, None] if usable.size else usable
    if frames.n_frames < min_frames:
        reason = f"too few voiced frames ({frames.n_frames} < {min_frames})"
    elif glide.clipped_fraction > float(cfg["max_clipped_fraction"]):
        reason = f"clipped ({100 * glide.clipped_fraction:.2f} % of samples at full scale)"
    elif int(rich.sum()) < min_frames:
        reason = (
            f"no harmonics above the noise floor ({int(rich.sum())} frames with {min_harm} harmonics "
            f"{cfg['floor_margin_db']} dB above it, < {min_frames})"
        )
    else:
        reason = ""
    return _Prepared(glide, frames, usable, reason)


def _rows(prepared: list[_Prepared], clusters: list[np.ndarray]) -> Rows:
    return rows_from_frames(
        [p.frames.level_db for p in prepared],
        [p.frames.f0_hz for p in prepared],
        [p.usable for p in prepared],
        clusters,
    )


def _bounds(cfg: dict) -> tuple[np.ndarray, np.ndarray]:
    (flo, fhi), (blo, bhi) = cfg["formant_bounds_hz"], cfg["bandwidth_bounds_hz"]
    return np.array([flo, blo] * 3, float), np.array([fhi, bhi] * 3, float)


def pooled_starts(rows: Rows, vowel: str, cfg: dict) -> list[np.ndarray]:
    """Starting points of the pooled fit: the vowel's prior with F1 (and F2) from a coarse profile.

    F1 takes ``n_f1_starts`` log-spaced values over ``f1_search_hz`` with F2, F3 and the
    bandwidths at the prior. A vowel without a prior of its own (``prior_hz.default``)
    also has F2 searched, over ``f2_search_hz`` (above F1): its F2 may lie anywhere (a back
    vowel's near F1). The starts: the prior itself and, for each of the ``n_pooled_starts``
    F1 values of lowest cost (``prior`` or ``searched``: more where F2 is searched too), its
    best profile point (distinct F1 values, so that the starts reach different basins of F1,
    not the same F1 with two F2s).
    """
    own = vowel in cfg["prior_hz"] and vowel != "default"
    prior_f = cfg["prior_hz"][vowel if own else "default"]
    prior = np.column_stack([prior_f, cfg["prior_bandwidths_hz"]]).ravel().astype(float)
    f1_grid = np.geomspace(*cfg["f1_search_hz"], int(cfg["n_f1_starts"]))
    f2_grid = [prior[2]] if own else np.geomspace(*cfg["f2_search_hz"], int(cfg["n_f1_starts"]))
    prob = EnvelopeProblem(rows, int(cfg["source_degree"]), prior, np.ones(6, bool), None)
    costs = []
    for f1 in f1_grid:
        for f2 in f2_grid:
            x = prior.copy()
            x[0], x[2] = f1, f2
            if f1 >= x[2]:
                if not own:
                    continue
                x[2] = f1 + (prior[2] - prior[0])  # F1 above the prior F2: move F2 up by the prior's spacing
            costs.append((prob.cost(x), x))
    costs.sort(key=lambda c: c[0])
    best: dict = {}  # F1 value -> its best profile point, in order of cost
    for _, x in costs:
        best.setdefault(float(x[0]), x)
    return [prior] + list(best.values())[: int(cfg["n_pooled_starts"]["prior" if own else "searched"])]


def _empty_row(subject, vowel, trial, method, n_frames, reason) -> dict:
    return {
        "subject": subject,
        "vowel": vowel,
        "trial": trial,
        "method": method,
        "f1_hz": np.nan,
        "b1_hz": np.nan,
        "f1_ci_low_hz": np.nan,
        "f1_ci_high_hz": np.nan,
        "f1_model_sd_hz": np.nan,
        "f1_misfit_sd_hz": np.nan,
        "n_frames": n_frames,
        "reason": reason,
    }


def _row(subject, vowel, trial, method, f1, b1, ci, n_frames, model_sd=np.nan, misfit_sd=np.nan) -> dict:
    return {
        "subject": subject,
        "vowel": vowel,
        "trial": trial,
        "method": method,
        "f1_hz": f1,
        "b1_hz": b1,
        "f1_ci_low_hz": ci[0],
        "f1_ci_high_hz": ci[1],
        "f1_model_sd_hz": model_sd,
        "f1_misfit_sd_hz": misfit_sd,
        "n_frames": n_frames,
        "reason": "",
    }


def model_alternatives(cfg: dict) -> list[tuple[int, float]]:
    """The envelope models beside the configured one: ``(source_degree, max_hz)`` pairs.

    Each differs from the configured model in one choice (``model_spread``): another source
    degree at the configured band, or a lower band limit at the configured degree.
    """
    degree, max_hz = int(cfg["source_degree"]), float(cfg["max_hz"])
    spread = cfg["model_spread"]
    return [(int(d), max_hz) for d in spread["source_degrees"]] + [(degree, float(f)) for f in spread["max_hz"]]


def model_sd(f1_hz: float, alternatives: list[float]) -> float:
    """RMS deviation (Hz) of the alternative models' F1 from the configured model's (NaN without any)."""
    alt = np.asarray([a for a in alternatives if np.isfinite(a)], float)
    return float(np.sqrt(np.mean((alt - f1_hz) ** 2))) if alt.size else np.nan


def widened(ci: tuple, f1_hz: float, sd_hz: float, level: float, misfit_sd_hz: float = np.nan) -> tuple[float, float]:
    """The bootstrap interval with the model error added: each half-width in quadrature with
    z·sd (the model spread) and z·misfit_sd (the misfit shared across glides).

    ``z`` is the normal quantile of the interval's level (1.96 at 95 %). The bootstrap sees
    the sampling error only; the spread over equally adequate envelope models, and the
    configured model's misfit at the frequencies every glide samples, are errors shared by
    every frame of a subject's vowel, which no resampling of its glides can show. A term
    that is NaN is left out.
    """
    terms = [t for t in (sd_hz, misfit_sd_hz) if np.isfinite(t)]
    if not (terms and np.all(np.isfinite(ci))):
        return ci
    z = float(norm.ppf(0.5 + 0.5 * float(level)))
    sd = float(np.hypot.reduce(terms))
    lo = f1_hz - np.hypot(f1_hz - ci[0], z * sd)
    hi = f1_hz + np.hypot(ci[1] - f1_hz, z * sd)
    return float(lo), float(hi)


def misfit_sd(rows: Rows, fit: EnvelopeFit, cfg: dict) -> float:
    """The pooled F1's standard deviation (Hz) from the misfit shared across its glides
    (:func:`~modallock.formants.misfit.misfit_variance`); NaN with ``misfit.bands_per_octave`` 0."""
    bands = int(cfg["misfit"]["bands_per_octave"])
    return float(np.sqrt(misfit_variance(rows, fit, int(cfg["source_degree"]), bands))) if bands else np.nan


def _blocks(time_s: np.ndarray, block_s: float) -> np.ndarray:
    """Bootstrap clusters of a glide's frames: consecutive blocks of ``block_s``."""
    return np.floor((time_s - time_s[0]) / block_s).astype(int) if time_s.size else np.zeros(0, int)


def _median_ci(values: list[np.ndarray], n_boot: int, level: float, rng: np.random.Generator) -> tuple:
    """Percentile interval of the median of the pooled values, clusters resampled with replacement."""
    if len(values) < 2:
        return np.nan, np.nan
    sizes = np.array([v.size for v in values])
    counts = rng.multinomial(len(values), np.full(len(values), 1.0 / len(values)), size=int(n_boot))
    flat = np.concatenate(values)
    order = np.argsort(flat)
    owner = np.repeat(np.arange(len(values)), sizes)[order]
    # the weighted median of every resample at once: the first sorted value whose cumulative
    # weight reaches half the resample's (integer weights, so the sums are exact; a resample's
    # total is at most len(values) times the largest cluster, in 32 bits twice as fast)
    weight = np.int32 if 2 * len(values) * int(sizes.max()) < np.iinfo(np.int32).max else np.int64
    cum = np.cumsum(counts.astype(weight)[:, owner], axis=1, dtype=weight)
    meds = flat[order][np.count_nonzero(2 * cum < cum[:, -1:], axis=1)]
    alpha = 0.5 * (1.0 - float(level))
    lo, hi = np.quantile(meds, [alpha, 1.0 - alpha])
    return float(lo), float(hi)


LEVEL_COLUMNS = ("vowel", "f_hz", "tract_db", "fit_db")


def pooled_fit(good: list[_Prepared], vowel: str, cfg: dict) -> tuple[Rows, EnvelopeFit]:
    """The rows of a vowel's usable glides (one bootstrap cluster each) and their pooled envelope
    fit, from :func:`pooled_starts`."""
    rows = _rows(good, [np.full(p.frames.n_frames, j) for j, p in enumerate(good)])
    fit = fit_envelope(
        rows, pooled_starts(rows, vowel, cfg), _bounds(cfg), int(cfg["source_degree"]), max_iter=int(cfg["max_iter"])
    )
    return rows, fit


def sweep_rows(
    subject: str, vowel: str, prepared: list[_Prepared], cfg: dict, seed: int, levels: list | None = None
) -> list[dict]:
    """Sweep rows of one vowel: the pooled fit, then each glide's F1 and B1 given the pooled rest.

    Each interval is the bootstrap's widened by the model error (:func:`widened`): the
    pooled fit is made again under each of :func:`model_alternatives`, from the configured
    fit, and ``f1_model_sd_hz`` is their F1's RMS deviation from it; ``f1_misfit_sd_hz`` is
    what the configured fit's misfit, shared across the glides at the same frequencies, adds
    to its F1's standard deviation (:func:`misfit_sd`). A glide, fitted at the pooled rest,
    carries both relative to its F1.

    ``levels``, if given, receives the pooled harmonics' levels against frequency with the
    frame and source terms removed (:func:`~modallock.formants.envelope.tract_levels`), as a
    DataFrame of :data:`LEVEL_COLUMNS`.
    """
    good = [p for p in prepared if not p.reason]
    out = []
    boot = cfg["bootstrap"]
    n_boot, level = int(boot["n_resamples"]), float(boot["level"])
    degree = int(cfg["source_degree"])
    max_iter = int(cfg["max_iter"])
    lo, hi = _bounds(cfg)
    alt_iter = int(cfg["model_spread"]["max_iter"])
    pooled, pooled_alt = None, []
    if good:
        rows, pooled = pooled_fit(good, vowel, cfg)
        pooled_steps = bootstrap_steps(rows, pooled, degree, np.ones(6, bool), n_boot, subject_rng(seed, subject, 0))
        theta = pooled.theta
        for alt_degree, alt_max_hz in model_alternatives(cfg):  # the same data under each alternative model
            band = rows.f_hz <= alt_max_hz
            alt_rows = rows if band.all() else rows.subset(band)  # the same rows at the configured band
            if alt_rows.k.size:
                pooled_alt.append(fit_envelope(alt_rows, [theta], (lo, hi), alt_degree, max_iter=alt_iter).f1_hz)
        pooled_sd = model_sd(pooled.f1_hz, pooled_alt)
        pooled_misfit = misfit_sd(rows, pooled, cfg)
        ci = widened(
            percentile_f1(pooled, pooled_steps, np.ones(6, bool), level), pooled.f1_hz, pooled_sd, level, pooled_misfit
        )
        out.append(
            _row(
                subject, vowel, pd.NA, "sweep", pooled.f1_hz, pooled.b1_hz, ci, rows.n_frames, pooled_sd, pooled_misfit
            )
        )
        if levels is not None:
            f, tract, fitted = tract_levels(rows, pooled, degree)
            levels.append(pd.DataFrame({"vowel": vowel, "f_hz": f, "tract_db": tract, "fit_db": fitted}))
    else:
        out.append(_empty_row(subject, vowel, pd.NA, "sweep", 0, "no glide of this vowel could be used"))
    free = np.array([True, True, False, False, False, False])
    rel_lo, rel_hi = cfg["glide_f1_range"]
    for p in prepared:
        trial = p.glide.trial
        if p.reason:
            out.append(_empty_row(subject, vowel, trial, "sweep", p.frames.n_frames, p.reason))
            continue
        rows = _rows([p], [_blocks(p.frames.time_s, float(boot["block_s"]))])
        glo, ghi = lo.copy(), hi.copy()
        glo[0], ghi[0] = max(lo[0], rel_lo * theta[0]), min(hi[0], rel_hi * theta[0])
        starts = [np.r_[theta[0] * s, theta[1:]] for s in cfg["glide_f1_starts"]]
        fit = fit_envelope(rows, starts, (glo, ghi), degree, free=free, fixed_beta=pooled.beta, max_iter=max_iter)
        # the joint bootstrap: resample b of the glide's blocks steps from the pooled fit's resample b
        # (its whole glides), so the interval carries the error of the pooled rest it is fitted at
        held = held_part(pooled_steps, free) if pooled_steps is not None else None
        steps = bootstrap_steps(rows, fit, degree, free, n_boot, subject_rng(seed, subject, 1, trial), held)
        # a glide's F1 is fitted at the pooled rest, so it shares the pooled fit's model error:
        # the pooled spread and misfit, relative to F1
        sd = pooled_sd / pooled.f1_hz * fit.f1_hz
        misfit = pooled_misfit / pooled.f1_hz * fit.f1_hz
        ci = widened(percentile_f1(fit, steps, free, level), fit.f1_hz, sd, level, misfit)
        out.append(_row(subject, vowel, trial, "sweep", fit.f1_hz, fit.b1_hz, ci, rows.n_frames, sd, misfit))
    return out


def burg_rows(subject: str, vowel: str, prepared: list[_Prepared], cfg: dict, seed: int) -> list[dict]:
    """Burg rows of one vowel: each glide's median F1 over its voiced frames, and the pooled median."""
    boot = cfg["bootstrap"]
    n_boot, level = int(boot["n_resamples"]), float(boot["level"])
    out, pooled_f1, pooled_b1 = [], [], []
    for p in prepared:
        g = p.glide
        if p.reason:
            out.append(_empty_row(subject, vowel, g.trial, "burg", 0, p.reason))
            continue
        voiced = np.isfinite(g.track_f0)
        span = (g.track_t[voiced].min(), g.track_t[voiced].max())
        i0 = max(0, int((span[0] - g.start_s) * g.sample_rate_hz))
        i1 = min(g.samples.size, int(np.ceil((span[1] - g.start_s) * g.sample_rate_hz)) + 1)
        t, f1, b1 = burg_track(g.samples[i0:i1], g.sample_rate_hz, g.start_s + i0 / g.sample_rate_hz, cfg["burg"])
        ok = voiced_at(t, g.track_t, g.track_f0) & np.isfinite(f1)
        if ok.sum() < int(cfg["min_frames"]) * float(cfg["frame_step_s"]) / float(cfg["burg"]["time_step_s"]):
            out.append(
                _empty_row(subject, vowel, g.trial, "burg", int(ok.sum()), "Praat's Burg found too few F1 frames")
            )
            continue
        blocks = _blocks(t[ok], float(boot["block_s"]))
        parts = [f1[ok][blocks == b] for b in np.unique(blocks)]
        ci = _median_ci(parts, n_boot, level, subject_rng(seed, subject, 2, g.trial))
        out.append(
            _row(
                subject,
                vowel,
                g.trial,
                "burg",
                float(np.median(f1[ok])),
                float(np.nanmedian(b1[ok])),
                ci,
                int(ok.sum()),
            )
        )
        pooled_f1.append(f1[ok])
        pooled_b1.append(b1[ok])
    if pooled_f1:
        ci = _median_ci(pooled_f1, n_boot, level, subject_rng(seed, subject, 3))
        out.insert(
            0,
            _row(
                subject,
                vowel,
                pd.NA,
                "burg",
                float(np.median(np.concatenate(pooled_f1))),
                float(np.nanmedian(np.concatenate(pooled_b1))),
                ci,
                int(sum(v.size for v in pooled_f1)),
            ),
        )
    else:
        out.insert(0, _empty_row(subject, vowel, pd.NA, "burg", 0, "no glide of this vowel could be used"))
    return out


def subject_formants(
    subject: str, glides: list[GlideAudio], cfg: dict, seed: int, methods: tuple = METHODS, levels: list | None = None
) -> pd.DataFrame:
    """F1 of one subject: one row per glide and method and one pooled row per vowel and method.

    Parameters
    ----------
    subject : str
    glides : list of GlideAudio
    cfg : dict
        ``config['formants']``.
    seed : int
        The project's seed (``config['seed']``): the bootstrap draws come from it and the
        subject id.
    methods : tuple of str
        Any of :data:`METHODS`.
    levels : list, optional
        Receives per vowel the pooled harmonics' levels (see :func:`sweep_rows`).

    Returns
    -------
    pandas.DataFrame
        :data:`FORMANT_COLUMNS`; ``trial`` empty on the pooled rows; ``f1_hz`` etc. empty
        and ``reason`` given where nothing could be estimated.
    """
    rows = []
    for vowel in dict.fromkeys(g.vowel for g in glides):
        prepared = [prepare_glide(g, cfg) for g in glides if g.vowel == vowel]
        if "sweep" in methods:
            rows += sweep_rows(subject, vowel, prepared, cfg, seed, levels)
        if "burg" in methods:
            rows += burg_rows(subject, vowel, prepared, cfg, seed)
    table = pd.DataFrame(rows, columns=list(FORMANT_COLUMNS))
    table["trial"] = table["trial"].astype("Int64")
    table["n_frames"] = table["n_frames"].astype(int)
    order = {m: i for i, m in enumerate(METHODS)}
    table = table.assign(_m=table["method"].map(order), _p=table["trial"].notna())
    table = table.sort_values(["vowel", "_p", "trial", "_m"], kind="stable").drop(columns=["_m", "_p"])
    return table.reset_index(drop=True)
