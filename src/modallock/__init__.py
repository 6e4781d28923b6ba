"""modallock: the glide experiment of Aalto, Malinen & Vainio, from stimulus to statistics.

One subpackage per stage of the workflow, each with a rule-facing ``stage`` module of
file-to-file steps that the workflow's scripts call:

- :mod:`modallock.stimuli` -- what is played to a subject: glides, cues, trial lists, session;
- :mod:`modallock.synthetic` -- the synthetic cohort (the default data);
- :mod:`modallock.analysis` -- recordings to f0, glides, DR, exclusions, qualification;
- :mod:`modallock.formants` -- F1 from the glides' own harmonics, locking where f0 meets it;
- :mod:`modallock.stats` -- Table 1, t-tests, mixed model, the DR Monte Carlo;
- :mod:`modallock.simulator` -- the coupled vocal fold / flow / Webster tract model, its glottal
  sources behind one interface (:mod:`modallock.simulator.sources`);
- :mod:`modallock.peer_vtl` -- VocalTractLab 2.4 over the same glides, an independent peer;
- :mod:`modallock.insilico` -- virtual singers on the simulator performing the experiment;
- :mod:`modallock.report` -- the paper's numbers beside the project's, provenance.

The paper's sections, the rules and these modules side by side: ``docs/development.md``.

Shared modules: :mod:`~modallock.config`, :mod:`~modallock.sheets` (the subjects sheet), :mod:`~modallock.ids`,
:mod:`~modallock.design` (conditions and labels), :mod:`~modallock.dr` (the Duration Ratio),
:mod:`~modallock.smk` (the scripts' logging) and :mod:`~modallock.codeinputs` (the rules'
code inputs, read when the workflow is parsed).

Importing the package is cheap: the workflow imports it when it is parsed.
"""

__version__ = "0.1.0"
