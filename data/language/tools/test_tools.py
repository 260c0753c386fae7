#!/usr/bin/env python3
"""Tests of the corpus tools: tokeniser, markup reader, validator, generator
determinism. Run: python3 data/language/tools/test_tools.py"""

import json
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import check  # noqa: E402
import markup  # noqa: E402
from common import tokenize  # noqa: E402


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
