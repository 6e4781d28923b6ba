"""Parse-time helpers of the in-silico rules (light: no NumPy, no pandas)."""


def gain_label(gain: float) -> str:
    """``{gain}`` of the paths: the gain as written in config (``0`` -> ``0``, ``2.5`` -> ``2.5``)."""
    g = float(gain)
    return str(int(g)) if g.is_integer() else f"{g:g}"
