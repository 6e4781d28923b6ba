"""The workflow's CSV tables as HTML tables for the report (shown in the page, not downloaded).

A column's unit and rounding follow from its name, the way the project names columns
(``*_hz`` in Hz, ``*_s`` in seconds, ``p_*`` p-values, ...); the decimals per kind of
quantity are config ``report.decimals`` (as the paper rounds them). The numbers are the CSV's
own: nothing is computed here but their printed form.
"""

from __future__ import annotations

import html
import math
import re
from pathlib import Path

import pandas as pd

from ..design import IPA
from .agreement import NOT_COMPARABLE, OUTSIDE, WITHIN

#: Units named by a column's last word (``jump_from_hz`` -> Hz).
UNITS = {
    "hz": "Hz",
    "s": "s",
    "mm": "mm",
    "pa": "Pa",
    "cents": "cents",
    "db": "dB",
    "w": "W",
    "m_s": "m/s",
    "kg_s": "kg/s",
    "cm3_s": "cm³/s",
    "kg_m3": "kg/m³",
}

#: CSS of every table page and of the landing page's table (one look throughout).
TABLE_CSS = """
.ml-table { border-collapse: collapse; font: 14px/1.35 system-ui, -apple-system, "Segoe UI", sans-serif;
  font-variant-numeric: tabular-nums; margin: 0.4em 0 1em; }
.ml-table th, .ml-table td { padding: 3px 8px; border-bottom: 1px solid #d8dde3; vertical-align: top; }
.ml-table thead th { position: sticky; top: 0; background: #eef1f4; text-align: left; font-weight: 600;
  border-bottom: 2px solid #9aa5b1; }
.ml-table td.num { text-align: right; white-space: nowrap; }
.ml-table td.long { min-width: 24em; }
.ml-table tbody tr:nth-child(even) { background: #f7f9fa; }
.ml-table tr.section th { background: #dfe6ec; text-align: left; font-weight: 600; }
.ml-table td.v-within { color: #14632c; white-space: nowrap; }
.ml-table td.v-outside { color: #a11d1d; font-weight: 600; white-space: nowrap; }
.ml-table td.v-nc { color: #5b6470; }
"""

#: Characters from which a text cell gets a minimum width (``td.long``; project choice).
LONG_TEXT = 40

_VERDICT_CLASS = {WITHIN: "v-within", OUTSIDE: "v-outside", NOT_COMPARABLE: "v-nc"}


def unit_of(name: str) -> str | None:
    """The unit a column's name ends with (``jump_from_hz`` -> ``Hz``), or None."""
    n = name.lower()
    for suffix in sorted(UNITS, key=len, reverse=True):
        if n.endswith("_" + suffix):
            return suffix
    return None


def column_kind(name: str) -> str:
    """The kind of quantity a column holds, from its name: a key of config ``report.decimals``
    (``general`` is in significant digits), or ``int``, ``text``, ``verdict``."""
    n = name.lower()
    if n == "verdict" or n.endswith("_verdict"):
        return "verdict"
    if n == "why" or n.endswith("_why"):
        return "text"
    if n == "z" or n.endswith("_z"):
        return "z"
    unit = unit_of(n)
    if unit is not None:
        return {"hz": "hz", "s": "seconds", "mm": "mm"}.get(unit, "general")
    if re.search(r"(^|_)(p|p_value|p_reported)$", n):
        return "p"
    if re.search(r"(^|_)(t|t_value|t_reported|statistic)$", n):
        return "t"
    if re.search(r"(^|_)(n|df|count|trials|blocks|glides|subjects|singers)$", n) or n.startswith("n_"):
        return "int"
    if "ratio" in n or "_over_" in n:
        return "ratio"
    if re.search(r"(mean|sd|dr|estimate|std_error|se|effect|diff)", n):
        return "dr"
    return "general"


def header(name: str) -> str:
    """A column's header: its words, and its unit in parentheses (``jump_from_hz`` -> ``jump from (Hz)``)."""
    suffix = unit_of(name)
    if suffix is None:
        return name.replace("_", " ")
    return f"{name[: -len(suffix) - 1].replace('_', ' ')} ({UNITS[suffix]})"


def format_cell(value, kind: str, decimals: dict) -> str:
    """The printed form of one cell (plain text; ``–`` for a missing number)."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "–"
    if isinstance(value, (bool,)) or str(value) in ("True", "False"):
        return "yes" if str(value) == "True" else "no"
    if kind in ("text", "verdict") or isinstance(value, str):
        return str(value)
    x = float(value)
    if kind == "int":
        text = f"{x:.0f}" if x == round(x) else f"{x:g}"
    elif kind == "p":
        digits = int(decimals["p"])
        text = f"< {10.0**-digits:.{digits}f}" if 0 <= x < 10.0**-digits else f"{x:.{digits}f}"
    elif kind == "z":
        text = f"{x:+.{int(decimals['z'])}f}"
    elif kind == "general":
        text = f"{x:.{int(decimals['general'])}g}"
    else:
        text = f"{x:.{int(decimals[kind])}f}"
    return text.replace("-", "−")  # the minus sign, not a hyphen


def cell_class(value, kind: str) -> str:
    """The CSS class of a cell: numbers right-aligned, verdicts coloured."""
    if kind == "verdict":
        return _VERDICT_CLASS.get(str(value), "")
    if kind in ("text",) or isinstance(value, str):
        # a long text takes width, not height (a narrow column would make the row very tall)
        return "long" if len(str(value)) > LONG_TEXT else ""
    return "num"


def html_table(
    table: pd.DataFrame, decimals: dict, table_id: str | None = None, section_column: str | None = None
) -> str:
    """``table`` as an HTML ``<table class="ml-table">`` (headers with units, cells rounded).

    ``section_column``: rows are grouped under a full-width header row each time its value
    changes (the column itself is not shown). Vowel codes are printed in IPA (``[ɑ]``).
    """
    shown = [c for c in table.columns if c != section_column]
    kinds = {c: column_kind(c) for c in shown}
    ident = f' id="{html.escape(table_id)}"' if table_id else ""
    out = [f'<table class="ml-table"{ident}>', "<thead><tr>"]
    out += [f"<th>{html.escape(header(c))}</th>" for c in shown]
    out.append("</tr></thead><tbody>")
    section = None
    for _, row in table.iterrows():
        if section_column is not None and row[section_column] != section:
            section = row[section_column]
            out.append(f'<tr class="section"><th colspan="{len(shown)}">{html.escape(str(section))}</th></tr>')
        cells = []
        for c in shown:
            value = row[c]
            if c == "vowel" and str(value) in IPA:
                value = f"[{IPA[str(value)]}]"
            css = cell_class(value, kinds[c])
            cls = f' class="{css}"' if css else ""
            cells.append(f"<td{cls}>{html.escape(format_cell(value, kinds[c], decimals))}</td>")
        out.append("<tr>" + "".join(cells) + "</tr>")
    out.append("</tbody></table>")
    return "\n".join(out)


def table_page(csv_path: str | Path, decimals: dict) -> str:
    """A self-contained HTML page showing the CSV at ``csv_path`` as a table."""
    table = pd.read_csv(csv_path, keep_default_na=True)
    name = Path(csv_path).name
    return (
        '<!doctype html><html lang="en"><head><meta charset="utf-8">'
        f"<title>{html.escape(name)}</title><style>body {{ margin: 12px; color: #1d2733; }}"
        f"p.src {{ font: 13px system-ui, sans-serif; color: #5b6470; }}{TABLE_CSS}</style></head><body>"
        f'<p class="src">{html.escape(str(csv_path))}: {len(table)} rows. The CSV itself is the entry '
        f"<b>{html.escape(name)}</b> of this section (download it there).</p>"
        f"{html_table(table, decimals)}</body></html>\n"
    )


def write_table_pages(csvs: dict[str, str | Path], htmls: dict[str, str | Path], decimals: dict) -> None:
    """Write ``htmls[name]`` from ``csvs[name]`` for every name."""
    missing = sorted(set(csvs) - set(htmls))
    if missing:
        raise KeyError(f"no HTML path for the tables {missing}")
    for name, csv in csvs.items():
        Path(htmls[name]).parent.mkdir(parents=True, exist_ok=True)
        Path(htmls[name]).write_text(table_page(csv, decimals), encoding="utf-8")
