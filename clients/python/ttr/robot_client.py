"""The robot-side client of ttr.v1.SessionService (mirrors clients/robot_client.h).

One RobotClient per robot holds the conversation: the session id and the turn
number of the last response, which it sends with the next turn. Each turn gets a
deadline and is retried on UNAVAILABLE or DEADLINE_EXCEEDED with jittered
exponential backoff; that is safe because the server returns the stored response
to an identical retried turn and never applies it twice.

    from ttr import RobotClient
    robot = RobotClient("robot-7", "session.ttr:50051")
    r = robot.instruct("bring me the red cup", regions=regions)
    if r.HasField("question"):
        r = robot.answer("the left one")

A RobotClient is NOT thread-safe (a robot has one conversation at a time); the
channel underneath may be shared by many clients.
"""

from __future__ import annotations

import random
import re
import time
from dataclasses import dataclass, field
from typing import Callable, FrozenSet, Optional, Sequence, Union

import grpc

from ttr.channel import ChannelOptions, new_channel
from ttr.errors import TtrError
from ttr.scene import ImageSizeLike, Region, make_scene
from ttr.v1 import session_pb2, session_pb2_grpc

_ROBOT_ID = re.compile(r"[A-Za-z0-9_.-]{1,64}")

#: Codes retried by default. UNAVAILABLE: the call did not get through or the
#: answer was lost; DEADLINE_EXCEEDED: the turn may have been applied, and the
#: retry then gets the stored response.
RETRYABLE_CODES: FrozenSet[grpc.StatusCode] = frozenset(
    {grpc.StatusCode.UNAVAILABLE, grpc.StatusCode.DEADLINE_EXCEEDED})


@dataclass
class RobotClientOptions:
    """Per-call behaviour of a RobotClient; defaults as in the C++ client."""

    #: Deadline of each attempt, seconds. Default 10.
    deadline: float = 10.0
    #: Attempts per turn, including the first, in [1, 20]. Default 4.
    max_attempts: int = 4
    #: Backoff before the second attempt, seconds; doubles each retry up to
    #: max_backoff, with +-20% jitter. Defaults 0.05 and 2.
    initial_backoff: float = 0.05
    max_backoff: float = 2.0
    #: Status codes that are retried (GetSession/EndSession are never retried).
    retry_codes: FrozenSet[grpc.StatusCode] = RETRYABLE_CODES
    #: Sleeps between attempts; replaceable so tests need no real waiting.
    sleep: Callable[[float], None] = field(default=time.sleep, repr=False)

    def validate(self) -> None:
        """Raises TtrError(INVALID_ARGUMENT) naming the first bad field."""
        if not 1 <= self.max_attempts <= 20:
            raise TtrError.invalid_argument("max_attempts: must be in [1, 20]")
        if self.deadline <= 0:
            raise TtrError.invalid_argument("deadline: must be positive")
        if self.initial_backoff < 0 or self.max_backoff < self.initial_backoff:
            raise TtrError.invalid_argument("backoff: need 0 <= initial_backoff <= max_backoff")


Target = Union[str, ChannelOptions, grpc.Channel]


class RobotClient:
    """One robot's conversation with the session service.

    Every turn method returns the server's ``ttr.v1.ResolveResponse`` (and
    remembers its turn number and session id) or raises :class:`TtrError` with
    the final status after retries. The response has ``session_state``, ``state``
    (ambiguity), ``candidates``, ``say`` and one of ``question``, ``plan`` or
    ``abort_reason`` (``response.WhichOneof("outcome")``).
    """

    def __init__(self, robot_id: str, target: Target = "127.0.0.1:50051",
                 options: Optional[RobotClientOptions] = None) -> None:
        """A client for ``robot_id`` ([A-Za-z0-9_.-]{1,64}).

        ``target`` is an address, a :class:`ChannelOptions` (TLS, token...) or an
        existing channel (shared, not closed by :meth:`close`). Raises
        TtrError(INVALID_ARGUMENT) on a bad id, options or channel options.
        """
        if not isinstance(robot_id, str) or not _ROBOT_ID.fullmatch(robot_id):
            raise TtrError.invalid_argument(f"robot_id: '{robot_id}' is not [A-Za-z0-9_.-]{{1,64}}")
        self._options = options if options is not None else RobotClientOptions()
        self._options.validate()
        if isinstance(target, str):
            target = ChannelOptions(address=target)
        self._owns_channel = isinstance(target, ChannelOptions)
        self._channel: grpc.Channel = new_channel(target) if self._owns_channel else target  # type: ignore[arg-type]
        self._stub = session_pb2_grpc.SessionServiceStub(self._channel)
        self._robot_id = robot_id
        self._turn = 0
        self._session_id = ""
        self._last_attempts = 0
        self._jitter = random.Random(robot_id)  # Robots that lost the server together spread out.

    # -- The four turns -------------------------------------------------------

    def instruct(self, instruction: str, regions: Optional[Sequence[Region]] = None,
                 image: Optional[bytes] = None, image_size: Optional[ImageSizeLike] = None,
                 timeout: Optional[float] = None) -> session_pb2.ResolveResponse:
        """Starts a task; with ``regions`` or ``image`` (JPEG/PNG bytes) the scene is
        grounded in the same turn. ``timeout`` overrides the per-attempt deadline."""
        request = session_pb2.ResolveRequest()
        request.instruct.instruction = instruction
        if regions is not None or image is not None:
            request.instruct.scene.CopyFrom(make_scene(regions, image, image_size))
        return self.send(request, timeout)

    def observe(self, regions: Optional[Sequence[Region]] = None, image: Optional[bytes] = None,
                image_size: Optional[ImageSizeLike] = None,
                timeout: Optional[float] = None) -> session_pb2.ResolveResponse:
        """Sends what the robot sees at the object's location (exactly one of
        ``regions`` or ``image``)."""
        request = session_pb2.ResolveRequest()
        request.observe.scene.CopyFrom(make_scene(regions, image, image_size))
        return self.send(request, timeout)

    def answer(self, text: str, timeout: Optional[float] = None) -> session_pb2.ResolveResponse:
        """Sends the person's reply to the pending question."""
        request = session_pb2.ResolveRequest()
        request.answer.text = text
        return self.send(request, timeout)

    def cancel(self, reason: str = "", timeout: Optional[float] = None) -> session_pb2.ResolveResponse:
        """Abandons the task; ``reason`` goes to the server's log."""
        request = session_pb2.ResolveRequest()
        request.cancel.SetInParent()
        if reason:
            request.cancel.reason = reason
        return self.send(request, timeout)

    def send(self, request: session_pb2.ResolveRequest,
             timeout: Optional[float] = None) -> session_pb2.ResolveResponse:
        """Sends a prepared turn (a copy, with robot_id and turn filled in), retrying
        identically on the retry codes. Raises TtrError with the last status."""
        sent = session_pb2.ResolveRequest()
        sent.CopyFrom(request)
        sent.robot_id = self._robot_id
        sent.turn = self._turn
        deadline = self._options.deadline if timeout is None else timeout
        backoff = self._options.initial_backoff
        attempt = 0
        while True:
            attempt += 1
            self._last_attempts = attempt
            try:
                response = self._stub.Resolve(sent, timeout=deadline)
            except grpc.RpcError as e:
                error = TtrError.from_rpc_error(e, attempt)
                if error.code not in self._options.retry_codes or attempt >= self._options.max_attempts:
                    raise error from None
                self._options.sleep(backoff * self._jitter.uniform(0.8, 1.2))
                backoff = min(backoff * 2, self._options.max_backoff)
                continue
            self._turn = response.turn
            self._session_id = response.session_id
            return response

    # -- The session ----------------------------------------------------------

    def session(self, timeout: Optional[float] = None) -> session_pb2.SessionInfo:
        """This robot's session (GetSession, one attempt). Does not change turn():
        call ``set_turn(info.turn)`` to continue a conversation found this way."""
        try:
            return self._stub.GetSession(session_pb2.GetSessionRequest(robot_id=self._robot_id),
                                         timeout=self._deadline(timeout))
        except grpc.RpcError as e:
            raise TtrError.from_rpc_error(e) from None

    def end(self, timeout: Optional[float] = None) -> bool:
        """Ends and forgets this robot's session (EndSession, one attempt) and resets
        the turn to 0. Returns whether a session existed."""
        try:
            response = self._stub.EndSession(
                session_pb2.EndSessionRequest(robot_id=self._robot_id), timeout=self._deadline(timeout))
        except grpc.RpcError as e:
            raise TtrError.from_rpc_error(e) from None
        self.reset()
        return response.existed

    # -- State ----------------------------------------------------------------

    @property
    def robot_id(self) -> str:
        return self._robot_id

    @property
    def turn(self) -> int:
        """Turn number of the last response seen (0 before the first)."""
        return self._turn

    @property
    def session_id(self) -> str:
        """Session id of the last response seen ("" before the first)."""
        return self._session_id

    @property
    def last_attempts(self) -> int:
        """Attempts made by the last turn (1 = no retry)."""
        return self._last_attempts

    def set_turn(self, turn: int) -> None:
        """Continues a conversation whose last seen turn is ``turn`` (e.g. from session())."""
        self._turn = int(turn)

    def reset(self) -> None:
        """Forgets the turn number and session id, so the next turn starts at 0."""
        self._turn = 0
        self._session_id = ""

    def close(self) -> None:
        """Closes the channel if this client created it."""
        if self._owns_channel:
            self._channel.close()

    def __enter__(self) -> "RobotClient":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def _deadline(self, timeout: Optional[float]) -> float:
        return self._options.deadline if timeout is None else timeout
