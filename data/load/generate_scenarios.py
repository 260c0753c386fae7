#!/usr/bin/env python3
"""Writes data/load/scenarios.json, the ttr-load scenario file, deterministically.

Hand-written base scenes (one per ambiguity situation, with the answers a person
would give) plus generated clutter: every base scene also appears with 60 regions
(the base regions plus distractors drawn from a fixed seed), the size a dense
captioner returns for a busy room. Run: python3 data/load/generate_scenarios.py
"""
import json
import os
import random

W, H = 640, 480

# name, instruction, target word, regions (box, caption, score), answers, scene_with
BASE = [
    ("two-red-cups-choice", "bring me the red cup from the kitchen", "cup",
     [([80, 220, 50, 60], "a red cup on the table", 0.93),
      ([300, 215, 50, 62], "a red plastic cup", 0.90),
      ([420, 120, 160, 90], "a wooden shelf", 0.71)],
     ["the left one", "the first one", "yes"], "instruct"),
    ("blue-not-red-mismatch", "bring me the red cup", "cup",
     [([120, 200, 55, 65], "a blue cup on the table", 0.91),
      ([400, 260, 120, 40], "a white plate", 0.80)],
     ["yes", "yes"], "instruct"),
    ("unique-mug", "take the white mug from the table", "mug",
     [([200, 180, 60, 70], "a white ceramic mug", 0.94),
      ([20, 300, 200, 150], "a brown wooden table", 0.77)],
     ["yes"], "instruct"),
    ("bottle-colour-unknown", "bring me the green bottle", "bottle",
     [([260, 140, 40, 110], "a glass bottle on the counter", 0.88),
      ([60, 90, 120, 80], "a microwave", 0.82)],
     ["yes", "that one"], "observe"),
    ("two-books-indistinct", "give me the book", "book",
     [([100, 260, 90, 30], "a book on the desk", 0.87),
      ([330, 255, 92, 31], "a book on the desk", 0.86),
      ([0, 300, 640, 180], "a desk", 0.70)],
     ["the one on the right", "the second one", "yes"], "instruct"),
    ("nothing-there", "bring me the scissors from the drawer", "scissors",
     [([50, 50, 100, 100], "a white wall", 0.60),
      ([300, 300, 120, 80], "a wooden drawer", 0.74)],
     ["the stapler", "stop"], "instruct"),
    ("red-and-white-mug", "take the mug", "mug",
     [([150, 150, 70, 80], "a red and white mug", 0.92),
      ([400, 160, 60, 70], "a black mug", 0.89)],
     ["the red one", "the first one", "yes"], "observe"),
    ("lamp-switch", "turn on the lamp in the bedroom", "lamp",
     [([500, 60, 80, 160], "a tall floor lamp", 0.90),
      ([100, 250, 300, 150], "a bed with a blue blanket", 0.85)],
     ["yes"], "instruct"),
]

SIZES = ["", "small ", "large "]
COLOURS = ["red", "blue", "green", "yellow", "white", "black", "grey", "orange", "brown"]
MATERIALS = ["", "plastic ", "wooden ", "metal ", "glass "]
OBJECTS = ["book", "box", "bowl", "plate", "lamp", "chair", "pillow", "towel", "remote",
           "phone", "laptop", "plant", "vase", "jar", "can", "bag", "shoe", "clock",
           "candle", "pen", "basket", "tray", "spoon", "pan", "kettle"]
LANDMARKS = ["the table", "the shelf", "the counter", "the desk", "the sofa", "the floor"]


def region(box, caption, score):
    return {"box": box, "caption": caption, "score": score}


def clutter(rng, target, n):
    out = []
    while len(out) < n:
        obj = rng.choice(OBJECTS)
        if obj == target:
            continue
        w, h = rng.randint(20, 140), rng.randint(20, 120)
        x, y = rng.randint(0, W - w), rng.randint(0, H - h)
        caption = "a %s%s %s%s on %s" % (rng.choice(SIZES), rng.choice(COLOURS),
                                          rng.choice(MATERIALS), obj, rng.choice(LANDMARKS))
        caption = " ".join(caption.split())
        out.append(region([x, y, w, h], caption, round(rng.uniform(0.3, 0.8), 2)))
    return out


def main():
    rng = random.Random(20261212)
    scenarios = []
    for name, instruction, target, regions, answers, scene_with in BASE:
        base_regions = [region(*r) for r in regions]
        for n in (len(base_regions), 60):
            rs = list(base_regions)
            if n > len(rs):
                rs += clutter(rng, target, n - len(rs))
            scenarios.append({
                "name": name if n == len(base_regions) else name + "-60",
                "instruction": instruction, "target": target, "scene_with": scene_with,
                "image": {"width": W, "height": H}, "regions": rs, "answers": answers})
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "scenarios.json")
    with open(path, "w") as f:
        json.dump({"scenarios": scenarios}, f, indent=1)
        f.write("\n")
    print("wrote %d scenarios to %s" % (len(scenarios), path))


if __name__ == "__main__":
    main()
