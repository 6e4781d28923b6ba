"""The synthetic cohort (the default data): virtual subjects who imitate the reference glides.

Each virtual subject has a behaviour profile (``pass`` or one of the paper's failure
patterns, "Data analysis"), a female vocal tract and a glottal source drawn from her
seed, and produces every trial of her list with a plausible lag, pitch scatter,
vibrato and -- near F1 -- modal-locking jumps that are fast movements rather than steps
("Discussion"). The source-filter synthesiser is in :mod:`.source_filter`, the pitch
model in :mod:`.voice`, the session and its files in :mod:`.cohort`.

Main entry point::

    write_subject(folder, trial_list, profile, seed, config) -> {file name: path}
"""

from .cohort import SyntheticSession, subject_pitch, synthesize_subject, truth_table, write_session, write_subject
from .voice import FAILURE_KINDS, KINDS, VirtualSubject, draw_subject, trial_pitch

__all__ = [
    "FAILURE_KINDS",
    "KINDS",
    "SyntheticSession",
    "VirtualSubject",
    "draw_subject",
    "subject_pitch",
    "synthesize_subject",
    "truth_table",
    "trial_pitch",
    "write_session",
    "write_subject",
]
