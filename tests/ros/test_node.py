"""``fgnl ros`` in one process, a fake robot and a walking person in another, over localhost.

The fake (tests/ros/fake_robot.py) publishes the AWS small house on /map, the robot's pose
and the person; it sends a command that names nothing ("Go to the zoo."), then "Follow the
person to the kitchen."; it drives the robot towards each goal the node publishes. The test
reads what the fake saw: the bad command rejected with its one-line error, plans and goals
arriving, goals behind the walking person, and the robot brought along behind them.
"""

from __future__ import annotations

import json
import os
import platform
import signal
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

if platform.system() != "Linux" or platform.machine() != "x86_64":
    pytest.skip(
        "the ros-rclpy wheels exist for x86_64 Linux only "
        f"(this is {platform.system()} {platform.machine()})",
        allow_module_level=True,
    )

HERE = Path(__file__).parent


@pytest.fixture(scope="module")
def seen(tmp_path_factory):
    import rclpy  # noqa: F401  (the ros extra must be installed: pip install -e '.[ros]')

    from factorgraph_nl.world.places import builtin_places_path

    out = tmp_path_factory.mktemp("node") / "seen.json"
    env = dict(os.environ)
    env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    env["ROS_DOMAIN_ID"] = str(1 + os.getpid() % 100)  # apart from any other test run here
    env.pop("ROS_LOCALHOST_ONLY", None)
    places = str(builtin_places_path("aws-small-house"))
    node = subprocess.Popen(
        [sys.executable, "-m", "factorgraph_nl.cli", "ros", "--places", places],
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    try:
        fake = subprocess.run(
            [sys.executable, str(HERE / "fake_robot.py"), str(out)],
            env=env,
            capture_output=True,
            text=True,
            timeout=240,
        )
    finally:
        alive = node.poll() is None
        node.send_signal(signal.SIGINT)
        try:
            log, _ = node.communicate(timeout=20)
        except subprocess.TimeoutExpired:
            node.kill()
            log, _ = node.communicate()
    assert fake.returncode == 0, fake.stderr[-3000:]
    data = json.loads(out.read_text())
    data["node_alive"], data["node_log"], data["node_status"] = alive, log, node.returncode
    return data


def test_a_bad_command_is_rejected_with_one_line_and_the_node_lives_on(seen):
    rejected = [s for s in seen["statuses"] if s["status"] == "rejected"]
    assert rejected, seen["node_log"][-2000:]
    error = rejected[0]["error"]
    assert "'the zoo'" in error and "fix:" in error and "\n" not in error
    assert seen["node_alive"], seen["node_log"][-2000:]
    assert any(s["status"] == "running" for s in seen["statuses"])


def test_plans_and_goals_arrive_and_the_status_names_the_grounding(seen):
    assert seen["phase"] == "running", seen["node_log"][-2000:]
    assert seen["plans"] >= 5 and len(seen["goals"]) >= 5
    running = [s for s in seen["statuses"] if s["status"] == "running" and s["groundings"]]
    assert running, seen["statuses"][-3:]
    assert running[-1]["sdcs"][0]["verb"] == "follow"
    assert {"sdc": 0, "landmark": {"kind": "person", "name": "person"}} in running[-1]["groundings"]


def _heading(track, t):
    """The person's walking direction and speed at time t (displacement over +-0.5 s)."""
    times = np.array([row["t"] for row in track])
    xy = np.array([row["person"] for row in track])
    before, after = (
        np.interp(t - 0.5, times, np.arange(len(times))),
        np.interp(t + 0.5, times, np.arange(len(times))),
    )
    a, b = xy[round(before)], xy[round(after)]
    step = b - a
    speed = float(np.hypot(*step)) / max(times[round(after)] - times[round(before)], 1e-9)
    return (step / max(np.hypot(*step), 1e-9)), speed


def test_goals_lead_the_robot_behind_the_walking_person(seen):
    track = seen["track"]
    behind, walking = 0, 0
    for goal in seen["goals"]:
        heading, speed = _heading(track, goal["t"])
        if speed < 0.1:
            continue
        walking += 1
        ahead = float(np.dot(np.array(goal["goal"]) - np.array(goal["person"]), heading))
        behind += ahead <= 0.3
    assert walking >= 5
    assert behind / walking >= 0.7, (behind, walking)
    # Driving to those goals, the robot came along behind: at most 0.3 m ahead of the person
    # along their heading on 70% of the steps they walk, within 4 m once it caught up, and
    # close at the end.
    behind, walking = 0, 0
    for row in track:
        heading, speed = _heading(track, row["t"])
        if speed >= 0.1:
            walking += 1
            behind += float(np.dot(np.subtract(row["robot"], row["person"]), heading)) <= 0.3
    assert behind / walking >= 0.7, (behind, walking)
    d = [np.hypot(*np.subtract(row["robot"], row["person"])) for row in track]
    late = d[len(d) // 3 :]
    assert np.mean(np.array(late) <= 4.0) >= 0.75
    assert d[-1] <= 3.0


def test_the_run_completes_and_ctrl_c_ends_the_node_cleanly(seen):
    assert seen["statuses"][-1]["status"] == "completed", seen["statuses"][-1]
    assert "internal error" not in seen["node_log"] and "Traceback" not in seen["node_log"]
    assert seen["node_status"] == 0, seen["node_log"][-2000:]
