"""Statistics stage (paper, "Quantification of the jumping pattern", "Data analysis", "Results").

- :mod:`~modallock.stats.data` -- reading and checking ``results/glides/all.csv``;
- :mod:`~modallock.stats.descriptives` -- Table 1 (mean, SD, N of DR per condition);
- :mod:`~modallock.stats.ttests` -- Hypotheses 1 and 2, power of the [ɑ] test;
- :mod:`~modallock.stats.mixed` -- the mixed model of Table 2 and model selection;
- :mod:`~modallock.stats.montecarlo` -- the DR Monte Carlo on jump patterns;
- :mod:`~modallock.stats.stage` -- the file-to-file steps the workflow scripts call.
"""
