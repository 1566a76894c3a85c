"""A rosbag2 (MCAP storage) of a run, for Foxglove, RViz or ``ros2 bag play``.

:func:`write_bag` turns a run's :class:`~factorgraph_nl.sim.trace.Trace` (with the routes the
robot was given, :attr:`~factorgraph_nl.sim.trace.Trace.plans`) and its world into these
topics, stamped with the run's own clock (seconds since its start):

- ``/map`` (``nav_msgs/msg/OccupancyGrid``): one, at 0 s, offered transient local;
- ``/fgnl/markers`` (``visualization_msgs/msg/MarkerArray``): one, at 0 s: the places and
  their names;
- ``/robot_pose`` (``geometry_msgs/msg/PoseStamped``): one per simulation step;
- ``/people`` (``visualization_msgs/msg/MarkerArray``): one per step, a cylinder per person
  whose ``text`` is the name;
- ``/plan`` (``nav_msgs/msg/Path``): one per route the robot was given (each re-plan);
- ``/goal_pose`` (``geometry_msgs/msg/PoseStamped``): one per route, the point ahead on it;
- ``/fgnl/status`` (``std_msgs/msg/String``): JSON at the start, at each clause change and
  at the end (with the verdict).

:func:`bag_topics` reads a bag back: every topic's type and message count.

Examples
--------
>>> import tempfile, pathlib
>>> from factorgraph_nl.sim.trace import Trace, TraceStep
>>> from factorgraph_nl.world import load_world
>>> trace = Trace("Stay.", (), "willow", 0.1, "completed", (TraceStep(0.0, (1.0, 1.0)),))
>>> folder = pathlib.Path(tempfile.mkdtemp()) / "run"
>>> counts = write_bag(folder, trace, load_world("willow"))
>>> bag_topics(folder)["/robot_pose"]
('geometry_msgs/msg/PoseStamped', 1)
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

from factorgraph_nl.errors import FgnlError
from factorgraph_nl.ros import messages as msgs
from factorgraph_nl.ros.markers import place_markers
from factorgraph_nl.ros.status import goal_along, status_json
from factorgraph_nl.ros.topics import (
    GOAL,
    MAP,
    MARKERS,
    PEOPLE,
    PLAN,
    ROBOT_POSE,
    STATUS,
    TOPICS,
)

__all__ = ["BAG_TOPICS", "GOAL_LOOKAHEAD", "bag_topics", "check_bag_folder", "write_bag"]

#: The topics a bag of a run holds, in the order they are added.
BAG_TOPICS = (MAP, MARKERS, ROBOT_POSE, PEOPLE, PLAN, GOAL, STATUS)
#: How far along a plan its goal lies (m): about two seconds at the robot's top speed.
GOAL_LOOKAHEAD = 2.5


def check_bag_folder(folder: str | os.PathLike[str], *, option: str = "--bag") -> Path:
    """Check before a run that a bag can be written at ``folder`` (a new folder).

    Examples
    --------
    >>> import tempfile
    >>> check_bag_folder(tempfile.mkdtemp())  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.FgnlError: bag folder already exists ...
    """
    folder = Path(folder)
    if folder.exists():
        raise FgnlError(
            "bag folder already exists",
            value=str(folder),
            fix=f"give {option} a new folder name (rosbag2 writes a folder of its own)",
        )
    parent = folder.parent if str(folder.parent) else Path(".")
    if not parent.is_dir():
        raise FgnlError(
            "bag folder's parent does not exist",
            value=str(parent),
            fix=f"create {parent} first or choose another {option}",
        )
    if not os.access(parent, os.W_OK):
        raise FgnlError(
            "cannot write into the bag folder's parent",
            value=str(parent),
            fix=f"choose a writable place for {option}",
        )
    msgs.typestore()  # rosbags installed? (a one-line error naming the extra if not)
    return folder


def _latched() -> Any:
    from rosbags.interfaces import (
        Qos,
        QosDurability,
        QosHistory,
        QosLiveliness,
        QosReliability,
        QosTime,
    )

    never = QosTime(0, 0)
    return Qos(
        QosHistory.KEEP_LAST,
        1,
        QosReliability.RELIABLE,
        QosDurability.TRANSIENT_LOCAL,
        never,
        never,
        QosLiveliness.AUTOMATIC,
        never,
        False,
    )


def write_bag(
    folder: str | os.PathLike[str],
    trace: Any,
    world: Any,
    *,
    verdict: str = "",
    replace: bool = False,
) -> dict[str, int]:
    """Write the run as a rosbag2 folder with MCAP storage; return each topic's count.

    ``world`` gives the map and the places; ``verdict`` (the judge's summary) goes into the
    last status. With ``replace``, a bag already at ``folder`` (a folder holding
    ``metadata.yaml``) is deleted first, as a rerun overwrites its traces.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> from factorgraph_nl.sim.trace import Trace, TraceStep
    >>> from factorgraph_nl.world import load_world
    >>> steps = tuple(TraceStep(0.1 * i, (1.0 + 0.1 * i, 1.0), {"bob": (3.0, 1.0)}, 0)
    ...               for i in range(5))
    >>> trace = Trace("Stay.", (), "willow", 0.1, "completed", steps)
    >>> folder = pathlib.Path(tempfile.mkdtemp()) / "run"
    >>> write_bag(folder, trace, load_world("willow"))["/people"]
    5
    """
    from rosbags.rosbag2 import StoragePlugin, Writer

    if replace and (Path(folder) / "metadata.yaml").is_file():
        import shutil

        shutil.rmtree(folder)
    folder = check_bag_folder(folder)
    store = msgs.typestore()
    counts = dict.fromkeys(BAG_TOPICS, 0)
    sdcs = list(trace.sdcs)
    groundings = {g.sdc: {"kind": g.kind, "name": g.name} for g in trace.groundings}

    def status(t: float, state: str, active: int, **extra: str) -> Any:
        known = {k: v for k, v in groundings.items() if k <= active}
        return msgs.string(
            status_json(
                t=t,
                status=state,
                command=trace.command,
                sdcs=sdcs,
                groundings=known,
                active_sdc=active,
                **extra,
            )
        )

    timeline: list[tuple[float, int, str, Any]] = []  # (t, order, topic, message)
    timeline.append((0.0, 0, MAP, msgs.occupancy_grid(world.map, 0.0)))
    timeline.append((0.0, 1, MARKERS, place_markers(world.places, 0.0)))
    last_active = None
    for step in trace.steps:
        timeline.append((step.t, 2, ROBOT_POSE, msgs.pose_stamped(step.t, step.robot)))
        timeline.append((step.t, 3, PEOPLE, msgs.people_markers(step.t, step.people)))
        if step.active_sdc != last_active:
            timeline.append((step.t, 6, STATUS, status(step.t, "running", step.active_sdc)))
            last_active = step.active_sdc
    for plan in trace.plans:
        timeline.append((plan.t, 4, PLAN, msgs.path(plan.t, plan.xy)))
        x, y, yaw = goal_along(plan.xy, GOAL_LOOKAHEAD)
        timeline.append((plan.t, 5, GOAL, msgs.pose_stamped(plan.t, (x, y), yaw)))
    end = trace.steps[-1] if trace.steps else None
    if end is not None:
        final = status(end.t, trace.status, end.active_sdc, verdict=verdict)
        timeline.append((end.t, 7, STATUS, final))
    timeline.sort(key=lambda item: (item[0], item[1]))

    with Writer(folder, version=9, storage_plugin=StoragePlugin.MCAP) as writer:
        connections = {
            topic: writer.add_connection(
                topic,
                TOPICS[topic],
                typestore=store,
                offered_qos_profiles=[_latched()] if topic in (MAP, MARKERS) else [],
            )
            for topic in BAG_TOPICS
        }
        for t, _, topic, message in timeline:
            writer.write(connections[topic], round(t * 1e9), msgs.serialize(message))
            counts[topic] += 1
    return counts


def bag_topics(folder: str | os.PathLike[str]) -> dict[str, tuple[str, int]]:
    """Each topic of a rosbag2 folder: its message type and how many messages it holds.

    The messages are read and decoded (not just counted from the metadata), so a bag that
    cannot be read back fails here.

    Examples
    --------
    >>> bag_topics("no/such/bag")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.FgnlError: no rosbag2 folder 'no/such/bag'; ...
    """
    from rosbags.rosbag2 import Reader

    folder = Path(folder)
    if not (folder / "metadata.yaml").is_file():
        raise FgnlError(
            "no rosbag2 folder",
            value=str(folder),
            fix="give the folder that fgnl run --bag wrote (it holds metadata.yaml)",
        )
    store = msgs.typestore()
    found: dict[str, tuple[str, int]] = {}
    with Reader(folder) as reader:
        for connection, _, data in reader.messages():
            store.deserialize_cdr(data, connection.msgtype)
            _, count = found.get(connection.topic, (connection.msgtype, 0))
            found[connection.topic] = (connection.msgtype, count + 1)
    return found


def write_run_bag(folder: str | os.PathLike[str], result: Any) -> str:
    """Write a finished run's bag (``fgnl run --bag``); return the line that reports it.

    Examples
    --------
    >>> from types import SimpleNamespace as S
    >>> write_run_bag("no/such/place/bag", S())  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.FgnlError: bag folder's parent does not exist ...
    """
    check_bag_folder(folder)
    counts = write_bag(folder, result.trace, result.world, verdict=result.verdict.summary)
    listed = ", ".join(f"{topic} {n}" for topic, n in counts.items())
    return f"wrote {folder} (rosbag2, MCAP): {listed}"


def check_bags_option(runs_dir: str | None) -> None:
    """``fgnl evaluate --bags`` needs ``--runs`` (where the bags go) and rosbags installed.

    Examples
    --------
    >>> check_bags_option(None)
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.FgnlError: --bags needs --runs; fix: add --runs DIR (each run's bag \
goes to DIR/<scenario>.bag)
    """
    if runs_dir is None:
        raise FgnlError(
            "--bags needs --runs", fix="add --runs DIR (each run's bag goes to DIR/<scenario>.bag)"
        )
    msgs.typestore()
