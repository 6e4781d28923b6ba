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
