#!/usr/bin/env python3
"""K-fold split of the real captions BY SCENE, for a cross-validated score of the
semantic-class CRF on real Visual Genome captions with the existing binaries.

Scenes (vg_phrases.jsonl "scene", sorted image_ids) go to fold i % K. For each
fold k it writes OUT/fold<k>_test.jsonl (the real captions of that fold's scenes)
and OUT/fold<k>_train.jsonl (phrases.jsonl without those captions; with --vg-only,
only the real captions of the other folds; with --no-vg, no real caption at all,
the baseline). Then, e.g.:

  python3 data/language/tools/vg_folds.py --out /tmp/vgcv
  for k in 0 1 2 3 4; do
    mkdir -p /tmp/vgcv/m$k
    build/bin/ttr-train-language --phrases /tmp/vgcv/fold$k\\_train.jsonl \\
      --out_dir /tmp/vgcv/m$k
    build/bin/ttr-eval labels --data /tmp/vgcv/fold$k\\_test.jsonl --models /tmp/vgcv/m$k --json
  done

(the token counts of the five test folds add up to the whole vg_phrases.jsonl).
"""

import argparse
import json
import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def read(path):
    with open(path, encoding="utf-8") as f:
        return [json.loads(l) for l in f if l.strip()]


def folds(vg, k):
    scenes = sorted({x["scene"] for x in vg})
    return {s: i % k for i, s in enumerate(scenes)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("-k", type=int, default=5)
    ap.add_argument("--vg-only", action="store_true",
                    help="train on the other folds' real captions only")
    ap.add_argument("--no-vg", action="store_true",
                    help="baseline: train on phrases.jsonl without any real caption")
    a = ap.parse_args()
    vg = read(os.path.join(ROOT, "vg_phrases.jsonl"))
    allp = read(os.path.join(ROOT, "phrases.jsonl"))
    fold_of = folds(vg, a.k)
    os.makedirs(a.out, exist_ok=True)
    for k in range(a.k):
        test = [x for x in vg if fold_of[x["scene"]] == k]
        test_keys = {tuple(x["tokens"]) for x in test}
        if a.no_vg:
            train = [x for x in allp if "scene" not in x]
        elif a.vg_only:
            train = [x for x in vg if fold_of[x["scene"]] != k]
        else:
            train = [x for x in allp if tuple(x["tokens"]) not in test_keys]
        for name, items in (("fold%d_train.jsonl" % k, train), ("fold%d_test.jsonl" % k, test)):
            with open(os.path.join(a.out, name), "w", encoding="utf-8") as f:
                for it in items:
                    f.write(json.dumps(it, ensure_ascii=False) + "\n")
        print("fold %d: %d scenes, %d test captions, %d training phrases" % (
            k, sum(1 for s in fold_of.values() if s == k), len(test), len(train)))


if __name__ == "__main__":
    main()
