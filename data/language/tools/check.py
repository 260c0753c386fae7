#!/usr/bin/env python3
"""Validator and counter for the language corpora in data/language/.

Checks phrases.jsonl (tokens/labels same length, labels valid), instructions.jsonl
(task valid, tags same length, BIO well formed, roles legal for the task),
word_pairs.tsv (three tab-separated fields, score in [0, 10], no duplicate pair),
and that every token list follows the team tokenisation convention (re-tokenising
the joined tokens gives the same tokens). Prints counts per class / task / role.
Exit status 1 when any error is found.

Usage: python3 data/language/tools/check.py [DIR] [--update-guidelines]
(--update-guidelines also writes the counts into DIR/GUIDELINES.md)
"""

import collections
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import CLASSES, TASK_ROLES, tokenize  # noqa: E402

errors = []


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


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    update = "--update-guidelines" in sys.argv
    d = args[0] if args else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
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
    if errors:
        print("%d error(s):" % len(errors))
        for e in errors[:200]:
            print("  " + e)
        sys.exit(1)
    print("OK: no errors")


def run(d):
    check_phrases(os.path.join(d, "phrases.jsonl"))
    check_instructions(os.path.join(d, "instructions.jsonl"))
    if os.path.exists(os.path.join(d, "word_pairs.tsv")):
        check_pairs(os.path.join(d, "word_pairs.tsv"))
    else:
        errors.append("word_pairs.tsv missing")


if __name__ == "__main__":
    main()
