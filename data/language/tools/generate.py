#!/usr/bin/env python3
"""Deterministic generator of the language corpora (data/language/):
phrases.jsonl (semantic classes) and instructions.jsonl (task + BIO roles).

Also vg_phrases.jsonl: the hand-labelled real Visual Genome captions
(handwritten/vg_phrases.txt), same format as phrases.jsonl plus "scene" (the
image_id). They are ALSO part of phrases.jsonl (with their "scene" field, which
the C++ reader ignores), so the semantic-class CRF trains on them.

Output = hand-written items (handwritten/*.txt, parsed by markup.py) + generated
items from the lexicons (lexicon.py) and the templates below, deduplicated and
shuffled with a fixed seed. Running it twice gives byte-identical files.

Usage: python3 data/language/tools/generate.py [--out DIR] [--seed N]
"""

import argparse
import json
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import captions  # noqa: E402
import lexicon as L  # noqa: E402
import markup  # noqa: E402
from common import sentence_hash, tokenize  # noqa: E402

SEED = 20261212
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

O, A, LM, OT = "object", "attribute", "spatial_landmark", "other"


# ----------------------------------------------------------------------------
# Small helpers
# ----------------------------------------------------------------------------

def plural(noun):
    if noun in L.PLURAL_IRREG:
        return L.PLURAL_IRREG[noun]
    words = noun.split()
    head = words[-1]
    if head in L.PLURAL_IRREG:
        p = L.PLURAL_IRREG[head]
    elif head.endswith(("s", "x", "ch", "sh")):
        p = head + "es"
    elif head.endswith("y") and head[-2:-1] not in "aeiou":
        p = head[:-1] + "ies"
    elif head.endswith("f"):
        p = head[:-1] + "ves"
    else:
        p = head + "s"
    return " ".join(words[:-1] + [p])


def is_plural(noun):
    """Plural-only and plural lexicon entries ("keys", "scissors")."""
    return noun in ("keys", "glasses", "sunglasses", "scissors", "headphones",
                    "earphones", "jeans", "trousers", "shorts", "pajamas",
                    "tissues", "grapes", "chopsticks", "pliers", "flowers",
                    "matches", "building blocks", "cotton swabs", "lights",
                    "curtains", "blinds", "shutters", "dice", "stairs")


def article(word):
    return "an" if word[0] in "aeiou" and not word.startswith(("uni", "usb", "eu")) else "a"


def all_small():
    out = []
    for kind, nouns in L.SMALL.items():
        for n in nouns:
            out.append((n, kind))
    return out


SMALL_ALL = all_small()


class Phrase:
    """Accumulates (tokens, labels)."""

    def __init__(self):
        self.tokens, self.labels = [], []

    def add(self, text, label):
        for t in tokenize(text):
            self.tokens.append(t)
            self.labels.append(label)
        return self

    def item(self):
        return {"tokens": self.tokens, "labels": self.labels}


def attr_for(rng, kind, kinds_allowed=("colour", "material", "size", "pattern",
                                        "shape", "state")):
    k = rng.choice(kinds_allowed)
    if k == "colour":
        return rng.choice(L.COLOURS if rng.random() < 0.5 else L.BASIC_COLOURS), k
    if k == "material":
        mats = L.MATERIALS.get(kind) or L.MATERIALS["kitchen"]
        return rng.choice(mats), k
    if k == "size":
        return rng.choice(L.SIZES), k
    if k == "pattern":
        return rng.choice(L.PATTERNS), k
    if k == "shape":
        return rng.choice(L.SHAPES), k
    sts = L.STATES.get(kind) or L.STATES["kitchen"]
    return rng.choice(sts), k


def attrs_for(rng, kind, n):
    """n attributes of distinct kinds in a natural English order
    (state/size, shape, pattern, colour, material)."""
    order = ["state", "size", "shape", "pattern", "colour", "material"]
    kinds = list(KIND_ATTRS.get(kind, ("colour", "material", "size", "state")))
    rng.shuffle(kinds)
    chosen = []
    for k in kinds[:n]:
        word, _ = attr_for(rng, kind, (k,))
        # "switched on" after the noun is more natural; keep before for captions.
        chosen.append((order.index(k), word))
    chosen.sort()
    return [w for _, w in chosen]


# Which attribute kinds are plausible for each kind of thing.
KIND_ATTRS = {
    "kitchen": ("colour", "material", "size", "pattern", "shape", "state"),
    "food": ("colour", "size", "state"),
    "office": ("colour", "material", "size", "state"),
    "electronics": ("colour", "material", "size", "state"),
    "textile": ("colour", "material", "size", "pattern", "shape", "state"),
    "clothing": ("colour", "material", "size", "pattern", "state"),
    "bag": ("colour", "material", "size", "pattern", "state"),
    "toiletry": ("colour", "material", "size", "state"),
    "decor": ("colour", "material", "size", "shape", "state"),
    "toy": ("colour", "material", "size", "state"),
    "tool": ("colour", "material", "size", "state"),
    "furniture": ("colour", "material", "size", "shape", "state"),
    "animate": ("size", "state", "colour"),
}


def two_colour(rng):
    a, b = rng.sample(L.BASIC_COLOURS, 2)
    return "%s and %s" % (a, b)


def det(rng, plural_form=False, first_word="x"):
    if plural_form:
        return rng.choice(["", "", "the", "some", "two", "three", "several", "many",
                           "a few"])
    r = rng.random()
    if r < 0.45:
        return article(first_word)
    if r < 0.8:
        return "the"
    if r < 0.9:
        return ""
    return rng.choice(["this", "that", "my", "one", "another", "your"])


def lm_pieces(rng, prep, room_p=0.15, det_p=0.93, ext_p=0.1):
    """Landmark NP fitting the preposition, as [(text, label)]: determiners
    `other`, every content word `spatial_landmark`; sometimes extended with
    "in the <room>" ("the table in the kitchen")."""
    cands = L.REL_CLASS.get(prep, L.NEAR)
    out = []
    if prep in L.ROOM_PREPS and (not cands or rng.random() < room_p):
        if rng.random() < det_p:
            out.append(("the", OT))
        out.append((rng.choice(L.ROOMS), LM))
        return out
    lm = rng.choice(cands or L.NEAR)
    mod = ""
    r = rng.random()
    if r < 0.08:
        mod = rng.choice(L.BASIC_COLOURS)
    elif r < 0.14:
        mod = rng.choice(L.MATERIALS["furniture"])
    elif r < 0.18:
        mod = rng.choice(["small", "big", "large", "low", "round", "old", "main",
                          "little", "new"])
    d = "the" if rng.random() < det_p else rng.choice(["a", "", "my", "that"])
    if d == "a":
        d = article(mod or lm)
    if d:
        out.append((d, OT))
    if mod:
        out.append((mod, LM))
    out.append((lm, LM))
    if rng.random() < ext_p:
        out.append((rng.choice(["in the", "in the", "of the"]), OT))
        out.append((rng.choice(L.ROOMS), LM))
    return out


def lm_text(pieces):
    return " ".join(t for t, _ in pieces)


# ----------------------------------------------------------------------------
# Phrase templates (captions, arguments, answers)
# ----------------------------------------------------------------------------

def ph_np(rng, p, n_attr=None, allow_two_colour=True, plural_form=False,
          noun_kind=None):
    noun, kind = noun_kind or rng.choice(SMALL_ALL)
    if n_attr is None:
        n_attr = rng.choice([0, 1, 1, 1, 2, 2, 3])
    attrs = attrs_for(rng, kind, n_attr)
    if allow_two_colour and rng.random() < 0.08:
        attrs = [a for a in attrs if a not in L.COLOURS] + [two_colour(rng)]
    surface_noun = plural(noun) if plural_form else noun
    first = (attrs[0] if attrs else surface_noun)
    d = det(rng, plural_form or is_plural(noun), first)
    if d:
        p.add(d, OT)
    for a in attrs:
        p.add(a, A)
    p.add(surface_noun, O)
    return noun, kind


def ph_relation(rng, p):
    rel = rng.choice(L.RELATIONS)
    p.add(rel, OT)
    for text, label in lm_pieces(rng, rel):
        p.add(text, label)


def gen_phrase(rng):
    p = Phrase()
    r = rng.random()
    if r < 0.08:  # short automatic-captioner shapes
        noun, kind = rng.choice(SMALL_ALL + [(f, "furniture") for f in L.FURNITURE[:40]])
        col = rng.choice(L.BASIC_COLOURS + ["gray", "red and white", "black and white",
                                            "blue and white"])
        size = rng.choice(["small", "large", ""])
        x = rng.random()
        if x < 0.3:
            p.add("the", OT).add(noun, O).add("are" if is_plural(noun) else "is", OT)
            p.add(rng.choice([col, size or "small"]), A)
        elif x < 0.55:
            p.add("the", OT).add(noun, O)
            prep, pos = position_pp(rng)
            p.add(prep, OT).add(pos, LM)
        elif x < 0.8:
            words = [w for w in (size, col) if w]
            p.add(article(words[0] if words else noun), OT)
            for w in words:
                p.add(w, A)
            p.add(noun, O)
            rel = rng.choice(["on the", "next to the", "near the", "on the", "in the"])
            p.add(rel, OT)
            p.add(rng.choice(L.REL_CLASS.get(rel.split()[0], L.NEAR)
                             if rel.split()[0] in ("on", "in") else L.NEAR), LM)
        else:
            p.add(noun, O).add(rng.choice(["next to the", "on the", "near the"]), OT)
            p.add(rng.choice(L.NEAR), LM)
    elif r < 0.11:  # argument span with its preposition ("to the red chair",
        # "for the keys"): the first NP is the referent, so its noun is `object`
        prep = rng.choice(["for", "for", "to", "to", "near", "next to", "in front of",
                           "behind", "towards", "close to", "to the left of", "beside",
                           "into", "on", "in"])
        p.add(prep, OT)
        if prep in ("on", "in", "into"):
            cands = L.REL_CLASS.get(prep, L.NEAR)
            noun = rng.choice(cands)
            kind = "furniture"
        elif prep == "for":
            noun, kind = rng.choice(SMALL_ALL)
        else:
            noun, kind = rng.choice(SMALL_ALL[:60] + [(f, "furniture") for f in L.NEAR])
        attrs = attrs_for(rng, kind, rng.choice([0, 0, 1, 1, 2]))
        p.add(rng.choice(["the", "the", "the", "a", "my", ""]), OT)
        for a_ in attrs:
            p.add(a_, A)
        p.add(noun, O)
        if rng.random() < 0.3:
            ph_relation(rng, p)
    elif r < 0.24:  # NP
        ph_np(rng, p)
    elif r < 0.50:  # NP + relation
        ph_np(rng, p)
        ph_relation(rng, p)
    elif r < 0.58:  # the X is ATTR (and ATTR)
        noun, kind = rng.choice(SMALL_ALL)
        pl = rng.random() < 0.2
        p.add(rng.choice(["the", "the", "this", "that", ""]) if not pl else
              rng.choice(["the", "these", "those", ""]), OT)
        p.add(plural(noun) if pl else noun, O)
        p.add("are" if pl or is_plural(noun) else "is", OT)
        if rng.random() < 0.15:
            p.add(rng.choice(["very", "quite", "really"]), OT)
        a1 = attrs_for(rng, kind, 1)[0]
        p.add(a1, A)
        if rng.random() < 0.3:
            a2 = attrs_for(rng, kind, 1)[0]
            if a2 != a1:
                # Two colours are one attribute ("red and white", GUIDELINES.md).
                both_colours = a1 in L.COLOURS and a2 in L.COLOURS
                p.add("and", A if both_colours else OT)
                p.add(a2, A)
    elif r < 0.63:  # the X is on the Y
        noun, kind = rng.choice(SMALL_ALL)
        p.add(rng.choice(["the", "a", ""]) or "the", OT)
        p.add(noun, O)
        p.add("are" if is_plural(noun) else "is", OT)
        ph_relation(rng, p)
    elif r < 0.68:  # parts
        part, wholes = rng.choice(L.PARTS)
        whole = rng.choice(wholes)
        if rng.random() < 0.3:
            p.add(rng.choice(["a", "the"]), OT)
            a = rng.choice(L.BASIC_COLOURS + ["metal", "wooden", "plastic", "broken"])
            p.add(a, A)
        else:
            p.add("the", OT)
        p.add(part, O)
        p.add("of", OT)
        p.add(rng.choice(["the", "a", "the"]), OT)
        if rng.random() < 0.25:
            p.add(rng.choice(L.BASIC_COLOURS), LM)
        p.add(whole, LM)
    elif r < 0.72:  # contents
        cont, fills = rng.choice([c for c in L.CONTENTS if c[1]])
        p.add(rng.choice(["a", "the", "a"]), OT)
        if rng.random() < 0.4:
            a = attrs_for(rng, "kitchen", 1)[0]
            p.add(a, A)
        p.add(cont, O)
        p.add(rng.choice(["of", "of", "full of", "filled with", "with"]) , OT)
        p.add(rng.choice(fills), A)
        if rng.random() < 0.3:
            ph_relation(rng, p)
    elif r < 0.78:  # counts / plurals / quantities
        if rng.random() < 0.4:
            q, nouns = rng.choice(L.QUANTITY)
            p.add(rng.choice(["a", "the"]), OT)
            p.add(q, OT)
            if rng.random() < 0.4:
                p.add(rng.choice(L.BASIC_COLOURS + ["old", "clean", "dirty", "folded"]), A)
            p.add(rng.choice(nouns), O)
        else:
            ph_np(rng, p, plural_form=True, n_attr=rng.choice([0, 1, 1, 2]))
        if rng.random() < 0.5:
            ph_relation(rng, p)
    elif r < 0.84:  # furniture / appliances described themselves
        lm = rng.choice(L.FURNITURE)
        n_attr = rng.choice([1, 1, 2])
        attrs = attrs_for(rng, "furniture", n_attr)
        d = det(rng, False, attrs[0])
        if d:
            p.add(d, OT)
        for a in attrs:
            p.add(a, A)
        p.add(lm, O)
        if rng.random() < 0.5:
            p.add(rng.choice(["in", "in", "inside"]), OT)
            p.add(rng.choice(["the", "a"]), OT)
            p.add(rng.choice(L.ROOMS), LM)
    elif r < 0.89:  # captioner mistakes
        noun, kind = rng.choice(SMALL_ALL)
        kindm = rng.random()
        attrs = attrs_for(rng, kind, rng.choice([1, 1, 2]))
        if kindm < 0.35:  # duplicated noun
            p.add(article(attrs[0]), OT)
            for a in attrs:
                p.add(a, A)
            p.add(noun, O)
            p.add(noun.split()[-1], O)
        elif kindm < 0.6:  # duplicated attribute
            p.add(article(attrs[0]), OT)
            p.add(attrs[0], A)
            p.add(attrs[0], A)
            p.add(noun, O)
        else:  # no articles at all
            for a in attrs:
                p.add(a, A)
            p.add(noun, O)
            rel = rng.choice(["on", "in", "next to", "near", "on top of", "under"])
            p.add(rel, OT)
            p.add(rng.choice(L.REL_CLASS.get(rel, L.NEAR)), LM)
    elif r < 0.93:  # relative clause / participle
        ph_np(rng, p, n_attr=rng.choice([0, 1]))
        p.add(rng.choice(["that is", "which is", "that's", "sitting", "lying",
                          "standing", "placed", "left", "kept", "resting"]), OT)
        rel = rng.choice(["on", "on", "in", "near", "next to", "under", "on top of",
                          "beside", "inside", "behind"])
        p.add(rel, OT)
        for text, label in lm_pieces(rng, rel):
            p.add(text, label)
    elif r < 0.96:  # "with" feature
        ph_np(rng, p, n_attr=rng.choice([0, 1]))
        p.add("with", OT)
        p.add(rng.choice(["a", "the", ""]) or "a", OT)
        if rng.random() < 0.6:
            p.add(rng.choice(L.BASIC_COLOURS), A)
        p.add(rng.choice(["lid", "handle", "label", "stripe", "logo", "sticker",
                          "zipper", "strap", "button", "pattern", "hood", "spout"]), A)
    else:  # rooms / scene-level
        noun, kind = rng.choice(SMALL_ALL)
        p.add(rng.choice(["a", "the"]), OT)
        p.add(noun, O)
        p.add(rng.choice(["in", "in", "inside"]), OT)
        p.add("the", OT)
        p.add(rng.choice(L.ROOMS), LM)
    return p.item()


ANSWER_ATTRS = L.BASIC_COLOURS + ["big", "small", "large", "tall", "short",
                                  "plastic", "glass", "wooden", "metal", "empty",
                                  "full", "open", "closed", "striped", "round",
                                  "ceramic", "leather", "dark", "light", "old",
                                  "new", "dirty", "clean", "bigger", "smaller",
                                  "red and white", "black and white"]
POSITIONS = ["left", "right", "middle", "center", "front", "back", "top", "bottom",
             "corner", "end"]


def position_pp(rng):
    """ "on the left", "in the middle", "at the back" ..."""
    pos = rng.choice(["left", "right", "left", "right", "middle", "center", "front",
                      "back", "top", "bottom", "corner", "end", "far left",
                      "far right", "left side", "right side"])
    prep = {"middle": ["in the"], "center": ["in the"], "front": ["in the", "at the"],
            "back": ["at the", "in the"], "top": ["on the", "at the"],
            "bottom": ["at the", "on the"], "corner": ["in the"], "end": ["at the"]
            }.get(pos, ["on the", "on the", "to the", "at the"])
    return rng.choice(prep), pos


def gen_answer(rng):
    p = Phrase()
    r = rng.random()
    lead = ""
    if rng.random() < 0.3:
        lead = rng.choice(["no ,", "no", "yes ,", "yes", "oh ,", "sorry ,", "um",
                           "i meant", "i mean", "i said", "actually ,", "no , i meant",
                           "well ,", "ok ,", "hmm", "i want", "give me", "bring me",
                           "i need", "get me", "i 'd prefer", "i would like",
                           "no , bring me", "take", "pick", "i asked for"])
    if lead:
        p.add(lead, OT)
    if r < 0.3:  # the ATTR one
        p.add(rng.choice(["the", "the", "that", ""]) or "the", OT)
        p.add(rng.choice(ANSWER_ATTRS), A)
        p.add(rng.choice(["one", "one", "one"]), OT)
    elif r < 0.45:  # the one REL LANDMARK / the one on the left
        p.add("the one", OT)
        if rng.random() < 0.5:
            prep, pos = position_pp(rng)
            p.add(prep, OT).add(pos, LM)
        else:
            ph_relation(rng, p)
    elif r < 0.6:  # the ATTR NOUN
        ph_np(rng, p, n_attr=rng.choice([1, 1, 2]))
    elif r < 0.75:  # the NOUN REL LM
        ph_np(rng, p, n_attr=rng.choice([0, 0, 1]))
        ph_relation(rng, p)
    elif r < 0.85:  # the left one / the red
        p.add("the", OT)
        if rng.random() < 0.5:
            p.add(rng.choice(POSITIONS[:4]), LM)
            p.add(rng.choice(["one", "one"]), OT)
        else:
            p.add(rng.choice(ANSWER_ATTRS), A)
    else:  # bare attribute / yes / no
        choice = rng.random()
        if choice < 0.5:
            p.add(rng.choice(ANSWER_ATTRS), A)
        else:
            p.add(rng.choice(["yes", "no", "yes please", "no thanks", "sure",
                              "either one", "any of them", "never mind", "go ahead",
                              "both", "neither", "the other one", "that one",
                              "this one", "it does n't matter", "ok", "yeah",
                              "nope", "stop", "forget it", "yes , continue"]), OT)
    if rng.random() < 0.12:
        p.add(rng.choice(["please", ", please", "thanks", "."]), OT)
    return p.item()


# ----------------------------------------------------------------------------
# Instruction templates
# ----------------------------------------------------------------------------

PARTICLES = {"up", "down", "out", "away", "on", "off", "back", "over"}
PRONOUNS = {"it", "them", "this", "that", "these", "those"}


class Instr:
    def __init__(self, task):
        self.task = task
        self.pieces = []  # (text, role or None)

    def add(self, text, role=None):
        if text:
            self.pieces.append((text, role))
        return self

    def fix_particles(self):
        """ "pick up it" -> "pick it up": a pronoun object goes between the verb
        and its particle."""
        out = list(self.pieces)
        for i in range(len(out) - 1):
            text, role = out[i]
            nxt, nrole = out[i + 1]
            words = text.split()
            if (role is None and len(words) >= 2 and words[-1] in PARTICLES
                    and nrole is not None and nxt in PRONOUNS):
                out[i] = (" ".join(words[:-1]), None)
                out.insert(i + 2, (words[-1], None))
                break
        self.pieces = out

    def item(self, rng, typo_p=0.05, drop_article_p=0.06):
        self.fix_particles()
        tokens, tags = [], []
        for text, role in self.pieces:
            toks = tokenize(text)
            for i, t in enumerate(toks):
                tokens.append(t)
                tags.append("O" if role is None else ("B-" if i == 0 else "I-") + role)
        # Spoken-style hesitation at the start or after the first word.
        if rng.random() < 0.03 and tokens:
            i = rng.choice([0, 1]) if len(tokens) > 1 else 0
            if i == 0 or tags[i] == "O":
                tokens.insert(i, rng.choice(["um", "uh", "er", "hmm", "well"]))
                tags.insert(i, "O")
        # Missing articles (a realistic mistake): drop one "the"/"a" not at a
        # span start, so the spans stay well-formed.
        if rng.random() < drop_article_p:
            idx = [i for i, t in enumerate(tokens) if t in ("the", "a")
                   and tags[i].startswith(("I-", "O"))]
            if idx:
                i = rng.choice(idx)
                del tokens[i]
                del tags[i]
        if rng.random() < typo_p:
            idx = [i for i, t in enumerate(tokens) if len(t) >= 4 and t.isalpha()]
            if idx:
                i = rng.choice(idx)
                tokens[i] = typo(rng, tokens[i])
        return {"tokens": tokens, "task": self.task, "tags": tags}


def typo(rng, w):
    op = rng.random()
    i = rng.randrange(1, len(w) - 1)
    if op < 0.3:  # swap
        return w[:i] + w[i + 1] + w[i] + w[i + 2:]
    if op < 0.55:  # drop
        return w[:i] + w[i + 1:]
    if op < 0.75:  # double
        return w[:i] + w[i] + w[i:]
    near = {"a": "s", "e": "r", "i": "o", "o": "p", "u": "y", "t": "r", "n": "m",
            "r": "t", "s": "a", "l": "k", "c": "v", "h": "j", "m": "n", "d": "f"}
    c = w[i]
    return w[:i] + near.get(c, c) + w[i + 1:]


# Set while generating the second command of "find the keys and bring them to me".
_FORCE_PRONOUN = [False]


def obj_np(rng, rel_p=0.12, allow_plural=True, allow_pronoun=False, kinds=None,
           bare_pp=True):
    """Noun phrase for a graspable object, as a text string."""
    if _FORCE_PRONOUN[0]:
        return rng.choice(["it", "it", "them"])
    if allow_pronoun and rng.random() < 0.12:
        return rng.choice(["it", "it", "it", "them", "them", "this", "that", "these",
                           "those", "this one", "that one", "everything"])
    pool = SMALL_ALL if kinds is None else [x for x in SMALL_ALL if x[1] in kinds]
    noun, kind = rng.choice(pool)
    n_attr = rng.choice([0, 0, 0, 0, 0, 1, 1, 1, 1, 2])
    attrs = attrs_for(rng, kind, n_attr)
    if rng.random() < 0.04:
        attrs = [two_colour(rng)]
    words = []
    r = rng.random()
    if allow_plural and r < 0.1:
        d = rng.choice(["two", "three", "the", "some", "all the", "2", "3", "a couple of",
                        "four", "both"])
        words = [d] + attrs + [plural(noun)]
    else:
        first = attrs[0] if attrs else noun
        d = rng.choice(["the"] * 10 + [article(first)] * 4 + ["my"] * 2 +
                       ["that", "this", "your", "our", "his", "her", "one", ""])
        if is_plural(noun) and d in ("a", "an", "one", "this", "that"):
            d = rng.choice(["the", "my", "some", "these", "those"])
        words = ([d] if d else []) + attrs + [noun]
    if rng.random() < rel_p:
        words += [rel_clause(rng, bare_pp)]
    return " ".join(words)


def rel_clause(rng, bare_pp=True):
    """Post-modifier of an object NP: relative clause, participle, "with" or
    (bare_pp) a bare locative PP."""
    r = rng.random()
    if not bare_pp and 0.35 <= r < 0.55:
        r = 0.1
    if r < 0.35:
        prep = rng.choice(["on", "in", "near", "next to", "under", "behind", "beside",
                           "on top of", "inside"])
        return "%s %s %s" % (rng.choice(["that is", "which is", "that 's", "that's",
                                         "which 's"]),
                             prep, lm_text(lm_pieces(rng, prep, room_p=0.2)))
    if r < 0.55:
        prep = rng.choice(["on", "in", "near", "next to", "beside", "on", "in", "by"])
        return "%s %s" % (prep, lm_text(lm_pieces(rng, prep, room_p=0.25)))
    if r < 0.7:
        prep = rng.choice(["on", "in", "near"])
        return "%s %s %s" % (rng.choice(["that i left", "i left", "that i put", "you saw",
                                         "we left", "that is lying", "sitting",
                                         "lying", "that you found"]),
                             prep, lm_text(lm_pieces(rng, prep, room_p=0.3)))
    if r < 0.85:
        return "with the %s %s" % (rng.choice(L.BASIC_COLOURS),
                                   rng.choice(["lid", "handle", "label", "cap", "cover",
                                               "stripes", "logo"]))
    return "that %s" % rng.choice(["belongs to john", "my mother gave me",
                                   "is broken", "is empty", "i bought yesterday",
                                   "is on the left", "is next to you",
                                   "you used this morning", "has a red lid",
                                   "i was using", "is full", "mary likes",
                                   "we bought last week", "is on the right"])


GOAL_PREPS_ROOM = ["to", "to", "to", "to", "into", "in", "towards", "inside"]
GOAL_PREPS_THING = ["to", "to", "to", "near", "next to", "in front of", "close to",
                    "towards", "beside", "behind", "to the left of",
                    "to the right of", "by", "in front of", "at", "up to",
                    "over to", "near"]
PLACE_PREPS = ["on", "on", "on", "in", "in", "into", "onto", "inside", "on top of",
               "under", "next to", "beside", "near", "behind", "in front of",
               "back on", "back in", "underneath", "by", "against", "between"]
SOURCE_PREPS = ["from", "from", "from", "from", "from", "off", "out of", "from inside",
                "from under", "from on top of", "from behind", "from the top of"]
AREA_PREPS = ["in", "in", "in", "in", "inside", "around", "on", "under", "near",
              "behind", "all over", "throughout", "in front of", "next to"]


def goal_phrase(rng, prep_override=None, room_p=0.45):
    if prep_override:
        prep = prep_override
        room = prep in L.ROOM_PREPS and rng.random() < room_p
    else:
        room = rng.random() < room_p
        prep = rng.choice(GOAL_PREPS_ROOM if room else GOAL_PREPS_THING)
    if room:
        d = "the " if rng.random() < 0.93 else ""
        return "%s %s%s" % (prep, d, rng.choice(L.ROOMS))
    return "%s %s" % (prep, lm_text(lm_pieces(rng, prep if prep in L.REL_CLASS else "near",
                                              room_p=0)))


def place_phrase(rng):
    prep = rng.choice(PLACE_PREPS)
    if prep == "between":
        a = lm_text(lm_pieces(rng, "near", ext_p=0))
        b = lm_text(lm_pieces(rng, "near", ext_p=0))
        return "between %s and %s" % (a, b)
    return "%s %s" % (prep, lm_text(lm_pieces(rng, prep, room_p=0.1)))


def source_phrase(rng):
    prep = rng.choice(SOURCE_PREPS)
    inner = {"from": "near", "off": "on", "from on top of": "on", "from behind": "near",
             "from the top of": "on"}.get(prep, prep)
    room_p = 0.35 if prep in ("from", "out of") else 0
    if prep == "from" and rng.random() < 0.5:
        inner = "on"
    pieces = lm_pieces(rng, inner, room_p=room_p)
    if prep == "from" and room_p and rng.random() < 0.35:
        pieces = [("the", OT), (rng.choice(L.ROOMS), LM)]
    return "%s %s" % (prep, lm_text(pieces))


def area_phrase(rng):
    prep = rng.choice(AREA_PREPS)
    room_p = 0.75 if prep in ("in", "inside", "throughout", "all over", "around") else 0
    if prep in ("throughout", "all over", "around") :
        return "%s the %s" % (prep, rng.choice(L.ROOMS)) if rng.random() < 0.8 else \
            "%s %s" % (prep, lm_text(lm_pieces(rng, "near", room_p=0)))
    return "%s %s" % (prep, lm_text(lm_pieces(rng, prep, room_p=room_p)))


def loc_np(rng, rooms=0.35, det_p=0.93):
    """A bare landmark/room NP (reach/approach/enter ...)."""
    if rng.random() < rooms:
        d = "the " if rng.random() < det_p else ""
        return d + rng.choice(L.ROOMS), "room"
    return lm_text(lm_pieces(rng, "near", room_p=0)), "thing"


POLITE_PRE = [""] * 28 + ["please", "please", "could you", "could you please",
              "can you", "can you please", "would you", "would you please",
              "robot ,", "hey robot ,", "i want you to", "i need you to",
              "i would like you to", "i 'd like you to", "now", "ok ,", "okay",
              "hey ,", "robot", "will you", "could you maybe", "you should",
              "quickly", "first", "try to", "please , robot ,", "i 'd like you to please"]
POLITE_POST = [""] * 40 + ["please", "please", ", please", "now", "right now",
               "quickly", ", thanks", ", thank you", "thanks", "when you can",
               "as soon as possible", ".", "!", "please .", "for a moment",
               "if you can", "immediately"]


# Set while generating the second half of a compound command, whose verb must
# stay in the base form ("go and bring ...", never "go and bringing ...").
_NO_GERUND = [False]


def polite(rng, ins, body_fn, gerund=None):
    """Wraps body_fn(ins, verb_form) with politeness. gerund: True when the
    verb must be in -ing form (would you mind ...)."""
    pre = rng.choice(POLITE_PRE)
    if gerund is not None and not _NO_GERUND[0] and rng.random() < 0.06:
        pre = rng.choice(["would you mind", "do you mind"])
        ins.add(pre)
        body_fn(ins, True)
    else:
        ins.add(pre)
        body_fn(ins, False)
    post = rng.choice(POLITE_POST)
    ins.add(post)


def ing(verb):
    special = {"put": "putting", "get": "getting", "set": "setting", "drop": "dropping",
               "grab": "grabbing", "shut": "shutting", "run": "running",
               "come": "coming", "leave": "leaving", "move": "moving",
               "place": "placing", "give": "giving", "take": "taking",
               "locate": "locating", "approach": "approaching", "navigate": "navigating",
               "make": "making", "store": "storing", "close": "closing",
               "see": "seeing", "have": "having", "continue": "continuing",
               "position": "positioning", "return": "returning", "pass": "passing"}
    first, _, rest = verb.partition(" ")
    f = special.get(first, first + "ing")
    return (f + " " + rest).strip()


def beneficiary(rng):
    return rng.choice(L.PEOPLE)


# --- bringing ---------------------------------------------------------------

BRING_V_BEN = ["bring", "bring", "bring", "get", "get", "fetch", "hand", "give",
               "pass", "grab", "take"]  # "take me X"? rare; kept via take-to below
BRING_V = ["bring", "bring", "bring", "carry", "fetch", "get", "deliver",
           "move", "bring back", "carry back"]
# "take X to Y": a destination makes take/carry/move a bringing.
TAKE_TO_V = ["take", "take", "take", "carry", "carry", "move", "bring back", "take back",
             "bring", "carry back", "move back", "transport", "bring over", "take over"]


def gen_bringing(rng):
    ins = Instr("bringing")
    r = rng.random()

    def body(ins, g):
        V = (lambda v: ing(v) if g else v)
        if r < 0.2:  # bring me X [from S]
            v = rng.choice(BRING_V_BEN[:-1])
            ins.add(V(v))
            ins.add(beneficiary(rng) if rng.random() < 0.35 else "me", "beneficiary")
            ins.add(obj_np(rng), "object")
            if rng.random() < 0.3:
                ins.add(source_phrase(rng), "source")
        elif r < 0.3:  # bring X to PERSON / for PERSON
            v = rng.choice(["bring", "give", "take", "hand", "pass", "carry", "deliver",
                            "bring", "get", "fetch"])
            ins.add(V(v))
            ins.add(obj_np(rng, allow_pronoun=True), "object")
            if rng.random() < 0.2:
                ins.add(source_phrase(rng), "source")
            prep = "to" if v in ("give", "hand", "pass", "deliver", "take") else rng.choice(["to", "for"])
            if rng.random() < 0.12 and ins.pieces[-1][1] == "object":
                # "bring to me the cup" (non-native order)
                obj = ins.pieces.pop()
                ins.add(prep + " " + beneficiary(rng), "beneficiary")
                ins.pieces.append(obj)
            else:
                ins.add(prep + " " + beneficiary(rng), "beneficiary")
        elif r < 0.6:  # take / carry / move X to GOAL
            v = rng.choice(TAKE_TO_V)
            ins.add(V(v))
            ins.add(obj_np(rng, rel_p=0.06, allow_pronoun=True) if rng.random() < 0.78
                    else rng.choice(["it", "them", "this", "these"]), "object")
            if rng.random() < 0.15:
                ins.add(source_phrase(rng), "source")
            x = rng.random()
            # With "take", only a directional preposition makes a destination
            # ("take the cup in the sink" reads as taking the cup that is there).
            directional = ["to", "to", "to", "into", "over to", "back to", "onto"]
            if x < 0.5 or (v.startswith("take") and x < 0.85):
                ins.add(goal_phrase(rng, prep_override=rng.choice(
                    directional if v.startswith("take") else directional + ["in", "inside"]),
                    room_p=0.55), "goal")
            elif x < 0.85:
                ins.add(place_phrase(rng), "goal")
            else:
                ins.add(rng.choice(["upstairs", "downstairs", "outside", "here", "there",
                                    "over there", "in here"]), "goal")
        elif r < 0.8:  # bring X (to|on|in) GOAL
            v = rng.choice(BRING_V)
            ins.add(V(v))
            ins.add(obj_np(rng, rel_p=0.08, allow_pronoun=True), "object")
            if rng.random() < 0.2:
                ins.add(source_phrase(rng), "source")
            if rng.random() < 0.5:
                ins.add(goal_phrase(rng), "goal")
            else:
                ins.add(place_phrase(rng), "goal")
        elif r < 0.9:  # bring X from S [to G]
            v = rng.choice(BRING_V + ["get"])
            ins.add(V(v))
            if rng.random() < 0.3:
                ins.add("me", "beneficiary")
            ins.add(obj_np(rng, rel_p=0.05), "object")
            ins.add(source_phrase(rng), "source")
            if rng.random() < 0.4:
                ins.add(goal_phrase(rng), "goal")
        else:  # bring X / fetch the X for me
            v = rng.choice(["bring", "fetch", "get", "deliver", "bring over"])
            ins.add(V(v))
            ins.add(obj_np(rng, rel_p=0.2, bare_pp=False), "object")
            if rng.random() < 0.5:
                ins.add("for me", "beneficiary")
            elif rng.random() < 0.5:
                ins.add("here", "goal")

    if rng.random() < 0.08:  # indirect: i need / i want
        ins.add(rng.choice(["i need", "i want", "i would like", "i 'd like",
                            "can i have", "could i have", "i 'd love", "i wish i had"]))
        ins.add(obj_np(rng), "object")
        if rng.random() < 0.3:
            ins.add(source_phrase(rng), "source")
        ins.add(rng.choice(["", "", "please", ", please", "now"]))
        return ins
    if rng.random() < 0.1:  # can you get me ...
        ins.add(rng.choice(["can you get", "could you get", "can you bring", "could you bring",
                            "would you bring", "can you fetch", "can you pass",
                            "could you hand"]))
        ins.add("me", "beneficiary")
        ins.add(obj_np(rng), "object")
        ins.add(rng.choice(["", "?", "please ?", ", please", "from the kitchen ?"]))
        return ins
    polite(rng, ins, body, gerund=True)
    return ins


# --- taking -----------------------------------------------------------------

TAKE_V = ["take", "take", "grab", "grab", "grasp", "pick up", "pick up", "pick up",
          "collect", "lift", "hold", "seize", "take hold of", "catch",
          "retrieve", "take out"]


def gen_taking(rng):
    ins = Instr("taking")
    r = rng.random()

    def body(ins, g):
        V = (lambda v: ing(v) if g else v)
        if r < 0.12:  # pick X up
            ins.add(V(rng.choice(["pick", "take", "lift"])))
            ins.add(obj_np(rng, rel_p=0.05, allow_pronoun=True), "object")
            ins.add("up")
            if rng.random() < 0.4:
                ins.add(source_phrase(rng), "source")
            return
        v = rng.choice(TAKE_V)
        ins.add(V(v))
        ins.add(obj_np(rng, rel_p=0.15, allow_pronoun=True), "object")
        if r < 0.55:
            ins.add(source_phrase(rng), "source")
        elif r < 0.62:
            ins.add("from " + rng.choice(["there", "here", "the top shelf",
                                          "the floor", "my bag", "the fridge"]), "source")

    if rng.random() < 0.1:
        # source before object: "from the table , take the cup"
        ins.add(source_phrase(rng), "source")
        ins.add(rng.choice([",", "", "please"]))
        ins.add(rng.choice(["take", "grab", "pick up"]))
        ins.add(obj_np(rng), "object")
        return ins
    polite(rng, ins, body, gerund=True)
    return ins


# --- placing ----------------------------------------------------------------

PLACE_V = ["put", "put", "put", "place", "place", "leave", "drop", "set", "put down",
           "lay", "set down", "position", "store", "stack", "hang", "throw",
           "return", "keep", "stick", "lay down", "rest", "arrange"]


def gen_placing(rng):
    ins = Instr("placing")
    r = rng.random()

    def body(ins, g):
        V = (lambda v: ing(v) if g else v)
        v = rng.choice(PLACE_V)
        if r < 0.1 and " " not in v:  # put X down on the table
            ins.add(V(v))
            ins.add(obj_np(rng, allow_pronoun=True, bare_pp=False), "object")
            ins.add(rng.choice(["down", "back", "away"]))
            ins.add(place_phrase(rng), "goal")
            return
        ins.add(V(v))
        ins.add(obj_np(rng, rel_p=0.1, allow_pronoun=True, bare_pp=False), "object")
        if rng.random() < 0.93:
            if v == "throw":
                ins.add(rng.choice(["in the trash", "into the bin", "in the trash can",
                                    "into the recycling bin", "in the garbage"]), "goal")
            elif rng.random() < 0.2:
                ins.add(goal_phrase(rng, prep_override=rng.choice(["in", "into", "inside"])), "goal")
            else:
                ins.add(place_phrase(rng), "goal")
        elif rng.random() < 0.5:  # deictic destination
            ins.add(rng.choice(["there", "here", "over there", "in there"]), "goal")
        else:  # particle only
            ins.add(rng.choice(["back", "away", "down"]))

    if rng.random() < 0.06:
        ins.add(rng.choice(["on the table", "in the box", "on the shelf", "in the sink",
                            "on the bed", "in the drawer"]), "goal")
        ins.add(rng.choice([",", "please", ""]))
        ins.add(rng.choice(["put", "place", "leave"]))
        ins.add(obj_np(rng), "object")
        return ins
    polite(rng, ins, body, gerund=True)
    return ins


# --- searching --------------------------------------------------------------

SEARCH_V = ["find", "find", "find", "locate", "look for", "look for", "search for",
            "search for", "look around for", "try to find", "spot", "look for",
            "hunt for", "seek", "check for", "track down", "detect", "identify",
            "see if you can find", "search", "find out where", "look everywhere for"]


def gen_searching(rng):
    ins = Instr("searching")

    def body(ins, g):
        V = (lambda v: ing(v) if g else v)
        v = rng.choice(SEARCH_V)
        # A preposition of the verb ("for") is part of the sought-entity span,
        # as in FrameNet/HuRIC: "look [for the keys]object".
        if v == "search" and rng.random() < 0.7:  # search the kitchen for X
            ins.add(V("search"))
            ins.add(loc_np(rng, rooms=0.7)[0], "area")
            ins.add("for " + obj_np(rng, rel_p=0.05), "object")
            return
        if v == "find out where":
            ins.add(V("find out where"))
            n = obj_np(rng, rel_p=0.0, allow_plural=False)
            ins.add(n, "object")
            ins.add("is")
            return
        words = v.split()
        if words[-1] == "for":
            ins.add(V(" ".join(words[:-1])))
            ins.add("for " + obj_np(rng, rel_p=0.1, bare_pp=False), "object")
        else:
            if v == "search":
                v = "search for"
                ins.add(V("search"))
                ins.add("for " + obj_np(rng, rel_p=0.1, bare_pp=False), "object")
            else:
                ins.add(V(v))
                ins.add(obj_np(rng, rel_p=0.1, bare_pp=False), "object")
        if rng.random() < 0.5:
            ins.add(area_phrase(rng), "area")

    r = rng.random()
    if r < 0.08:
        lead = rng.choice(["where is", "where 's", "do you see", "can you see",
                           "have you seen", "tell me where", "show me where"])
        ins.add(lead)
        ins.add(obj_np(rng, allow_plural=False, rel_p=0), "object")
        if lead in ("tell me where", "show me where"):
            ins.add("is")
        elif rng.random() < 0.3:
            ins.add(area_phrase(rng), "area")
        ins.add(rng.choice(["?", "", "?"]))
        return ins
    if r < 0.14:
        ins.add(area_phrase(rng), "area")
        ins.add(rng.choice([",", "", "please"]))
        ins.add(rng.choice(["find", "look for", "search for", "locate"]).split()[0])
        v_last = ins.pieces[-1][0]
        obj = obj_np(rng)
        if v_last in ("look", "search"):
            ins.add("for " + obj, "object")
        else:
            ins.add(obj, "object")
        return ins
    polite(rng, ins, body, gerund=True)
    return ins


# --- motion -----------------------------------------------------------------

MOTION_V = ["go", "go", "go", "go", "move", "move", "walk", "navigate", "head",
            "come", "run", "drive", "proceed", "return", "go back", "come back",
            "get", "travel", "hurry", "roll", "get over", "make your way",
            "go straight", "move forward", "go ahead", "walk over"]
MOTION_V_DIRECT = ["reach", "approach", "enter", "visit", "go in", "get into",
                   "reach", "approach"]


def gen_motion(rng):
    ins = Instr("motion")
    r = rng.random()

    def body(ins, g):
        V = (lambda v: ing(v) if g else v)
        if r >= 0.93:  # no goal: "go forward", "turn around"
            ins.add(V(rng.choice(["go", "move", "walk", "turn", "step", "come", "drive",
                                  "back up", "go", "move"])))
            ins.add(rng.choice(["forward", "back", "backwards", "around", "left", "right",
                                "a bit", "a little", "straight ahead", "away", "ahead",
                                "two meters forward", "a little to the left",
                                "one step back", "closer", "slowly"]))
            return
        if r < 0.18:  # reach the table / approach the sofa / enter the kitchen
            v = rng.choice(MOTION_V_DIRECT)
            ins.add(V(v))
            ins.add(loc_np(rng, rooms=0.5 if v not in ("enter", "visit") else 1.0)[0], "goal")
            return
        if r < 0.24:  # come here / come to me
            ins.add(V(rng.choice(["come", "come", "come back", "get over", "move", "go"])))
            ins.add(rng.choice(["here", "to me", "over here", "there", "closer to me",
                                "near me", "over there", "back here", "to my side",
                                "next to me", "in front of me", "to the door", "back to me",
                                "behind me", "upstairs", "downstairs"]), "goal")
            return
        v = rng.choice(MOTION_V)
        ins.add(V(v))
        if v == "get":
            ins.add(goal_phrase(rng, prep_override="to"), "goal")
        elif v in ("head", "make your way"):
            ins.add(goal_phrase(rng, prep_override=rng.choice(["to", "towards", "into"])), "goal")
        else:
            ins.add(goal_phrase(rng), "goal")
        if rng.random() < 0.08:
            ins.add(rng.choice(["slowly", "carefully", "fast", "quickly", "now"]))

    polite(rng, ins, body, gerund=True)
    return ins


# --- change_state -----------------------------------------------------------

def device_np(rng):
    d = rng.choice(L.DEVICES)
    det_ = rng.choice(["the"] * 8 + ["my", "that", "this", ""])
    mod = ""
    if rng.random() < 0.12:
        mod = rng.choice(["kitchen", "bedroom", "bathroom", "big", "small", "old", "new",
                          "left", "right", "main", "white", "black"]) + " "
    return (det_ + " " + mod + d).strip()


def gen_change_state(rng):
    ins = Instr("change_state")
    r = rng.random()

    def body(ins, g):
        V = (lambda v: ing(v) if g else v)
        if r < 0.45:  # turn on the tv
            v = rng.choice(["turn", "switch", "turn", "switch", "power", "flip", "put"])
            st = rng.choice(["on", "off", "on", "off"] if v != "put" else ["on"])
            ins.add(V(v))
            ins.add(st, "state")
            ins.add(device_np(rng), "device")
        elif r < 0.7:  # turn the tv on
            v = rng.choice(["turn", "switch", "turn", "switch", "power", "shut"])
            st = rng.choice(["on", "off"] if v not in ("shut",) else ["off", "down"])
            ins.add(V(v))
            ins.add(device_np(rng), "device")
            ins.add(st, "state")
        elif r < 0.8:  # turn up / down
            v = rng.choice(["turn", "turn"])
            st = rng.choice(["up", "down"])
            dev = rng.choice(["the volume", "the music", "the heating", "the radio",
                              "the tv", "the lights", "the thermostat", "the heater",
                              "the sound", "the air conditioning", "the fan"])
            ins.add(V(v))
            if rng.random() < 0.5:
                ins.add(st, "state")
                ins.add(dev, "device")
            else:
                ins.add(dev, "device")
                ins.add(st, "state")
        else:  # open / close / start / stop X: no separate state word
            v = rng.choice(["open", "close", "shut", "open", "close", "start", "stop",
                            "activate", "deactivate", "unlock", "lock", "dim",
                            "brighten", "mute", "unmute", "unplug", "plug in"])
            ins.add(V(v))
            if v in ("open", "close", "shut", "unlock", "lock"):
                n = rng.choice(L.OPENABLE)
                ins.add(rng.choice(["the", "the", "the", "that", "my", ""]) + " " + n
                        if rng.random() < 0.95 else n, "device")
            else:
                ins.add(device_np(rng), "device")

    polite(rng, ins, body, gerund=True)
    return ins


# --- check_state ------------------------------------------------------------

CHECK_STATES = ["open", "closed", "on", "off", "switched on", "switched off",
                "turned on", "turned off", "locked", "unlocked", "empty", "full",
                "clean", "dirty", "running", "plugged in", "shut", "working", "ready",
                "charged", "broken", "still on", "open or closed", "on or off",
                "boiling", "done", "tidy", "ajar", "wide open", "unplugged", "dry",
                "wet", "hot", "cold"]


OPEN_STATES = ["open", "closed", "locked", "unlocked", "ajar", "shut", "wide open",
               "open or closed", "still open", "closed properly"]
DEVICE_STATES = ["on", "off", "switched on", "switched off", "turned on", "turned off",
                 "working", "running", "plugged in", "unplugged", "still on",
                 "on or off", "broken", "ready", "hot", "charged"]
THING_STATES = ["empty", "full", "clean", "dirty", "broken", "charged", "dry", "wet",
                "hot", "cold", "ready", "tidy", "folded", "there", "open", "closed"]


def check_obj_state(rng):
    r = rng.random()
    if r < 0.35:
        n, sts = rng.choice(L.OPENABLE), OPEN_STATES
    elif r < 0.7:
        n, sts = rng.choice(L.DEVICES), DEVICE_STATES
    else:
        n, sts = rng.choice([x[0] for x in SMALL_ALL]), THING_STATES
    o = (rng.choice(["the"] * 8 + ["my", "that", "your", ""]) + " " + n).strip()
    return o, rng.choice(sts)


def check_obj(rng):
    return check_obj_state(rng)[0]


def gen_check_state(rng):
    ins = Instr("check_state")
    r = rng.random()

    def body(ins, g):
        V = (lambda v: ing(v) if g else v)
        if r < 0.64:
            v = rng.choice(["check", "check", "check", "see", "make sure", "verify",
                            "tell me", "find out", "control", "look", "ensure",
                            "check and tell me", "confirm", "figure out", "double check"])
            ins.add(V(v))
            conj = {"make sure": ["", "that"], "verify": ["that", "if", "whether"],
                    "ensure": ["that", ""], "confirm": ["that", "whether"],
                    "look": ["if", "whether"]}.get(v, ["if", "whether", "if"])
            ins.add(rng.choice(conj))
            o, st = check_obj_state(rng)
            ins.add(o, "object")
            plural_o = o.endswith(("lights", "curtains", "blinds", "shutters", "windows",
                                   "doors")) or o.endswith("s") and not o.endswith("ss")
            ins.add(rng.choice(["are", "are still"] if plural_o else
                               ["is", "is", "is still", "has been", "is already", "'s"]))
            if rng.random() < 0.12:
                ins.add("not")
            ins.add(st, "state")
            if rng.random() < 0.1:
                ins.add(rng.choice(["or not", "yet", "already"]))
        elif r < 0.9:  # check the X
            v = rng.choice(["check", "inspect", "check on", "examine", "look at",
                            "have a look at", "take a look at", "control", "monitor",
                            "verify", "check out", "look over",
                            "make sure to check"])
            ins.add(V(v))
            ins.add(check_obj(rng), "object")
            if rng.random() < 0.2:
                ins.add(rng.choice(["in the kitchen", "in the bedroom", "for me"]))
        else:  # check the X [room]
            v = rng.choice(["check", "inspect", "examine"])
            ins.add(V(v))
            ins.add(check_obj(rng), "object")

    if rng.random() < 0.07:  # is the X STATE ?
        ins.add(rng.choice(["is", "robot , is", "hey , is"]))
        o, st = check_obj_state(rng)
        ins.add(o, "object")
        ins.add(rng.choice(["", "", "still"]) if not st.startswith("still") else "")
        ins.add(st, "state")
        ins.add("?")
        return ins
    polite(rng, ins, body, gerund=True)
    return ins


# --- compound commands ------------------------------------------------------

def gen_compound(rng):
    """Two commands joined by "and" / "then": the task and the tags are those of
    the FIRST frame; every token of the second command is O."""
    first = rng.choice([gen_motion, gen_motion, gen_taking, gen_searching, gen_bringing,
                        gen_placing, gen_change_state, gen_check_state])
    second = rng.choice([gen_bringing, gen_taking, gen_placing, gen_change_state,
                         gen_searching, gen_motion, gen_check_state])
    a = first(rng)
    _NO_GERUND[0] = True
    _FORCE_PRONOUN[0] = a.task in ("taking", "searching", "bringing") and rng.random() < 0.6
    b = second(rng)
    _NO_GERUND[0] = False
    _FORCE_PRONOUN[0] = False
    # Strip politeness suffix pieces from a and prefix pieces of b roughly by
    # regenerating without them is complex; instead keep a's pieces and append
    # b's pieces as O.
    joined = Instr(a.task)
    joined.pieces = [p for p in a.pieces if p[0] not in POLITE_POST]
    joined.add(rng.choice(["and", "and", "and", "and then", ", then", "then", ", and",
                           "and after that", ". then", "and also", ",", ", and then"]))
    b.fix_particles()
    for i, (text, _role) in enumerate(b.pieces):
        if i == 0 and text in POLITE_PRE:
            continue
        joined.add(text, None)
    if rng.random() < 0.15:  # a third command: "go to X , take Y and bring it to me"
        _NO_GERUND[0] = True
        _FORCE_PRONOUN[0] = True
        c = rng.choice([gen_bringing, gen_placing])(rng)
        _NO_GERUND[0] = False
        _FORCE_PRONOUN[0] = False
        joined.add(rng.choice(["and", "and then", ", then"]))
        c.fix_particles()
        for i, (text, _role) in enumerate(c.pieces):
            if i == 0 and text in POLITE_PRE:
                continue
            joined.add(text, None)
    return joined


def gen_go_and(rng):
    """ "go and X" / "go to the kitchen and X": Motion is the first frame."""
    ins = Instr("motion")
    ins.add(rng.choice(["", "", "please", "could you", "robot ,", "can you"]))
    ins.add(rng.choice(["go", "go", "come", "move", "walk", "run"]))
    if rng.random() < 0.55:
        ins.add(goal_phrase(rng), "goal")
    ins.add(rng.choice(["and", "and", "and then", ", then"]))
    _NO_GERUND[0] = True
    b = rng.choice([gen_bringing, gen_taking, gen_searching, gen_placing,
                    gen_change_state, gen_check_state])(rng)
    _NO_GERUND[0] = False
    b.fix_particles()
    for i, (text, _role) in enumerate(b.pieces):
        if i == 0 and text in POLITE_PRE + ["would you mind", "do you mind"]:
            continue
        ins.add(text, None)
    return ins


# ----------------------------------------------------------------------------

def read_exclusions():
    """Hashes of normalised HuRIC dev sentences (huric_exclude.txt): a generated
    item with one of them is never emitted (HuRIC is evaluation-only)."""
    path = os.path.join(ROOT, "huric_exclude.txt")
    if not os.path.exists(path):
        return frozenset()
    with open(path, encoding="utf-8") as f:
        return frozenset(l.strip() for l in f if l.strip() and not l.startswith("#"))


def dedupe(items, key):
    seen, out = set(), []
    for it in items:
        k = key(it)
        if k in seen:
            continue
        seen.add(k)
        out.append(it)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=ROOT)
    ap.add_argument("--phrases", type=int, default=950, help="generated phrases")
    ap.add_argument("--captions", type=int, default=2000,
                    help="generated dense-caption style phrases (captions.py)")
    ap.add_argument("--instructions", type=int, default=880,
                    help="generated instructions")
    ap.add_argument("--seed", type=int, default=SEED,
                    help="seed of the generated items (default %d, the committed files); "
                    "other seeds measure the spread due to the template draw" % SEED)
    args = ap.parse_args()
    seed = args.seed
    rng = random.Random(seed)

    hand_ph = markup.read_phrases(os.path.join(ROOT, "handwritten", "phrases.txt"))
    vg_ph = markup.read_vg_phrases(os.path.join(ROOT, "handwritten", "vg_phrases.txt"))
    hand_in = markup.read_instructions(os.path.join(ROOT, "handwritten", "instructions.txt"))

    excluded = read_exclusions()
    gen_ph = []
    while len(gen_ph) < args.phrases:
        item = gen_answer(rng) if rng.random() < 0.16 else gen_phrase(rng)
        if len(item["tokens"]) > 15:  # phrases are 1-15 tokens
            continue
        if sentence_hash(item["tokens"]) in excluded:
            continue
        gen_ph.append(item)
        gen_ph = dedupe(gen_ph, lambda x: tuple(x["tokens"]))
    vg_ph = dedupe(vg_ph, lambda x: tuple(x["tokens"]))
    vg_out = [{"tokens": x["tokens"], "labels": x["labels"], "scene": x["scene"]}
              for x in vg_ph]  # file order = scene order of vg_phrases.txt
    phrases = dedupe(hand_ph + vg_out + gen_ph, lambda x: tuple(x["tokens"]))

    mix = [(gen_bringing, 0.19), (gen_motion, 0.13), (gen_searching, 0.12),
           (gen_taking, 0.11), (gen_placing, 0.11), (gen_change_state, 0.09),
           (gen_check_state, 0.10), (gen_compound, 0.10), (gen_go_and, 0.05)]
    gen_in = []
    while len(gen_in) < args.instructions:
        x = rng.random()
        acc = 0
        for fn, w in mix:
            acc += w
            if x < acc:
                break
        item = fn(rng).item(rng)
        if sentence_hash(item["tokens"]) in excluded:
            continue
        gen_in.append(item)
        gen_in = dedupe(gen_in, lambda x: tuple(x["tokens"]))
    instructions = dedupe(hand_in + gen_in, lambda x: tuple(x["tokens"]))

    rng2 = random.Random(seed + 1)
    rng2.shuffle(phrases)
    rng2.shuffle(instructions)

    # Caption-style phrases (people, animals, streets, nature) with their own
    # generator, so that adding them leaves instructions.jsonl unchanged.
    rng3 = random.Random(seed + 3)
    cap_gen = captions.Gen(rng3, tokenize)
    seen = set(tuple(x["tokens"]) for x in phrases)
    gen_cap = []
    while len(gen_cap) < args.captions:
        item = cap_gen.generate()
        key = tuple(item["tokens"])
        if len(item["tokens"]) > 15 or key in seen:
            continue
        if sentence_hash(item["tokens"]) in excluded:
            continue
        seen.add(key)
        gen_cap.append(item)
    phrases = phrases + gen_cap
    rng3.shuffle(phrases)
    for name, items in (("phrases.jsonl", phrases), ("instructions.jsonl", instructions),
                        ("vg_phrases.jsonl", vg_out)):
        with open(os.path.join(args.out, name), "w", encoding="utf-8") as f:
            for it in items:
                f.write(json.dumps(it, ensure_ascii=False) + "\n")
    print("phrases: %d (%d hand-written, %d real vg captions, %d caption-style)  "
          "instructions: %d (%d hand-written)  vg_phrases: %d" % (
              len(phrases), len(hand_ph), sum(1 for x in phrases if "scene" in x),
              len(gen_cap), len(instructions), len(hand_in), len(vg_out)))


if __name__ == "__main__":
    main()
