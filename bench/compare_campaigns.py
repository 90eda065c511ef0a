"""Two campaign directories compared trial by trial (the same seeds): how many records are
identical (every field, floats bit for bit), how many outcomes, and which outcomes changed.

    .venv/bin/python bench/compare_campaigns.py BEFORE_DIR AFTER_DIR [MODE]    # one JSON line
"""

from __future__ import annotations

import json
import math
import sys
from collections import Counter

from ndacatch.campaign.records import read_records


def same(a, b) -> bool:
    """Equal values, NaN equal to NaN, lists and dicts element by element."""
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(same(a[k], b[k]) for k in a)
    return a == b


def compare(before_dir, after_dir, mode: str | None = None) -> dict:
    """The trial-by-trial comparison of the records both directories hold (of `mode`, if given)."""
    def by_seed(d):
        return {r["seed"]: r for r in read_records(d) if mode is None or r["mode"] == mode}

    a, b = by_seed(before_dir), by_seed(after_dir)
    seeds = sorted(set(a) & set(b))
    changes = Counter(f"{a[s]['outcome']}->{b[s]['outcome']}" for s in seeds if a[s]["outcome"] != b[s]["outcome"])
    return {"trials": len(seeds), "identical_records": sum(same(a[s], b[s]) for s in seeds),
            "identical_outcomes": sum(a[s]["outcome"] == b[s]["outcome"] for s in seeds),
            "caught_before": sum(a[s]["outcome"] == "caught" for s in seeds),
            "caught_after": sum(b[s]["outcome"] == "caught" for s in seeds), "outcome_changes": dict(changes)}


if __name__ == "__main__":
    print(json.dumps(compare(*sys.argv[1:4])))
