"""Rule `analyse_subject`: one subject's recording to f0, glides, diagnostics, subject row, TextGrid."""
from modallock.analysis.stage import run_analyse_subject
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    out, p = snakemake.output, snakemake.params
    run_analyse_subject(snakemake.wildcards.subject, p.folder, p.source, p.recordings, p.stimuli, p.analysis,
                        out.f0, out.glides, out.diagnostics, out.subject, out.textgrid,
                        next(iter(snakemake.input.aligned), None), logger=log)
