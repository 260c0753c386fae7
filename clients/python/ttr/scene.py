"""What the robot sees, as plain dataclasses: boxes, regions and the scene proto.

Boxes follow DenseCap: ``[x, y, w, h]`` in pixels, top-left origin (DESIGN.md 4).
The dataclasses are immutable; ``make_scene`` turns them (or image bytes) into a
``ttr.v1.Scene``. Checks here are only the ones that keep a message well formed;
the server validates the rest and names the field it rejects.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping, Optional, Sequence, Tuple, Union

from ttr.errors import TtrError
from ttr.v1 import common_pb2


@dataclass(frozen=True)
class Box:
    """An axis-aligned box in pixels: left x, top y, width w, height h."""

    x: float
    y: float
    w: float
    h: float

    @classmethod
    def from_list(cls, xywh: Sequence[float]) -> "Box":
        """A box from DenseCap's ``[x, y, w, h]``; INVALID_ARGUMENT unless 4 numbers."""
        if len(xywh) != 4:
            raise TtrError.invalid_argument(f"box: need [x, y, w, h], got {list(xywh)}")
        return cls(*(float(v) for v in xywh))

    def to_proto(self) -> common_pb2.Box:
        return common_pb2.Box(x=self.x, y=self.y, w=self.w, h=self.h)


@dataclass(frozen=True)
class Region:
    """One dense-caption region that the robot's own captioner produced."""

    box: Box
    caption: str
    score: float = 1.0

    @classmethod
    def from_json(cls, obj: Mapping[str, Any]) -> "Region":
        """A region from the datasets' JSON: ``{"box": [x, y, w, h], "caption": ..., "score": ...}``."""
        return cls(Box.from_list(obj["box"]), str(obj["caption"]), float(obj.get("score", 1.0)))

    def to_proto(self) -> common_pb2.Region:
        return common_pb2.Region(box=self.box.to_proto(), caption=self.caption, score=self.score)


@dataclass(frozen=True)
class ImageSize:
    """Pixel size of the image the regions refer to (0 = unknown)."""

    width: int
    height: int

    def to_proto(self) -> common_pb2.ImageSize:
        return common_pb2.ImageSize(width=self.width, height=self.height)


ImageSizeLike = Union[ImageSize, Tuple[int, int]]


def make_scene(regions: Optional[Sequence[Region]] = None, image: Optional[bytes] = None,
               image_size: Optional[ImageSizeLike] = None) -> common_pb2.Scene:
    """A ``ttr.v1.Scene`` holding either regions or encoded image bytes (JPEG/PNG).

    Raises TtrError(INVALID_ARGUMENT) when both or neither are given.
    """
    if (regions is None) == (image is None):
        raise TtrError.invalid_argument("scene: give exactly one of regions or image")
    scene = common_pb2.Scene()
    if image is not None:
        scene.image = bytes(image)
    else:
        scene.regions.SetInParent()  # An empty list is still a regions scene.
        scene.regions.regions.extend(r.to_proto() for r in regions)  # type: ignore[union-attr]
    if image_size is not None:
        size = image_size if isinstance(image_size, ImageSize) else ImageSize(*image_size)
        scene.image_size.CopyFrom(size.to_proto())
    return scene
