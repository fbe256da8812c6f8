"""Experiment tables as markdown (for docs/results.md and the terminal) and CSV (for analysis)."""

from __future__ import annotations

import csv
import io
from collections.abc import Sequence
from pathlib import Path

from planner.atomic import write_text


def fmt(value, digits: int = 3) -> str:
    """A cell: None as ``-``, floats to ``digits`` significant figures (at least 1 decimal)."""
    if value is None:
        return "-"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        if value != value:
            return "-"
        if abs(value) >= 10**digits:
            return f"{value:.1f}"
        return f"{value:.{digits}g}"
    return str(value)


def markdown(rows: Sequence[dict], columns: Sequence[tuple[str, str]], note: str = "") -> str:
    """A markdown table of ``rows``; ``columns`` are (key, header) pairs; ``note`` goes above."""
    head = "| " + " | ".join(h for _, h in columns) + " |"
    rule = "|" + "|".join("---" for _ in columns) + "|"
    body = ["| " + " | ".join(fmt(r.get(k)) for k, _ in columns) + " |" for r in rows]
    text = "\n".join([head, rule, *body])
    return f"{note}\n\n{text}\n" if note else text + "\n"


def csv_text(rows: Sequence[dict], columns: Sequence[tuple[str, str]]) -> str:
    """The same table as CSV, keys as the header, values unformatted."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow([k for k, _ in columns])
    for r in rows:
        w.writerow(["" if r.get(k) is None else r.get(k) for k, _ in columns])
    return buf.getvalue()


def write_table(
    out_dir: str | Path,
    stem: str,
    rows: Sequence[dict],
    columns: Sequence[tuple[str, str]],
    note: str = "",
) -> tuple[Path, Path, str]:
    """Write ``<stem>.md`` and ``<stem>.csv`` under ``out_dir``; returns (md, csv, markdown)."""
    out = Path(out_dir)
    md = markdown(rows, columns, note)
    md_path = write_text(out / f"{stem}.md", md)
    csv_path = write_text(out / f"{stem}.csv", csv_text(rows, columns))
    return md_path, csv_path, md
