"""The 2^3 factorial design of the experiment (paper, "Experimental setup").

Labels used in every file of the workflow: vowel ``a`` ([ɑ]) or ``i`` ([i]);
direction ``rise`` or ``fall``; speed ``fast`` (T = 1.5 s) or ``slow`` (T = 3.0 s).
"""

from __future__ import annotations

from itertools import product
from typing import NamedTuple

VOWELS: tuple[str, ...] = ("a", "i")
DIRECTIONS: tuple[str, ...] = ("fall", "rise")
SPEEDS: tuple[str, ...] = ("fast", "slow")
FACTORS: tuple[str, ...] = ("vowel", "direction", "speed")
LEVELS: dict[str, tuple[str, ...]] = {"vowel": VOWELS, "direction": DIRECTIONS, "speed": SPEEDS}
#: IPA symbol of each vowel label, for figures and tables.
IPA: dict[str, str] = {"a": "ɑ", "i": "i"}


class Condition(NamedTuple):
    """One cell of the design."""

    vowel: str
    direction: str
    speed: str

    @property
    def label(self) -> str:
        """Short label, e.g. ``fast-rise-i``."""
        return f"{self.speed}-{self.direction}-{self.vowel}"


#: The eight conditions, in the row order of the paper's Table 1
#: (fast fall [ɑ], fast fall [i], fast rise [ɑ], ..., slow rise [i]).
CONDITIONS: tuple[Condition, ...] = tuple(
    Condition(vowel=v, direction=d, speed=s) for s, d, v in product(SPEEDS, DIRECTIONS, VOWELS)
)


def check_label(factor: str, value: object) -> str:
    """Return ``value`` if it is a level of ``factor``; raise ``ValueError`` naming the levels."""
    levels = LEVELS[factor]
    if value not in levels:
        raise ValueError(f"unknown {factor} {value!r}; expected one of {', '.join(levels)}")
    return str(value)
