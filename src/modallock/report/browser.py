"""Open the built report in a real browser (headless Chromium): its DOM and a screenshot.

Used by the report's browser test and to make the landing page's screenshot of
docs/report.md::

    python3 -m modallock.report.browser results/report.html docs/report_landing.png

Chromium runs headless, without sandbox or GPU, with every background network service off and
a fresh profile directory, so that it works offline and leaves nothing behind.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
from html.parser import HTMLParser
from pathlib import Path

#: The executables tried, in order (Debian's package is ``chromium``).
CHROMIUM_NAMES = ("chromium", "chromium-browser", "google-chrome")
#: Chromium's flags for an offline, headless, throw-away run.
FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--hide-scrollbars",
    "--mute-audio",
)
#: Milliseconds of virtual time the page's scripts get before the DOM is read (the report's
#: React app renders its landing page within a second or two; project choice, with margin).
VIRTUAL_TIME_MS = 20000
#: The browser window of the screenshot (px): a laptop screen at 100 % zoom.
WINDOW = (1600, 1000)
#: Seconds before a Chromium run is given up.
TIMEOUT_S = 180


def find_chromium() -> str | None:
    """The path of a Chromium executable on PATH, or None."""
    for name in CHROMIUM_NAMES:
        path = shutil.which(name)
        if path:
            return path
    return None


def _run(args: list[str]) -> subprocess.CompletedProcess:
    chromium = find_chromium()
    if chromium is None:
        raise FileNotFoundError(
            f"no Chromium on PATH (tried {', '.join(CHROMIUM_NAMES)}); on Debian: apt-get install chromium"
        )
    with tempfile.TemporaryDirectory(prefix="modallock-chromium-") as profile:
        cmd = [chromium, *FLAGS, f"--user-data-dir={profile}", f"--virtual-time-budget={VIRTUAL_TIME_MS}", *args]
        proc = subprocess.run(
            cmd, capture_output=True, text=True, timeout=TIMEOUT_S, env={**os.environ, "HOME": profile}
        )
    if proc.returncode != 0:
        raise RuntimeError(f"chromium failed ({proc.returncode}): {' '.join(cmd)}\n{proc.stderr[-3000:]}")
    return proc


def dump_dom(html_path: str | Path) -> str:
    """The page's DOM after its scripts ran (``chromium --dump-dom``)."""
    return _run(["--dump-dom", Path(html_path).resolve().as_uri()]).stdout


def screenshot(html_path: str | Path, png_path: str | Path, window: tuple[int, int] = WINDOW) -> Path:
    """A PNG of the page as it first shows (``chromium --screenshot``)."""
    png_path = Path(png_path).resolve()
    png_path.parent.mkdir(parents=True, exist_ok=True)
    _run([f"--screenshot={png_path}", f"--window-size={window[0]},{window[1]}", Path(html_path).resolve().as_uri()])
    if not png_path.is_file():
        raise RuntimeError(f"chromium wrote no screenshot {png_path}")
    return png_path


class _Tables(HTMLParser):
    """Collect the rows (cell texts) of the table with a given id."""

    def __init__(self, table_id: str):
        super().__init__()
        self.table_id, self.depth, self.rows, self._row, self._cell = table_id, 0, [], None, None

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "table" and (self.depth or attrs.get("id") == self.table_id):
            self.depth += 1
        elif self.depth and tag == "tr":
            self._row = {"attrs": attrs, "cells": []}
        elif self.depth and tag in ("td", "th") and self._row is not None:
            self._cell = []

    def handle_endtag(self, tag):
        if tag == "table" and self.depth:
            self.depth -= 1
        elif self.depth and tag in ("td", "th") and self._cell is not None:
            self._row["cells"].append("".join(self._cell).strip())
            self._cell = None
        elif self.depth and tag == "tr" and self._row is not None:
            self.rows.append(self._row)
            self._row = None

    def handle_data(self, data):
        if self._cell is not None:
            self._cell.append(data)


def table_rows(dom: str, table_id: str) -> list[dict]:
    """The rows of the ``<table id=table_id>`` in ``dom``: ``{"attrs": {...}, "cells": [text, ...]}``."""
    parser = _Tables(table_id)
    parser.feed(dom)
    return parser.rows


if __name__ == "__main__":  # python3 -m modallock.report.browser REPORT.html SCREENSHOT.png
    if len(sys.argv) != 3:
        sys.exit("usage: python3 -m modallock.report.browser REPORT.html SCREENSHOT.png")
    print(screenshot(sys.argv[1], sys.argv[2]))
