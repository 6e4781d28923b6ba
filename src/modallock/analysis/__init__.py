"""The glide analysis chain (paper, "Data analysis"): recordings -> f0 (Praat cc) ->
chopped glides -> fullness, Duration Ratio, exclusions -> subject qualification.

Modules: :mod:`.layout` (where recordings are, which files are read; light, imported when
the workflow is parsed), :mod:`.recordings` (validation), :mod:`.alignment`,
:mod:`.pitch`, :mod:`.glides`, :mod:`.schedule`, :mod:`.exclusions`, :mod:`.subject`,
:mod:`.textgrid`, :mod:`.figures`, and :mod:`.stage` (the rules' file-to-file steps).

Importing this package imports nothing else (parsing the workflow must not load Praat
or numba); the names below are loaded on first use.
"""

from __future__ import annotations

import importlib

_NAMES = {
    "FAILURES": "glides",
    "GLIDE_COLUMNS": "glides",
    "failure_pattern": "glides",
    "measure_glides": "glides",
    "qualify": "glides",
    "summarise": "glides",
    "extract_f0": "pitch",
    "pitch_track": "pitch",
    "Recording": "recordings",
    "load_recording": "recordings",
    "read_trials": "recordings",
    "RecordingError": "layout",
    "discover_subjects": "layout",
    "merge_subjects": "layout",
    "aggregate": "subject",
    "analyse_subject": "subject",
}
__all__ = sorted(_NAMES)


def __getattr__(name: str):
    if name in _NAMES:
        return getattr(importlib.import_module(f".{_NAMES[name]}", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
