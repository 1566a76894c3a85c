"""Numbers YAML 1.1 leaves as strings, read as the numbers their authors meant.

PyYAML implements YAML 1.1, whose floats need a dot: ``1e9``, ``5e-2`` and ``1E3`` come back
as strings. ROS's map_server (yaml-cpp, YAML 1.2) and people read them as numbers, so the map,
scenario and places readers turn such strings into floats before checking them.
"""

from __future__ import annotations

import re
from typing import Any

__all__ = ["yaml11_float"]

_EXPONENT_NUMBER = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)[eE][-+]?\d+")


def yaml11_float(value: Any) -> Any:
    """A number written the YAML 1.2 way (``1e9``) that PyYAML left as a string, as a float.

    Anything else comes back unchanged.

    Examples
    --------
    >>> yaml11_float("1e9"), yaml11_float("5e-2"), yaml11_float("1E3"), yaml11_float("soon")
    (1000000000.0, 0.05, 1000.0, 'soon')
    """
    if isinstance(value, str) and _EXPONENT_NUMBER.fullmatch(value.strip()):
        return float(value)
    return value
