"""VocalTractLab as an independent peer of the simulator (rules of ``workflow/rules/peer_vtl.smk``).

VocalTractLab 2.4 (P. Birkholz, vocaltractlab.de; its C API through the PyPI wrapper
``vocaltractlab-cython``) synthesises speech from a self-oscillating glottis model
coupled to a branched tube model of the tract in the time domain. Its "Triangular
glottis" (Birkholz, Kröger & Neuschaefer-Rube 2011, "Synthesis of breathy, normal, and
pressed phonation using a two-mass model with a triangular glottis", Interspeech 2011)
is a two-mass model driven by the transglottal pressure, so the tract's pressure acts
back on the folds -- the source-tract coupling that modal locking needs -- in a model
built and tuned by others than this project's simulator.

Modules:

- :mod:`.session` -- VTL itself: the API, the speaker file and its glottis model,
  :class:`~.session.VtlVoice` (the loaded speaker, the system edge), F1 from VTL's transfer function;
- :mod:`.glides` -- a run's commanded F0, its synthesis (:func:`~.glides.run_vtl`) and Praat's f0
  of the sound, split into the rising and the falling glide;
- :mod:`.jumps` -- the jump criteria: ``vtl/jumps.csv`` by the simulator's own
  :func:`modallock.simulator.jumps.analyse_glide`, and the run summary (hysteresis, F1 plateau, φ);
- :mod:`.figures` -- a run's figure;
- :mod:`.stage` -- the rules' file-to-file steps.
"""
