"""Self-contained HTML pages: matplotlib figures embedded as base64 PNG, tables (written with
``custom_model.atomic_io.write_atomic``)."""

from __future__ import annotations

import base64
import html
import io
from collections.abc import Iterable, Sequence
from typing import Any

import matplotlib

matplotlib.use("Agg")  # off-screen: reports are written on machines without a display

import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

STYLE = """
body { font-family: system-ui, sans-serif; margin: 2em auto; max-width: 1100px; color: #222; }
h1 { font-size: 1.6em; } h2 { font-size: 1.25em; margin-top: 1.6em; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; margin: 0.6em 0; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 3px 8px; text-align: right; }
th { background: #f2f2f2; } td.l, th.l { text-align: left; }
.pass { color: #1a7f37; font-weight: 600; } .fail { color: #cf222e; font-weight: 600; }
.deviation { color: #9a6700; font-weight: 600; }
.note { color: #555; font-size: 0.9em; } img { max-width: 100%; }
code { background: #f5f5f5; padding: 0 3px; }
"""


def esc(text: Any) -> str:
    """HTML-escape ``str(text)``."""
    return html.escape(str(text))


def figure(fig: Figure, alt: str = "", dpi: int = 110) -> str:
    """An ``<img>`` tag holding ``fig`` as an embedded PNG; the figure is closed."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, bbox_inches="tight")
    plt.close(fig)
    data = base64.b64encode(buf.getvalue()).decode("ascii")
    return f'<img alt="{esc(alt)}" src="data:image/png;base64,{data}">'


def fmt(value: Any, digits: int = 4) -> str:
    """A number with ``digits`` significant digits; anything else as text."""
    if isinstance(value, bool) or value is None:
        return str(value)
    if isinstance(value, (int, float)):
        return f"{value:.{digits}g}"
    return str(value)


def table(
    header: Sequence[str], rows: Iterable[Sequence[Any]], left: int = 1, classes: Any = None
) -> str:
    """An HTML table; the first ``left`` columns are left-aligned. ``classes(row, col, value)``
    may return a CSS class for a cell (for example "pass" or "fail")."""
    head = "".join(
        f'<th class="{"l" if i < left else ""}">{esc(h)}</th>' for i, h in enumerate(header)
    )
    body = []
    for row in rows:
        cells = []
        for i, v in enumerate(row):
            cls = ["l"] if i < left else []
            extra = classes(row, i, v) if classes else None
            if extra:
                cls.append(extra)
            cells.append(f'<td class="{" ".join(cls)}">{esc(fmt(v))}</td>')
        body.append("<tr>" + "".join(cells) + "</tr>")
    return f"<table><tr>{head}</tr>{''.join(body)}</table>"


def page(title: str, sections: Iterable[str]) -> str:
    """A complete HTML document with the shared style."""
    body = "\n".join(sections)
    return (
        f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8"><title>{esc(title)}</title>'
        f"<style>{STYLE}</style></head><body><h1>{esc(title)}</h1>\n{body}\n</body></html>\n"
    )
