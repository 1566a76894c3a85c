"""The topic names and message types shared by the node and the bags.

Examples
--------
>>> TOPICS["/plan"]
'nav_msgs/msg/Path'
"""

from __future__ import annotations

#: The occupancy grid (latched: transient local).
MAP = "/map"
#: The robot's pose in the map frame.
ROBOT_POSE = "/robot_pose"
#: The people, one marker each, with the person's name as the marker's text.
PEOPLE = "/people"
#: Unnamed people (the node names them ``person_1``, ``person_2`` ... in order).
PEOPLE_POSES = "/people_poses"
#: Commands in words.
COMMAND = "/fgnl/command"
#: Every re-plan's path.
PLAN = "/plan"
#: The next goal, for Nav2's navigator.
GOAL = "/goal_pose"
#: The SDCs, their groundings, the active clause and the run's status, as JSON.
STATUS = "/fgnl/status"
#: Places, plan and people for RViz or Foxglove.
MARKERS = "/fgnl/markers"

#: topic -> message type, as a bag or ``ros2 topic info`` names it.
TOPICS: dict[str, str] = {
    MAP: "nav_msgs/msg/OccupancyGrid",
    ROBOT_POSE: "geometry_msgs/msg/PoseStamped",
    PEOPLE: "visualization_msgs/msg/MarkerArray",
    PEOPLE_POSES: "geometry_msgs/msg/PoseArray",
    COMMAND: "std_msgs/msg/String",
    PLAN: "nav_msgs/msg/Path",
    GOAL: "geometry_msgs/msg/PoseStamped",
    STATUS: "std_msgs/msg/String",
    MARKERS: "visualization_msgs/msg/MarkerArray",
}

#: The frame every message is in.
FRAME = "map"
