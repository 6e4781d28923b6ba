# The software of every rule (the Snakefile's global `conda:` directive), for users of
# `snakemake --software-deployment-method conda`: pyproject.toml's dependencies with the same
# bounds (tests/workflow/test_project_files.py keeps the two lists equal), from PyPI through pip
# so that the names are pyproject's, then the project itself (../.. is the project folder
# seen from this file and from Snakemake's copy of it in .snakemake/conda/).
# Not tested here: the project's machines and CI have no conda.
name: modallock
channels:
  - conda-forge
  - nodefaults
dependencies:
  - python=3.11
  - pip
  - pip:
      - numpy>=1.26
      - scipy>=1.11
      - soundfile>=0.12
      - praat-parselmouth>=0.4.3
      - pandas>=2.1
      - statsmodels>=0.14
      - snakemake[reports]>=9,<10
      - numba>=0.59
      - matplotlib>=3.8
      - pyyaml>=6
      - jsonschema>=4
      - --editable ../..
