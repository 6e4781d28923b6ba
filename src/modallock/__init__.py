"""modallock: the glide experiment of Aalto, Malinen & Vainio, from stimulus to statistics.

Subpackages and modules (one per stage of the workflow):

- :mod:`modallock.stimuli`, :mod:`modallock.trials`, :mod:`modallock.session` -- what is
  played to a subject (stage 1);
- :mod:`modallock.simulator` -- the coupled vocal fold / flow / Webster tract model;
- :mod:`modallock.synthetic`, :mod:`modallock.analysis`, :mod:`modallock.dr` -- the
  synthetic cohort and the glide analysis chain;
- :mod:`modallock.stats` -- Table 1, t-tests, mixed model, the DR Monte Carlo.

Importing the package is cheap: the Snakefile imports it to locate module sources.
"""

__version__ = "0.1.0"
