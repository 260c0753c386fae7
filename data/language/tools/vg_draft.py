#!/usr/bin/env python3
"""One-off drafting aid for handwritten/vg_phrases.txt (real Visual Genome region
captions, development data). Picks captions spread over all scenes of
/work/shared/data/vg/scenes.jsonl (fixed seed, distinct token sequences) and
prints them in the vg markup (`<image_id> | <phrase markup>`) with DRAFT labels
from a crude rule (adjectives from a word list = attribute, first noun phrase =
object, nouns after a preposition = spatial_landmark, nouns after
with/wearing/has = attribute).

The draft is only a starting point: every line of vg_phrases.txt was then read
and corrected by hand under GUIDELINES.md ("Real captions"). Running this again
does not touch the hand-written file.

Usage: python3 data/language/tools/vg_draft.py [--scenes PATH] [--per-scene N]
"""

import argparse
import json
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lexicon as L  # noqa: E402
from common import caption_tokens  # noqa: E402

SEED = 20261217
HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(os.path.dirname(HERE)))
DEFAULT_SCENES = os.path.join(os.path.dirname(REPO), "shared", "data", "vg", "scenes.jsonl")

FUNC = set("a an the this that these those some two three four five six seven eight "
           "nine ten several many few one and or of is are was were be been being it its "
           "his her their there 's , . ! ? ; : very has have had".split())
PREP = set("on in at near by beside behind under above below over across along "
           "inside outside against next to between around through into onto from "
           "down up toward towards underneath beneath atop among within".split())
FEATURE = set("with wearing wears wear has have holding holds carrying carries "
              "dressed".split())
POSITION = set("front top bottom left right side edge corner middle center back end "
               "rear".split())
ADJ = set(L.BASIC_COLOURS + [c for c in L.COLOURS if " " not in c] + L.SIZES +
          [p for p in L.PATTERNS if " " not in p] + L.SHAPES +
          [m for ms in L.MATERIALS.values() for m in ms if " " not in m] +
          [s for ss in L.STATES.values() for s in ss if " " not in s] +
          "dark light bright pale colorful colourful old young new wooden metal metallic "
          "concrete brick stone glass plastic empty parked open closed clear cloudy "
          "sunny blue white leafy bare tall short asian older little big large "
          "striped tan grey gray".split())


def is_verb(w):
    return w.endswith("ing") and w not in ("building", "ceiling", "railing", "clothing",
                                            "awning", "painting", "lighting", "sibling",
                                            "string", "ring", "king", "wing", "thing")


CLOTHES = set("shirt t-shirt jacket coat pants jeans shorts dress skirt top vest hat cap "
              "glasses sunglasses shoes sneakers boots clothing clothes outfit suit "
              "sweater hoodie uniform helmet scarf blouse trousers sleeve".split())
META = set("picture photo photos image pic scene photograph colour color".split())
ADJ |= set("outdoor indoor daytime shiny faded brunette blond blonde weathered "
           "decorative beautiful grassy bricked paved lit".split())


def draft(tokens):
    labs = []
    state = "head"
    found = False
    for i, t in enumerate(tokens):
        nxt = tokens[i + 1] if i + 1 < len(tokens) else ""
        if t == "in" and any(w in CLOTHES for w in tokens[i + 1:i + 6]):
            state = "feature"
            labs.append("other")
        elif t in META and i > 0 and tokens[i - 1] in ("the", "this", "in"):
            labs.append("other")
        elif t in FEATURE:
            state = "feature"
            labs.append("other")
        elif t in PREP or t == "of":
            if state in ("head", "pred"):
                state = "landmark"
            labs.append("other")
        elif t in ("made", "seen", "painted", "taken", "cast", "says", "reads", "sitting",
                   "standing", "walking", "parked", "line", "lines", "walk", "walks"):
            labs.append("other")
        elif t in ("is", "are"):
            state = "pred"
            labs.append("other")
        elif t in FUNC or t.isdigit() or is_verb(t):
            labs.append("other")
        elif state == "landmark":
            labs.append("other" if t in POSITION and nxt == "of" else "spatial_landmark")
        elif state == "feature":
            labs.append("attribute")
        elif t in ADJ and not (found and state == "head"):
            labs.append("attribute")
        elif t.endswith("ed") and found:
            labs.append("other")
        else:
            found = True
            labs.append("object")
    return labs


def to_markup(tokens, labels):
    code = {"object": "/o", "attribute": "/a", "spatial_landmark": "/l", "other": ""}
    return " ".join(t + code[l] for t, l in zip(tokens, labels))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenes", default=DEFAULT_SCENES)
    ap.add_argument("--per-scene", type=int, default=21)
    args = ap.parse_args()
    rng = random.Random(SEED)
    seen = set()
    for line in open(args.scenes, encoding="utf-8"):
        scene = json.loads(line)
        caps = []
        for r in scene["regions"]:
            toks = caption_tokens(r["caption"])
            if toks and toks not in seen:
                seen.add(toks)
                caps.append(toks)
        rng.shuffle(caps)
        for toks in caps[:args.per_scene]:
            print("%d | %s" % (scene["image_id"], to_markup(toks, draft(list(toks)))))


if __name__ == "__main__":
    main()
