"""Rule `analyse_subject`: one subject's recording to f0, glides, diagnostics, subject row, TextGrid."""
from modallock.analysis.stage import run_analyse_subject
from modallock.smk import script_log

with script_log(snakemake) as log:  # noqa: F821 (snakemake is injected)
    out, p = snakemake.output, snakemake.params
    run_analyse_subject(
        subject=snakemake.wildcards.subject,
        folder=p.folder,
        source=p.source,
        recordings_cfg=p.recordings,
        stimuli_cfg=p.stimuli,
        analysis_cfg=p.analysis,
        f0_csv=out.f0,
        glides_csv=out.glides,
        diagnostics_csv=out.diagnostics,
        subject_csv=out.subject,
        textgrid=out.textgrid,
        aligned_trials_csv=next(iter(snakemake.input.aligned), None),
        logger=log,
    )
