"""examples/robot_loop.py completes the demo conversations against a real ttr-stack."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from conftest import REPO, Stack

EXAMPLE = REPO / "clients" / "python" / "examples" / "robot_loop.py"


def run_example(stack: Stack, *args: str) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in sys.path if p))
    return subprocess.run([sys.executable, str(EXAMPLE), "--address", stack.address, *args],
                          capture_output=True, text=True, timeout=60, env=env, cwd=REPO)


def test_plays_the_three_turn_two_cups_conversation(stack: Stack) -> None:
    result = run_example(stack, "data/demo/1-two-cups.json", "--robot_id", "py-example-1")
    assert result.returncode == 0, result.stderr
    assert "[turn 3, GROUNDED, AA]" in result.stdout
    assert "PICK_UP(the cup = 'a white cup'" in result.stdout


@pytest.mark.parametrize("demo", ["2-wrong-colour.json", "3-one-mug.json"])
def test_plays_the_other_demos(stack: Stack, demo: str) -> None:
    result = run_example(stack, f"data/demo/{demo}", "--robot_id", f"py-example-{demo[0]}")
    assert result.returncode == 0, result.stdout + result.stderr
    assert "GROUNDED" in result.stdout and "plan:" in result.stdout


def test_instruct_with_the_scene_takes_two_turns(stack: Stack) -> None:
    result = run_example(stack, "--instruct_with_scene", "--robot_id", "py-example-4")
    assert result.returncode == 0, result.stderr
    assert "[turn 1, AWAITING_ANSWER, AA]" in result.stdout
    assert "[turn 2, GROUNDED, AA]" in result.stdout
