# Run the same workflow on a Slurm cluster (docs/cluster.md): from the checkout, with the
# environment on the shared filesystem installed from this checkout,
#   python3 -m pip install -e ".[cluster]"
#   snakemake --workflow-profile profiles/slurm
# Set slurm_partition (and slurm_account, unless your user has a default account) below.
executor: slurm
jobs: 50
latency-wait: 60
printshellcmds: false
keep-going: true
rerun-incomplete: true
rerun-triggers: [mtime, params, input, code]

# How the executor learns that a job has finished. `sacct` needs job accounting (slurmdbd);
# on a cluster without it (`sacct` prints "Slurm accounting storage is disabled") a run with
# sacct never ends: set `squeue` (it needs MinJobAge >= 3 x the interval below; `scontrol show
# config | grep MinJobAge`, Slurm's default is 300 s).
slurm-status-command: sacct
# Seconds between status checks while jobs finish (the executor's default is 40 s; every stage
# of the workflow waits up to this long before the next is submitted). One sacct/squeue call per
# check for the whole run, backing off by 10 s per check up to 180 s while nothing finishes.
slurm-init-seconds-before-status-checks: 5
# Slurm's own job logs (stdout/stderr of each job), kept also for jobs that succeed.
slurm-logdir: logs/slurm
slurm-keep-successful-logs: true

# One Slurm job per subject: its synthetic session, analysis, F1 from her glides and her glide
# figure (which marks F1) run one after the other in a single allocation (a Slurm job costs several seconds to start; the trial list
# before them is a local rule).
groups:
  - synthesize_subject=subject
  - analyse_subject=subject
  - glide_figure=subject
  - formants_subject=subject

# Sizes from the benchmark files of a run of the default target and of `insilico` on the idle
# 2-core machine (benchmarks/<rule>/*.tsv, max_rss MB and wall s; 16 Dec 2026), turned into
# requests by `python tools/slurm_resources.py` (2x the peak memory, rounded up to 100 MB, and
# 2x the longest wall time, at least 10 min; docs/cluster.md). Every job fits the default but
# the three below; make them again after changing the config (`--check` names a rule whose
# request is below its peak).
default-resources:
  slurm_partition: "main"
  # slurm_account: "my_project"
  runtime: 10
  mem_mb: 1000
  cpus_per_task: 1
set-resources:
  # a virtual singer's session on the two-mass folds: peak 596 MB, 17 s
  insilico_sing:
    mem_mb: 1200
    runtime: 10
  # the simulator's glides (numba-compiled 20 µs loop): peak 604 MB, 8.3 s (the 16 s glides)
  simulate_glide:
    mem_mb: 1300
    runtime: 10
  # a virtual subject's session: peak 524 MB, 4.3 s
  synthesize_subject:
    mem_mb: 1100
    runtime: 10
