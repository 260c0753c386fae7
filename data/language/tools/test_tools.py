#!/usr/bin/env python3
"""Tests of the corpus tools: tokeniser, markup reader, validator, generator
determinism. Run: python3 data/language/tools/test_tools.py"""

import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import agreement  # noqa: E402
import check  # noqa: E402
import markup  # noqa: E402
import vg_select  # noqa: E402
from common import normalise, tokenize  # noqa: E402


class TokenizeTest(unittest.TestCase):
    def test_follows_team_convention(self):
        self.assertEqual(tokenize("Don't bring the T-shirt, I'm fine!"),
                         ["do", "n't", "bring", "the", "t-shirt", ",", "i", "'m", "fine", "!"])
        self.assertEqual(tokenize("it's 2 cups"), ["it", "'s", "2", "cups"])
        self.assertEqual(tokenize("can't won't"), ["ca", "n't", "wo", "n't"])

    def test_is_idempotent_on_tokens(self):
        toks = tokenize("could you bring me the cup that's on the table ?")
        self.assertEqual(tokenize(" ".join(toks)), toks)


class MarkupTest(unittest.TestCase):
    def test_phrase_markup_labels_marked_words(self):
        item = markup.parse_phrase("a red/a cup/o on the [coffee table]l")
        self.assertEqual(item["tokens"], ["a", "red", "cup", "on", "the", "coffee", "table"])
        self.assertEqual(item["labels"], ["other", "attribute", "object", "other", "other",
                                          "spatial_landmark", "spatial_landmark"])

    def test_instruction_markup_makes_bio(self):
        item = markup.parse_instruction("bringing | bring [me]ben [the red cup]obj please")
        self.assertEqual(item["task"], "bringing")
        self.assertEqual(item["tags"], ["O", "B-beneficiary", "B-object", "I-object",
                                        "I-object", "O"])

    def test_rejects_role_not_legal_for_task(self):
        with self.assertRaises(markup.MarkupError):
            markup.parse_instruction("motion | go [the cup]obj")

    def test_rejects_unknown_task_and_missing_bar(self):
        with self.assertRaises(markup.MarkupError):
            markup.parse_instruction("dancing | dance")
        with self.assertRaises(markup.MarkupError):
            markup.parse_instruction("go to the kitchen")

    def test_rejects_unknown_class(self):
        with self.assertRaises(markup.MarkupError):
            markup.parse_phrase("a [red]x cup/o")


class ValidatorTest(unittest.TestCase):
    def run_check(self, phrases, instructions, pairs):
        check.errors.clear()
        with tempfile.TemporaryDirectory() as d:
            for name, lines in (("phrases.jsonl", phrases),
                                ("instructions.jsonl", instructions),
                                ("word_pairs.tsv", pairs)):
                with open(os.path.join(d, name), "w", encoding="utf-8") as f:
                    f.write("".join(l + "\n" for l in lines))
            with open(os.devnull, "w") as null:
                old, sys.stdout = sys.stdout, null
                try:
                    check.run(d)
                finally:
                    sys.stdout = old
        return list(check.errors)

    GOOD_P = json.dumps({"tokens": ["a", "cup"], "labels": ["other", "object"]})
    GOOD_I = json.dumps({"tokens": ["take", "it"], "task": "taking", "tags": ["O", "B-object"]})
    GOOD_W = "cup\tmug\t8.5"

    def test_accepts_valid_files(self):
        self.assertEqual(self.run_check([self.GOOD_P], [self.GOOD_I], [self.GOOD_W]), [])

    def test_reports_length_mismatch_and_bad_label(self):
        errs = self.run_check(
            [json.dumps({"tokens": ["a", "cup"], "labels": ["other"]}),
             json.dumps({"tokens": ["a", "cup"], "labels": ["other", "thing"]})],
            [self.GOOD_I], [self.GOOD_W])
        self.assertEqual(len(errs), 2)
        self.assertIn("phrases.jsonl:1", errs[0])
        self.assertIn("invalid label", errs[1])

    def test_reports_broken_bio_and_illegal_role(self):
        errs = self.run_check(
            [self.GOOD_P],
            [json.dumps({"tokens": ["take", "it"], "task": "taking", "tags": ["O", "I-object"]}),
             json.dumps({"tokens": ["go", "home"], "task": "motion", "tags": ["O", "B-object"]})],
            [self.GOOD_W])
        self.assertEqual(len(errs), 2)
        self.assertIn("does not continue", errs[0])
        self.assertIn("not legal", errs[1])

    def test_reports_tokens_against_convention_and_malformed_json(self):
        errs = self.run_check(
            [json.dumps({"tokens": ["don't"], "labels": ["other"]}), "{not json"],
            [self.GOOD_I], [self.GOOD_W])
        self.assertEqual(len(errs), 2)
        self.assertIn("convention", errs[0])
        self.assertIn("malformed JSON", errs[1])

    def test_reports_bad_pairs(self):
        errs = self.run_check([self.GOOD_P], [self.GOOD_I],
                              ["cup\tmug\t10.5", "cup\tmug", "mug\tcup\t8", "a\tb\tnan"])
        self.assertEqual(len(errs), 4)
        self.assertIn("outside [0, 10]", errs[0])
        self.assertIn("3 tab-separated", errs[1])
        self.assertIn("duplicate pair", errs[2])
        self.assertIn("outside [0, 10]", errs[3])


class VgPhrasesTest(unittest.TestCase):
    def test_vg_markup_keeps_scene(self):
        item = markup.parse_vg_phrase("16 | man/o wearing sunglasses/a")
        self.assertEqual(item["scene"], 16)
        self.assertEqual(item["labels"], ["object", "other", "attribute"])
        with self.assertRaises(markup.MarkupError):
            markup.parse_vg_phrase("man/o wearing sunglasses/a")

    def test_vg_item_must_have_scene_and_be_in_phrases(self):
        check.errors.clear()
        good = {"tokens": ["a", "cup"], "labels": ["other", "object"]}
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "phrases.jsonl"), "w") as f:
                f.write(json.dumps(dict(good, scene=1)) + "\n")
            with open(os.path.join(d, "vg_phrases.jsonl"), "w") as f:
                f.write(json.dumps(dict(good, scene=1)) + "\n")
                f.write(json.dumps(dict(good, tokens=["a", "mug"])) + "\n")
            with open(os.devnull, "w") as null:
                old, sys.stdout = sys.stdout, null
                try:
                    check.check_vg_phrases(os.path.join(d, "vg_phrases.jsonl"),
                                           os.path.join(d, "phrases.jsonl"))
                finally:
                    sys.stdout = old
        errs = list(check.errors)
        self.assertEqual(len(errs), 2, errs)
        self.assertIn("vg_phrases.jsonl:2: scene", errs[0])
        self.assertIn("not in phrases.jsonl", errs[1])


class AgreementTest(unittest.TestCase):
    def items(self, n):
        return [{"scene": i % 7, "tokens": ["cup", str(i)], "labels": ["object", "other"]}
                for i in range(n)]

    def test_sample_ignores_captions_appended_after_the_population(self):
        base = agreement.sample(self.items(50), n=10, population=50)
        self.assertEqual(agreement.sample(self.items(80), n=10, population=50), base)
        self.assertNotEqual(agreement.sample(self.items(80), n=10, population=0), base)

    def test_score_counts_disagreements_and_kappa(self):
        one = self.items(4)
        two = [dict(x) for x in one]
        two[0] = dict(two[0], labels=["attribute", "other"])
        with open(os.devnull, "w") as out:
            po, k = agreement.score(one, two, out=out)
        self.assertAlmostEqual(po, 7 / 8)
        self.assertLess(k, po)
        self.assertGreater(k, 0.0)


class VgSelectTest(unittest.TestCase):
    def test_picks_new_captions_per_scene_in_region_order(self):
        def reg(i, c):
            return {"region_id": i, "caption": c}
        scenes = [{"image_id": 1, "regions": [reg(5, "a red cup"), reg(2, "A blue mug"),
                                               reg(3, "a [bad] one"), reg(4, "old cup"),
                                               reg(1, "the table")]},
                  {"image_id": 2, "regions": [reg(9, "a red cup"), reg(8, "a chair")]}]
        got = vg_select.pick(scenes, {("old", "cup")}, per_scene=3)
        self.assertEqual(got, [(1, ("the", "table")), (1, ("a", "blue", "mug")),
                               (1, ("a", "red", "cup")), (2, ("a", "chair"))])
        got = vg_select.pick(scenes, {("old", "cup")}, per_scene=2)
        self.assertEqual(got[-2:], [(2, ("a", "chair")), (2, ("a", "red", "cup"))])


class HuricOverlapTest(unittest.TestCase):
    """check.py fails when a training sentence equals a (normalised) HuRIC dev one."""

    DEV = ["go to the garage and wait there", "put the hammer in the toolbox"]

    def test_normalise_strips_vocatives_politeness_and_punctuation(self):
        self.assertEqual(normalise(tokenize("Robot , can you please go to the kitchen ?")),
                         ("go", "to", "the", "kitchen"))
        self.assertEqual(normalise(tokenize("hey , could you find the keys , thanks")),
                         ("find", "the", "keys"))
        self.assertEqual(normalise(tokenize("will you kindly open it ok")), ("open", "it"))
        # "you" alone stays: only the listed phrases are dropped.
        self.assertEqual(normalise(["i", "want", "you", "to", "go"]),
                         ("i", "want", "you", "to", "go"))

    def run_check(self, d, huric):
        p = subprocess.run([sys.executable, os.path.join(HERE, "check.py"), d,
                            "--huric", huric], stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, universal_newlines=True)
        return p.returncode, p.stdout

    def copy_corpus(self, d):
        src = os.path.dirname(HERE)
        for name in ("phrases.jsonl", "instructions.jsonl", "vg_phrases.jsonl",
                     "word_pairs.tsv"):
            shutil.copy(os.path.join(src, name), d)
        shutil.copytree(os.path.join(src, "handwritten"), os.path.join(d, "handwritten"))

    def test_planted_overlap_fails_with_file_and_line(self):
        with tempfile.TemporaryDirectory() as d:
            self.copy_corpus(d)
            huric = os.path.join(d, "dev.jsonl")
            with open(huric, "w") as f:
                for s in self.DEV:
                    f.write(json.dumps({"id": "x", "tokens": s.split(), "task": "motion",
                                        "tags": ["O"] * len(s.split())}) + "\n")
            rc, out = self.run_check(d, huric)
            self.assertEqual(rc, 0, out)
            self.assertIn("0 training sentences overlap", out)
            # Plant: a hand-written command and a JSONL item that differ from the
            # dev sentences only by vocatives, politeness and punctuation.
            path = os.path.join(d, "handwritten", "instructions.txt")
            with open(path, encoding="utf-8") as f:
                n_hand = sum(1 for _ in f) + 1
            with open(path, "a", encoding="utf-8") as f:
                f.write("motion | robot , go [to the garage]goal and wait there please\n")
            path = os.path.join(d, "instructions.jsonl")
            with open(path, encoding="utf-8") as f:
                n_json = sum(1 for _ in f) + 1
            toks = tokenize("can you put the hammer in the toolbox ?")
            with open(path, "a", encoding="utf-8") as f:
                f.write(json.dumps({"tokens": toks, "task": "placing",
                                    "tags": ["O"] * len(toks)}) + "\n")
            rc, out = self.run_check(d, huric)
            self.assertEqual(rc, 1, out)
            self.assertIn("handwritten/instructions.txt:%d:" % n_hand, out)
            self.assertIn("instructions.jsonl:%d:" % n_json, out)
            self.assertIn("2 training sentences overlap", out)

    def test_missing_huric_file_is_skipped_with_a_note(self):
        with tempfile.TemporaryDirectory() as d:
            self.copy_corpus(d)
            rc, out = self.run_check(d, os.path.join(d, "absent.jsonl"))
            self.assertEqual(rc, 0, out)
            self.assertIn("skipped", out)


class GeneratorTest(unittest.TestCase):
    def test_is_deterministic_and_valid(self):
        outs = []
        for _ in range(2):
            with tempfile.TemporaryDirectory() as d:
                subprocess.run([sys.executable, os.path.join(HERE, "generate.py"), "--out", d,
                                "--phrases", "60", "--instructions", "60"],
                               check=True, stdout=subprocess.DEVNULL)
                texts = []
                for n in ("phrases.jsonl", "instructions.jsonl"):
                    with open(os.path.join(d, n), encoding="utf-8") as f:
                        texts.append(f.read())
                outs.append(texts)
        self.assertEqual(outs[0], outs[1])


if __name__ == "__main__":
    unittest.main()
