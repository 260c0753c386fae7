#!/usr/bin/env python3
"""A robot's loop against a running ttr-stack: plays a demo conversation.

Reads a conversation in the format of data/demo/*.json (instruct, observe with
the robot's own regions, the person's answers), sends each turn through
ttr.RobotClient, prints what the robot would say and, at the end, the plan.

    scripts/stack.sh start          # or: build/bin/ttr-stack --address=127.0.0.1:50051
    PYTHONPATH=clients/python python3 clients/python/examples/robot_loop.py \
        --address 127.0.0.1:50051 data/demo/1-two-cups.json

Exits 0 when the object is grounded and the plan is complete, 1 otherwise.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any, Dict, List

from ttr import ChannelOptions, Region, RobotClient, TtrError
from ttr.v1 import common_pb2, session_pb2

REPO = Path(__file__).resolve().parents[3]


def short(enum: Any, value: int) -> str:
    """AMBIGUITY_STATE_AA -> AA, SESSION_STATE_GROUNDED -> GROUNDED."""
    name = enum.Name(value)
    return name.split("_STATE_")[-1] if "_STATE_" in name else name.split("_TYPE_")[-1]


def describe_plan(plan: common_pb2.Plan) -> List[str]:
    lines = []
    for action in plan.actions:
        args = []
        for a in action.arguments:
            where = a.WhichOneof("grounding")
            if where == "object":
                b = a.object.box
                args.append(f"{a.text} = '{a.object.caption}' at [{b.x:g}, {b.y:g}, {b.w:g}, {b.h:g}]")
            elif where == "location":
                args.append(f"{a.text} = {a.location.name} ({a.location.x:g}, {a.location.y:g})")
            else:
                args.append(f"{a.text} (not grounded)")
        lines.append(f"{short(common_pb2.ActionType, action.type)}({'; '.join(args)})")
    return lines


def scene_args(observe: Dict[str, Any]) -> Dict[str, Any]:
    image = observe.get("image", {})
    return {"regions": [Region.from_json(r) for r in observe["regions"]],
            "image_size": (image.get("width", 0), image.get("height", 0))}


def play(robot: RobotClient, turns: List[Dict[str, Any]], instruct_with_scene: bool) -> session_pb2.ResolveResponse:
    # An instruct turn is a string, or {"instruction": ..., "regions": ..., "image": ...}.
    turns = [{"instruct": t["instruct"]["instruction"], "scene": t["instruct"]}
             if isinstance(t.get("instruct"), dict) else t for t in turns]
    if instruct_with_scene and len(turns) > 1 and "instruct" in turns[0] and "observe" in turns[1]:
        turns = [{"instruct": turns[0]["instruct"], "scene": turns[1]["observe"]}] + turns[2:]
    response = session_pb2.ResolveResponse()
    for turn in turns:
        if "instruct" in turn:
            print(f"person> {turn['instruct']}")
            extra = scene_args(turn["scene"]) if "scene" in turn else {}
            response = robot.instruct(turn["instruct"], **extra)
        elif "observe" in turn:
            print(f"robot sees {len(turn['observe']['regions'])} regions")
            response = robot.observe(**scene_args(turn["observe"]))
        elif "answer" in turn:
            print(f"person> {turn['answer']}")
            response = robot.answer(turn["answer"])
        print(f"robot>  {response.say or '(nothing to say)'}   "
              f"[turn {response.turn}, {short(session_pb2.SessionState, response.session_state)}, "
              f"{short(common_pb2.AmbiguityState, response.state)}]")
    return response


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("conversation", nargs="?", default=str(REPO / "data/demo/1-two-cups.json"))
    parser.add_argument("--address", default="127.0.0.1:50051", help="ttr-stack HOST:PORT")
    parser.add_argument("--robot_id", default=None, help="default: the file's robot_id")
    parser.add_argument("--instruct_with_scene", action="store_true",
                        help="send the first observed scene with the instruction (one turn less)")
    parser.add_argument("--tls", action="store_true")
    parser.add_argument("--root_certs", default=None, help="PEM file of the roots to trust")
    parser.add_argument("--token", default=None, help="bearer token (needs --tls)")
    args = parser.parse_args()

    conversation = json.loads(Path(args.conversation).read_text())
    channel = ChannelOptions(address=args.address, tls=args.tls, root_certs_file=args.root_certs,
                             token=args.token)
    try:
        with RobotClient(args.robot_id or conversation.get("robot_id", "robot-1"), channel) as robot:
            robot.end()  # Start from a clean slate if this robot had a conversation.
            last = play(robot, conversation["turns"], args.instruct_with_scene)
            if last.WhichOneof("outcome") == "plan":
                print("plan:" + "".join(f"\n  {line}" for line in describe_plan(last.plan)))
            elif last.WhichOneof("outcome") == "abort_reason":
                print(f"aborted: {last.abort_reason}")
            robot.end()
    except TtrError as e:
        print(f"robot_loop: {e}", file=sys.stderr)
        return 2
    grounded = last.session_state == session_pb2.SESSION_STATE_GROUNDED and last.plan.complete
    return 0 if grounded else 1


if __name__ == "__main__":
    sys.exit(main())
