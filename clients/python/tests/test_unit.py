"""RobotClient without a server: local validation, scenes, backoff."""

from __future__ import annotations

import socket
from typing import List

import grpc
import pytest

import conftest  # noqa: F401  (sets up sys.path)
from ttr import (Box, ChannelOptions, ImageSize, Region, RobotClient, RobotClientOptions,
                 TtrError, make_scene, new_channel)


def closed_port() -> int:
    """A loopback port that nothing listens on (bound, then released)."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.parametrize("robot_id", ["", "a" * 65, "robot 7", "robot/7", "röbot"])
def test_rejects_bad_robot_ids(robot_id: str) -> None:
    with pytest.raises(TtrError) as error:
        RobotClient(robot_id, "127.0.0.1:1")
    assert error.value.code == grpc.StatusCode.INVALID_ARGUMENT
    assert error.value.message.startswith("robot_id:")


def test_accepts_the_longest_robot_id() -> None:
    RobotClient("a" * 64, "127.0.0.1:1").close()


@pytest.mark.parametrize("options, field", [
    (RobotClientOptions(max_attempts=0), "max_attempts"),
    (RobotClientOptions(max_attempts=21), "max_attempts"),
    (RobotClientOptions(deadline=0), "deadline"),
    (RobotClientOptions(initial_backoff=1.0, max_backoff=0.5), "backoff"),
])
def test_rejects_bad_options(options: RobotClientOptions, field: str) -> None:
    with pytest.raises(TtrError) as error:
        RobotClient("robot-1", "127.0.0.1:1", options)
    assert error.value.code == grpc.StatusCode.INVALID_ARGUMENT
    assert error.value.message.startswith(field)


def test_refuses_a_token_without_tls() -> None:
    with pytest.raises(TtrError) as error:
        new_channel(ChannelOptions(address="127.0.0.1:1", token="secret"))
    assert error.value.code == grpc.StatusCode.INVALID_ARGUMENT
    assert "token" in error.value.message


def test_make_scene_holds_regions_or_an_image() -> None:
    scene = make_scene([Region(Box(1, 2, 3, 4), "a red cup", 0.5)], image_size=(640, 480))
    assert scene.WhichOneof("content") == "regions"
    region = scene.regions.regions[0]
    assert (region.box.x, region.box.y, region.box.w, region.box.h) == (1, 2, 3, 4)
    assert (region.caption, region.score) == ("a red cup", 0.5)
    assert (scene.image_size.width, scene.image_size.height) == (640, 480)
    assert make_scene([]).WhichOneof("content") == "regions"  # An empty scene is still a scene.
    image = make_scene(image=b"\x89PNG", image_size=ImageSize(2, 3))
    assert (image.WhichOneof("content"), image.image) == ("image", b"\x89PNG")
    for regions, image_bytes in (([], b"x"), (None, None)):
        with pytest.raises(TtrError, match="exactly one of regions or image"):
            make_scene(regions, image_bytes)


def test_region_from_dataset_json() -> None:
    region = Region.from_json({"box": [12, 40, 120, 88], "caption": "a blue cup", "score": 0.91})
    assert region == Region(Box(12, 40, 120, 88), "a blue cup", 0.91)
    assert Region.from_json({"box": [0, 0, 1, 1], "caption": "x"}).score == 1.0
    with pytest.raises(TtrError, match=r"box: need \[x, y, w, h\]"):
        Region.from_json({"box": [1, 2, 3], "caption": "x"})


def test_retries_unavailable_with_doubling_jittered_backoff_then_gives_up() -> None:
    sleeps: List[float] = []
    options = RobotClientOptions(max_attempts=5, initial_backoff=0.1, max_backoff=0.3,
                                 sleep=sleeps.append, deadline=5)
    with RobotClient("robot-1", f"127.0.0.1:{closed_port()}", options) as robot:
        robot.set_turn(7)
        with pytest.raises(TtrError) as error:
            robot.answer("yes")
    assert error.value.code == grpc.StatusCode.UNAVAILABLE and error.value.attempts == 5
    assert robot.last_attempts == 5 and robot.turn == 7
    assert len(sleeps) == 4
    for slept, base in zip(sleeps, [0.1, 0.2, 0.3, 0.3]):  # Doubles, then stays at max_backoff.
        assert 0.8 * base <= slept <= 1.2 * base


def test_does_not_retry_codes_outside_retry_codes() -> None:
    sleeps: List[float] = []
    options = RobotClientOptions(retry_codes=frozenset(), sleep=sleeps.append)
    with RobotClient("robot-1", f"127.0.0.1:{closed_port()}", options) as robot:
        with pytest.raises(TtrError) as error:
            robot.instruct("bring me the cup")
    assert (error.value.code, error.value.attempts, sleeps) == (grpc.StatusCode.UNAVAILABLE, 1, [])
