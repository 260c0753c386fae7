"""Reader of the hand-written corpus files (handwritten/*.txt), a compact
bracket markup that is easier to write and review than JSON.

phrases.txt, one phrase a line:
    a red/a plastic/a cup/o on the [coffee table]l
  `word/x` labels one word, `[several words]x` labels each of them, where x is
  o = object, a = attribute, l = spatial_landmark; unmarked words are other.

instructions.txt, one command a line:
    bringing | bring [me]ben [the red cup]obj [from the kitchen]src
  task, a bar, then the text with `[span]role`; roles: obj ben src goal dev
  state area (or the full role name). Unmarked words are O.

vg_phrases.txt, one real caption a line, its scene first:
    16 | man/o wearing sunglasses/a
  the Visual Genome image_id, a bar, then a phrase in the phrases.txt markup.

All: lines starting with # and blank lines are ignored. The text inside a
line is tokenised with the team tokeniser (common.tokenize). Pure functions.
"""

import re

from common import CLASSES, TASK_ROLES, tokenize

_CLS = {"o": "object", "a": "attribute", "l": "spatial_landmark"}
_ROLE = {"obj": "object", "ben": "beneficiary", "src": "source", "goal": "goal",
         "dev": "device", "state": "state", "area": "area"}
_SPAN = re.compile(r"\[([^\]]+)\]([a-z_]+)")


class MarkupError(ValueError):
    pass


def _lines(path):
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            line = line.strip()
            if line and not line.startswith("#"):
                yield n, line


def parse_phrase(line):
    tokens, labels = [], []
    pos = 0
    for m in list(_SPAN.finditer(line)) + [None]:
        chunk = line[pos:m.start()] if m else line[pos:]
        for w in chunk.split():
            if re.search(r"/[oal]$", w):
                word, cls = w[:-2], _CLS[w[-1]]
            else:
                word, cls = w, "other"
            for t in tokenize(word):
                tokens.append(t)
                labels.append(cls)
        if m:
            cls = _CLS.get(m.group(2)) or (m.group(2) if m.group(2) in CLASSES else None)
            if cls is None:
                raise MarkupError("unknown class %r" % m.group(2))
            for t in tokenize(m.group(1)):
                tokens.append(t)
                labels.append(cls)
            pos = m.end()
    if "[" in "".join(tokens) or "]" in "".join(tokens):
        raise MarkupError("unbalanced bracket")
    return {"tokens": tokens, "labels": labels}


def parse_instruction(line):
    if "|" not in line:
        raise MarkupError("missing 'task |'")
    task, text = (s.strip() for s in line.split("|", 1))
    if task not in TASK_ROLES:
        raise MarkupError("unknown task %r" % task)
    tokens, tags = [], []
    pos = 0
    for m in list(_SPAN.finditer(text)) + [None]:
        chunk = text[pos:m.start()] if m else text[pos:]
        for t in tokenize(chunk):
            tokens.append(t)
            tags.append("O")
        if m:
            role = _ROLE.get(m.group(2), m.group(2))
            if role not in TASK_ROLES[task]:
                raise MarkupError("role %r not legal for %s" % (role, task))
            for i, t in enumerate(tokenize(m.group(1))):
                tokens.append(t)
                tags.append(("B-" if i == 0 else "I-") + role)
            pos = m.end()
    if any(c in t for t in tokens for c in "[]|"):
        raise MarkupError("stray markup character")
    return {"tokens": tokens, "task": task, "tags": tags}


def _read(path, fn):
    out = []
    for n, line in _lines(path):
        try:
            out.append(fn(line))
        except MarkupError as e:
            raise MarkupError("%s:%d: %s: %s" % (path, n, e, line))
    return out


def read_phrases(path):
    return _read(path, parse_phrase)


def read_instructions(path):
    return _read(path, parse_instruction)


def parse_vg_phrase(line):
    """`<image_id> | <phrase markup>` -> phrase item plus "scene" (int)."""
    if "|" not in line:
        raise MarkupError("missing 'image_id |'")
    scene, text = (s.strip() for s in line.split("|", 1))
    if not scene.isdigit():
        raise MarkupError("image_id %r is not a number" % scene)
    item = parse_phrase(text)
    if not item["tokens"]:
        raise MarkupError("empty phrase")
    item["scene"] = int(scene)
    return item


def read_vg_phrases(path):
    return _read(path, parse_vg_phrase)
