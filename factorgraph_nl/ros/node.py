"""``fgnl ros``: the ROS 2 node that follows commands on a robot.

It runs the simulator's controller (through :class:`~factorgraph_nl.ros.live.LiveRun`) on
what the robot observes:

* subscribes to ``/map`` (``nav_msgs/OccupancyGrid``, transient local; or a map file given by
  the ``map`` parameter), the robot's pose (``geometry_msgs/PoseStamped``,
  ``PoseWithCovarianceStamped`` or ``nav_msgs/Odometry``; topic and type are parameters),
  the people (``visualization_msgs/MarkerArray`` on ``/people``, each marker's ``text`` the
  person's name, and ``geometry_msgs/PoseArray`` on ``/people_poses`` for unnamed people) and
  commands (``std_msgs/String`` on ``/fgnl/command``);
* publishes every new plan (``nav_msgs/Path`` on ``/plan``), the next goal along it
  (``geometry_msgs/PoseStamped`` on ``/goal_pose``, which Nav2's navigator takes), a JSON
  status (``std_msgs/String`` on ``/fgnl/status``: the SDCs, their groundings, the active
  clause and the run's status) and markers (places, plan, goal) on ``/fgnl/markers``.

A bad command, or a command before the map and pose have arrived, gets a status
``rejected`` with the one-line error; a failure inside a run ends that run with status
``failed`` and its reason. The node itself never stops on bad input.

Messages are built and read with ``rosbags`` (:mod:`factorgraph_nl.ros.messages`) and pass
through ``rclpy`` as serialized bytes.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

from factorgraph_nl.errors import FgnlError
from factorgraph_nl.ros import messages as msgs
from factorgraph_nl.ros import topics
from factorgraph_nl.ros.markers import place_markers, plan_markers
from factorgraph_nl.ros.status import goal_along, status_json

__all__ = ["POSE_TYPES", "NodeOptions", "run_node"]

#: The robot pose message types the node reads, by the name its parameter takes.
POSE_TYPES = {
    "PoseStamped": "geometry_msgs/msg/PoseStamped",
    "PoseWithCovarianceStamped": "geometry_msgs/msg/PoseWithCovarianceStamped",
    "Odometry": "nav_msgs/msg/Odometry",
}


@dataclass(frozen=True)
class NodeOptions:
    """The node's settings (each is also a ROS parameter of the same name).

    Examples
    --------
    >>> NodeOptions().robot_pose_type
    'PoseStamped'
    """

    map: str = ""
    places: str = ""
    robot_pose_topic: str = topics.ROBOT_POSE
    robot_pose_type: str = "PoseStamped"
    people_topic: str = topics.PEOPLE
    people_poses_topic: str = topics.PEOPLE_POSES
    command_topic: str = topics.COMMAND
    backend: str = ""
    goal_lookahead: float = 2.5
    max_time: float = 600.0
    speaker: str = ""
    robot_radius: float = 0.3
    tick: float = 0.1

    def check(self) -> NodeOptions:
        """Refuse settings that cannot work (one-line FgnlError naming the setting).

        Examples
        --------
        >>> NodeOptions(robot_pose_type="Twist").check()
        Traceback (most recent call last):
        ...
        factorgraph_nl.errors.FgnlError: unknown robot_pose_type 'Twist'; valid choices: \
Odometry, PoseStamped, PoseWithCovarianceStamped; fix: set robot_pose_type to the type of \
the pose topic
        """
        if self.robot_pose_type not in POSE_TYPES:
            raise FgnlError(
                "unknown robot_pose_type",
                value=self.robot_pose_type,
                choices=list(POSE_TYPES),
                fix="set robot_pose_type to the type of the pose topic",
            )
        for name in ("goal_lookahead", "max_time", "tick"):
            if not getattr(self, name) > 0:
                raise FgnlError(
                    f"{name} must be positive", value=getattr(self, name), fix=f"set {name} > 0"
                )
        if self.backend:
            from factorgraph_nl.control.planning import check_backend

            check_backend(self.backend)
        return self


def _rclpy() -> Any:
    try:
        import rclpy
    except ImportError as err:
        raise msgs.RosUnavailableError(
            f"the ROS 2 node needs rclpy, which cannot be imported ({err})",
            fix="pip install 'factorgraph_nl[ros]' (x86_64 Linux, CPython 3.10-3.13)",
        ) from err
    return rclpy


def _message_class(typename: str) -> Any:
    import importlib

    package, _, name = typename.split("/")
    return getattr(importlib.import_module(f"{package}.msg"), name)


class _Follower:
    """The node's state and callbacks (built by :func:`run_node`; needs rclpy)."""

    def __init__(self, node: Any, options: NodeOptions) -> None:
        from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

        self.node = node
        self.options = options
        self.world: Any = None
        self.robot: tuple[float, float] | None = None
        self.named: dict[str, tuple[float, float]] = {}
        self.unnamed: dict[str, tuple[float, float]] = {}
        self.run: Any = None
        self.started = 0.0
        self.last_status = 0.0
        latched = QoSProfile(
            depth=1,
            reliability=ReliabilityPolicy.RELIABLE,
            durability=DurabilityPolicy.TRANSIENT_LOCAL,
        )
        cls = _message_class
        self.pub_plan = node.create_publisher(cls(topics.TOPICS[topics.PLAN]), topics.PLAN, 10)
        self.pub_goal = node.create_publisher(cls(topics.TOPICS[topics.GOAL]), topics.GOAL, 10)
        self.pub_status = node.create_publisher(
            cls(topics.TOPICS[topics.STATUS]), topics.STATUS, latched
        )
        self.pub_markers = node.create_publisher(
            cls(topics.TOPICS[topics.MARKERS]), topics.MARKERS, latched
        )
        pose_type = POSE_TYPES[options.robot_pose_type]
        subscriptions = [
            (options.robot_pose_topic, pose_type, self.on_pose, 10),
            (options.people_topic, topics.TOPICS[topics.PEOPLE], self.on_people, 10),
            (options.people_poses_topic, topics.TOPICS[topics.PEOPLE_POSES], self.on_poses, 10),
            (options.command_topic, topics.TOPICS[topics.COMMAND], self.on_command, 10),
        ]
        if options.map:
            self.set_world(self.load_map_file(options.map))
        else:
            subscriptions.append((topics.MAP, topics.TOPICS[topics.MAP], self.on_map, latched))
        self.subscriptions = [
            node.create_subscription(cls(kind), topic, self._guarded(kind, handler), qos, raw=True)
            for topic, kind, handler, qos in subscriptions
        ]
        self.timer = node.create_timer(options.tick, self._guarded(None, self.on_tick))
        self.publish_status(self.state())

    # --- plumbing ----------------------------------------------------------------------

    def _guarded(self, typename: str | None, handler: Any) -> Any:
        """A callback that decodes the raw message and never lets an error out.

        A bad command is ``rejected``; a failure in the loop ends the run as ``failed``; a
        message that cannot be used is reported and the run goes on without it.
        """

        def callback(data: Any = None) -> None:
            try:
                handler(msgs.deserialize(data, typename) if typename else None)
            except Exception as err:  # nothing the robot sends may take the node down
                if isinstance(err, FgnlError):
                    text = str(err)
                else:
                    text = f"internal error: {type(err).__name__}: {err}"
                self.node.get_logger().error(text)
                if handler == self.on_tick:
                    self.publish_status("failed", error=text)
                    self.run = None
                elif handler == self.on_command:
                    self.publish_status("rejected", error=text)
                else:
                    self.publish_status(self.state(), error=text)

        return callback

    def state(self) -> str:
        if self.run is not None:
            return "running"
        return "idle" if self.world is not None else "waiting"

    def now(self) -> float:
        return time.monotonic() - self.started if self.run is not None else 0.0

    def people(self) -> dict[str, tuple[float, float]]:
        return {**self.unnamed, **self.named}

    def publish(self, publisher: Any, message: Any) -> None:
        publisher.publish(msgs.serialize(message))

    def publish_status(self, state: str, **extra: str) -> None:
        run = self.run
        body = status_json(
            t=self.now(),
            status=state,
            command=run.command if run is not None else "",
            sdcs=run.sdcs if run is not None else [],
            groundings=run.groundings() if run is not None else None,
            active_sdc=run.active_sdc if run is not None else None,
            **extra,
        )
        self.publish(self.pub_status, msgs.string(body))
        self.last_status = time.monotonic()

    # --- inputs ------------------------------------------------------------------------

    def load_map_file(self, name: str) -> Any:
        from factorgraph_nl.world import load_world

        return load_world(name, places=self.options.places or None)

    def set_world(self, world: Any) -> None:
        self.world = world
        self.publish(self.pub_markers, place_markers(world.places, 0.0))
        self.node.get_logger().info(world.summary())

    def on_map(self, message: Any) -> None:
        from factorgraph_nl.world import world_from_map

        occupancy = msgs.occupancy_map(message)
        world = world_from_map(
            occupancy, self.options.places or None, robot_radius=self.options.robot_radius
        )
        self.set_world(world)
        if self.run is None:
            self.publish_status("idle")

    def on_pose(self, message: Any) -> None:
        self.robot = msgs.robot_xy(message)

    def on_people(self, message: Any) -> None:
        self.named = msgs.markers_people(message)

    def on_poses(self, message: Any) -> None:
        self.unnamed = msgs.pose_array_people(message)

    def on_command(self, message: Any) -> None:
        from factorgraph_nl.ros.live import LiveRun

        text = str(message.data)
        self.run = None
        if self.world is None:
            raise FgnlError(
                "no map yet", fix=f"publish {topics.MAP} (transient local) or start with --map"
            )
        if self.robot is None:
            raise FgnlError(
                "no robot pose yet",
                fix=f"publish the robot's pose on {self.options.robot_pose_topic}",
            )
        options = self.options
        run = LiveRun(
            self.world,
            text,
            robot=self.robot,
            people=self.people(),
            dt=options.tick,
            backend=options.backend or None,
            max_time=options.max_time,
            speaker=options.speaker or None,
        )
        self.run, self.started = run, time.monotonic()
        self.node.get_logger().info(f"following: {run.command}")
        self.publish_status("running")

    # --- the loop ----------------------------------------------------------------------

    def on_tick(self, _: Any = None) -> None:
        run = self.run
        if run is None or self.robot is None:
            return
        # Ticks that were missed while a re-plan ran are recorded, so each row of the
        # history stays one tick apart in time.
        due = int(self.now() / self.options.tick) - run.steps
        for _missed in range(max(0, due - 1)):
            run.skip(self.robot, self.people())
        before = (run.active_sdc, run.status)
        update = run.tick(self.robot, self.people())
        t = self.now()
        if update.new_plan and update.route is not None:
            self.publish(self.pub_plan, msgs.path(t, update.route))
            goal = goal_along(update.route, self.options.goal_lookahead)
            self.publish(self.pub_goal, msgs.pose_stamped(t, goal[:2], goal[2]))
            self.publish(self.pub_markers, plan_markers(update.route, goal, t))
        if run.status != "running":
            self.publish_status(run.status, reason=run.reason)
            self.node.get_logger().info(f"{run.status}: {run.reason}")
            self.run = None
        elif (run.active_sdc, run.status) != before or time.monotonic() - self.last_status > 1:
            self.publish_status("running")


def run_node(options: NodeOptions, ros_args: list[str] | None = None) -> None:
    """Start the node and spin until interrupted (Ctrl-C) or shut down.

    ROS parameters of the same names as :class:`NodeOptions` override ``options``
    (``--ros-args -p places:=home.places.yaml``).

    Examples
    --------
    >>> run_node(NodeOptions(robot_pose_type="Twist"))
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.FgnlError: unknown robot_pose_type 'Twist'; ...
    """
    import dataclasses

    options.check()
    rclpy = _rclpy()
    from rclpy.executors import ExternalShutdownException

    rclpy.init(args=["fgnl", *(ros_args or [])])
    node = rclpy.create_node("fgnl")
    try:
        values = {}
        for field in dataclasses.fields(NodeOptions):
            default = getattr(options, field.name)
            values[field.name] = node.declare_parameter(field.name, default).value
        options = dataclasses.replace(options, **values).check()
        _Follower(node, options)
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass  # Ctrl-C, or the ROS context shut down: a normal end
    finally:
        node.destroy_node()
        if rclpy.ok():
            rclpy.shutdown()
