"""Fixtures: a real ttr-stack on a free loopback port, started and stopped by PID.

TTR_BIN_DIR (default build/bin) holds ttr-stack; TTR_BUILD_DIR (default build)
holds models/. Relative paths are taken from the repository root, which is also
the server's working directory (it reads data/params and data/maps from there).
"""

from __future__ import annotations

import os
import queue
import re
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path
from typing import Iterator, List, Optional

import pytest

REPO = Path(__file__).resolve().parents[3]
# Importable without installing: the package and the generated stubs.
sys.path[:0] = [str(REPO / "clients" / "python"),
                str(Path(os.environ.get("TTR_BUILD_DIR", REPO / "build")) / "python")]

_LISTENING = re.compile(r"listening on 127\.0\.0\.1:(\d+)")


def _repo_path(value: str) -> Path:
    path = Path(value)
    return path if path.is_absolute() else REPO / path


class Stack:
    """A running ttr-stack child process; its output is collected by a thread."""

    def __init__(self, extra_args: Optional[List[str]] = None, start_timeout: float = 60.0) -> None:
        binary = _repo_path(os.environ.get("TTR_BIN_DIR", "build/bin")) / "ttr-stack"
        models = _repo_path(os.environ.get("TTR_BUILD_DIR", "build")) / "models"
        if not binary.exists():
            pytest.fail(f"{binary} not found: build it (scripts/setup.sh) or set TTR_BIN_DIR")
        argv = [str(binary), "--address=127.0.0.1:0", f"--language_models_dir={models}",
                f"--captioning_models_dir={models}", *(extra_args or [])]
        self.process = subprocess.Popen(argv, cwd=REPO, stdin=subprocess.DEVNULL,
                                        stdout=subprocess.PIPE,
                                        stderr=subprocess.STDOUT, text=True)
        self.lines: List[str] = []
        self._ports: "queue.Queue[int]" = queue.Queue()
        threading.Thread(target=self._drain, daemon=True).start()
        try:
            self.port = self._ports.get(timeout=start_timeout)
        except queue.Empty:
            self.stop()
            pytest.fail(f"ttr-stack printed no 'listening on' within {start_timeout} s:\n"
                        + "".join(self.lines))
        self.address = f"127.0.0.1:{self.port}"

    def _drain(self) -> None:
        assert self.process.stdout is not None
        for line in self.process.stdout:
            self.lines.append(line)
            match = _LISTENING.search(line)
            if match:
                self._ports.put(int(match.group(1)))

    def stop(self, timeout: float = 15.0) -> int:
        """SIGTERM to our child's PID, then SIGKILL if it has not exited in time."""
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
            try:
                return self.process.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                self.process.kill()
        return self.process.wait(timeout=5)


@pytest.fixture(scope="session")
def stack() -> Iterator[Stack]:
    """One plaintext ttr-stack for the whole test session."""
    server = Stack()
    import ttr  # After sys.path is set up.
    with ttr.new_channel(ttr.ChannelOptions(address=server.address)) as channel:
        ttr.wait_until_serving(channel, timeout=30)
    yield server
    code = server.stop()
    assert code == 0, f"ttr-stack exited with {code} on SIGTERM:\n" + "".join(server.lines[-20:])


@pytest.fixture
def robot_id(request: pytest.FixtureRequest) -> str:
    """A robot id unique to the test, so tests sharing a stack never share a session."""
    name = re.sub(r"[^A-Za-z0-9_.-]", "-", request.node.name)[:40]
    return f"py-{name}-{int(time.monotonic() * 1000) % 100000}"
