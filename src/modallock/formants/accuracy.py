"""VocalTractLab glides as input of the formants stage: an accuracy check with a known F1 (run by
studies/formants_accuracy.py and the tests, not by a rule).

A VTL run (:func:`modallock.peer_vtl.glides.run_vtl`) commands F0 up and back down; its
rising and falling halves become two :class:`~modallock.formants.subject.GlideAudio`, with
Praat's f0 of the run (subharmonic frames left out) as their track and the run's F1 from
VTL's transfer function as the truth.
"""

from __future__ import annotations

import numpy as np

from .subject import GlideAudio


def vtl_glides(
    audio: np.ndarray,
    sample_rate_hz: float,
    shape: str,
    run_time_s: np.ndarray,
    f0_hz: np.ndarray,
    direction: np.ndarray,
    clip_level: float,
) -> list[GlideAudio]:
    """The rise (trial 1) and the fall (trial 2) of a VTL run, with the vowel label ``shape``.

    ``run_time_s``, ``f0_hz``, ``direction`` are the run's trajectory columns (s from the
    run's start, Hz with NaN unvoiced or subharmonic, ``rise``/``fall``).
    """
    glides = []
    for trial, name in enumerate(("rise", "fall"), start=1):
        keep = np.asarray(direction) == name
        t, f0 = np.asarray(run_time_s, float)[keep], np.asarray(f0_hz, float)[keep]
        i0, i1 = int(t[0] * sample_rate_hz), min(audio.size, int(np.ceil(t[-1] * sample_rate_hz)) + 1)
        x = audio[i0:i1]
        glides.append(
            GlideAudio(
                trial=trial,
                vowel=shape,
                samples=x,
                sample_rate_hz=float(sample_rate_hz),
                start_s=i0 / sample_rate_hz,
                track_t=t,
                track_f0=f0,
                clipped_fraction=float(np.mean(np.abs(x) >= clip_level)) if x.size else 0.0,
            )
        )
    return glides


def f1_profile(glides: list[GlideAudio], vowel: str, cfg: dict, f1_hz: list[float]) -> list[dict]:
    """How strongly a vowel's glides prefer one F1 to another under the envelope model.

    The pooled fit (:func:`~modallock.formants.subject.sweep_rows`' first fit), then the same
    rows fitted with F1 held at each value of ``f1_hz`` and everything else (B1, F2-B3, the
    source and skirt terms, the frame levels) fitted again from the pooled fit. Where the
    residual at the true F1 is well above the fit's own, the harmonics under this model
    contradict the truth (model error: no search or interval reaches it); where it is about
    the same over a wide range, the harmonics do not tell F1 (it is not identified).

    Returns
    -------
    list of dict
        ``f1_hz``, ``rms_db`` (RMS residual, dB) and ``estimate`` (True for the pooled fit's
        own row, first); empty without a usable glide of ``vowel``.
    """
    from .envelope import fit_envelope
    from .subject import _bounds, pooled_fit, prepare_glide

    good = [p for p in (prepare_glide(g, cfg) for g in glides if g.vowel == vowel) if not p.reason]
    if not good:
        return []
    rows, pooled = pooled_fit(good, vowel, cfg)
    out = [{"f1_hz": pooled.f1_hz, "rms_db": pooled.rms_db, "estimate": True}]
    held_f1 = np.r_[False, np.ones(5, bool)]
    for f1 in f1_hz:
        start = pooled.theta
        start[0] = float(f1)
        fit = fit_envelope(
            rows, [start], _bounds(cfg), int(cfg["source_degree"]), free=held_f1, max_iter=int(cfg["max_iter"])
        )
        out.append({"f1_hz": float(f1), "rms_db": fit.rms_db, "estimate": False})
    return out
