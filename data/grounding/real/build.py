#!/usr/bin/env python3
"""Real-scene ambiguity dev set from Visual Genome scenes (stdlib only, deterministic).

Usage:
  python3 data/grounding/real/build.py                 # labels.txt + scenes -> real.jsonl, print counts
  python3 data/grounding/real/build.py show ID [ID..]  # print a scene's objects (grouped by name) and captions
  python3 data/grounding/real/build.py grep ID WORD..  # objects and captions of a scene that contain a word
  python3 data/grounding/real/build.py blind [N]       # print N items (deterministic sample) without states
  python3 data/grounding/real/build.py agree           # agreement of relabel.txt with labels.txt

labels.txt: one item a line, fields separated by " | ":
  scene | task | instruction | argument | state | reason
Lines starting with '#' and blank lines are ignored.
relabel.txt: "item-id | state" per line (second, blind pass).
"""
import hashlib
import json
import os
import sys
from collections import Counter, defaultdict

HERE = os.path.dirname(os.path.abspath(__file__))
SCENES = os.environ.get("TTR_VG_SCENES", "/work/shared/data/vg/scenes.jsonl")
LABELS = os.path.join(HERE, "labels.txt")
RELABEL = os.path.join(HERE, "relabel.txt")
OUT = os.path.join(HERE, "real.jsonl")
STATES = ["NQ", "AA", "IMA", "AM", "ANF", "AOA", "NF"]
TASKS = {"bringing", "taking", "searching", "placing", "check_state", "motion", "change_state"}


def load_scenes():
    scenes = {}
    with open(SCENES, encoding="utf-8") as f:
        for line in f:
            line = line.strip()
            if line:
                s = json.loads(line)
                scenes[s["image_id"]] = s
    return scenes


def split_of(image_id):
    # Fixed rule, by scene: even image_id -> val, odd image_id -> test.
    return "val" if image_id % 2 == 0 else "test"


def load_labels(path=LABELS):
    items = []
    per_scene = Counter()
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            parts = [p.strip() for p in line.split(" | ")]
            if len(parts) != 6:
                sys.exit("labels.txt:%d: expected 6 fields, got %d: %s" % (n, len(parts), line))
            scene, task, instr, arg, state, reason = parts
            scene = int(scene)
            if state not in STATES:
                sys.exit("labels.txt:%d: bad state %r" % (n, state))
            if task not in TASKS:
                sys.exit("labels.txt:%d: bad task %r" % (n, task))
            if arg.lower() not in instr.lower():
                sys.exit("labels.txt:%d: argument %r not in instruction %r" % (n, arg, instr))
            per_scene[scene] += 1
            items.append({"id": "vg%d-%02d" % (scene, per_scene[scene]), "scene": scene,
                          "task": task, "instruction": instr, "argument": arg,
                          "state": state, "reason": reason, "line": n})
    return items


def cmd_build():
    scenes = load_scenes()
    items = load_labels()
    seen = set()
    counts = defaultdict(Counter)
    with open(OUT, "w", encoding="utf-8") as out:
        for it in items:
            s = scenes.get(it["scene"])
            if s is None:
                sys.exit("labels.txt:%d: unknown scene %d" % (it["line"], it["scene"]))
            key = (it["scene"], it["instruction"].lower())
            if key in seen:
                sys.exit("labels.txt:%d: duplicate instruction in scene" % it["line"])
            seen.add(key)
            split = split_of(it["scene"])
            rec = {"id": it["id"], "instruction": it["instruction"], "task": it["task"],
                   "argument": it["argument"], "role": "object", "state": it["state"],
                   "split": split, "scene": it["scene"],
                   "image": {"width": s["image"]["width"], "height": s["image"]["height"]},
                   "regions": [{"box": r["box"], "caption": r["caption"], "score": 1.0}
                               for r in s["regions"]],
                   "reason": it["reason"]}
            out.write(json.dumps(rec, ensure_ascii=False) + "\n")
            counts[split][it["state"]] += 1
    print("%-6s %s  total" % ("split", " ".join("%4s" % s for s in STATES)))
    for split in ("val", "test"):
        c = counts[split]
        print("%-6s %s  %d" % (split, " ".join("%4d" % c[s] for s in STATES), sum(c.values())))
    tot = counts["val"] + counts["test"]
    print("%-6s %s  %d" % ("all", " ".join("%4d" % tot[s] for s in STATES), sum(tot.values())))
    print("scenes: val %d, test %d; wrote %s" % (
        len({i["scene"] for i in items if split_of(i["scene"]) == "val"}),
        len({i["scene"] for i in items if split_of(i["scene"]) == "test"}), OUT))


def cmd_show(ids, words=None):
    scenes = load_scenes()
    for sid in ids:
        s = scenes[int(sid)]
        print("=== scene %d %s split=%s" % (s["image_id"], s["image"], split_of(s["image_id"])))
        objs = sorted(s["objects"], key=lambda o: (o["names"][0].lower(), o["box"][0]))
        print("-- objects")
        for o in objs:
            line = "o%d %s [%s] %s" % (o["object_id"], "/".join(o["names"]),
                                       ",".join(o.get("attributes") or []), o["box"])
            if words and not any(w.lower() in line.lower() for w in words):
                continue
            print("  " + line)
        print("-- captions")
        for i, r in enumerate(s["regions"]):
            if words and not any(w.lower() in r["caption"].lower() for w in words):
                continue
            print("  r%d %s %s" % (i, r["box"], r["caption"]))


def sample(items, n):
    key = lambda it: hashlib.sha1(("blind:" + it["id"]).encode()).hexdigest()
    return sorted(items, key=key)[:n]


def cmd_blind(n):
    for it in sample(load_labels(), n):
        print("%s | %d | %s | %s" % (it["id"], it["scene"], it["instruction"], it["argument"]))


def kappa(pairs):
    n = len(pairs)
    po = sum(a == b for a, b in pairs) / n
    ca = Counter(a for a, _ in pairs)
    cb = Counter(b for _, b in pairs)
    pe = sum(ca[k] * cb[k] for k in STATES) / (n * n)
    return po, (po - pe) / (1 - pe) if pe < 1 else 1.0


def cmd_agree():
    first = {it["id"]: it for it in load_labels()}
    pairs = []
    with open(RELABEL, encoding="utf-8") as f:
        for line in f:
            if not line.strip() or line.startswith("#"):
                continue
            iid, st = [p.strip() for p in line.split(" | ")[:2]]
            if iid not in first:
                sys.exit("relabel.txt: unknown id %s" % iid)
            pairs.append((first[iid]["state"], st))
            if first[iid]["state"] != st:
                it = first[iid]
                print("DISAGREE %s scene %d: %r arg %r first=%s second=%s (%s)" % (
                    iid, it["scene"], it["instruction"], it["argument"], it["state"], st, it["reason"]))
    po, k = kappa(pairs)
    print("items %d  agreement %.1f%%  Cohen's kappa %.3f" % (len(pairs), 100 * po, k))


if __name__ == "__main__":
    a = sys.argv[1:]
    if not a:
        cmd_build()
    elif a[0] == "show":
        cmd_show(a[1:])
    elif a[0] == "grep":
        cmd_show([a[1]], a[2:])
    elif a[0] == "blind":
        cmd_blind(int(a[1]) if len(a) > 1 else 60)
    elif a[0] == "agree":
        cmd_agree()
    else:
        sys.exit(__doc__)
