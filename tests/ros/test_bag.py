"""``fgnl run --bag``: a rosbag2 (MCAP) of a run that reads back with every topic."""

from __future__ import annotations

import json

import numpy as np
import pytest

pytest.importorskip("rosbags", reason="the bag extra is not installed: pip install -e '.[bag]'")

from factorgraph_nl.cli import main
from factorgraph_nl.ros.bag import bag_topics


def _messages(folder, topic):
    from rosbags.rosbag2 import Reader

    from factorgraph_nl.ros.messages import typestore

    store = typestore()
    with Reader(folder) as reader:
        wanted = [c for c in reader.connections if c.topic == topic]
        return [store.deserialize_cdr(d, c.msgtype) for c, _, d in reader.messages(wanted)]


@pytest.fixture(scope="module")
def bag(tmp_path_factory):
    root = tmp_path_factory.mktemp("bag")
    folder, trace = root / "run.bag", root / "run.json"
    status = main(["run", "Go to the kitchen.", "--bag", str(folder), "--trace", str(trace)])
    assert status == 0
    return folder, json.loads(trace.read_text())


def test_every_topic_reads_back_with_its_type_and_count(bag):
    folder, trace = bag
    topics = bag_topics(folder)
    steps = len(trace["steps"])
    assert {t: kind for t, (kind, _) in topics.items()} == {
        "/map": "nav_msgs/msg/OccupancyGrid",
        "/fgnl/markers": "visualization_msgs/msg/MarkerArray",
        "/robot_pose": "geometry_msgs/msg/PoseStamped",
        "/people": "visualization_msgs/msg/MarkerArray",
        "/plan": "nav_msgs/msg/Path",
        "/goal_pose": "geometry_msgs/msg/PoseStamped",
        "/fgnl/status": "std_msgs/msg/String",
    }
    assert topics["/map"][1] == 1
    assert topics["/robot_pose"][1] == steps
    assert topics["/people"][1] == steps
    # A plan a second for a run of tens of seconds (the controller re-plans every second).
    assert steps / 10 / 3 < topics["/plan"][1] <= steps / 10 + 1
    assert topics["/goal_pose"][1] == topics["/plan"][1]
    assert topics["/fgnl/status"][1] >= 2


def test_poses_and_people_are_the_traces(bag):
    folder, trace = bag
    poses = _messages(folder, "/robot_pose")
    xy = np.array([[p.pose.position.x, p.pose.position.y] for p in poses])
    assert np.allclose(xy, [s["robot"] for s in trace["steps"]])
    people = _messages(folder, "/people")
    last = {m.text: [m.pose.position.x, m.pose.position.y] for m in people[-1].markers}
    want = trace["steps"][-1]["people"]
    assert set(last) == set(want) == {"person"}
    assert np.allclose(last["person"], want["person"])


def test_map_and_plans_are_in_the_map_frame(bag):
    from factorgraph_nl.world import load_world

    folder, _ = bag
    grid = _messages(folder, "/map")[0]
    world = load_world("willow")
    assert (grid.info.height, grid.info.width) == world.map.shape
    assert grid.info.resolution == pytest.approx(world.map.resolution)
    assert np.array_equal(grid.data.reshape(world.map.shape), world.map.grid)
    for plan in _messages(folder, "/plan"):
        assert plan.header.frame_id == "map" and len(plan.poses) >= 2
    # The last plan ends in the kitchen.
    end = _messages(folder, "/plan")[-1].poses[-1].pose.position
    assert world.places.place("kitchen").contains(np.array([end.x, end.y]))


def test_the_last_status_holds_the_outcome_and_verdict(bag):
    folder, _ = bag
    statuses = [json.loads(m.data) for m in _messages(folder, "/fgnl/status")]
    assert statuses[0]["status"] == "running"
    assert statuses[-1]["status"] == "completed"
    assert statuses[-1]["verdict"].startswith("obeyed")
    assert statuses[-1]["groundings"] == [
        {"sdc": 0, "landmark": {"kind": "place", "name": "kitchen"}}
    ]


def test_an_existing_bag_folder_is_refused_before_the_run(tmp_path, capsys):
    assert main(["run", "Go to the kitchen.", "--bag", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "bag folder already exists" in err and "simulating" not in err


def test_evaluate_writes_a_bag_beside_every_trace(tmp_path):
    from factorgraph_nl.evaluation.corpus import load_corpus
    from factorgraph_nl.evaluation.runner import evaluate_entry

    entry = next(e for e in load_corpus() if e.id == "go_aws_bathroom")
    evaluate_entry(entry, demonstrators=False, runs_dir=str(tmp_path), bags=True)
    trace = json.loads((tmp_path / "go_aws_bathroom.json").read_text())
    topics = bag_topics(tmp_path / "go_aws_bathroom.bag")
    assert topics["/robot_pose"] == ("geometry_msgs/msg/PoseStamped", len(trace["steps"]))
    assert topics["/plan"][1] >= 1
    # A rerun overwrites the bag, as it does the trace.
    evaluate_entry(entry, demonstrators=False, runs_dir=str(tmp_path), bags=True)
    assert bag_topics(tmp_path / "go_aws_bathroom.bag") == topics


def test_evaluate_bags_without_runs_is_refused_before_the_runs(capsys):
    assert main(["evaluate", "--bags", "--no-demonstrators"]) == 2
    err = capsys.readouterr().err
    assert "--bags needs --runs" in err and "fix: add --runs DIR" in err
