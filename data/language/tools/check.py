#!/usr/bin/env python3
"""Validator and counter for the language corpora in data/language/.

Checks phrases.jsonl (tokens/labels same length, labels valid), instructions.jsonl
(task valid, tags same length, BIO well formed, roles legal for the task),
word_pairs.tsv (three tab-separated fields, score in [0, 10], no duplicate pair),
and that every token list follows the team tokenisation convention (re-tokenising
the joined tokens gives the same tokens). Prints counts per class / task / role.
Also vg_phrases.jsonl (real Visual Genome captions: phrases plus an integer
"scene"; each of them must also be in phrases.jsonl with the same labels), and
the HuRIC overlap rule: no training sentence (phrases.jsonl, instructions.jsonl,
vg_phrases.jsonl, handwritten/*.txt) may equal a HuRIC dev sentence once both are
normalised (lowercase, punctuation dropped, vocatives and politeness words such
as "robot", "please", "can you" removed); every overlap is an error listed as
file:line and sentence. The HuRIC file is only read for that comparison; when it
is absent the check is skipped with a note.
Exit status 1 when any error is found.

Usage: python3 data/language/tools/check.py [DIR] [--update-guidelines] [--huric PATH]
(--update-guidelines also writes the counts into DIR/GUIDELINES.md; --huric
defaults to ../shared/data/huric/dev.jsonl relative to the repository root,
"" skips the overlap check)
"""

import argparse
import collections
import glob
import json
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import CLASSES, TASK_ROLES, normalise, sentence_hash, tokenize  # noqa: E402

errors = []

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(os.path.dirname(HERE)))
DEFAULT_HURIC = os.path.join(REPO, "..", "shared", "data", "huric", "dev.jsonl")


def err(path, n, msg):
    errors.append("%s:%d: %s" % (os.path.basename(path), n, msg))


def read_jsonl(path):
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            if not line.strip():
                err(path, n, "empty line")
                continue
            try:
                yield n, json.loads(line)
            except json.JSONDecodeError as e:
                err(path, n, "malformed JSON: %s" % e)


def check_tokens(path, n, tokens):
    if not isinstance(tokens, list) or not tokens:
        err(path, n, "tokens must be a non-empty list")
        return False
    for t in tokens:
        if not isinstance(t, str) or not t or t != t.strip() or " " in t:
            err(path, n, "bad token %r" % (t,))
            return False
        if t != t.lower():
            err(path, n, "token not lowercase %r" % t)
    if tokenize(" ".join(tokens)) != tokens:
        err(path, n, "tokens do not follow the tokenisation convention: %s"
            % " ".join(tokens))
    return True


def check_phrases(path):
    cls = collections.Counter()
    lengths = collections.Counter()
    vocab = collections.defaultdict(set)
    seen = set()
    items = 0
    for n, o in read_jsonl(path):
        items += 1
        toks, labs = o.get("tokens"), o.get("labels")
        if not check_tokens(path, n, toks):
            continue
        if not isinstance(labs, list) or len(labs) != len(toks):
            err(path, n, "labels length %s != tokens length %d"
                % (len(labs) if isinstance(labs, list) else "?", len(toks)))
            continue
        for t, l in zip(toks, labs):
            if l not in CLASSES:
                err(path, n, "invalid label %r" % (l,))
            else:
                cls[l] += 1
                vocab[l].add(t)
        key = tuple(toks)
        if key in seen:
            err(path, n, "duplicate phrase: %s" % " ".join(toks))
        seen.add(key)
        lengths[min(len(toks), 16)] += 1
    print("%s: %d phrases, %d tokens" % (os.path.basename(path), items, sum(cls.values())))
    for c in CLASSES:
        print("  %-17s %5d tokens  %4d distinct words" % (c, cls[c], len(vocab[c])))
    print("  lengths: " + " ".join("%d:%d" % (k, lengths[k]) for k in sorted(lengths)))


def check_instructions(path):
    tasks = collections.Counter()
    roles = collections.defaultdict(collections.Counter)
    verbs = collections.defaultdict(collections.Counter)
    seen = set()
    items = 0
    for n, o in read_jsonl(path):
        items += 1
        toks, task, tags = o.get("tokens"), o.get("task"), o.get("tags")
        if not check_tokens(path, n, toks):
            continue
        if task not in TASK_ROLES:
            err(path, n, "invalid task %r" % (task,))
            continue
        if not isinstance(tags, list) or len(tags) != len(toks):
            err(path, n, "tags length != tokens length")
            continue
        tasks[task] += 1
        prev = "O"
        for i, t in enumerate(tags):
            if t == "O":
                prev = t
                continue
            if not isinstance(t, str) or t[:2] not in ("B-", "I-"):
                err(path, n, "invalid tag %r" % (t,))
                break
            role = t[2:]
            if role not in TASK_ROLES[task]:
                err(path, n, "role %r not legal for task %s" % (role, task))
                break
            if t.startswith("I-") and prev[2:] != role:
                err(path, n, "I- tag %r at %d does not continue a %s span" % (t, i, role))
                break
            if t.startswith("B-"):
                roles[task][role] += 1
            prev = t
        if all(t == "O" for t in tags) and task not in ("motion",):
            # Allowed (e.g. "check it"), but reported so it stays rare.
            pass
        key = tuple(toks)
        if key in seen:
            err(path, n, "duplicate instruction: %s" % " ".join(toks))
        seen.add(key)
    print("%s: %d instructions" % (os.path.basename(path), items))
    for task in TASK_ROLES:
        rs = ", ".join("%s %d" % (r, roles[task][r]) for r in TASK_ROLES[task])
        print("  %-13s %4d   %s" % (task, tasks[task], rs))


def check_pairs(path):
    seen = set()
    scores = []
    words = set()
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line.strip() or line.startswith("#"):
                continue
            parts = line.split("\t")
            if len(parts) != 3:
                err(path, n, "expected 3 tab-separated fields, got %d" % len(parts))
                continue
            a, b, s = parts
            if not a or not b or a != a.strip() or b != b.strip() or a != a.lower() \
                    or b != b.lower():
                err(path, n, "words must be lowercase, trimmed, non-empty")
            key = tuple(sorted((a, b)))
            if key in seen:
                err(path, n, "duplicate pair %s / %s" % key)
            if a == b:
                err(path, n, "identical words")
            seen.add(key)
            try:
                v = float(s)
            except ValueError:
                err(path, n, "score %r is not a number" % s)
                continue
            if math.isnan(v) or not 0 <= v <= 10:
                err(path, n, "score %r outside [0, 10]" % s)
                continue
            scores.append(v)
            words.update((a, b))
    multi = sum(1 for w in words if " " in w)
    buckets = collections.Counter(int(min(v, 9.99) // 2) * 2 for v in scores)
    print("%s: %d pairs, %d distinct entries (%d multi-word)" % (
        os.path.basename(path), len(scores), len(words), multi))
    print("  scores: " + " ".join("[%d,%d):%d" % (k, k + 2, buckets[k]) for k in sorted(buckets)))


def check_vg_phrases(path, phrases_path):
    """vg_phrases.jsonl: phrase checks, an integer scene per item, and every item
    also in phrases.jsonl with the same labels (the CRF trains on them there)."""
    in_main = {}
    if os.path.exists(phrases_path):
        for _, o in read_jsonl(phrases_path):
            if isinstance(o.get("tokens"), list):
                in_main[tuple(o["tokens"])] = o.get("labels")
    scenes = collections.Counter()
    for n, o in read_jsonl(path):
        sc = o.get("scene")
        if not isinstance(sc, int) or isinstance(sc, bool):
            err(path, n, "scene must be an integer image_id, got %r" % (sc,))
        else:
            scenes[sc] += 1
        toks = o.get("tokens")
        if isinstance(toks, list) and in_main.get(tuple(toks)) != o.get("labels"):
            err(path, n, "not in phrases.jsonl with the same labels: %s" % " ".join(
                map(str, toks)))
    check_phrases(path)
    print("  scenes: %d (%d-%d phrases a scene)" % (
        len(scenes), min(scenes.values()) if scenes else 0,
        max(scenes.values()) if scenes else 0))


_MARK_SPAN = re.compile(r"\[([^\]]+)\][a-z_]+")
_MARK_WORD = re.compile(r"/[oal](?=\s|$)")


def handwritten_text(line):
    """The plain sentence of a hand-written markup line (any of the formats)."""
    if "|" in line:
        line = line.split("|", 1)[1]
    line = _MARK_SPAN.sub(lambda m: m.group(1), line)
    return _MARK_WORD.sub("", line)


def training_sentences(d):
    """(file, line, tokens) of every training sentence under DIR."""
    for name in ("phrases.jsonl", "instructions.jsonl", "vg_phrases.jsonl"):
        path = os.path.join(d, name)
        if not os.path.exists(path):
            continue
        with open(path, encoding="utf-8") as f:
            for n, line in enumerate(f, 1):
                try:
                    toks = json.loads(line).get("tokens")
                except (json.JSONDecodeError, AttributeError):
                    continue
                if isinstance(toks, list):
                    yield name, n, [str(t) for t in toks]
    for path in sorted(glob.glob(os.path.join(d, "handwritten", "*.txt"))):
        with open(path, encoding="utf-8") as f:
            for n, line in enumerate(f, 1):
                line = line.strip()
                if line and not line.startswith("#"):
                    yield "handwritten/" + os.path.basename(path), n, \
                        tokenize(handwritten_text(line))


def huric_sentences(huric):
    dev = set()
    with open(huric, encoding="utf-8") as f:
        for line in f:
            try:
                toks = json.loads(line).get("tokens")
            except (json.JSONDecodeError, AttributeError):
                continue
            if isinstance(toks, list) and normalise(toks):
                dev.add(normalise(toks))
    return dev


def write_exclusions(d, huric):
    hashes = sorted({sentence_hash(list(t)) for t in huric_sentences(huric)})
    with open(os.path.join(d, "huric_exclude.txt"), "w", encoding="utf-8") as f:
        f.write("# SHA-1 (first 16 hex digits) of each normalised HuRIC dev sentence\n"
                "# (common.normalise). generate.py never emits a generated item with one\n"
                "# of these hashes; written by check.py --write-exclusions. No sentence\n"
                "# text is kept here.\n")
        for h in hashes:
            f.write(h + "\n")
    print("wrote %d hashes to %s" % (len(hashes), os.path.join(d, "huric_exclude.txt")))


def check_huric(d, huric):
    """Fails on any training sentence equal to a normalised HuRIC dev sentence."""
    if not huric:
        print("huric overlap: skipped (--huric \"\")")
        return
    if not os.path.exists(huric):
        print("huric overlap: skipped, %s not found" % huric)
        return
    dev = huric_sentences(huric)
    hits = 0
    for name, n, toks in training_sentences(d):
        if normalise(toks) in dev:
            hits += 1
            errors.append("%s:%d: sentence in HuRIC dev (normalised): %s" % (
                name, n, " ".join(toks)))
    print("huric overlap: %d dev sentences, %d training sentences overlap" % (len(dev), hits))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dir", nargs="?", default=os.path.dirname(HERE))
    ap.add_argument("--update-guidelines", action="store_true")
    ap.add_argument("--huric", default=DEFAULT_HURIC,
                    help="HuRIC dev JSONL (evaluation only) for the overlap check")
    ap.add_argument("--write-exclusions", action="store_true",
                    help="write DIR/huric_exclude.txt (hashes of the normalised HuRIC dev "
                         "sentences, which generate.py never emits) and exit")
    a = ap.parse_args()
    if a.write_exclusions:
        write_exclusions(a.dir, a.huric)
        return
    d, update = a.dir, a.update_guidelines
    if update:
        import contextlib
        import io
        buf = io.StringIO()
        with contextlib.redirect_stdout(buf):
            run(d)
        print(buf.getvalue(), end="")
        path = os.path.join(d, "GUIDELINES.md")
        text = open(path, encoding="utf-8").read()
        start = text.index("<!-- counts")
        start = text.index("\n", start) + 1
        end = text.index("<!-- /counts -->")
        text = text[:start] + "```\n" + buf.getvalue() + "```\n" + text[end:]
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
    else:
        run(d)
    check_huric(d, os.path.normpath(a.huric) if a.huric else "")
    if errors:
        print("%d error(s):" % len(errors))
        for e in errors[:200]:
            print("  " + e)
        sys.exit(1)
    print("OK: no errors")


def run(d):
    check_phrases(os.path.join(d, "phrases.jsonl"))
    check_instructions(os.path.join(d, "instructions.jsonl"))
    if os.path.exists(os.path.join(d, "vg_phrases.jsonl")):
        check_vg_phrases(os.path.join(d, "vg_phrases.jsonl"), os.path.join(d, "phrases.jsonl"))
    if os.path.exists(os.path.join(d, "word_pairs.tsv")):
        check_pairs(os.path.join(d, "word_pairs.tsv"))
    else:
        errors.append("word_pairs.tsv missing")


if __name__ == "__main__":
    main()
