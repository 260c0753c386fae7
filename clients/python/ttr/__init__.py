"""Python client of the Talk-to-Resolve (ttr) back end.

A robot holds one :class:`RobotClient` per conversation and sends it turns:

    from ttr import RobotClient, Region, Box
    robot = RobotClient("robot-7", "127.0.0.1:50051")
    r = robot.instruct("bring me the cup", regions=[Region(Box(92, 210, 58, 70), "a red cup")])
    if r.HasField("question"):
        r = robot.answer("the white one")

The protobuf and gRPC stubs (``ttr.v1.*_pb2``, ``ttr.health.v1``) are generated
from proto/ by ``clients/python/gen_stubs.py`` and are not in the source tree: put
the generated directory on sys.path (PYTHONPATH), or install the package, which
generates them at build time. In a source checkout <repo>/build/python (where the
CMake build writes them) is found without help.
"""

import pkgutil as _pkgutil
from pathlib import Path as _Path

# Generated stubs live in another directory named ttr/ (e.g. build/python/ttr);
# extend_path adds every such directory on sys.path to this package.
__path__ = _pkgutil.extend_path(__path__, __name__)
_HERE = _Path(__file__).resolve().parent
if (_HERE.parent / "gen_stubs.py").is_file():  # A source checkout: clients/python/ttr.
    _build_stubs = _HERE.parents[2] / "build" / "python" / "ttr"
    if _build_stubs.is_dir() and str(_build_stubs) not in __path__:
        __path__.append(str(_build_stubs))

try:
    from ttr.v1 import session_pb2 as _session_pb2  # noqa: F401
except ImportError as _e:  # pragma: no cover - depends on the environment
    raise ImportError(
        "ttr: the generated stubs (ttr.v1.session_pb2) were not found: run "
        "'python3 clients/python/gen_stubs.py --out build/python' and put build/python "
        f"on PYTHONPATH ({_e})") from _e

from ttr.channel import ChannelOptions, new_channel, wait_until_serving
from ttr.errors import TtrError
from ttr.robot_client import RobotClient, RobotClientOptions
from ttr.scene import Box, ImageSize, Region, make_scene

__all__ = [
    "Box", "ChannelOptions", "ImageSize", "Region", "RobotClient", "RobotClientOptions",
    "TtrError", "make_scene", "new_channel", "wait_until_serving",
]
__version__ = "0.1.0"
