"""Rule `trial_list`: one subject's pseudo-randomised trial list."""
from modallock.smk import script_log
from modallock.trials import constraints_from_config, longest_runs, make_trial_list

with script_log(snakemake) as log:
    t = snakemake.params.trials
    table = make_trial_list(n_blocks=snakemake.params.n_blocks, seed=snakemake.params.seed,
                            max_search_nodes=t["max_search_nodes"], **constraints_from_config(t))
    table.to_csv(snakemake.output[0], index=False)
    log.info("%s: %d trials, seed %d, longest runs %s", snakemake.wildcards.subject, len(table),
             snakemake.params.seed, longest_runs(table))
