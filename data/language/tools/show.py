#!/usr/bin/env python3
"""Prints corpus items in the hand-written bracket markup, for review:
show.py phrases|instructions [N] [SEED]  (N random items; all when N is 0)."""
import json
import os
import random
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
_ABBR = {"object": "o", "attribute": "a", "spatial_landmark": "l"}


def phrase(o):
    return " ".join(t if l == "other" else "%s/%s" % (t, _ABBR[l])
                    for t, l in zip(o["tokens"], o["labels"]))


def instruction(o):
    out, cur = [], None
    for t, g in zip(o["tokens"], o["tags"]):
        if g.startswith("B-") or (g == "O" and cur):
            if cur:
                out[-1] += "]" + cur
            cur = None
        if g.startswith("B-"):
            cur = g[2:]
            out.append("[" + t)
        else:
            out.append(t)
    if cur:
        out[-1] += "]" + cur
    return "%s | %s" % (o["task"], " ".join(out))


def main():
    kind = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 30
    seed = int(sys.argv[3]) if len(sys.argv) > 3 else 1
    items = [json.loads(l) for l in open(os.path.join(ROOT, kind + ".jsonl"), encoding="utf-8")]
    if n:
        items = random.Random(seed).sample(items, min(n, len(items)))
    for o in items:
        print(phrase(o) if kind == "phrases" else instruction(o))


if __name__ == "__main__":
    main()
