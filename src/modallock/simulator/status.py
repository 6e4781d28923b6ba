"""How a compiled time loop ends: its status codes and the error a failed run raises.

Every source's loop (:mod:`.sources`) returns one of the codes below with the last step
it completed; :meth:`.model.VowelModel.start`'s run turns a failure into
:class:`SimulationUnstable`, naming the time, the cause and the state.
"""

from __future__ import annotations

STATUS_OK, STATUS_NONFINITE, STATUS_OPENING, STATUS_PRESSURE = 0, 1, 2, 3


class SimulationUnstable(RuntimeError):
    """The coupled model left its physical range (non-finite state, huge opening or pressure)."""


def failure_cause(status: int, opening_limit_m: float, pressure_limit_pa: float) -> str:
    """The words for a failed loop ``status`` (the limits in m and Pa)."""
    return {
        STATUS_NONFINITE: "a non-finite state",
        STATUS_OPENING: f"an opening beyond {opening_limit_m * 1e3:g} mm",
        STATUS_PRESSURE: f"a counter pressure beyond {pressure_limit_pa:g} Pa",
    }[status]
