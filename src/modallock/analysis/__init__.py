"""The glide analysis chain (paper, "Data analysis"): recordings -> f0 (Praat cc) ->
chopped glides -> fullness, Duration Ratio, exclusions -> subject qualification."""

from .glides import FAILURES, GLIDE_COLUMNS, failure_pattern, measure_glides, qualify, summarise
from .pitch import extract_f0, pitch_track
from .recordings import Recording, RecordingError, discover_subjects, load_recording, merge_subjects, read_trials
from .subject import aggregate, analyse_subject

__all__ = [
    "FAILURES", "GLIDE_COLUMNS", "Recording", "RecordingError", "aggregate", "analyse_subject",
    "discover_subjects", "extract_f0", "failure_pattern", "load_recording", "measure_glides", "merge_subjects",
    "pitch_track", "qualify", "read_trials", "summarise",
]
