#!/usr/bin/env python3
"""Second labelling pass of the real captions (handwritten/vg_phrases.txt).

  python3 data/language/tools/agreement.py sample   # 100 captions, fixed seed, NO labels
  python3 data/language/tools/agreement.py score    # pass 2 against pass 1
  python3 data/language/tools/agreement.py score --pass2 handwritten/vg_phrases_pass3.txt

The sample is drawn from the first POPULATION (874) captions of vg_phrases.txt,
the round-1 set, so that captions appended later (issue 12, round 4) do not
change it; `--population 0` draws from the whole file.

`sample` prints `image_id | caption` lines to label blind in
handwritten/vg_phrases_pass2.txt (same markup as vg_phrases.txt). `score` pairs
each pass-2 item with the pass-1 item of the same scene and tokens and prints
token-level agreement, Cohen's kappa, per-class agreement (specific agreement
2*both / (pass1 + pass2) and the counts of each pass) and the disagreements.
"""

import argparse
import collections
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import markup  # noqa: E402
from common import CLASSES  # noqa: E402

SEED = 20261218
N = 100
POPULATION = 874  # captions of vg_phrases.txt when the sample was first drawn
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PASS1 = os.path.join(ROOT, "handwritten", "vg_phrases.txt")
PASS2 = os.path.join(ROOT, "handwritten", "vg_phrases_pass2.txt")
SHORT = {"object": "o", "attribute": "a", "spatial_landmark": "l", "other": "-"}


def sample(items, n=N, seed=SEED, population=POPULATION):
    """n items chosen by a fixed seed from the first `population` items (all when 0):
    stable while those keep their captions, whatever is appended after them."""
    if population:
        items = items[:population]
    keys = sorted({(x["scene"], tuple(x["tokens"])) for x in items})
    return sorted(random.Random(seed).sample(keys, min(n, len(keys))))


def kappa(pairs):
    n = len(pairs)
    if not n:
        return 0.0, 0.0
    po = sum(a == b for a, b in pairs) / n
    c1 = collections.Counter(a for a, _ in pairs)
    c2 = collections.Counter(b for _, b in pairs)
    pe = sum(c1[c] * c2[c] for c in CLASSES) / (n * n)
    return po, (po - pe) / (1 - pe) if pe < 1 else 1.0


def score(pass1, pass2, out=sys.stdout):
    one = {(x["scene"], tuple(x["tokens"])): x["labels"] for x in pass1}
    pairs, diffs, missing = [], [], 0
    for x in pass2:
        key = (x["scene"], tuple(x["tokens"]))
        if key not in one:
            missing += 1
            print("not in pass 1: %d | %s" % (key[0], " ".join(key[1])), file=out)
            continue
        p = list(zip(one[key], x["labels"]))
        pairs.extend(p)
        if any(a != b for a, b in p):
            diffs.append((key, p))
    po, k = kappa(pairs)
    print("items %d, tokens %d, token agreement %.3f, Cohen's kappa %.3f, items identical %d"
          % (len(pass2) - missing, len(pairs), po, k, len(pass2) - missing - len(diffs)),
          file=out)
    c1 = collections.Counter(a for a, _ in pairs)
    c2 = collections.Counter(b for _, b in pairs)
    both = collections.Counter(a for a, b in pairs if a == b)
    print("  %-17s %6s %6s %6s %9s" % ("class", "pass1", "pass2", "both", "agreement"), file=out)
    for c in CLASSES:
        agr = 2 * both[c] / (c1[c] + c2[c]) if c1[c] + c2[c] else 0.0
        print("  %-17s %6d %6d %6d %9.3f" % (c, c1[c], c2[c], both[c], agr), file=out)
    conf = collections.Counter((a, b) for a, b in pairs if a != b)
    print("  confusions (pass1 -> pass2): " + ", ".join(
        "%s->%s %d" % (SHORT[a], SHORT[b], n) for (a, b), n in conf.most_common()), file=out)
    for (scene, toks), p in diffs:
        print("  %d | %s" % (scene, " ".join(
            t if a == b else "%s[%s>%s]" % (t, SHORT[a], SHORT[b])
            for t, (a, b) in zip(toks, p))), file=out)
    return po, k


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mode", choices=("sample", "score"))
    ap.add_argument("--pass1", default=PASS1)
    ap.add_argument("--pass2", default=PASS2, help="the other pass to score against pass 1")
    ap.add_argument("--population", type=int, default=POPULATION,
                    help="sample from the first N captions of pass 1 (0 = all)")
    a = ap.parse_args()
    pass1 = markup.read_vg_phrases(a.pass1)
    if a.mode == "sample":
        for scene, toks in sample(pass1, population=a.population):
            print("%d | %s" % (scene, " ".join(toks)))
    else:
        score(pass1, markup.read_vg_phrases(a.pass2))


if __name__ == "__main__":
    main()
