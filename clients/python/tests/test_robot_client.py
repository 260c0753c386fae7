"""RobotClient against a real ttr-stack: a conversation, turn tracking, errors, retry."""

from __future__ import annotations

import json
from typing import List

import grpc
import pytest

from conftest import REPO, Stack

from ttr import Box, Region, RobotClient, RobotClientOptions, TtrError
from ttr.v1 import common_pb2, session_pb2


def demo_regions() -> List[Region]:
    """The scene of data/demo/1-two-cups.json: a red cup and a white cup (AA)."""
    demo = json.loads((REPO / "data" / "demo" / "1-two-cups.json").read_text())
    observe = next(t["observe"] for t in demo["turns"] if "observe" in t)
    return [Region.from_json(r) for r in observe["regions"]]


def pick_up_object(response: session_pb2.ResolveResponse) -> common_pb2.Candidate:
    for action in response.plan.actions:
        if action.type == common_pb2.ACTION_TYPE_PICK_UP:
            for argument in action.arguments:
                if argument.WhichOneof("grounding") == "object":
                    return argument.object
    raise AssertionError(f"no grounded PICK_UP object in {response.plan}")


class LoseFirstResponse(grpc.UnaryUnaryClientInterceptor):
    """Lets the first Resolve reach the server, then reports `code` instead of its
    response, as when the answer is lost on the way back."""

    class _Lost(grpc.RpcError):
        def __init__(self, code: grpc.StatusCode) -> None:
            self._code = code

        def code(self) -> grpc.StatusCode:
            return self._code

        def details(self) -> str:
            return "response lost (test)"

        def result(self, timeout=None):
            raise self

    def __init__(self, code: grpc.StatusCode) -> None:
        self.code = code
        self.lost: List[session_pb2.ResolveResponse] = []
        self.requests: List[bytes] = []

    def intercept_unary_unary(self, continuation, client_call_details, request):
        outcome = continuation(client_call_details, request)
        if client_call_details.method.endswith("/Resolve"):
            self.requests.append(request.SerializeToString())
            if not self.lost:
                self.lost.append(outcome.result())  # Applied on the server.
                return self._Lost(self.code)
        return outcome


def test_plays_the_two_cups_conversation_and_tracks_turns(stack: Stack, robot_id: str) -> None:
    with RobotClient(robot_id, stack.address) as robot:
        assert (robot.turn, robot.session_id) == (0, "")
        r = robot.instruct("bring me the cup from the kitchen")
        assert r.session_state == session_pb2.SESSION_STATE_AWAITING_SCENE
        assert (robot.turn, robot.session_id) == (1, r.session_id)
        assert r.session_id.startswith(robot_id)

        r = robot.observe(regions=demo_regions(), image_size=(640, 480))
        assert r.state == common_pb2.AMBIGUITY_STATE_AA
        assert r.WhichOneof("outcome") == "question"
        assert r.question.expected_answer == common_pb2.ANSWER_KIND_CHOICE
        labels = [o.label for o in r.question.options]  # The phrasing varies; the options do not.
        assert len(labels) == 2 and any("white" in l for l in labels) and any("red" in l for l in labels)
        assert robot.turn == 2 and robot.last_attempts == 1

        r = robot.answer("the white one")
        assert r.session_state == session_pb2.SESSION_STATE_GROUNDED
        assert r.WhichOneof("outcome") == "plan" and r.plan.complete
        assert pick_up_object(r).caption == "a white cup"
        assert robot.turn == 3

        info = robot.session()
        assert (info.turn, info.session_id) == (3, robot.session_id)
        assert [h.kind for h in info.history] == ["instruct", "observe", "answer"]
        assert robot.end() is True
        assert (robot.turn, robot.session_id) == (0, "")
        assert robot.end() is False


def test_instruct_with_regions_asks_in_the_same_turn(stack: Stack, robot_id: str) -> None:
    with RobotClient(robot_id, stack.address) as robot:
        r = robot.instruct("bring me the cup", regions=demo_regions())
        assert (r.turn, r.state) == (1, common_pb2.AMBIGUITY_STATE_AA)
        assert r.say == r.question.text


def test_a_stale_turn_is_failed_precondition_and_not_retried(stack: Stack, robot_id: str) -> None:
    with RobotClient(robot_id, stack.address) as robot:
        robot.instruct("bring me the cup", regions=demo_regions())
        robot.answer("the white one")
        robot.set_turn(1)
        with pytest.raises(TtrError) as error:
            robot.answer("the red one")
        assert error.value.code == grpc.StatusCode.FAILED_PRECONDITION
        assert "turn 1 is stale" in error.value.message and "send turn 2" in error.value.message
        assert error.value.attempts == 1 and robot.last_attempts == 1
        assert robot.turn == 1  # A failed turn changes nothing.


def test_a_bad_request_is_invalid_argument_naming_the_field(stack: Stack, robot_id: str) -> None:
    with RobotClient(robot_id, stack.address) as robot:
        with pytest.raises(TtrError) as error:
            robot.instruct("bring me the cup", regions=[Region(Box(10, 10, 0, 5), "a cup")])
        assert error.value.code == grpc.StatusCode.INVALID_ARGUMENT
        assert "instruct.scene.regions.regions[0].box" in error.value.message
        with pytest.raises(TtrError) as error:
            robot.instruct("")
        assert error.value.code == grpc.StatusCode.INVALID_ARGUMENT
        assert error.value.message.startswith("instruct.instruction")
        assert robot.turn == 0


def test_an_answer_without_a_session_is_failed_precondition(stack: Stack, robot_id: str) -> None:
    with RobotClient(robot_id, stack.address) as robot:
        with pytest.raises(TtrError) as error:
            robot.answer("yes")
        assert error.value.code == grpc.StatusCode.FAILED_PRECONDITION
        assert "no live session" in error.value.message


@pytest.mark.parametrize("code", [grpc.StatusCode.UNAVAILABLE, grpc.StatusCode.DEADLINE_EXCEEDED])
def test_a_lost_response_is_retried_and_gets_the_stored_response(
        stack: Stack, robot_id: str, code: grpc.StatusCode) -> None:
    interceptor = LoseFirstResponse(code)
    sleeps: List[float] = []
    with grpc.insecure_channel(stack.address) as plain:
        channel = grpc.intercept_channel(plain, interceptor)
        robot = RobotClient(robot_id, channel, RobotClientOptions(sleep=sleeps.append))
        r = robot.instruct("bring me the cup", regions=demo_regions())
        assert robot.last_attempts == 2 and len(sleeps) == 1 and 0.04 <= sleeps[0] <= 0.06
        assert interceptor.requests[0] == interceptor.requests[1]  # Retried identically.
        assert r.SerializeToString() == interceptor.lost[0].SerializeToString()
        assert (r.turn, robot.turn) == (1, 1)  # Not applied twice.
        assert [h.kind for h in robot.session().history] == ["instruct"]
        assert robot.answer("the white one").session_state == session_pb2.SESSION_STATE_GROUNDED
        assert robot.last_attempts == 1


def test_the_per_call_deadline_applies(stack: Stack, robot_id: str) -> None:
    robot = RobotClient(robot_id, stack.address, RobotClientOptions(max_attempts=1))
    # A turn that takes the server far longer than the deadline: 4,000 captions it
    # has never seen (about a second of annotation). A bare "bring me the cup" with
    # a microsecond deadline raced the client's own timer, and won about 1 in 4.
    colours = ["red", "blue", "green", "white", "black", "yellow", "grey", "brown"]
    unseen = [Region(Box(i % 600, (i // 600) * 60 % 420, 30, 30),
                     f"a {colours[i % 8]} box number {i} near shelf {i * 7 % 997}")
              for i in range(4000)]
    with pytest.raises(TtrError) as error:
        robot.instruct("bring me the cup", regions=unseen, timeout=0.05)
    assert error.value.code == grpc.StatusCode.DEADLINE_EXCEEDED
    assert robot.instruct("bring me the cup", timeout=10).turn >= 1
    robot.close()
