"""TLS with a root certificate and bearer tokens against a real ttr-stack."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path
from typing import Iterator, Optional, Tuple

import grpc
import pytest

from conftest import Stack

from ttr import ChannelOptions, RobotClient, RobotClientOptions, TtrError

pytestmark = pytest.mark.skipif(shutil.which("openssl") is None, reason="needs openssl")


@pytest.fixture(scope="module")
def tls_stack(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Tuple[Stack, bytes]]:
    """A ttr-stack serving TLS with a self-signed certificate made here, and tokens."""
    d: Path = tmp_path_factory.mktemp("tls")
    subprocess.run(["openssl", "req", "-x509", "-newkey", "rsa:2048", "-nodes", "-days", "2",
                    "-subj", "/CN=localhost", "-addext", "subjectAltName=DNS:localhost,IP:127.0.0.1",
                    "-keyout", str(d / "key.pem"), "-out", str(d / "cert.pem")],
                   check=True, capture_output=True, timeout=60)
    (d / "tokens").write_text("# token name\ntok-robot-1 robot-1\n")
    server = Stack([f"--tls_cert={d / 'cert.pem'}", f"--tls_key={d / 'key.pem'}",
                    f"--auth_tokens_file={d / 'tokens'}"])
    yield server, (d / "cert.pem").read_bytes()
    assert server.stop() == 0


def instruct_with(stack: Stack, roots: bytes, token: Optional[str]) -> int:
    channel = ChannelOptions(address=stack.address, tls=True, root_certs=roots, token=token)
    with RobotClient("robot-1", channel, RobotClientOptions(max_attempts=1, deadline=10)) as robot:
        return robot.instruct("bring me the cup").turn


def test_a_known_token_gets_through(tls_stack: Tuple[Stack, bytes]) -> None:
    stack, roots = tls_stack
    assert instruct_with(stack, roots, "tok-robot-1") >= 1


@pytest.mark.parametrize("token", [None, "tok-unknown"])
def test_a_missing_or_unknown_token_is_unauthenticated(
        tls_stack: Tuple[Stack, bytes], token: Optional[str]) -> None:
    stack, roots = tls_stack
    with pytest.raises(TtrError) as error:
        instruct_with(stack, roots, token)
    assert error.value.code == grpc.StatusCode.UNAUTHENTICATED
    assert "authorization" in error.value.message


def test_a_certificate_not_trusted_fails(tls_stack: Tuple[Stack, bytes],
                                         tmp_path: Path) -> None:
    stack, _ = tls_stack
    subprocess.run(["openssl", "req", "-x509", "-newkey", "rsa:2048", "-nodes", "-days", "2",
                    "-subj", "/CN=other", "-keyout", str(tmp_path / "k.pem"),
                    "-out", str(tmp_path / "other.pem")], check=True, capture_output=True, timeout=60)
    with pytest.raises(TtrError) as error:
        instruct_with(stack, (tmp_path / "other.pem").read_bytes(), "tok-robot-1")
    assert error.value.code == grpc.StatusCode.UNAVAILABLE
