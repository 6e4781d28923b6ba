"""Stage 1: what is played to a subject (paper, "Glide imitation stimuli", "Experimental setup").

- :mod:`~modallock.stimuli.sounds` -- the reference glides, the cues and their manifest;
- :mod:`~modallock.stimuli.trials` -- the pseudo-randomised trial list of each subject;
- :mod:`~modallock.stimuli.session` -- the session playback and its schedule;
- :mod:`~modallock.stimuli.figures` -- the stage's figure for the report;
- :mod:`~modallock.stimuli.stage` -- the file-to-file steps the workflow scripts call.

Importing the package loads none of them: a rule that makes trial lists does not depend
on the sound code.
"""


def __getattr__(name):
    # The later stages read the glide definition as `from modallock.stimuli import GlideSpec`;
    # it is loaded only when asked for (PEP 562), so the other modules stay independent of it.
    if name == "GlideSpec":
        from .sounds import GlideSpec

        return GlideSpec
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
