"""Tables as Markdown (docs and the terminal) and CSV (analysis): the one table writer.

A table is a list of row dictionaries and a list of columns. A column is ``(key, header)`` or
``(key, header, spec)``: ``spec`` is a format specification for numbers (``".1%"``, ``".2f"``)
or a function of the value that returns the cell's text. Without a spec a float gets 3
significant figures (:func:`cell`); a missing value (None, a key the row lacks, NaN) prints as
``missing``.
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Callable, Sequence
from numbers import Number
from pathlib import Path
from typing import Any

from planner.atomic import write_text

Spec = str | Callable[[Any], str] | None
Column = tuple[str, str] | tuple[str, str, Spec]


def cell(value: Any, spec: Spec = None, missing: str = "-", digits: int = 3) -> str:
    """One cell's text.

    Args:
        value: the value; None and NaN print as ``missing``, booleans as ``yes``/``no``.
        spec: a number's format specification, or a function of the value giving the text.
        missing: the text of a missing value.
        digits: significant figures of a float without ``spec`` (at least 1 decimal at
            ``10**digits`` and above).
    """
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return missing
    if isinstance(value, bool):
        return "yes" if value else "no"
    if callable(spec):
        return spec(value)
    if not isinstance(value, Number):
        return str(value)
    if spec:
        return format(value, spec)
    if isinstance(value, float):
        return f"{value:.1f}" if abs(value) >= 10**digits else f"{value:.{digits}g}"
    return str(value)


def _parts(column: Column) -> tuple[str, str, Spec]:
    key, header, *spec = column
    return key, header, spec[0] if spec else None


def markdown(
    rows: Sequence[dict], columns: Sequence[Column], note: str = "", missing: str = "-"
) -> str:
    """A Markdown table of ``rows``, ``note`` (when given) above it after a blank line."""
    cols = [_parts(c) for c in columns]
    head = "| " + " | ".join(h for _, h, _ in cols) + " |"
    rule = "|" + "|".join("---" for _ in cols) + "|"
    body = ["| " + " | ".join(cell(r.get(k), s, missing) for k, _, s in cols) + " |" for r in rows]
    text = "\n".join([head, rule, *body])
    return f"{note}\n\n{text}\n" if note else text + "\n"


def csv_text(rows: Sequence[dict], columns: Sequence[Column]) -> str:
    """The same table as CSV: the keys as the header, the values unformatted."""
    keys = [_parts(c)[0] for c in columns]
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(keys)
    for r in rows:
        w.writerow(["" if r.get(k) is None else r.get(k) for k in keys])
    return buf.getvalue()


def write_table(
    out_dir: str | Path,
    stem: str,
    rows: Sequence[dict],
    columns: Sequence[Column],
    note: str = "",
) -> tuple[Path, Path, str]:
    """Write ``<stem>.md`` and ``<stem>.csv`` under ``out_dir`` atomically; returns (md path,
    csv path, the Markdown)."""
    out = Path(out_dir)
    md = markdown(rows, columns, note)
    md_path = write_text(out / f"{stem}.md", md)
    csv_path = write_text(out / f"{stem}.csv", csv_text(rows, columns))
    return md_path, csv_path, md
