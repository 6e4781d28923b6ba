"""The reproduction report: the paper's numbers beside the project's, and the run's provenance.

- :mod:`~modallock.report.paper` -- the paper's published tables (``data/paper/``) and the
  comparisons with the project's;
- :mod:`~modallock.report.figures` -- the figures that combine stages;
- :mod:`~modallock.report.provenance` -- code version, configuration hash, software versions
  and their difference from ``requirements/lock.txt``;
- :mod:`~modallock.report.stage` -- the file-to-file steps the workflow scripts call.

Importing the package loads none of them (the rule files import the provenance module when
the workflow is parsed).
"""
