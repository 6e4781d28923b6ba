"""Rule `analyse_subject`: validate one subject's recording, Praat f0 of every glide,
fullness, DR, exclusions, qualification and the TextGrid (one job per subject)."""
from pathlib import Path

from modallock.analysis.subject import analyse_subject, write_f0, write_table
from modallock.smk import script_log

with script_log(snakemake) as log:
    out = snakemake.output
    result = analyse_subject(
        snakemake.wildcards.subject,
        snakemake.params.folder,
        snakemake.params.source,
        snakemake.params.recordings,
        snakemake.params.stimuli,
        snakemake.params.analysis,
        log=log,
    )
    write_f0(result["f0"], out.f0)
    write_table(result["glides"], out.glides)
    write_table(result["diagnostics"], out.diagnostics)
    write_table(result["subject"], out.subject)
    Path(out.textgrid).write_text(result["textgrid"])
