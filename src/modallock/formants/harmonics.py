"""Levels of the harmonics of every voiced frame of a glide, from its Praat f0 track.

Each analysis frame is a Hann window of ``n_periods`` periods of the local f0. The
harmonic amplitudes are the projections of the windowed audio on ``exp(j k Φ(t))``, with
``Φ(t) = 2π ∫ f0`` integrated along the f0 track (linear between its frames): the
projection follows the glide's chirp, vibrato and jitter, so even high harmonics stay in
their bin. The window holds four periods, so the Hann transform is zero at ±f0 and at
±f0/2: neighbouring harmonics do not leak into each other, and the projections at the
half-integer multiples (k ± ½)·f0 measure the noise between harmonics (aspiration, the
room's floor). A harmonic is kept where it stands ``floor_margin_db`` above both of its
half-integer neighbours.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class HarmonicFrames:
    """Harmonic levels of a set of analysis frames.

    Attributes
    ----------
    time_s : numpy.ndarray, shape (n,)
        Frame centres (s, on the axis of the f0 track).
    f0_hz : numpy.ndarray, shape (n,)
        f0 at the centres (Hz).
    level_db : numpy.ndarray, shape (n, K)
        Level of harmonic k = 1..K (dB re full scale amplitude); NaN above ``max_hz``.
    floor_db : numpy.ndarray, shape (n, K)
        The louder of the two half-integer neighbours (k ± ½)·f0 (dB); NaN above ``max_hz``.
    """

    time_s: np.ndarray
    f0_hz: np.ndarray
    level_db: np.ndarray
    floor_db: np.ndarray

    @property
    def n_frames(self) -> int:
        return len(self.time_s)

    def usable(self, max_hz: float, floor_margin_db: float) -> np.ndarray:
        """Mask (n, K) of the harmonics below ``max_hz`` and ``floor_margin_db`` above the floor."""
        k = np.arange(1, self.level_db.shape[1] + 1)
        below = np.outer(self.f0_hz, k) <= max_hz
        with np.errstate(invalid="ignore"):
            return below & np.isfinite(self.level_db) & (self.level_db - self.floor_db >= floor_margin_db)


def frame_centres(
    track_t: np.ndarray, track_f0: np.ndarray, step_s: float, n_periods: float
) -> tuple[np.ndarray, np.ndarray]:
    """Analysis frame centres every ``step_s`` where the track is voiced over the whole window.

    Parameters
    ----------
    track_t, track_f0 : numpy.ndarray
        The f0 track (s, Hz; NaN unvoiced), times increasing.
    step_s : float
        Spacing of the centres (s).
    n_periods : float
        Window length in periods of the local f0.

    Returns
    -------
    time_s, f0_hz : numpy.ndarray
        Centres (s) and the track's f0 there (Hz), linear between its frames.
    """
    voiced = np.isfinite(track_f0)
    if voiced.sum() < 2:
        return np.empty(0), np.empty(0)
    tv, fv = track_t[voiced], track_f0[voiced]
    centres = np.arange(tv[0], tv[-1], step_s)
    f0 = np.interp(centres, tv, fv)
    half = 0.5 * n_periods / f0
    # the window is voiced when no unvoiced track frame lies inside it (and it is inside the track)
    unvoiced_before = np.concatenate([[0], np.cumsum(~voiced)])
    lo = np.searchsorted(track_t, centres - half, side="left")
    hi = np.searchsorted(track_t, centres + half, side="right")
    ok = (unvoiced_before[hi] - unvoiced_before[lo] == 0) & (centres - half >= tv[0]) & (centres + half <= tv[-1])
    return centres[ok], f0[ok]


def harmonic_levels(
    samples: np.ndarray,
    sample_rate_hz: float,
    start_s: float,
    track_t: np.ndarray,
    track_f0: np.ndarray,
    step_s: float,
    n_periods: float,
    max_hz: float,
) -> HarmonicFrames:
    """Harmonic levels of the voiced frames of one stretch of audio.

    ``samples`` (mono, full scale 1) at ``sample_rate_hz`` start at ``start_s`` (s, on the
    axis of ``track_t``).

    Parameters
    ----------
    track_t, track_f0 : numpy.ndarray
        The Praat f0 track of the stretch (s, Hz; NaN unvoiced).
    step_s : float
        Spacing of the analysis frames (s).
    n_periods : float
        Hann window length in periods of the local f0 (4: zeros at ±f0/2 and ±f0).
    max_hz : float
        Highest harmonic frequency measured (Hz).

    Returns
    -------
    HarmonicFrames
    """
    fs = float(sample_rate_hz)
    centres, f0c = frame_centres(np.asarray(track_t, float), np.asarray(track_f0, float), step_s, n_periods)
    sample_t = start_s + np.arange(samples.size) / fs
    keep = (
        (centres - 0.5 * n_periods / f0c >= sample_t[0]) & (centres + 0.5 * n_periods / f0c <= sample_t[-1])
        if samples.size
        else np.zeros(centres.size, bool)
    )
    centres, f0c = centres[keep], f0c[keep]
    n_k = int(max_hz // f0c.min()) if centres.size else 0
    if n_k < 1:
        return HarmonicFrames(centres, f0c, np.empty((centres.size, 0)), np.empty((centres.size, 0)))
    voiced = np.isfinite(track_f0)
    f0_samples = np.interp(sample_t, track_t[voiced], track_f0[voiced])
    phase = 2.0 * np.pi * np.cumsum(f0_samples) / fs
    above = np.outer(f0c, np.arange(1, n_k + 1)) > max_hz
    # a frame uses the multiples up to (K_f + ½)·f0 only, K_f its harmonics below max_hz: with the
    # frames in order of K_f, most first, each multiple is projected on a leading run of them
    n_below = n_k - above.sum(axis=1)
    order = np.argsort(-n_below, kind="stable")
    half_len = np.round(0.5 * n_periods * fs / f0c[order]).astype(int)
    offsets = np.arange(-half_len.max(), half_len.max() + 1)
    centre_idx = np.round((centres[order] - start_s) * fs).astype(int)
    idx = np.clip(centre_idx[:, None] + offsets[None, :], 0, samples.size - 1)
    inside = np.abs(offsets)[None, :] <= half_len[:, None]
    window = np.where(inside, 0.5 + 0.5 * np.cos(np.pi * offsets[None, :] / np.maximum(half_len[:, None], 1)), 0.0)
    xw = (samples[idx] * window).astype(np.complex64)
    # one half-harmonic step, exp(-j Φ/2) (single precision: ample for levels to a hundredth of a
    # dB); its cosine and sine are what the complex exponential of an imaginary argument computes,
    # at a fraction of its cost
    half_step = -0.5 * (phase[idx] - phase[centre_idx][:, None])
    rot = np.empty(half_step.shape, np.complex64)
    rot.real, rot.imag = np.cos(half_step), np.sin(half_step)
    norm = 2.0 / window.sum(axis=1)
    amps = np.full((centres.size, 2 * n_k + 1), np.nan)  # NaN: a multiple the frame does not use
    acc = np.ones_like(rot)
    for m in range(2 * n_k + 1):  # multiples ½, 1, 3/2, ..., K + ½ of f0
        n_use = np.count_nonzero(n_below >= (m + 1) // 2)
        acc[:n_use] *= rot[:n_use]
        amps[order[:n_use], m] = np.abs((xw[:n_use] * acc[:n_use]).sum(axis=1)) * norm[:n_use]
    with np.errstate(divide="ignore"):
        db = 20.0 * np.log10(amps)
    level = db[:, 1::2]
    floor = np.maximum(db[:, 0:-1:2], db[:, 2::2])
    level[above] = np.nan
    return HarmonicFrames(centres, f0c, level, floor)
