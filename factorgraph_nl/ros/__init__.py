"""ROS 2 drivers of the controller: a live node (``fgnl ros``) and a rosbag2 of a run.

Like :mod:`factorgraph_nl.sim`, this folder drives the core and nothing in the core imports
it. Its messages are built with ``rosbags`` (pure Python) and handed to ``rclpy`` as
serialized bytes, so one set of conversions serves the bag and the node. ``rosbags`` and
``rclpy`` are imported only when used: install them with ``pip install 'factorgraph_nl[ros]'``
(the node and bags) or ``'factorgraph_nl[bag]'`` (bags alone).
"""

from __future__ import annotations

__all__ = ["topics"]
