"""ROS 2 messages to and from the project's own types, built with ``rosbags`` (pure Python).

Every message is a ``rosbags`` dataclass of the ROS 2 message type; :func:`serialize` turns it
into the CDR bytes that a bag stores and that ``rclpy`` publishes as they are, and
:func:`deserialize` reads such bytes back. No ``rclpy`` is needed here.

Examples
--------
>>> msg = pose_stamped(1.5, (2.0, 3.0), yaw=0.0)
>>> robot_xy(deserialize(serialize(msg), "geometry_msgs/msg/PoseStamped"))
(2.0, 3.0)
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from factorgraph_nl.errors import FgnlError
from factorgraph_nl.ros.topics import FRAME

__all__ = [
    "deserialize",
    "make",
    "markers_people",
    "occupancy_grid",
    "occupancy_map",
    "path",
    "people_markers",
    "pose_array_people",
    "pose_stamped",
    "robot_xy",
    "serialize",
    "string",
    "typestore",
]

_NUMPY_TYPES = {
    "bool": np.bool_,
    "int8": np.int8,
    "uint8": np.uint8,
    "byte": np.uint8,
    "char": np.uint8,
    "int16": np.int16,
    "uint16": np.uint16,
    "int32": np.int32,
    "uint32": np.uint32,
    "int64": np.int64,
    "uint64": np.uint64,
    "float32": np.float32,
    "float64": np.float64,
}


class RosUnavailableError(FgnlError):
    """A ROS feature was asked for without its optional packages installed.

    Examples
    --------
    >>> print(RosUnavailableError("bags need rosbags", fix="pip install 'factorgraph_nl[bag]'"))
    bags need rosbags; fix: pip install 'factorgraph_nl[bag]'
    """


@functools.cache
def typestore() -> Any:
    """The ``rosbags`` type store of ROS 2 Kilted (the messages of the ``ros-*`` wheels).

    Examples
    --------
    >>> "nav_msgs/msg/Path" in typestore().types
    True
    """
    try:
        from rosbags.typesys import Stores, get_typestore
    except ImportError as err:
        raise RosUnavailableError(
            "ROS 2 messages need the rosbags package, which is not installed",
            fix="pip install 'factorgraph_nl[bag]' (bags) or 'factorgraph_nl[ros]' (the node)",
        ) from err
    return get_typestore(Stores.ROS2_KILTED)


def _default(node: tuple[Any, Any]) -> Any:
    kind, detail = node
    kind = int(kind)
    if kind == 1:  # a base type: (name, string bound)
        name = detail[0]
        if name == "string":
            return ""
        return False if name == "bool" else _NUMPY_TYPES.get(name, float)(0).item()
    if kind == 2:  # a message
        return make(detail)
    element, length = detail
    if int(element[0]) == 1 and element[1][0] in _NUMPY_TYPES:  # numbers: a numpy array
        return np.zeros(length if kind == 3 else 0, dtype=_NUMPY_TYPES[element[1][0]])
    return [_default(element) for _ in range(length if kind == 3 else 0)]


def make(typename: str, **fields: Any) -> Any:
    """A message of ``typename`` with ``fields`` set and every other field at its zero value.

    Examples
    --------
    >>> make("std_msgs/msg/String", data="hi").data
    'hi'
    >>> make("geometry_msgs/msg/Pose").orientation.w
    0.0
    """
    store = typestore()
    if typename not in store.types:
        raise FgnlError(
            "unknown ROS message type", value=typename, fix="use e.g. nav_msgs/msg/Path"
        )
    _, defs = store.fielddefs[typename]
    values = {name: fields[name] if name in fields else _default(node) for name, node in defs}
    unknown = set(fields) - set(values)
    if unknown:
        raise FgnlError(f"{typename} has no field", value=sorted(unknown)[0], choices=list(values))
    return store.types[typename](**values)


def serialize(message: Any) -> bytes:
    """The CDR bytes of ``message`` (what a bag stores and ``rclpy`` publishes raw).

    Examples
    --------
    >>> len(serialize(string("hi"))) > 4
    True
    """
    return bytes(typestore().serialize_cdr(message, message.__msgtype__))


def deserialize(data: bytes, typename: str) -> Any:
    """A message of ``typename`` from its CDR bytes.

    Examples
    --------
    >>> deserialize(serialize(string("hi")), "std_msgs/msg/String").data
    'hi'
    """
    return typestore().deserialize_cdr(bytes(data), typename)


def _stamp(t: float) -> Any:
    t = max(0.0, float(t))
    seconds = math.floor(t)
    return make("builtin_interfaces/msg/Time", sec=seconds, nanosec=round((t - seconds) * 1e9))


def _header(t: float) -> Any:
    return make("std_msgs/msg/Header", stamp=_stamp(t), frame_id=FRAME)


def _pose(xy: Sequence[float], yaw: float = 0.0) -> Any:
    position = make("geometry_msgs/msg/Point", x=float(xy[0]), y=float(xy[1]), z=0.0)
    orientation = make("geometry_msgs/msg/Quaternion", z=math.sin(yaw / 2.0), w=math.cos(yaw / 2.0))
    return make("geometry_msgs/msg/Pose", position=position, orientation=orientation)


def string(text: str) -> Any:
    """A ``std_msgs/String``.

    Examples
    --------
    >>> string('{"status": "running"}').data
    '{"status": "running"}'
    """
    return make("std_msgs/msg/String", data=str(text))


def pose_stamped(t: float, xy: Sequence[float], yaw: float = 0.0) -> Any:
    """A ``geometry_msgs/PoseStamped`` in the map frame at time ``t`` (s).

    Examples
    --------
    >>> msg = pose_stamped(2.25, (1.0, 2.0), yaw=math.pi / 2)
    >>> msg.header.stamp.sec, msg.header.stamp.nanosec, round(msg.pose.orientation.z, 3)
    (2, 250000000, 0.707)
    """
    return make("geometry_msgs/msg/PoseStamped", header=_header(t), pose=_pose(xy, yaw))


def path(t: float, xy: np.ndarray) -> Any:
    """A ``nav_msgs/Path`` through the points ``xy`` (N, 2), each pose facing the next.

    Examples
    --------
    >>> msg = path(0.0, np.array([[0.0, 0.0], [0.0, 1.0]]))
    >>> len(msg.poses), round(msg.poses[0].pose.orientation.z, 3)
    (2, 0.707)
    """
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    poses = []
    for i, point in enumerate(xy):
        if i + 1 < len(xy):
            ahead = xy[i + 1] - point
        else:
            ahead = point - xy[i - 1] if i > 0 else np.zeros(2)
        yaw = math.atan2(ahead[1], ahead[0]) if np.any(ahead) else 0.0
        poses.append(pose_stamped(t, point, yaw))
    return make("nav_msgs/msg/Path", header=_header(t), poses=poses)


def occupancy_grid(occupancy: Any, t: float = 0.0) -> Any:
    """A ``nav_msgs/OccupancyGrid`` of an :class:`~factorgraph_nl.world.maps.OccupancyMap`.

    Both keep row 0 at the origin (the map's lower edge), so the cells go over unchanged.

    Examples
    --------
    >>> from factorgraph_nl.world.maps import OccupancyMap
    >>> grid = OccupancyMap.from_array(np.array([[0, 100]]), resolution=0.5, origin=(1, 2, 0))
    >>> msg = occupancy_grid(grid)
    >>> msg.info.width, msg.info.height, msg.data.tolist()
    (2, 1, [0, 100])
    """
    rows, cols = occupancy.shape
    x, y, yaw = occupancy.origin
    info = make(
        "nav_msgs/msg/MapMetaData",
        map_load_time=_stamp(t),
        resolution=float(occupancy.resolution),
        width=int(cols),
        height=int(rows),
        origin=_pose((x, y), yaw),
    )
    data = np.ascontiguousarray(occupancy.grid, dtype=np.int8).reshape(-1)
    return make("nav_msgs/msg/OccupancyGrid", header=_header(t), info=info, data=data)


def occupancy_map(message: Any, name: str = "ros") -> Any:
    """The :class:`~factorgraph_nl.world.maps.OccupancyMap` of an ``OccupancyGrid`` message.

    Examples
    --------
    >>> from factorgraph_nl.world.maps import OccupancyMap
    >>> grid = OccupancyMap.from_array(np.array([[0, 100]]), resolution=0.5, origin=(1, 2, 0))
    >>> occupancy_map(occupancy_grid(grid)).grid.tolist()
    [[0, 100]]
    """
    from factorgraph_nl.world.maps import OccupancyMap

    info = message.info
    q = info.origin.orientation
    yaw = math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))
    grid = np.asarray(message.data, dtype=np.int8).reshape(int(info.height), int(info.width))
    # map_server writes 0 free, 100 occupied, -1 unknown; anything in between is a cost:
    # above the usual 65 % occupied threshold, occupied, else free.
    grid = np.where(grid < 0, -1, np.where(grid >= 65, 100, 0)).astype(np.int8)
    origin = (float(info.origin.position.x), float(info.origin.position.y), yaw)
    return OccupancyMap(name, "/map", grid, float(info.resolution), origin)


def people_markers(t: float, people: Mapping[str, Sequence[float]]) -> Any:
    """A ``visualization_msgs/MarkerArray``: one cylinder per person, its ``text`` the name.

    Each name keeps its marker id (its place in sorted order); ``ns`` is ``people``.

    Examples
    --------
    >>> msg = people_markers(0.0, {"bob": (1.0, 2.0)})
    >>> [(m.text, m.pose.position.x) for m in msg.markers]
    [('bob', 1.0)]
    """
    markers = []
    for k, name in enumerate(sorted(people)):
        markers.append(
            make(
                "visualization_msgs/msg/Marker",
                header=_header(t),
                ns="people",
                id=k,
                type=3,  # CYLINDER
                action=0,
                pose=_pose(people[name]),
                scale=make("geometry_msgs/msg/Vector3", x=0.5, y=0.5, z=1.7),
                color=make("std_msgs/msg/ColorRGBA", r=0.85, g=0.35, b=0.1, a=0.9),
                text=str(name),
            )
        )
    return make("visualization_msgs/msg/MarkerArray", markers=markers)


def markers_people(message: Any) -> dict[str, tuple[float, float]]:
    """The people of a ``MarkerArray``: each added marker's ``text`` is a name.

    A marker without text is named ``person_<id>``; a DELETE marker drops its person.

    Examples
    --------
    >>> markers_people(people_markers(0.0, {"bob": (1.0, 2.0), "kim": (3.0, 4.0)}))
    {'bob': (1.0, 2.0), 'kim': (3.0, 4.0)}
    """
    people: dict[str, tuple[float, float]] = {}
    for marker in message.markers:
        if int(marker.action) in (2, 3):  # DELETE, DELETEALL
            continue
        name = str(marker.text).strip().lower() or f"person_{int(marker.id)}"
        p = marker.pose.position
        if math.isfinite(p.x) and math.isfinite(p.y):
            people[name] = (float(p.x), float(p.y))
    return people


def pose_array_people(message: Any) -> dict[str, tuple[float, float]]:
    """The unnamed people of a ``geometry_msgs/PoseArray``: ``person_1``, ``person_2``, ...

    Examples
    --------
    >>> poses = [_pose((1.0, 2.0)), _pose((3.0, 4.0))]
    >>> pose_array_people(make("geometry_msgs/msg/PoseArray", poses=poses))
    {'person_1': (1.0, 2.0), 'person_2': (3.0, 4.0)}
    """
    people = {}
    for k, pose in enumerate(message.poses, start=1):
        if math.isfinite(pose.position.x) and math.isfinite(pose.position.y):
            people[f"person_{k}"] = (float(pose.position.x), float(pose.position.y))
    return people


def robot_xy(message: Any) -> tuple[float, float]:
    """The robot's (x, y) from a ``PoseStamped``, ``PoseWithCovarianceStamped`` or ``Odometry``.

    Examples
    --------
    >>> robot_xy(pose_stamped(0.0, (1.0, 2.0)))
    (1.0, 2.0)
    """
    pose = message.pose
    if not hasattr(pose, "position"):  # Odometry, PoseWithCovarianceStamped: pose.pose
        pose = pose.pose
    return (float(pose.position.x), float(pose.position.y))


def fields_of(message: Any) -> list[str]:
    """The field names of a message (for error messages and tests).

    Examples
    --------
    >>> fields_of(string("x"))
    ['data']
    """
    return [f.name for f in dataclasses.fields(message) if not f.name.startswith("__")]
