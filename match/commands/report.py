"""`spl-match report DIR`: report.md and PNG plots of a sweep's results folder."""
from __future__ import annotations

import argparse

from match.sweep.report import write_report


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("report", help="write report.md and plots of a sweep's results",
                              description="Read DIR/rows/*.parquet of `spl-match sweep` and write "
                                          "DIR/report.md and DIR/plots/*.png.")
    p.add_argument("dir", metavar="DIR")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    path = write_report(args.dir)
    print(f"report: {path}")
    return 0
