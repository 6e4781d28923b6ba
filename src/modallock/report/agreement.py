"""Agreement of a project number with the paper's, in units of the paper's standard error.

The rule (docs/report.md, "Agreement with the paper"), fixed before the project's rows were
looked at: ``z = (project - paper) / SE`` with ``SE**2 = SE_sampling**2 + u**2 / 12``, the
paper's sampling standard error of the printed number and the error of its rounding (``u`` one
unit of its last printed digit); within sampling error when ``|z| <= z_within``, outside it
otherwise, and not comparable (with the reason) where the paper gives only a bound or a number
without sampling error, or where the project has no value.
"""

from __future__ import annotations

import math
import re

WITHIN = "within sampling error"
OUTSIDE = "outside sampling error"
NOT_COMPARABLE = "not comparable"

_NUMBER = re.compile(r"^[-+−]?\d+(\.(\d+))?$")


def printed_value(text) -> float | None:
    """The number the paper prints (``"0.270"`` -> 0.27); None for a bound such as ``"< 0.01"``."""
    s = str(text).strip()
    if not _NUMBER.match(s):
        return None
    return float(s.replace("−", "-"))


def printed_unit(text) -> float:
    """One unit of the last printed digit (``"0.270"`` -> 0.001, ``"845"`` -> 1.0).

    Raises
    ------
    ValueError
        If ``text`` is not a plain number as printed (a bound such as ``"|t| < 0.9"``).
    """
    s = str(text).strip()
    m = _NUMBER.match(s)
    if not m:
        raise ValueError(f"not a printed number: {text!r}")
    decimals = len(m.group(2) or "")
    return 10.0**-decimals


def paper_se(sampling_se: float, printed) -> float:
    """The paper's standard error of a printed number: sampling and rounding, ``sqrt(se² + u²/12)``."""
    u = printed_unit(printed)
    return math.sqrt(float(sampling_se) ** 2 + u * u / 12.0)


def se_of_mean(sd: float, n: float) -> float:
    """Sampling standard error of a mean, ``sd / sqrt(n)``."""
    return float(sd) / math.sqrt(float(n))


def se_of_sd(sd: float, n: float) -> float:
    """Sampling standard error of a standard deviation (normal data), ``sd / sqrt(2 (n - 1))``."""
    return float(sd) / math.sqrt(2.0 * (float(n) - 1.0))


def se_of_t(df: float) -> float:
    """Standard deviation of a t statistic about its expected value, ``sqrt(df / (df - 2))``."""
    df = float(df)
    if df <= 2:
        raise ValueError(f"a t statistic with df = {df} has no finite variance (df must exceed 2)")
    return math.sqrt(df / (df - 2.0))


def verdict(project, paper, se, z_within: float) -> tuple[float, str, str]:
    """``(z, verdict, why)`` of one project number against the paper's.

    Parameters
    ----------
    project, paper : float or None
        The two numbers (same units); None or NaN where missing.
    se : float
        The paper's standard error (same units), from :func:`paper_se`.
    z_within : float
        The largest ``|z|`` still within sampling error (config ``report.agreement.z_within``).

    Returns
    -------
    tuple
        ``z`` (NaN when not comparable), the verdict and, when not comparable, why.
    """
    if paper is None or is_missing(paper):
        return math.nan, NOT_COMPARABLE, "the paper gives no number"
    if project is None or is_missing(project):
        return math.nan, NOT_COMPARABLE, "the project has no value (no included glide or no fit)"
    z = (float(project) - float(paper)) / float(se)
    return z, (WITHIN if abs(z) <= z_within else OUTSIDE), ""


def not_comparable(why: str) -> tuple[float, str, str]:
    """``(NaN, "not comparable", why)``."""
    return math.nan, NOT_COMPARABLE, why


def is_missing(x) -> bool:
    try:
        return math.isnan(float(x))
    except (TypeError, ValueError):
        return True
