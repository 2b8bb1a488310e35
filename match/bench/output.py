"""How a benchmark prints its result: one JSON object (--json), else one `name value` line
per figure."""
from __future__ import annotations

import json


def print_result(res: dict, as_json: bool, width: int = 40, digits: int | None = None) -> None:
    """`digits`: floats rounded to that many decimals first."""
    if digits is not None:
        res = {k: (round(v, digits) if isinstance(v, float) else v) for k, v in res.items()}
    if as_json:
        print(json.dumps(res, indent=1))
    else:
        for k, v in res.items():
            print(f"{k:{width}s} {v}")
