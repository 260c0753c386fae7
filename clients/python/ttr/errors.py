"""The one exception type of the ttr client: a gRPC status code and its message."""

from __future__ import annotations

import grpc


class TtrError(Exception):
    """A failed call (after any retries) or a request refused before it was sent.

    Attributes:
        code: the gRPC status code, e.g. ``grpc.StatusCode.FAILED_PRECONDITION``.
        message: the server's (or the client's) message; it names the offending
            field for INVALID_ARGUMENT, e.g. ``"instruct.scene.regions[0].box: ..."``.
        attempts: attempts made for the call (1 = no retry; 0 = never sent).
    """

    def __init__(self, code: grpc.StatusCode, message: str, attempts: int = 0) -> None:
        super().__init__(f"{code.name}: {message}")
        self.code = code
        self.message = message
        self.attempts = attempts

    @classmethod
    def from_rpc_error(cls, error: grpc.RpcError, attempts: int = 1) -> "TtrError":
        """Wraps a grpc.RpcError raised by a stub call (it is also a grpc.Call)."""
        code = error.code() if hasattr(error, "code") else grpc.StatusCode.UNKNOWN
        details = error.details() if hasattr(error, "details") else str(error)
        return cls(code or grpc.StatusCode.UNKNOWN, details or "", attempts)

    @classmethod
    def invalid_argument(cls, message: str) -> "TtrError":
        """A request refused locally, as the server would refuse it."""
        return cls(grpc.StatusCode.INVALID_ARGUMENT, message, attempts=0)
