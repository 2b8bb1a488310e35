"""The local backend's worker process: one match. `python -m match.sweep.worker
[--logs DIR] < TASK.json`; prints the row as one line `ROW {json}` on stdout (nothing when the
match was interrupted). SIGTERM or SIGINT stops the match cleanly, like `spl-match run`."""
from __future__ import annotations

import argparse
import json
import signal
import sys

from match.sweep.player import play_safely

ROW_PREFIX = "ROW "   # the row line, whatever else reaches stdout


def _interrupt(signum, frame):
    raise KeyboardInterrupt


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m match.sweep.worker")
    p.add_argument("--logs", default=None, metavar="DIR", help="keep the match log here")
    args = p.parse_args(argv)
    signal.signal(signal.SIGINT, _interrupt)
    signal.signal(signal.SIGTERM, _interrupt)
    task = json.loads(sys.stdin.read())
    row = play_safely(task, args.logs)
    if row is None:
        return 130
    sys.stdout.write(ROW_PREFIX + json.dumps(row) + "\n")
    sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
