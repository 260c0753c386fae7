"""Shared helpers for the language corpora tools: the team tokeniser and the
label/role inventories. Pure functions, no state; safe to import anywhere."""

import hashlib
import re

CLASSES = ("object", "attribute", "spatial_landmark", "other")

TASK_ROLES = {
    "bringing": ("object", "beneficiary", "source", "goal"),
    "change_state": ("device", "state"),
    "check_state": ("object", "state"),
    "motion": ("goal",),
    "placing": ("object", "goal"),
    "searching": ("object", "area"),
    "taking": ("object", "source"),
}

_PUNCT = ",.!?;:"
_SPECIAL = {"can't": ["ca", "n't"], "won't": ["wo", "n't"]}


def tokenize(text):
    """Team convention: lowercase; whitespace split; , . ! ? ; : separate tokens;
    PTB contractions (don't -> do n't, i'm -> i 'm); hyphenated words and numbers
    stay one token."""
    text = text.lower().replace("\u2019", "'")
    out = []
    for raw in text.split():
        # Peel leading/trailing punctuation marks into their own tokens.
        lead, trail = [], []
        while raw and raw[0] in _PUNCT:
            lead.append(raw[0])
            raw = raw[1:]
        while raw and raw[-1] in _PUNCT:
            # keep decimal numbers like 2.5 intact (only trailing marks peeled)
            trail.insert(0, raw[-1])
            raw = raw[:-1]
        out.extend(lead)
        if raw:
            out.extend(_split_contraction(raw))
        out.extend(trail)
    return out


MAX_CAPTION_TOKENS = 20


def caption_tokens(caption):
    """Tokens of a real (Visual Genome) caption usable in vg_phrases.txt, or None:
    no markup characters `[ ] | / #`, not empty, at most MAX_CAPTION_TOKENS."""
    if any(ch in caption for ch in "[]|/#"):
        return None
    toks = tuple(tokenize(caption))
    return toks if toks and len(toks) <= MAX_CAPTION_TOKENS else None


def _split_contraction(word):
    if word in _SPECIAL:
        return list(_SPECIAL[word])
    if word.endswith("n't") and len(word) > 3:
        return [word[:-3], "n't"]
    for suf in ("'m", "'s", "'re", "'ve", "'ll", "'d"):
        if word.endswith(suf) and len(word) > len(suf):
            return [word[: -len(suf)], suf]
    return [word]


# Vocatives and politeness words dropped before comparing with HuRIC (longest
# first; multi-word entries only as a whole).
POLITE = [("would", "you", "mind"), ("could", "you", "please"), ("can", "you", "please"),
          ("can", "you"), ("could", "you"), ("would", "you"), ("will", "you"),
          ("thank", "you"), ("robot",), ("please",), ("kindly",), ("hey",), ("ok",),
          ("okay",), ("thanks",), ("pls",), ("plz",)]
_PUNCT_TOKEN = re.compile(r"^[^\w]+$")


def normalise(tokens):
    """Lowercase, punctuation dropped, vocatives/politeness words removed."""
    toks = []
    for t in tokens:
        t = t.lower()
        if _PUNCT_TOKEN.match(t):
            continue
        t = t.strip(",.!?;:\"")
        if t:
            toks.append(t)
    out, i = [], 0
    while i < len(toks):
        for p in POLITE:
            if tuple(toks[i:i + len(p)]) == p:
                i += len(p)
                break
        else:
            out.append(toks[i])
            i += 1
    return tuple(out)


def sentence_hash(tokens):
    """Short SHA-1 of the normalised sentence (the generator's HuRIC exclusion list
    stores these, never the sentences)."""
    return hashlib.sha1(" ".join(normalise(tokens)).encode("utf-8")).hexdigest()[:16]
