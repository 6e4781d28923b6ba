"""The report's HTML tables and its landing page's headline, from the workflow's CSVs."""

import math

import numpy as np
import pandas as pd
import pytest

from modallock.config import load_config
from modallock.report import agreement as ag
from modallock.report.headline import cohort_sentence, headline_html, outside_sentence, simulator_rows
from modallock.report.tables import column_kind, format_cell, header, html_table, table_page

from ..conftest import PROJECT

DECIMALS = load_config(PROJECT / "config" / "config.yaml")["report"]["decimals"]


def test_units_and_kinds_from_the_column_names():
    assert header("jump_from_hz") == "jump from (Hz)" and header("velocity_max_m_s") == "velocity max (m/s)"
    assert header("lock_duration_s") == "lock duration (s)" and header("paper_mean") == "paper mean"
    kinds = {
        c: column_kind(c)
        for c in (
            "p_sub_pa",
            "p_value",
            "paper_p",
            "project_t",
            "statistic",
            "paper_n",
            "df",
            "mean_z",
            "verdict",
            "why",
            "jump_to_hz",
            "power_ratio",
            "paper_mean",
        )
    }
    assert kinds == {
        "p_sub_pa": "general",
        "p_value": "p",
        "paper_p": "p",
        "project_t": "t",
        "statistic": "t",
        "paper_n": "int",
        "df": "int",
        "mean_z": "z",
        "verdict": "verdict",
        "why": "text",
        "jump_to_hz": "hz",
        "power_ratio": "ratio",
        "paper_mean": "dr",
    }


def test_cells_are_rounded_as_the_paper_rounds():
    assert format_cell(-0.01649, "dr", DECIMALS) == "−0.016"
    assert format_cell(0.00042, "p", DECIMALS) == "< 0.001" and format_cell(0.4213, "p", DECIMALS) == "0.421"
    assert format_cell(491.6, "hz", DECIMALS) == "492" and format_cell(2.884, "z", DECIMALS) == "+2.9"
    assert format_cell(float("nan"), "dr", DECIMALS) == "–" and format_cell("< 0.01", "p", DECIMALS) == "< 0.01"
    assert format_cell(True, "general", DECIMALS) == "yes"


def test_a_csv_becomes_a_self_contained_html_table(tmp_path):
    csv = tmp_path / "t.csv"
    pd.DataFrame(
        {"vowel": ["i", "a"], "paper_mean": [0.32, 0.337], "z": [2.5, -0.4], "verdict": [ag.OUTSIDE, ag.WITHIN]}
    ).to_csv(csv, index=False)
    page = table_page(csv, DECIMALS)
    assert page.startswith("<!doctype html>") and "<script" not in page and "http" not in page
    assert "<th>paper mean</th>" in page and "<td>[ɑ]</td>" in page and ">0.337<" in page
    assert '<td class="v-outside">outside sampling error</td>' in page and ">+2.5<" in page
    grouped = html_table(
        pd.DataFrame({"part": ["A", "A", "B"], "x_hz": [1.0, 2.0, 3.0]}), DECIMALS, section_column="part"
    )
    assert grouped.count('class="section"') == 2 and "<th>part</th>" not in grouped


def _jumps(source, phi_u, phi_d):
    return [
        {
            "glide": "oe_rise",
            "source": source,
            "f1_hz": 647.0,
            "jump_from_hz": 492.0,
            "jump_to_hz": 614.0,
            "phi_hz": phi_u,
            "lock_f0_hz": 640.0,
        },
        {
            "glide": "oe_fall",
            "source": source,
            "f1_hz": 647.0,
            "jump_from_hz": 600.0,
            "jump_to_hz": 420.0,
            "phi_hz": phi_d,
            "lock_f0_hz": 640.0,
        },
    ]


def test_simulator_rows_cover_every_source_in_the_table():
    jumps = pd.DataFrame(_jumps("paper", 135.0, 257.0) + _jumps("any_new_source", float("nan"), float("nan")))
    physics = pd.DataFrame(
        {
            "glide": ["oe_rise", "oe_fall"] * 2,
            "source": ["paper"] * 2 + ["any_new_source"] * 2,
            "passes": [False, False, True, True],
        }
    )
    rows = pd.DataFrame(simulator_rows(jumps, physics, "oe_rise", "oe_fall", ["oe_slow_rise"], DECIMALS))
    assert [s.split("“")[1].split("”")[0] for s in dict.fromkeys(rows["section"])] == ["paper", "any_new_source"]
    paper = rows[rows["section"].str.contains("“paper”")].set_index("quantity")
    jump = paper.loc["rising glide: f0 where it jumps away from f̃0"]
    assert jump["verdict"] == ag.NOT_COMPARABLE and "+22 Hz (+4.7 %)" in jump["why"]
    assert "φ_d > φ_u, as the paper" in paper.loc["φ_u (rise) and φ_d (fall)", "why"]
    assert "oe_slow_rise was not simulated" in paper.loc["φ of the slow glide oe_slow_rise (paper: lower bound)", "why"]
    assert paper.loc["glides meeting every physics limit (physics.csv)", "project"] == "0 of 2"
    other = rows[rows["section"].str.contains("any_new_source")].set_index("quantity")
    assert other.loc["glides meeting every physics limit (physics.csv)", "project"] == "2 of 2"
    assert "φ_u or φ_d missing" in other.loc["φ_u (rise) and φ_d (fall)", "why"]


def test_the_landing_fragment_names_the_rows_outside():
    headline = pd.DataFrame(
        [
            {
                "section": "Table 1: mean DR",
                "quantity": "all [i] glides",
                "kind": "dr",
                "paper": 0.320,
                "project": 0.3196,
                "paper_se": 0.0047,
                "z": -0.1,
                "verdict": ag.WITHIN,
                "why": "",
                "detail": "",
            },
            {
                "section": "Hypotheses 1 and 2: t statistic",
                "quantity": "one-sample vs 1/3, fast rise [i]",
                "kind": "t",
                "paper": "-3.1",
                "project": -0.19,
                "paper_se": math.nan,
                "z": 2.88,
                "verdict": ag.OUTSIDE,
                "why": "",
                "detail": "",
            },
            {
                "section": "Hypotheses 1 and 2: t statistic",
                "quantity": "one-sample vs 1/3, all [ɑ]",
                "kind": "t",
                "paper": "|t| < 0.9",
                "project": 0.5,
                "paper_se": math.nan,
                "z": math.nan,
                "verdict": ag.NOT_COMPARABLE,
                "why": "the paper gives only the bound",
                "detail": "",
            },
        ]
    )
    sentence = outside_sentence(headline, DECIMALS)
    assert sentence == (
        "Outside the paper's sampling error (1 of 2 comparable numbers): one-sample vs 1/3, fast rise "
        "[i] (−0.19 vs the paper's −3.1, z = +2.9)."
    )
    page = headline_html(headline, "The data: test.", DECIMALS, 2.0)
    assert page.count("<tr data-verdict=") == 3 and 'id="headline-table"' in page
    assert "1 of 2 comparable numbers are within" in page and '<td class="num">|t| &lt; 0.9</td>' in page


def test_the_cohort_sentence_says_what_the_data_are():
    sheet = pd.DataFrame({"synthetic": ["pass", "pass", "octave", ""]}, index=["s1", "s2", "s3", "P01"])
    subjects = pd.DataFrame({"subject": ["s1", "s2", "s3"], "source": "synthetic", "qualified": [True, True, False]})
    glides = pd.DataFrame({"included": [True] * 5 + [False] * 3})
    text = cohort_sentence(sheet, subjects, glides)
    assert text.startswith("The data are NOT the paper's subjects: 3 virtual subjects")
    assert "profiles: 2 pass, 1 octave" in text and "2 of 3 qualified; 5 glides are included" in text
    assert "(the paper: 8 of 11 subjects qualified, 856 of their 864 glides were full)" in text
    recorded = pd.concat([subjects, pd.DataFrame({"subject": ["R1"], "source": ["recorded"], "qualified": [True]})])
    assert cohort_sentence(sheet, recorded, glides).startswith("The data: 3 virtual subjects")
    assert "1 recorded subject(s)" in cohort_sentence(sheet, recorded, glides)


@pytest.mark.parametrize("name", ["table1", "ttests"])
def test_paper_text_keeps_the_printed_digits(name):
    from modallock.report.paper import paper_text

    assert paper_text(name).map(lambda x: isinstance(x, str)).all().all()


def test_f0_against_the_command_has_a_panel_per_source_and_peer_run(tmp_path):
    from modallock.report.figures import plot_f0_vs_command

    t = np.linspace(0.0, 2.0, 201)
    f_tilde = 350.0 + 230.0 * t
    paths = []
    for source, f0 in (("paper", np.where(f_tilde < 500, f_tilde, 647.0)), ("a_new_source", np.full_like(t, np.nan))):
        for glide, direction in (("oe_rise", "rise"), ("oe_fall", "fall")):
            path = tmp_path / f"{source}_{glide}.csv"
            pd.DataFrame(
                {"glide": glide, "source": source, "direction": direction, "f_tilde_hz": f_tilde, "f0_hz": f0}
            ).to_csv(path, index=False)
            paths.append(path)
    jumps = tmp_path / "jumps.csv"
    pd.DataFrame(
        {"glide": ["oe_rise", "oe_fall"] * 2, "source": ["paper"] * 2 + ["a_new_source"] * 2, "f1_hz": 647.0}
    ).to_csv(jumps, index=False)
    peer = tmp_path / "shape2.csv"
    pd.DataFrame(
        {
            "glide": ["shape2_rise"] * 3 + ["shape2_fall"] * 3,
            "run": "shape2",
            "direction": ["rise"] * 3 + ["fall"] * 3,
            "f_tilde_hz": [150.0, 300.0, 450.0, 450.0, 300.0, 150.0],
            "f0_hz": [150.0, 318.0, 440.0, 450.0, 318.0, 150.0],
            "f1_hz": 317.5,
        }
    ).to_csv(peer, index=False)
    out = tmp_path / "f0.svg"
    drawn = plot_f0_vs_command(paths, jumps, [peer], out)
    assert list(dict.fromkeys(drawn["panel"])) == [
        "simulator, source “paper”",
        "simulator, source “a_new_source”",
        "VocalTractLab, run “shape2”",
    ]
    assert drawn.set_index(["panel", "glide"]).loc[("VocalTractLab, run “shape2”", "shape2_rise"), "f1_hz"] == 317.5
    svg = out.read_text()
    assert svg.lstrip().startswith("<?xml") and "no phonation on oe_rise, oe_fall" in svg
    assert "F1 = 647 Hz" in svg and "F1 = 318 Hz" in svg and out.stat().st_size < 200_000
    # drawn again, the same bytes: no date and no random element ids (a Slurm run is compared
    # with a local one file by file)
    again = tmp_path / "again.svg"
    plot_f0_vs_command(paths, jumps, [peer], again)
    assert again.read_bytes() == out.read_bytes()
