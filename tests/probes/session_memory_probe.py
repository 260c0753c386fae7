"""Session memory probe (issue 14): 100 robots each start a conversation on a
2,500-region scene against a real ttr-stack (memory store), then end it.

Asserts the server's RSS stays under 400 MB with the 100 live sessions and falls
back near its idle RSS (within 60 MB) after EndSession. Loopback only; the stack
is started on a free port and stopped by PID. Prints the figures it measured.
"""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "clients" / "python" / "tests"))

from conftest import Stack  # noqa: E402  (adds the ttr package and stubs to sys.path)

from ttr import Box, Region, RobotClient  # noqa: E402
import ttr  # noqa: E402

ROBOTS = 100
REGIONS = 2500
RSS_LIMIT_MB = 400
BACK_NEAR_IDLE_MB = 60

COLOURS = ["red", "blue", "green", "white", "black", "yellow", "grey", "brown", "pink", "orange"]
THINGS = ["cup", "mug", "bowl", "plate", "book", "lamp", "chair", "box", "bottle", "vase"]


def rss_mb(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024.0
    raise AssertionError("no VmRSS")


def scene() -> list:
    return [Region(box=Box(x=(i * 7) % 600, y=(i * 13) % 440, w=30, h=30),
                   caption=f"a {COLOURS[i % 10]} {THINGS[(i // 10) % 10]} on the table", score=0.9)
            for i in range(REGIONS)]


def wait_for_rss_below(pid: int, limit: float, timeout: float) -> float:
    deadline = time.monotonic() + timeout
    rss = rss_mb(pid)
    while rss > limit and time.monotonic() < deadline:
        time.sleep(1.0)
        rss = rss_mb(pid)
    return rss


def test_rss_is_bounded_with_100_large_sessions_and_falls_back_after_they_end() -> None:
    server = Stack()
    try:
        with ttr.new_channel(ttr.ChannelOptions(address=server.address)) as channel:
            ttr.wait_until_serving(channel, timeout=30)
        regions = scene()
        warm = RobotClient("probe-warm", server.address)
        warm.instruct("bring me the red cup", regions, timeout=30)
        warm.end()
        idle = wait_for_rss_below(server.process.pid, 0, 8)  # Settle for 8 s.
        clients, peak = [], 0.0
        started = time.monotonic()
        for r in range(ROBOTS):
            client = RobotClient(f"probe-{r}", server.address)
            response = client.instruct("bring me the red cup", regions, timeout=30)
            assert response.session_id
            clients.append(client)
            peak = max(peak, rss_mb(server.process.pid))
        elapsed = time.monotonic() - started
        live = rss_mb(server.process.pid)
        for client in clients:
            assert client.end()
        after = wait_for_rss_below(server.process.pid, idle + 20, 40)
        print(f"idle {idle:.0f} MB, {ROBOTS} x {REGIONS}-region sessions: peak {peak:.0f} MB, "
              f"live {live:.0f} MB ({elapsed:.1f} s), after EndSession {after:.0f} MB")
        assert peak < RSS_LIMIT_MB, f"peak RSS {peak:.0f} MB >= {RSS_LIMIT_MB} MB"
        assert after <= idle + BACK_NEAR_IDLE_MB, (
            f"RSS {after:.0f} MB after EndSession, idle was {idle:.0f} MB")
    finally:
        assert server.stop() == 0
