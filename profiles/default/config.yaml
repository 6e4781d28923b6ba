# Used automatically by `snakemake` run in the project folder (Snakemake's workflow profile).
cores: 2
printshellcmds: false
# keep going with independent jobs when one subject fails; the failed job's outputs are removed
keep-going: true
rerun-incomplete: true
rerun-triggers: [mtime, params, input, code]
