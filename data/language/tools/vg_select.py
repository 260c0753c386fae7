#!/usr/bin/env python3
"""Picks more real captions to label (issue 12, round 4): for every scene of
/work/shared/data/vg/scenes.jsonl, the first N captions in region_id order that
are not yet labelled, printed as plain `<image_id> | <caption>` lines WITHOUT any
label (no draft: every token is labelled by hand afterwards, GUIDELINES.md).

Kept out: captions already in handwritten/vg_phrases.txt (same token sequence),
captions equal to a hand-written phrase of handwritten/phrases.txt (the
hand-written item would win the deduplication in generate.py), token sequences
already picked in another scene, captions with markup characters `[ ] | / #`
and captions over 20 tokens (common.caption_tokens, as tools/vg_draft.py). Selection in
region_id order, not by content, so the pick does not depend on difficulty.

Usage: python3 data/language/tools/vg_select.py [--per-scene N] [--scenes PATH]
"""

import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import markup  # noqa: E402
from common import caption_tokens  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
REPO = os.path.dirname(os.path.dirname(ROOT))
DEFAULT_SCENES = os.path.join(os.path.dirname(REPO), "shared", "data", "vg", "scenes.jsonl")


def pick(scenes, taken, per_scene):
    """[(image_id, tokens)]: per scene the first per_scene new captions by region_id."""
    seen = set(taken)
    out = []
    for scene in scenes:
        n = 0
        for r in sorted(scene["regions"], key=lambda r: r["region_id"]):
            if n >= per_scene:
                break
            toks = caption_tokens(r["caption"])
            if toks and toks not in seen:
                seen.add(toks)
                out.append((scene["image_id"], toks))
                n += 1
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", default=DEFAULT_SCENES)
    ap.add_argument("--per-scene", type=int, default=15)
    a = ap.parse_args()
    hw = os.path.join(ROOT, "handwritten")
    taken = {tuple(x["tokens"]) for x in markup.read_vg_phrases(os.path.join(hw, "vg_phrases.txt"))}
    taken |= {tuple(x["tokens"]) for x in markup.read_phrases(os.path.join(hw, "phrases.txt"))}
    with open(a.scenes, encoding="utf-8") as f:
        scenes = [json.loads(line) for line in f if line.strip()]
    for scene, toks in pick(scenes, taken, a.per_scene):
        print("%d | %s" % (scene, " ".join(toks)))


if __name__ == "__main__":
    main()
