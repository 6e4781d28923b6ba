"""The Monte Carlo experiment on the Duration Ratio (paper, "Quantification of the jumping pattern").

A *jump pattern* is a full, logarithmically linear glide ``f_tilde`` with one modal
locking episode at the position ``F_tilde`` (= F1 in the paper's simulations) and a
jump of ``jump_hz`` (paper, Fig. "sweeps1"b):

* rising glide: ``f0`` follows ``f_tilde`` until ``f_tilde = F_tilde - jump_hz``, then
  jumps up to ``F_tilde`` and stays locked there until ``f_tilde`` catches up with it
  (``f_tilde = F_tilde``), then follows ``f_tilde`` again;
* falling glide (the same locking, time reversed): ``f0`` follows ``f_tilde`` down to
  ``F_tilde``, stays locked at ``F_tilde`` while ``f_tilde`` falls a further
  ``jump_hz``, then jumps down to ``f_tilde``.

The jump *lands at* ``F_tilde`` on a rise and *leaves from* it on a fall, i.e. the
plateau is always at ``F_tilde`` and the skipped band is ``(F_tilde - jump_hz,
F_tilde)``. This is the pattern that reproduces the paper's four (E[DR], SD[DR])
pairs (see README); DR is invariant under time reversal and time scaling, so both
directions and any glide duration give the same DR.

Because ``f_tilde`` is logarithmically linear, time is an affine function of
``u = log2(f_tilde / f_low)``, so DR can be computed in closed form in ``u`` for a
million tokens at once (:func:`jump_pattern_dr`). :func:`jump_pattern_f0` renders a
token on a time grid for cross-checks with the sampled-trajectory DR.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

#: Columns of ``results/montecarlo/dr_jump.csv``.
DR_JUMP_COLUMNS = ("mu_hz", "sigma_hz", "jump_hz", "n", "mean_dr", "sd_dr")


@dataclass(frozen=True)
class DRBands:
    """The critical frequencies of DR (paper, "Quantification of the jumping pattern").

    ``f_A = gamma f_low``, ``f_a = gamma f_A``, ``f_b = gamma f_a``, ``f_B = gamma f_b``
    (Hz); with ``f_low = 200`` Hz and ``gamma = 2**(1/5)``: 230, 264, 303, 348 Hz.
    """

    f_low_hz: float = 200.0
    gamma: float = 2.0**0.2

    @property
    def f_hz(self) -> tuple[float, float, float, float]:
        """``(f_A, f_a, f_b, f_B)`` in Hz."""
        g = self.gamma
        return tuple(self.f_low_hz * g**k for k in (1, 2, 3, 4))  # type: ignore[return-value]

    @property
    def u(self) -> tuple[float, float, float, float]:
        """The same frequencies as ``log2(f / f_low)`` (octaves above ``f_low``)."""
        return tuple(float(np.log2(f / self.f_low_hz)) for f in self.f_hz)  # type: ignore[return-value]


def _first_at_or_above(x: float, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """First ``u``-time at which ``f0 >= x`` on a rising jump pattern with plateau ``[lo, hi]``."""
    return np.where((x > lo) & (x <= hi), lo, x)


def _last_at_or_below(x: float, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Last ``u``-time at which ``f0 <= x`` on a rising jump pattern with plateau ``[lo, hi]``."""
    return np.where((x >= lo) & (x < hi), lo, x)


def jump_pattern_dr(
    f_tilde_hz: np.ndarray,
    jump_hz: float,
    bands: DRBands = DRBands(),
    glide_hz: tuple[float, float] = (25.0, 1600.0),
) -> np.ndarray:
    """Exact DR of logarithmically linear jump patterns, vectorised over tokens.

    Parameters
    ----------
    f_tilde_hz : array of float
        Jump position ``F_tilde`` of each token (Hz): the frequency at which ``f0`` is
        locked; the skipped band is ``(F_tilde - jump_hz, F_tilde)``.
    jump_hz : float
        Jump size (Hz), > 0.
    bands : DRBands
        ``f_low`` and ``gamma`` of the DR definition.
    glide_hz : (float, float)
        Range of the underlying glide ``f_tilde`` (Hz). It must extend below
        ``f_A - jump_hz`` and above ``f_B`` for the result not to depend on it: a token
        whose jump would start below the glide's lower end starts locked at ``F_tilde``.

    Returns
    -------
    ndarray of float
        DR of each token; NaN where it is undefined (the jump skips all of
        ``[f_A, f_B]``, so ``t_B - t_A = 0``).
    """
    if jump_hz <= 0:
        raise ValueError(f"jump_hz must be > 0, got {jump_hz}")
    f_start, f_end = glide_hz
    u_A, u_a, u_b, u_B = bands.u
    f_A, _, _, f_B = bands.f_hz
    if not (0 < f_start < f_A and f_end > f_B):
        raise ValueError(
            f"glide_hz {glide_hz} must start below f_A = {f_A:.1f} Hz and end above f_B = {f_B:.1f} Hz (a full glide)"
        )
    f_tilde = np.asarray(f_tilde_hz, dtype=float)
    # Plateau in u = log2(f / f_low), clipped at the glide's start (a token whose
    # jump would begin before the glide starts locked; F_tilde below the glide: none).
    lo = np.log2(np.maximum(f_tilde - jump_hz, f_start) / bands.f_low_hz)
    hi = np.log2(np.maximum(f_tilde, f_start) / bands.f_low_hz)
    t_A = _first_at_or_above(u_A, lo, hi)
    t_a = _first_at_or_above(u_a, lo, hi)
    t_b = _last_at_or_below(u_b, lo, hi)
    t_B = _last_at_or_below(u_B, lo, hi)
    total = t_B - t_A
    mid = np.maximum(t_b - t_a, 0.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(total > 0, mid / np.where(total > 0, total, 1.0), np.nan)


def jump_pattern_f0(
    time_s: np.ndarray,
    f_tilde_hz: float,
    jump_hz: float,
    duration_s: float,
    glide_hz: tuple[float, float] = (25.0, 1600.0),
    direction: str = "rise",
) -> np.ndarray:
    """One jump-pattern token sampled at ``time_s`` (for cross-checks with sampled DR).

    Parameters
    ----------
    time_s : array of float
        Sample times (s), in ``[0, duration_s]``.
    f_tilde_hz : float
        Locking frequency ``F_tilde`` (Hz).
    jump_hz : float
        Jump size (Hz).
    duration_s : float
        Duration of the log-linear glide from ``glide_hz[0]`` to ``glide_hz[1]`` (s).
    glide_hz : (float, float)
        Start and end frequency of the rising ``f_tilde`` (Hz); a falling glide runs
        from ``glide_hz[1]`` down to ``glide_hz[0]``.
    direction : {"rise", "fall"}
        Glide direction; see the module docstring for the two patterns.

    Returns
    -------
    ndarray of float
        ``f0`` (Hz) at ``time_s``.
    """
    f_start, f_end = glide_hz
    t = np.asarray(time_s, dtype=float)
    if direction == "rise":
        tau = t / duration_s
    elif direction == "fall":
        tau = 1.0 - t / duration_s
    else:
        raise ValueError(f"direction must be 'rise' or 'fall', got {direction!r}")
    f_glide = f_start * (f_end / f_start) ** tau
    locked = (f_glide > f_tilde_hz - jump_hz) & (f_glide < f_tilde_hz)
    return np.where(locked, f_tilde_hz, f_glide)


def simulate_dr(
    mu_hz: float,
    sigma_hz: float,
    jump_hz: float,
    n: int,
    rng: np.random.Generator,
    bands: DRBands = DRBands(),
    glide_hz: tuple[float, float] = (25.0, 1600.0),
    chunk: int = 1_000_000,
) -> dict[str, float]:
    """E[DR] and SD[DR] over ``n`` tokens with ``F_tilde ~ N(mu_hz, sigma_hz)``.

    Parameters
    ----------
    mu_hz, sigma_hz : float
        Mean and standard deviation of the jump position (Hz).
    jump_hz : float
        Jump size (Hz).
    n : int
        Number of tokens.
    rng : numpy.random.Generator
        Source of the ``F_tilde`` draws.
    bands, glide_hz
        As in :func:`jump_pattern_dr`.
    chunk : int
        Tokens per vectorised batch (bounds memory).

    Returns
    -------
    dict
        ``mu_hz, sigma_hz, jump_hz, n`` (tokens with a defined DR), ``mean_dr``,
        ``sd_dr`` (sample SD, ddof = 1).
    """
    count, total, total_sq = 0, 0.0, 0.0
    shift = 1.0 / 3.0  # accumulate around the nominal value for numerical stability
    for start in range(0, n, chunk):
        size = min(chunk, n - start)
        dr = jump_pattern_dr(rng.normal(mu_hz, sigma_hz, size), jump_hz, bands, glide_hz)
        dr = dr[np.isfinite(dr)] - shift
        count += dr.size
        total += float(dr.sum())
        total_sq += float(np.dot(dr, dr))
    mean = total / count if count else np.nan
    var = (total_sq - count * mean**2) / (count - 1) if count > 1 else np.nan
    return {
        "mu_hz": float(mu_hz),
        "sigma_hz": float(sigma_hz),
        "jump_hz": float(jump_hz),
        "n": int(count),
        "mean_dr": mean + shift,
        "sd_dr": float(np.sqrt(max(var, 0.0))),
    }


def _token_rng(seed: int, mu_hz: float, jump_hz: float) -> np.random.Generator:
    """A generator per (mu, jump): results do not depend on the order or set of mu values."""
    return np.random.default_rng([int(seed), int(round(mu_hz * 1000)), int(round(jump_hz * 1000))])


def dr_jump_table(
    mu_hz: list[float],
    sigma_hz: float,
    jump_hz: list[float] | float,
    n: int,
    seed: int,
    bands: DRBands = DRBands(),
    glide_hz: tuple[float, float] = (25.0, 1600.0),
) -> pd.DataFrame:
    """The Monte Carlo table: one row per (jump, mu), columns :data:`DR_JUMP_COLUMNS`.

    Parameters
    ----------
    mu_hz : list of float
        Means of ``F_tilde`` (Hz).
    sigma_hz : float
        SD of ``F_tilde`` (Hz).
    jump_hz : float or list of float
        Jump size(s) (Hz).
    n : int
        Tokens per row.
    seed : int
        Base seed; each (mu, jump) gets its own generator derived from it.
    bands, glide_hz
        As in :func:`jump_pattern_dr`.
    """
    jumps = [jump_hz] if np.isscalar(jump_hz) else list(jump_hz)
    rows = [
        simulate_dr(mu, sigma_hz, jump, n, _token_rng(seed, mu, jump), bands, glide_hz)
        for jump in jumps
        for mu in mu_hz
    ]
    return pd.DataFrame(rows, columns=list(DR_JUMP_COLUMNS))


def plot_dr_sweep(
    sweep: pd.DataFrame,
    path,
    nominal_dr: float = 1.0 / 3.0,
    paper: pd.DataFrame | None = None,
    bands: DRBands = DRBands(),
):
    """Figure of E[DR] and SD[DR] against mu, one line per jump size; saved to ``path`` (PNG).

    Parameters
    ----------
    sweep : DataFrame
        Output of :func:`dr_jump_table` over a range of mu and jump sizes.
    path : path
        Output PNG.
    nominal_dr : float
        DR of an unperturbed log-linear glide (1/3), drawn as a reference line.
    paper : DataFrame, optional
        Points to overlay (columns ``mu_hz, jump_hz, mean_dr, sd_dr``): the main table
        ``dr_jump.csv``, whose values reproduce the paper's.
    bands : DRBands
        Critical frequencies, drawn as dotted vertical lines (f_A, f_a, f_b, f_B).
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharex=True)
    for jump, group in sweep.groupby("jump_hz"):
        group = group.sort_values("mu_hz")
        axes[0].plot(group["mu_hz"], group["mean_dr"], label=f"jump {jump:g} Hz")
        axes[1].plot(group["mu_hz"], group["sd_dr"], label=f"jump {jump:g} Hz")
    if paper is not None:
        label = f"dr_jump.csv (jump {paper['jump_hz'].iloc[0]:g} Hz)"
        axes[0].plot(paper["mu_hz"], paper["mean_dr"], "ko", label=label)
        axes[1].plot(paper["mu_hz"], paper["sd_dr"], "ko", label=label)
    axes[0].axhline(nominal_dr, color="grey", lw=0.8, ls="--")
    axes[0].set_ylabel("E[DR]")
    axes[1].set_ylabel("SD[DR]")
    sigma = sweep["sigma_hz"].iloc[0]
    for ax in axes:
        for f in bands.f_hz:
            ax.axvline(f, color="grey", lw=0.6, ls=":")
        ax.set_xlabel(r"$\mu$ of $\tilde F$ (Hz)")
        ax.grid(alpha=0.3)
    axes[0].set_title(rf"E[DR], $\tilde F \sim N(\mu, {sigma:g}$ Hz$)$")
    axes[1].set_title("SD[DR]")
    axes[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
