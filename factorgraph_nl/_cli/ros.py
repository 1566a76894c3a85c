"""``fgnl ros``: follow commands on a ROS 2 robot (:mod:`factorgraph_nl.ros.node`).

Needs the ``ros`` extra (``pip install 'factorgraph_nl[ros]'``). Every option is also a ROS
parameter of the same name with ``_`` for ``-`` (``--ros-args -p places:=home.places.yaml``).
"""

from __future__ import annotations

import click

from factorgraph_nl.ros.node import POSE_TYPES, NodeOptions

_DEFAULTS = NodeOptions()


@click.command("ros", context_settings={"ignore_unknown_options": True})
@click.option("--map", "map_name", default="", help="A map file or built-in name (default: /map).")
@click.option("--places", default="", help="The places file (places@1 YAML).")
@click.option(
    "--robot-pose-topic", default=_DEFAULTS.robot_pose_topic, show_default=True, help="Pose topic."
)
@click.option(
    "--robot-pose-type",
    type=click.Choice(sorted(POSE_TYPES)),
    default=_DEFAULTS.robot_pose_type,
    show_default=True,
    help="The pose topic's message type.",
)
@click.option("--people-topic", default=_DEFAULTS.people_topic, show_default=True)
@click.option("--people-poses-topic", default=_DEFAULTS.people_poses_topic, show_default=True)
@click.option("--command-topic", default=_DEFAULTS.command_topic, show_default=True)
@click.option("--backend", default="", help="Inference backend (default: the controller's).")
@click.option(
    "--goal-lookahead",
    type=float,
    default=_DEFAULTS.goal_lookahead,
    show_default=True,
    help="How far along the plan the goal on /goal_pose lies (m).",
)
@click.option("--max-time", type=float, default=_DEFAULTS.max_time, show_default=True)
@click.option("--speaker", default="", help="The person who speaks (who 'me' is).")
@click.argument("ros_args", nargs=-1, type=click.UNPROCESSED)
def command(
    map_name: str,
    places: str,
    robot_pose_topic: str,
    robot_pose_type: str,
    people_topic: str,
    people_poses_topic: str,
    command_topic: str,
    backend: str,
    goal_lookahead: float,
    max_time: float,
    speaker: str,
    ros_args: tuple[str, ...],
) -> None:
    """Run the ROS 2 node: commands on /fgnl/command, plans on /plan, goals on /goal_pose."""
    from factorgraph_nl.ros.node import run_node

    extra = list(ros_args)
    if extra and extra[0] != "--ros-args":
        raise click.UsageError(
            f"unexpected argument {extra[0]!r}; fix: put ROS arguments after --ros-args"
        )
    options = NodeOptions(
        map=map_name,
        places=places,
        robot_pose_topic=robot_pose_topic,
        robot_pose_type=robot_pose_type,
        people_topic=people_topic,
        people_poses_topic=people_poses_topic,
        command_topic=command_topic,
        backend=backend,
        goal_lookahead=goal_lookahead,
        max_time=max_time,
        speaker=speaker,
    ).check()
    if places:
        from factorgraph_nl.world.places_file import load_places

        load_places(places)  # a bad places file fails here, before ROS starts
    run_node(options, extra)
