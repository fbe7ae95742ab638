"""The report's Markdown tables."""

from __future__ import annotations

__all__ = ["md_table"]


def md_table(header: list, rows: list) -> list:
    """The lines of a Markdown table: ``header``, its rule, then one line per row."""
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return lines
