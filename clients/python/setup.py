"""Build hook: the stubs are generated from ../../proto into the build tree
(ttr/v1, ttr/health/v1) by gen_stubs.py, so an installed ttr carries them and
the source tree never does. Metadata lives in pyproject.toml."""

import sys
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import gen_stubs  # noqa: E402


class BuildPyWithStubs(build_py):
    def run(self):
        super().run()
        gen_stubs.main(["--out", self.build_lib, "--proto_root", str(HERE.parent.parent / "proto")])


setup(cmdclass={"build_py": BuildPyWithStubs})
