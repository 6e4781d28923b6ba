"""The report's landing page: what was reproduced, paper vs project, with agreement verdicts.

Every number is read from a CSV the workflow wrote (the comparison tables of
:mod:`modallock.report.paper`, ``jumps.csv``, ``physics.csv``, ``subjects.csv``,
``glides/all.csv``); nothing is computed here but differences and their verdicts by the rule
of :mod:`modallock.report.agreement`.
"""

from __future__ import annotations

import html
import math

import pandas as pd

from ..design import IPA
from . import agreement as ag
from .paper import paper_text, paper_values
from .tables import TABLE_CSS, format_cell

#: Columns of ``results/report/headline.csv``. ``kind`` (a key of config ``report.decimals``)
#: says how ``paper`` and ``project`` are rounded on the page.
HEADLINE_COLUMNS = ("section", "quantity", "kind", "paper", "project", "paper_se", "z", "verdict", "why", "detail")

_POOLED = "all"  # speed and direction of Table 1's pooled rows ("All [i]", "All [ɑ]")


def _row(section, quantity, kind, paper, project, paper_se=math.nan, judged=None, detail="") -> dict:
    z, verdict, why = judged if judged is not None else (math.nan, "", "")
    return {
        "section": section,
        "quantity": quantity,
        "kind": kind,
        "paper": paper,
        "project": project,
        "paper_se": paper_se,
        "z": z,
        "verdict": verdict,
        "why": why,
        "detail": detail,
    }


def table1_rows(table1_vs_paper: pd.DataFrame, decimals: dict) -> list[dict]:
    """The pooled [i] and [ɑ] means of Table 1 (paper, "Results")."""
    rows = []
    pooled = table1_vs_paper[(table1_vs_paper["speed"] == _POOLED) & (table1_vs_paper["direction"] == _POOLED)]
    for r in pooled.itertuples(index=False):
        rows.append(
            _row(
                "Table 1: mean DR",
                f"all [{IPA[r.vowel]}] glides",
                "dr",
                r.paper_mean,
                r.project_mean,
                r.paper_se,
                (r.z, r.verdict, r.why),
                f"SD {_fmt(r.paper_sd, 'dr', decimals)} vs {_fmt(r.project_sd, 'dr', decimals)}; N {_fmt(r.paper_n, 'int', decimals)} vs "
                f"{_fmt(r.project_n, 'int', decimals)}",
            )
        )
    return rows


def table2_rows(table2_vs_paper: pd.DataFrame, decimals: dict) -> list[dict]:
    """The mixed model's fixed effects but the intercept (paper, Table 2), with SE and p."""
    names = {
        "vowel": "vowel effect ([i] − [ɑ])",
        "direction": "direction effect (rise − fall)",
        "speed": "speed effect (slow − fast)",
    }
    rows = []
    for r in table2_vs_paper.itertuples(index=False):
        if r.term not in names:
            continue
        opposite = "; opposite sign" if r.paper_estimate * r.project_estimate < 0 else ""
        rows.append(
            _row(
                "Table 2: mixed model",
                names[r.term],
                "dr",
                r.paper_estimate,
                r.project_estimate,
                r.paper_se,
                (r.z, r.verdict, r.why),
                f"SE {_fmt(r.paper_std_error, 'dr', decimals)} vs {_fmt(r.project_std_error, 'dr', decimals)}; "
                f"p {_fmt(r.paper_p_value, 'p', decimals)} vs {_fmt(r.project_p_value, 'p', decimals)}"
                f"{opposite}",
            )
        )
    return rows


def ttest_rows(ttests_vs_paper: pd.DataFrame, decimals: dict) -> list[dict]:
    """Hypotheses 1 and 2: the t statistics the paper reports (paper, "Results")."""
    rows = []
    for r in ttests_vs_paper.itertuples(index=False):
        # "H2 fast rise [i] (one-sample vs 1/3)"; the paper's t as it prints it (or a bound)
        test = r.test.replace("[a]", f"[{IPA['a']}]")
        name = f"{test} ({r.description.split(',')[0]})"
        rows.append(
            _row(
                "Hypotheses 1 and 2: t statistic",
                name,
                "t",
                str(r.paper_t),
                r.project_t,
                math.nan,
                (r.z, r.verdict, r.why),
                f"p {r.paper_p} vs {_fmt(r.project_p, 'p', decimals)}; df {_fmt(r.paper_df, 'int', decimals)} vs "
                f"{_fmt(r.project_df, 'general', decimals)}",
            )
        )
    return rows


def montecarlo_rows(montecarlo_vs_paper: pd.DataFrame) -> list[dict]:
    """E[DR] and SD[DR] of the Monte Carlo per μ (paper, "Quantification of the jumping pattern")."""
    rows = []
    for r in montecarlo_vs_paper.itertuples(index=False):
        mu = f"μ = {r.mu_hz:.0f} Hz"
        rows.append(
            _row(
                "Monte Carlo (jump of 100 Hz at F̃ ~ N(μ, 50 Hz))",
                f"E[DR], {mu}",
                "dr",
                r.paper_mean_dr,
                r.project_mean_dr,
                r.paper_se_mean_dr,
                (r.mean_z, r.mean_verdict, r.mean_why),
            )
        )
        rows.append(
            _row(
                "Monte Carlo (jump of 100 Hz at F̃ ~ N(μ, 50 Hz))",
                f"SD[DR], {mu}",
                "dr",
                r.paper_sd_dr,
                r.project_sd_dr,
                r.paper_se_sd_dr,
                (r.sd_z, r.sd_verdict, r.sd_why),
            )
        )
    return rows


def _deterministic(project, paper, unit: str, wording: str, missing: str) -> tuple[float, str, str]:
    """Not comparable (a deterministic simulation): the difference in units and per cent, or
    ``missing`` (what the glide lacks) where the project has no value."""
    if ag.is_missing(project):
        return ag.not_comparable(f"{missing}; the paper: {wording}")
    diff = float(project) - float(paper)
    return ag.not_comparable(
        f"a deterministic simulation, no sampling error; difference {diff:+.0f} {unit} "
        f"({100.0 * diff / float(paper):+.1f} %); the paper: {wording}"
    )


def simulator_rows(
    jumps: pd.DataFrame, physics: pd.DataFrame, rise: str, fall: str, slow_glides: list[str], decimals: dict
) -> list[dict]:
    """Per simulator source found in ``jumps.csv``: the paper's locking figures ("Simulation results").

    The rising glide ``rise``: where f0 leaves f̃0 (paper: about 470 Hz) and where it locks
    (paper: F1 = 647 Hz); φ_u, φ_d (``rise``, ``fall``; the paper: φ_d > φ_u); φ of the
    ``slow_glides`` (the paper's lower bound φ ≈ 174 Hz); the glides meeting every physics limit.
    """
    paper = paper_values("simulation").set_index("quantity")["value"]
    text = paper_text("simulation").set_index("quantity")["paper_text"]
    sources = list(dict.fromkeys(jumps["source"])) if "source" in jumps else ["paper"]
    rows = []
    for source in sources:
        mine = jumps[jumps["source"] == source] if "source" in jumps else jumps
        by_glide = mine.set_index("glide")
        section = f"Simulator, source “{source}” ([ø:] glides 350 ↔ 810 Hz)"

        def value(glide, column, by_glide=by_glide):
            return float(by_glide.loc[glide, column]) if glide in by_glide.index else math.nan

        rows.append(
            _row(
                section,
                "rising glide: f0 where it jumps away from f̃0",
                "hz",
                paper["rising_jump_from_f0_hz"],
                value(rise, "jump_from_hz"),
                judged=_deterministic(
                    value(rise, "jump_from_hz"),
                    paper["rising_jump_from_f0_hz"],
                    "Hz",
                    text["rising_jump_from_f0_hz"],
                    f"no jump on {rise}",
                ),
            )
        )
        rows.append(
            _row(
                section,
                "rising glide: f0 where it locks (paper: at F1)",
                "hz",
                paper["f1_hz"],
                value(rise, "lock_f0_hz"),
                judged=_deterministic(
                    value(rise, "lock_f0_hz"), paper["f1_hz"], "Hz", text["f1_hz"], f"no lock on {rise}"
                ),
                detail=f"F1 of the simulated tract {_fmt(value(rise, 'f1_hz'), 'hz', decimals)} Hz",
            )
        )
        phi_u, phi_d = value(rise, "phi_hz"), value(fall, "phi_hz")
        order = (
            ("φ_d > φ_u, as the paper" if phi_d > phi_u else "φ_d ≤ φ_u, unlike the paper")
            if not (ag.is_missing(phi_u) or ag.is_missing(phi_d))
            else "φ_u or φ_d missing (no lock)"
        )
        rows.append(
            _row(
                section,
                "φ_u (rise) and φ_d (fall)",
                "text",
                "φ_d > φ_u",
                f"φ_u {_fmt(phi_u, 'hz', decimals)} Hz, φ_d {_fmt(phi_d, 'hz', decimals)} Hz",
                judged=ag.not_comparable(f"a qualitative statement of the paper; {order}"),
            )
        )
        for glide in slow_glides:
            rows.append(
                _row(
                    section,
                    f"φ of the slow glide {glide} (paper: lower bound)",
                    "hz",
                    paper["phi_lower_bound_hz"],
                    value(glide, "phi_hz"),
                    judged=_deterministic(
                        value(glide, "phi_hz"),
                        paper["phi_lower_bound_hz"],
                        "Hz",
                        text["phi_lower_bound_hz"],
                        f"no lock on {glide}",
                    )
                    if glide in by_glide.index
                    else ag.not_comparable(f"{glide} was not simulated"),
                )
            )
        phys = physics[physics["source"] == source] if "source" in physics else physics
        passing = int(phys["passes"].astype(str).eq("True").sum())
        rows.append(
            _row(
                section,
                "glides meeting every physics limit (physics.csv)",
                "text",
                "",
                f"{passing} of {len(phys)}",
                judged=ag.not_comparable("the paper states no physics limits"),
            )
        )
    return rows


def cohort_sentence(subjects_sheet: pd.DataFrame, subjects: pd.DataFrame, glides: pd.DataFrame) -> str:
    """What the data are: how many virtual and recorded subjects, their profiles, who qualified.

    ``subjects_sheet`` is ``config/subjects.tsv`` as :func:`modallock.sheets.read_subjects`
    reads it (index the subject id, column ``synthetic`` the behaviour profile or empty).
    """
    analysed = subjects.set_index("subject")
    synthetic = [s for s in analysed.index if str(analysed.loc[s, "source"]) == "synthetic"]
    recorded = [s for s in analysed.index if s not in synthetic]
    profiles = (
        subjects_sheet.loc[[s for s in synthetic if s in subjects_sheet.index], "synthetic"].value_counts().to_dict()
    )
    qualified = int(analysed["qualified"].astype(str).eq("True").sum())
    included = int(glides["included"].astype(str).eq("True").sum())
    paper = paper_values("cohort").set_index("quantity")["value"]
    paper_n = int(paper_values("table1").query("speed != @_POOLED")["n"].sum())
    parts = []
    if synthetic:
        kinds = ", ".join(f"{n} {k}" for k, n in profiles.items())
        parts.append(
            f"{len(synthetic)} virtual subjects of the synthetic cohort (config/subjects.tsv, profiles: "
            f"{kinds}), whose recordings stage 2 synthesises from seeded draws: a singer's imitation of "
            f"each reference glide, with modal locking near F1 where the glide crosses it (docs/synthetic.md)"
        )
    if recorded:
        parts.append(f"{len(recorded)} recorded subject(s) from recordings/")
    what = " and ".join(parts) if parts else "no analysed subject"
    lead = "The data are NOT the paper's subjects: " if synthetic and not recorded else "The data: "
    return (
        f"{lead}{what}. {qualified} of {len(analysed)} qualified; {included} glides are included in the "
        f"statistics (the paper: {int(paper['qualified_subjects'])} of {int(paper['subjects'])} subjects qualified, "
        f"{paper_n} of their {int(paper['glides_processed'])} glides were full)."
    )


def headline_table(table1, table2, ttests, montecarlo, jumps, physics, report_cfg: dict) -> pd.DataFrame:
    """Every headline row (:data:`HEADLINE_COLUMNS`) from the comparison and simulation tables."""
    sketch, decimals = report_cfg["locking_sketch"], report_cfg["decimals"]
    rows = (
        table1_rows(table1, decimals)
        + table2_rows(table2, decimals)
        + ttest_rows(ttests, decimals)
        + montecarlo_rows(montecarlo)
        + simulator_rows(jumps, physics, sketch["rise"], sketch["fall"], list(report_cfg["phi_bound_glides"]), decimals)
    )
    return pd.DataFrame(rows, columns=list(HEADLINE_COLUMNS))


def outside_sentence(headline: pd.DataFrame, decimals: dict) -> str:
    """The rows outside the paper's sampling error, named with both numbers and z."""
    out = headline[headline["verdict"] == ag.OUTSIDE]
    if out.empty:
        return "Every comparable number is within the paper's sampling error."
    items = [
        f"{r.quantity} ({_fmt(r.project, r.kind, decimals)} vs the paper's {_fmt(r.paper, r.kind, decimals)}, "
        f"z = {_fmt(r.z, 'z', decimals)})"
        for r in out.itertuples(index=False)
    ]
    return (
        f"Outside the paper's sampling error ({len(out)} of {int((headline['verdict'] != ag.NOT_COMPARABLE).sum())} "
        f"comparable numbers): " + "; ".join(items) + "."
    )


def headline_html(headline: pd.DataFrame, cohort: str, decimals: dict, z_within: float) -> str:
    """The landing page's fragment: the data sentence, the rows outside, and the headline table."""
    within = int((headline["verdict"] == ag.WITHIN).sum())
    comparable = int((headline["verdict"] != ag.NOT_COMPARABLE).sum())
    lines = [
        '<div id="modallock-headline">',
        f"<style>{TABLE_CSS}#modallock-headline p {{ margin: 0.4em 0; }}"
        "#modallock-headline .outside { color: #a11d1d; }"
        "#modallock-headline td.v-nc { white-space: nowrap; } #headline-table td:first-child { min-width: 15em; }"
        # the landing text sits in a narrow column beside the rule graph: give the table room,
        # and start the page at its top (the report centres its content vertically, which
        # puts the top of a text taller than the window out of reach)
        ".prose:has(#modallock-headline) { max-width: 72rem; }"
        "div.items-center:has(#modallock-headline) { align-items: flex-start; justify-content: flex-start; }"
        "</style>",
        f'<p class="cohort">{html.escape(cohort)}</p>',
        f'<p class="summary">{within} of {comparable} comparable numbers are within the paper\'s sampling error '
        f"(|z| ≤ {z_within:g}, z = (project − paper) / the paper's SE; the rule: docs/report.md).</p>",
        f'<p class="outside">{html.escape(outside_sentence(headline, decimals))}</p>',
        '<table class="ml-table" id="headline-table"><thead><tr><th>quantity</th><th>paper</th><th>project</th>'
        "<th>z</th><th>verdict</th><th>note</th></tr></thead><tbody>",
    ]
    section = None
    css = {ag.WITHIN: "v-within", ag.OUTSIDE: "v-outside", ag.NOT_COMPARABLE: "v-nc"}
    for r in headline.itertuples(index=False):
        if r.section != section:
            section = r.section
            lines.append(f'<tr class="section"><th colspan="6">{html.escape(section)}</th></tr>')
        note = "; ".join(x for x in (r.why, r.detail) if isinstance(x, str) and x)
        lines.append(
            f'<tr data-verdict="{html.escape(str(r.verdict))}"><td>{html.escape(str(r.quantity))}</td>'
            f'<td class="num">{html.escape(_fmt(r.paper, r.kind, decimals))}</td>'
            f'<td class="num">{html.escape(_fmt(r.project, r.kind, decimals))}</td>'
            f'<td class="num">{html.escape(_fmt(r.z, "z", decimals))}</td>'
            f'<td class="{css.get(r.verdict, "")}">{html.escape(str(r.verdict))}</td>'
            f"<td>{html.escape(note)}</td></tr>"
        )
    lines.append("</tbody></table></div>")
    return "\n".join(lines) + "\n"


def _fmt(value, kind: str, decimals: dict) -> str:
    """A number as the page prints it (config ``report.decimals``); text (a bound the paper prints) as is."""
    if isinstance(value, str):  # as printed; a printed number gets the minus sign of the others
        return value.replace("-", "−") if ag.printed_value(value) is not None else value
    return format_cell(value, kind, decimals)
