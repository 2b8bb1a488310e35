"""Argument checks the benchmark entry points share: one clear argparse error naming the
flag, the value and what is allowed."""
from __future__ import annotations

import argparse


def comma_choices(ap: argparse.ArgumentParser, flag: str, value: str, allowed) -> tuple[str, ...]:
    """`value` split at commas, every item one of `allowed` (else `ap.error`)."""
    items = tuple(v for v in value.split(",") if v)
    bad = [v for v in items if v not in allowed]
    if bad:
        ap.error(f"{flag}: {bad[0]!r}; allowed: {', '.join(allowed)}")
    return items


def at_least_one(ap: argparse.ArgumentParser, flag: str, value: int) -> int:
    if value < 1:
        ap.error(f"{flag}: {value}; allowed: an integer >= 1")
    return value
