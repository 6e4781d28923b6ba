# Run the same workflow on a SLURM cluster:
#   pip install snakemake-executor-plugin-slurm
#   snakemake --workflow-profile profiles/slurm
# Adjust slurm_partition / slurm_account below to your cluster.
executor: slurm
jobs: 50
latency-wait: 60
printshellcmds: false
keep-going: true
rerun-incomplete: true
rerun-triggers: [mtime, params, input, code]
default-resources:
  slurm_partition: "main"
  runtime: 20        # minutes
  mem_mb: 2000
  cpus_per_task: 1
set-resources:
  # the simulator's glides are the heavy jobs (numba-compiled 20 µs loop)
  simulate_glide:
    runtime: 30
    mem_mb: 4000
  simulate_predicted:
    runtime: 30
    mem_mb: 4000
  analyse_subject:
    runtime: 20
    mem_mb: 4000
  montecarlo_dr:
    runtime: 15
    mem_mb: 8000
