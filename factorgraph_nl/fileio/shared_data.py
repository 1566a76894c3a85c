"""Where the third-party source data (``../shared/data``) is, when it is at hand.

Developers and CI have it beside the repository; a user's install does not, and keeps the
shipped, derived files. Tests that read it skip cleanly without it.
"""

from __future__ import annotations

import os
from pathlib import Path

__all__ = ["shared_data_dir"]


def shared_data_dir(needs: str = "") -> Path | None:
    """The shared data folder holding ``needs`` (a sub-path), or ``None``.

    Looked for in ``$FGNL_SHARED_DATA``, then ``$FGNL_SHARED/data``, then ``shared/data``
    beside the source tree.

    Examples
    --------
    >>> shared_data_dir("no/such/folder") is None
    True
    """
    candidates = [os.environ.get("FGNL_SHARED_DATA", "")]
    if os.environ.get("FGNL_SHARED"):
        candidates.append(str(Path(os.environ["FGNL_SHARED"]) / "data"))
    candidates.append(str(Path(__file__).resolve().parents[3] / "shared" / "data"))
    for candidate in candidates:
        if candidate and (Path(candidate) / needs).is_dir():
            return Path(candidate)
    return None
