"""The self-contained HTML report of a ``sfem-sumo run`` folder.

``write_report(run_dir, net_file=None)`` reads ``metrics.json``, ``predictions.parquet``,
``tracks.parquet`` and the SUMO network, and writes ``run_dir/report.html``: one file with inline
CSS and inline SVG (no scripts, fonts, images or network access). See ``docs/report.md``.
"""

from __future__ import annotations

from sfem_sumo.report.page import REPORT_NAME, render, write_report

__all__ = ["REPORT_NAME", "render", "write_report"]
