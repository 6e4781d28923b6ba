"""F1 from the glides themselves (paper, "Glide production experiment").

The paper leaves open where f0 crosses F1 in a recorded glide: near F1 the harmonics are
too sparse for a formant tracker. A glide is itself a sweep, though: over an octave of f0,
harmonic k samples the tract's transfer magnitude at k·f0(t), so the harmonics of all
glides of one vowel sample the tract's response densely. This stage turns that into an
F1 estimate per subject and vowel (pooled) and per glide, with Praat's Burg formant
tracker on the same glides beside it.

Modules: :mod:`~modallock.formants.harmonics` (levels of the harmonics of each voiced
frame from the Praat f0 track), :mod:`~modallock.formants.envelope` (the envelope fit),
:mod:`~modallock.formants.bootstrap` (its bootstrap interval), :mod:`~modallock.formants.misfit` (the misfit the pooled fit shares
across its glides), :mod:`~modallock.formants.burg` (Praat's Burg tracker),
:mod:`~modallock.formants.subject` (one subject's table), :mod:`~modallock.formants.locking`
(what f0 does at F1), :mod:`~modallock.formants.stage` (the rules' file-to-file steps),
:mod:`~modallock.formants.accuracy` (VocalTractLab glides for the accuracy checks).
"""
