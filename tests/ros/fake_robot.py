"""A fake robot and a walking person, as a ROS 2 process of its own (for test_node.py).

On the AWS small house (the ``aws_follow`` scenario's start): publishes ``/map``, the robot's
pose and the person (a marker whose text is ``person``) at 10 Hz; sends a bad command, then
"Follow the person to the kitchen."; once the node runs it, the person walks to the kitchen
at 0.7 m/s along the roadmap and the robot drives towards each goal on ``/goal_pose`` at
1 m/s along the roadmap (as a navigator would). Everything seen is written as JSON to the
file given as the first argument. Ends when the node reports the run over, or at a deadline.
"""

from __future__ import annotations

import json
import sys
import time

import numpy as np
import rclpy
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import OccupancyGrid, Path
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from std_msgs.msg import String
from visualization_msgs.msg import MarkerArray

from factorgraph_nl.ros import messages as msgs
from factorgraph_nl.sim.scenario import builtin_scenario_path, load_scenario

BAD_COMMAND = "Go to the zoo."
COMMAND = "Follow the person to the kitchen."
PERSON_SPEED, ROBOT_SPEED, DT = 0.7, 1.0, 0.1
DEADLINE = 150.0  # s of wall time in all
RUN_LIMIT = 75.0  # s of wall time after the command


def walk(path: np.ndarray, xy: np.ndarray, distance: float) -> tuple[np.ndarray, np.ndarray]:
    """Move ``distance`` along ``path`` (which starts near ``xy``); the rest of the path."""
    while len(path) and distance > 0:
        step = path[0] - xy
        length = float(np.hypot(*step))
        if length <= distance:
            xy, path, distance = path[0].copy(), path[1:], distance - length
        else:
            return xy + step * (distance / length), path
    return xy, path


def main(out_path: str) -> None:
    scenario = load_scenario(builtin_scenario_path("aws_follow"))
    world = scenario.load_world()
    robot = np.asarray(scenario.resolve(scenario.robot_at, world), dtype=float)
    person = np.asarray(scenario.resolve(scenario.people[0].at, world), dtype=float)
    kitchen = world.roadmap.free_point_in(world.places.place("kitchen"))
    person_path = np.asarray(world.roadmap.route(person, kitchen), dtype=float)

    rclpy.init()
    node = rclpy.create_node("fake_robot")
    latched = QoSProfile(
        depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL
    )
    pub_map = node.create_publisher(OccupancyGrid, "/map", latched)
    pub_pose = node.create_publisher(PoseStamped, "/robot_pose", 10)
    pub_people = node.create_publisher(MarkerArray, "/people", 10)
    pub_command = node.create_publisher(String, "/fgnl/command", 10)
    seen = {"statuses": [], "goals": [], "plans": 0, "track": [], "commands": []}
    state = {"goal": None, "route": np.zeros((0, 2)), "walking": False, "t0": None}

    def now() -> float:
        return time.monotonic() - state["t0"] if state["t0"] is not None else 0.0

    def on_status(message: String) -> None:
        seen["statuses"].append({"wall": now(), **json.loads(message.data)})

    def on_goal(message: PoseStamped) -> None:
        goal = np.array([message.pose.position.x, message.pose.position.y])
        seen["goals"].append({"t": now(), "goal": goal.tolist(), "person": person.tolist()})
        state["goal"] = goal
        state["route"] = np.asarray(world.roadmap.route(robot, goal), dtype=float)

    def on_plan(message: Path) -> None:
        seen["plans"] += 1

    node.create_subscription(String, "/fgnl/status", on_status, latched)
    node.create_subscription(PoseStamped, "/goal_pose", on_goal, 10)
    node.create_subscription(Path, "/plan", on_plan, 10)
    pub_map.publish(msgs.serialize(msgs.occupancy_grid(world.map)))

    started = time.monotonic()
    phase = "wait_ready"
    while time.monotonic() - started < DEADLINE:
        tick = time.monotonic()
        rclpy.spin_once(node, timeout_sec=0.0)
        last = seen["statuses"][-1]["status"] if seen["statuses"] else None
        if phase == "wait_ready" and last == "idle":
            pub_command.publish(String(data=BAD_COMMAND))
            seen["commands"].append(BAD_COMMAND)
            phase = "wait_rejected"
        elif phase == "wait_rejected" and last == "rejected":
            pub_command.publish(String(data=COMMAND))
            seen["commands"].append(COMMAND)
            phase = "wait_running"
        elif phase == "wait_running" and last == "running":
            phase, state["t0"] = "running", time.monotonic()
        elif phase == "running":
            if now() > 2.0:  # the person sets off two seconds after the command
                person, person_path = walk(person_path, person, PERSON_SPEED * DT)
            robot, state["route"] = walk(state["route"], robot, ROBOT_SPEED * DT)
            seen["track"].append({"t": now(), "robot": robot.tolist(), "person": person.tolist()})
            if last in ("completed", "failed", "timeout") or now() > RUN_LIMIT:
                break
        stamp = now()
        pub_pose.publish(msgs.serialize(msgs.pose_stamped(stamp, robot)))
        pub_people.publish(msgs.serialize(msgs.people_markers(stamp, {"person": person})))
        time.sleep(max(0.0, DT - (time.monotonic() - tick)))
    seen["phase"] = phase
    with open(out_path, "w", encoding="utf-8") as out:
        json.dump(seen, out)
    node.destroy_node()
    rclpy.shutdown()


if __name__ == "__main__":
    main(sys.argv[1])
