"""`python -m match.bench NAME [options]`: the project's benchmarks, each printing JSON.

Each benchmark is a module match/bench/<NAME>.py with `main(argv) -> int`; `python -m
match.bench NAME --help` gives its options. Modules whose name starts with `_` are helpers."""
from __future__ import annotations

import ast
import importlib
import pkgutil
import re
import sys
from pathlib import Path

import match.bench as bench


def benchmarks() -> dict[str, str]:
    """Benchmark name -> what it measures (its module docstring, read without importing)."""
    out = {}
    for m in sorted(pkgutil.iter_modules(bench.__path__), key=lambda m: m.name):
        if m.name.startswith("_"):
            continue
        doc = ast.get_docstring(ast.parse(Path(bench.__path__[0], f"{m.name}.py").read_text())) or ""
        out[m.name] = summary(doc)
    return out


def summary(doc: str, width: int = 90) -> str:
    """A docstring's first sentence without a leading `command`: prefix, at most `width` chars."""
    text = " ".join(doc.split("\n\n")[0].split())
    text = re.sub(r"^`[^`]*`:\s*", "", text)
    text = re.sub(r"^Benchmark:\s*", "", text)
    text = text.split(". ")[0].split(": `python")[0].rstrip(".")
    return text if len(text) <= width else text[:width - 3].rstrip() + "..."


def usage(names: dict[str, str]) -> str:
    width = max(map(len, names))
    lines = [f"usage: python -m match.bench NAME [options]   (python -m match.bench NAME --help)", "",
             "benchmarks:"]
    lines += [f"  {name:<{width}}  {doc}" for name, doc in names.items()]
    return "\n".join(lines)


def main(argv: list[str]) -> int:
    names = benchmarks()
    if not argv or argv[0] in ("-h", "--help"):
        print(usage(names), file=sys.stdout if argv else sys.stderr)
        return 0 if argv else 2
    if argv[0] not in names:
        print(f"python -m match.bench: unknown benchmark {argv[0]!r}; allowed: {', '.join(names)}",
              file=sys.stderr)
        return 2
    return int(importlib.import_module(f"match.bench.{argv[0]}").main(argv[1:]) or 0)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
