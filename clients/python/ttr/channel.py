"""How to reach a ttr server: address, TLS, bearer token (mirrors clients/robot_client.h).

A channel may be shared by many RobotClients (one per robot) and by threads.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import List, Optional, Tuple, Union

import grpc

from ttr.errors import TtrError
from ttr.health.v1 import health_pb2, health_pb2_grpc


@dataclass
class ChannelOptions:
    """Transport settings of a channel; every field has the C++ client's default."""

    #: HOST:PORT of the server.
    address: str = "127.0.0.1:50051"
    #: Use TLS. Default False (plaintext, for loopback and private networks).
    tls: bool = False
    #: PEM root certificates to trust; None = the system roots. Only with tls.
    root_certs: Optional[bytes] = None
    #: A PEM file to read root_certs from (used when root_certs is None).
    root_certs_file: Optional[Union[str, Path]] = None
    #: Name checked against the server certificate instead of the host; None = the host.
    server_name: Optional[str] = None
    #: Bearer token sent as "authorization: Bearer <token>" on every call (the
    #: metadata the servers' --auth_tokens_file checks); None = none. Needs tls.
    token: Optional[str] = None
    #: Client-side round_robin over every address the name resolves to. Default pick_first.
    round_robin: bool = False
    #: Largest message either way, bytes. Default 64 MiB.
    max_message_bytes: int = 64 << 20


def new_channel(options: ChannelOptions) -> grpc.Channel:
    """A channel for ``options``; the caller closes it.

    Raises TtrError(INVALID_ARGUMENT) for an empty address or a token without TLS
    (tokens never travel in plaintext), and when root_certs_file cannot be read.
    """
    if not options.address:
        raise TtrError.invalid_argument("address: empty")
    if options.token and not options.tls:
        raise TtrError.invalid_argument("token: needs TLS (tls=True); tokens never travel in plaintext")
    args: List[Tuple[str, Union[str, int]]] = [
        ("grpc.max_receive_message_length", options.max_message_bytes),
        ("grpc.max_send_message_length", options.max_message_bytes),
    ]
    if options.round_robin:
        args.append(("grpc.lb_policy_name", "round_robin"))
    if not options.tls:
        return grpc.insecure_channel(options.address, options=args)
    if options.server_name:
        args.append(("grpc.ssl_target_name_override", options.server_name))
    roots = options.root_certs
    if roots is None and options.root_certs_file is not None:
        try:
            roots = Path(options.root_certs_file).read_bytes()
        except OSError as e:
            raise TtrError.invalid_argument(f"root_certs_file: {e}") from e
    credentials = grpc.ssl_channel_credentials(root_certificates=roots)
    if options.token:
        credentials = grpc.composite_channel_credentials(
            credentials, grpc.access_token_call_credentials(options.token))
    return grpc.secure_channel(options.address, credentials, options=args)


def wait_until_serving(channel: grpc.Channel, service: str = "ttr.v1.SessionService",
                       timeout: float = 20.0) -> None:
    """Polls grpc.health.v1.Health/Check until ``service`` is SERVING.

    Raises TtrError(DEADLINE_EXCEEDED) with the last status seen after ``timeout`` s.
    """
    stub = health_pb2_grpc.HealthStub(channel)
    deadline = time.monotonic() + timeout
    last = "no answer"
    while True:
        remaining = deadline - time.monotonic()
        if remaining <= 0:
            raise TtrError(grpc.StatusCode.DEADLINE_EXCEEDED,
                           f"{service}: not SERVING within {timeout} s ({last})")
        try:
            reply = stub.Check(health_pb2.HealthCheckRequest(service=service),
                               timeout=min(remaining, 2.0), wait_for_ready=True)
            if reply.status == health_pb2.HealthCheckResponse.SERVING:
                return
            last = health_pb2.HealthCheckResponse.ServingStatus.Name(reply.status)
        except grpc.RpcError as e:
            last = f"{e.code().name}: {e.details()}"
        time.sleep(min(0.05, max(deadline - time.monotonic(), 0)))
