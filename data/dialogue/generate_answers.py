#!/usr/bin/env python3
"""Deterministic generator of the dialogue answers set (DESIGN.md section 4).

Writes data/dialogue/answers.jsonl: the generated items followed by the
hand-written ones from data/dialogue/answers_handwritten.jsonl. Every item gets
a "split" field, "dev" or "test", from a hash of its id (about half each), so
the split never changes when items are added; hand-written items that were
written as probes while developing the interpreter (h-101 on) are pinned to
"dev" so the test split holds only replies the interpreter was not tuned on.

    python3 data/dialogue/generate_answers.py            # writes answers.jsonl
    python3 data/dialogue/generate_answers.py --check    # fails if the file is stale

Scenes: 2-3 candidates (AA, AOA) or one (IMA, AM, ANF) or none/unrelated ones
(NF) of household objects with colours and materials, boxes in a 640x480 image.
Replies are drawn from per-act phrasings written the way people answer: short,
elliptical, hedged ("umm", "i guess"), with casing and punctuation noise and
typos (one random edit in a word) on about a fifth of the items. Gold choices
for positions are computed from the boxes: left/right by box centre,
closest = lowest bottom edge, big/small by area; ordinals count the options in
the order the question names them (AA: candidate order, AOA: left to right).
"""
import hashlib
import json
import os
import random
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "answers.jsonl")
HAND = os.path.join(HERE, "answers_handwritten.jsonl")

OBJECTS = ["cup", "mug", "bottle", "bowl", "book", "pillow", "lamp", "chair", "box", "plate",
           "glass", "bag", "towel", "remote", "jacket", "vase", "apple", "shoe", "can",
           "laptop", "phone", "jar", "basket", "umbrella", "hat", "notebook", "kettle",
           "toy", "spoon", "bucket"]
COLOURS = ["red", "blue", "green", "yellow", "white", "black", "orange", "purple", "pink",
           "brown", "gray", "silver"]
MATERIALS = ["plastic", "metal", "wooden", "glass", "ceramic", "paper", "leather"]
LANDMARKS = ["table", "shelf", "counter", "desk", "sofa", "chair", "floor", "sink",
             "window", "bed", "cabinet", "tv"]
RELATIONS = ["on the", "next to the", "near the", "by the", "under the", "beside the",
             "behind the", "in front of the"]
OTHER_OBJECTS = ["laptop", "plant", "clock", "keyboard", "candle", "teapot", "towel",
                 "basket", "speaker", "scissors"]

HEDGES_BEFORE = ["", "", "", "", "umm, ", "uh ", "hmm ", "well, ", "i guess ", "i think ",
                 "maybe ", "oh, ", "er, ", "i'd say ", "let me think... "]
HEDGES_AFTER = ["", "", "", "", "?", " please", " i guess", " thanks", "!", " i think", "..."]

AFFIRM = ["yes", "yeah", "yep", "yup", "sure", "ok", "okay", "yes please", "yeah, go ahead",
          "go ahead", "ok do it", "sure thing", "sounds good", "that's fine", "fine",
          "yes, that's the one", "yeah that works", "of course", "go for it", "alright",
          "correct", "yeah bring it", "sure, why not", "yes it is", "that'll do", "ya",
          "perfect", "absolutely", "that one's fine", "yeah, that's it", "ok, take it",
          "definitely", "yep, go on", "good enough", "yes that one", "right, go ahead",
          "ok sure", "carry on", "please do", "sure go ahead"]
DENY = ["no", "nope", "nah", "no thanks", "not that one", "that's not it", "no, that's wrong",
        "wrong one", "no way", "not really", "nope, not that", "no, don't", "that isn't it",
        "no, not that", "no no", "no thank you", "negative", "that's not the one",
        "nah, not that", "definitely not", "no, that won't do", "nope, wrong",
        "i don't think so", "no, that's not what i meant"]
ANY = ["any", "any of them", "doesn't matter", "whichever", "whichever one", "either one",
       "either is fine", "i don't care", "you choose", "you pick", "up to you",
       "any one is fine", "whatever", "doesn't matter to me", "either", "both are fine",
       "dont care", "it doesnt matter", "any will do", "no preference", "your choice",
       "i don't mind", "just pick one, doesn't matter", "any of them is ok"]
ABORT = ["stop", "cancel", "forget it", "never mind", "nevermind", "no, stop", "cancel that",
         "abort", "forget about it", "don't bother", "just stop", "stop, forget it",
         "cancel the task", "leave it", "never mind, i'll do it myself", "quit",
         "stop please", "forget it, thanks", "no need, cancel", "skip it", "let's drop it",
         "nah forget it", "ok stop", "cancel cancel"]
UNCLEAR = ["hmm", "what?", "i'm not sure", "dunno", "huh?", "i don't know", "uh",
           "can you repeat that?", "which?", "maybe later", "no idea", "um...", "???",
           "hmm let me see", "what do you mean", "pardon?", "sorry?", "i can't tell",
           "the", "er", "asdf", "wait", "not sure", "how should i know"]


def box_at(rng, slot, n):
    width = 640 // n
    w = rng.randint(40, min(120, width - 10))
    h = rng.randint(40, 130)
    x = slot * width + rng.randint(0, max(1, width - w - 5))
    y = rng.randint(60, 470 - h)
    return [x, y, w, h]


def distinct_boxes(rng, n):
    while True:
        boxes = [box_at(rng, k, n) for k in range(n)]
        bottoms = sorted(b[1] + b[3] for b in boxes)
        areas = sorted(b[2] * b[3] for b in boxes)
        if all(bottoms[i + 1] - bottoms[i] > 15 for i in range(n - 1)) and \
           all(areas[i + 1] > areas[i] * 1.25 for i in range(n - 1)):
            return boxes


def center(b):
    return b[0] + b[2] / 2


def left_to_right(boxes):
    return sorted(range(len(boxes)), key=lambda i: center(boxes[i]))


def typo(rng, text):
    words = text.split(" ")
    idx = [i for i, w in enumerate(words) if len(w) >= 4 and w.isalpha()]
    if not idx:
        return text
    i = rng.choice(idx)
    w = words[i]
    op = rng.randint(0, 3)
    p = rng.randint(1, len(w) - 2)
    if op == 0:
        w = w[:p] + w[p + 1:]                       # drop a letter
    elif op == 1:
        w = w[:p] + w[p + 1] + w[p] + w[p + 2:]     # swap two
    elif op == 2:
        w = w[:p] + w[p] + w[p:]                    # double a letter
    else:
        w = w[:p] + rng.choice("aeiou") + w[p + 1:]  # wrong vowel/letter
    words[i] = w
    return " ".join(words)


def dress(rng, core, allow_typo=True):
    text = rng.choice(HEDGES_BEFORE) + core + rng.choice(HEDGES_AFTER)
    if allow_typo and rng.random() < 0.2:
        text = typo(rng, text)
    r = rng.random()
    if r < 0.1:
        text = text.capitalize()
    elif r < 0.13:
        text = text.upper()
    return text.strip()


def caption(colour, obj, material=None, landmark=None):
    words = ["a"]
    if colour:
        words.append(colour)
    if material:
        words.append(material)
    words.append(obj)
    text = " ".join(words)
    if text.startswith("a ") and text[2] in "aeiou":
        text = "an " + text[2:]
    if landmark:
        text += " " + landmark
    return text


def scene(rng, state):
    obj = rng.choice(OBJECTS)
    if state in ("AA", "AOA"):
        n = rng.choice([2, 2, 3])
        boxes = distinct_boxes(rng, n)
        if state == "AA":
            colours = rng.sample(COLOURS, n)
            mat = rng.choice([None, None, rng.choice(MATERIALS)])
            cands = [{"caption": caption(c, obj, mat), "box": b} for c, b in zip(colours, boxes)]
            return obj, "the " + obj, cands, {"colours": colours}
        colour = rng.choice(COLOURS + [None])
        cands = [{"caption": caption(colour, obj), "box": b} for b in boxes]
        arg_colour = rng.choice([None, colour, rng.choice(COLOURS)])
        arg = "the " + (arg_colour + " " if arg_colour and arg_colour != colour else "") + obj
        if colour is None:
            arg = "the " + obj
        return obj, arg, cands, {"colour": colour}
    boxes = distinct_boxes(rng, 1)
    if state == "IMA":
        colour = rng.choice(COLOURS)
        cands = [{"caption": caption(colour, obj, rng.choice([None, rng.choice(MATERIALS)])),
                  "box": boxes[0]}]
        return obj, "the " + obj, cands, {"colour": colour}
    if state == "AM":
        want, seen = rng.sample(COLOURS, 2)
        cands = [{"caption": caption(seen, obj), "box": boxes[0]}]
        return obj, "the %s %s" % (want, obj), cands, {"colour": seen, "want": want}
    if state == "ANF":
        want = rng.choice(COLOURS)
        cands = [{"caption": caption(None, obj, rng.choice(MATERIALS)), "box": boxes[0]}]
        return obj, "the %s %s" % (want, obj), cands, {"want": want}
    # NF: unrelated objects, or nothing.
    want = rng.choice(COLOURS + [None])
    others = rng.sample(OTHER_OBJECTS, rng.choice([0, 1, 2]))
    obj2 = obj
    while obj2 == obj or obj2 in others:
        obj2 = rng.choice(OBJECTS)
    bxs = distinct_boxes(rng, max(1, len(others)))
    cands = [{"caption": caption(rng.choice(COLOURS), o), "box": b} for o, b in zip(others, bxs)]
    arg = "the " + (want + " " if want else "") + obj
    return obj, arg, cands, {"want": want, "others": others, "obj2": obj2}


def select_reply(rng, state, obj, cands, info):
    """A reply that picks one candidate; returns (text, choice) or None."""
    boxes = [c["box"] for c in cands]
    n = len(cands)
    order = list(range(n)) if state == "AA" else left_to_right(boxes)
    kinds = ["position", "ordinal", "closest", "size"]
    if state == "AA":
        kinds += ["attribute"] * 4 + ["negated"]
    kind = rng.choice(kinds)
    if kind == "attribute":
        k = rng.randrange(n)
        colour = info["colours"][k]
        text = rng.choice(["the %s one", "%s", "the %s %s", "%s one", "i want the %s one",
                           "the %s", "%s please", "the %s one i think", "bring the %s one",
                           "%s, definitely", "prob the %s one", "oh the %s %s"])
        text = text % ((colour, obj) if text.count("%s") == 2 else (colour,))
        return text, k
    if kind == "negated":
        if n != 2:
            return None
        k = rng.randrange(2)
        text = rng.choice(["not the %s one", "not %s", "the one that's not %s"]) % info["colours"][k]
        if text.startswith("the one that"):
            return None
        return text, 1 - k
    if kind == "position":
        lr = left_to_right(boxes)
        pos = rng.choice(["left", "right"] + (["middle"] if n == 3 else []))
        k = {"left": lr[0], "right": lr[-1], "middle": lr[1] if n == 3 else None}[pos]
        text = rng.choice(["the %s one", "the one on the %s", "%s", "on the %s", "the %s",
                           "%s one", "the one %s", "the %s %s"])
        if pos == "middle":
            text = rng.choice(["the middle one", "the one in the middle", "middle",
                               "the one in the center", "center one"])
        elif text == "the one %s":
            text = "the one to the " + pos
        elif text.count("%s") == 2:
            text = text % (pos, obj)
        else:
            text = text % pos
        if pos == "left" and rng.random() < 0.3:
            text = rng.choice(["the leftmost", "leftmost one"])
        if pos == "right" and rng.random() < 0.3:
            text = rng.choice(["the rightmost one", "the far right one"])
        return text, k
    if kind == "ordinal":
        i = rng.randrange(n)
        words = [["first", "1st", "number one"], ["second", "2nd", "number 2"],
                 ["third", "3rd", "number three"]][i]
        w = rng.choice(words)
        if i == n - 1 and rng.random() < 0.4:
            w = "last"
        text = rng.choice(["the %s one", "%s", "the %s", "%s one", "the %s %s"])
        text = text % ((w, obj) if text.count("%s") == 2 else (w,))
        if w.startswith("number"):
            text = w
        return text, order[i]
    if kind == "closest":
        far = rng.random() < 0.3
        key = (lambda b: -(b[1] + b[3])) if far else (lambda b: b[1] + b[3])
        k = max(range(n), key=lambda i: key(boxes[i]))
        if far:
            text = rng.choice(["the one at the back", "the farthest one", "the one further away",
                               "the far one", "the back one"])
        else:
            text = rng.choice(["the closest", "the closest one", "the nearest one",
                               "whichever is closest", "the one in front", "the closer one",
                               "the near one", "closest"])
            if text == "whichever is closest":
                text = "the one closest to you"
                text = "the closest one to you" if rng.random() < 0.5 else "nearest"
        return text, k
    big = rng.random() < 0.5
    areas = [b[2] * b[3] for b in boxes]
    k = max(range(n), key=lambda i: areas[i] if big else -areas[i])
    text = rng.choice(["the big one", "the bigger one", "the biggest", "the large one",
                       "the larger one"] if big else
                      ["the small one", "the smaller one", "the little one", "the tiny one",
                       "the smallest"])
    return text, k


def rephrase_reply(rng, state, obj, cands, info):
    """A new description; returns (text, choice or None)."""
    lead = rng.choice(["", "no, ", "actually ", "no, i meant ", "i want ", "bring me ",
                       "get ", "try ", "hmm no, ", "not quite, "])
    kind = rng.choice(["landmark", "novel_object", "novel_colour", "landmark_on_scene"])
    if kind == "landmark_on_scene" and state in ("AA", "AOA") and len(cands) >= 2:
        # Put distinct landmarks in the captions so one of them can be picked.
        lms = rng.sample(LANDMARKS, len(cands))
        rels = [rng.choice(RELATIONS) for _ in cands]
        for c, rel, lm in zip(cands, rels, lms):
            c["caption"] += " %s %s" % (rel, lm)
        k = rng.randrange(len(cands))
        text = rng.choice(["the one %s %s", "the %s %s %s"])
        text = text % ((rels[k], lms[k]) if text.count("%s") == 2 else (obj, rels[k], lms[k]))
        return lead + text, k
    if kind == "novel_colour":
        seen = set(info.get("colours", [])) | {info.get("colour")}
        colour = rng.choice([c for c in COLOURS if c not in seen and c != info.get("want")])
        text = rng.choice(["the %s one", "a %s one", "the %s %s", "%s one instead"])
        text = text % ((colour, obj) if text.count("%s") == 2 else (colour,))
        return lead + text, None
    if kind == "novel_object":
        other = rng.choice([o for o in OBJECTS if o != obj])
        colour = rng.choice(["", rng.choice(COLOURS) + " "])
        text = rng.choice(["the %s%s instead", "a %s%s", "the %s%s", "my %s%s"]) % (colour, other)
        return lead + text, None
    lm = rng.choice(LANDMARKS)
    rel = rng.choice(RELATIONS)
    text = rng.choice(["the %s %s %s", "the one %s %s", "it's %s %s", "there's one %s %s"])
    text = text % ((obj, rel, lm) if text.count("%s") == 3 else (rel, lm))
    return lead + text, None


def item(rng, n, state, act):
    obj, arg, cands, info = scene(rng, state)
    d = {"id": "g-%03d" % n, "state": state, "argument": arg, "candidates": cands}
    choice = None
    if act == "affirm":
        text = rng.choice(AFFIRM)
    elif act == "deny":
        text = rng.choice(DENY)
    elif act == "any":
        text = rng.choice(ANY)
    elif act == "abort":
        text = rng.choice(ABORT)
    elif act == "unclear":
        text = rng.choice(UNCLEAR)
    elif act == "select":
        if state in ("AA", "AOA"):
            r = None
            while r is None:
                r = select_reply(rng, state, obj, cands, info)
            text, choice = r
        else:
            # One candidate on offer: naming it picks it.
            colour = info.get("colour")
            text = rng.choice(["the %s one" % colour, "that %s %s" % (colour, obj),
                               "the %s %s" % (colour, obj)]) if colour else \
                "that %s" % obj
            choice = 0
    else:
        text, choice = rephrase_reply(rng, state, obj, cands, info)
    allow_typo = act not in ("unclear",)
    d["answer"] = dress(rng, text, allow_typo) if act != "unclear" else text
    d["act"] = act
    if choice is not None:
        d["choice"] = choice
    # Labelled as data/dialogue/heldout/README.md defines the acts: select and
    # any answer which-one questions; answering a yes/no question about one
    # object, naming it ("the brown one i guess") or not caring ("you pick")
    # accepts it. The replies (and the random stream) are unchanged.
    if state in ("IMA", "AM", "ANF") and act in ("select", "any"):
        d["act"] = "affirm"
        d.pop("choice", None)
    return d


PLAN = {
    "AA": ["select"] * 10 + ["any"] * 2 + ["rephrase"] * 3 + ["abort", "deny", "unclear"],
    "AOA": ["select"] * 8 + ["any"] * 3 + ["rephrase"] * 3 + ["abort", "unclear", "deny"],
    "IMA": ["affirm"] * 5 + ["deny"] * 3 + ["rephrase"] * 2 + ["abort", "unclear", "select", "any"],
    "AM": ["affirm"] * 5 + ["deny"] * 4 + ["rephrase"] * 3 + ["abort", "unclear", "any"],
    "ANF": ["affirm"] * 5 + ["deny"] * 4 + ["rephrase"] * 2 + ["abort", "unclear", "any"],
    "NF": ["rephrase"] * 6 + ["abort"] * 3 + ["any", "affirm", "deny"] + ["unclear"] * 2,
}


def split_of(item_id):
    return "dev" if int(hashlib.sha1(item_id.encode()).hexdigest(), 16) % 2 == 0 else "test"


def generate(count=340):
    rng = random.Random(20261212)
    states = list(PLAN)
    items = []
    for n in range(count):
        state = states[n % len(states)]
        act = rng.choice(PLAN[state])
        items.append(item(rng, n, state, act))
    return items


def main():
    items = generate()
    with open(HAND) as f:
        for line in f:
            if line.strip():
                items.append(json.loads(line))
    lines = []
    for it in items:
        # Hand-written items used while developing the interpreter carry
        # "split": "dev" and keep it; every other item is split by its id.
        it["split"] = it.get("split") or split_of(it["id"])
        lines.append(json.dumps(it, ensure_ascii=False))
    text = "\n".join(lines) + "\n"
    if "--check" in sys.argv:
        with open(OUT) as f:
            if f.read() != text:
                sys.exit("answers.jsonl is stale: run data/dialogue/generate_answers.py")
        return
    with open(OUT, "w") as f:
        f.write(text)
    print("wrote %d items to %s" % (len(items), OUT))


if __name__ == "__main__":
    main()
