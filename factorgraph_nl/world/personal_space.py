"""The space people keep around themselves: a contact distance and Hall's proxemic zones.

Every margin the planner keeps from a person is named here, and each comes from one of two
sources, never from how a run is later judged:

- **Bodies** (a physical fact): the robot is a disc of radius :data:`ROBOT_RADIUS`, a
  person's body about :data:`PERSON_BODY_RADIUS`; their centres closer than
  :data:`CONTACT_DISTANCE` (the sum) touch.
- **Proxemics**: E. T. Hall, *The Hidden Dimension* (1966), measured the distances
  North Americans keep: *intimate* up to 0.45 m, *personal* 0.45-1.2 m (close phase to
  0.75 m), *social* 1.2-3.6 m (close phase to 2.1 m), *public* beyond. A robot that
  enters someone's intimate zone uninvited crowds them; conversation happens at personal
  distance; people who are not together keep social distance.

The docs page "Margins" lists which rule uses which of these, and why.

Examples
--------
>>> CONTACT_DISTANCE, INTIMATE, PERSONAL, SOCIAL
(0.45, 0.45, 1.2, 3.6)
>>> INTIMATE <= PERSONAL_CLOSE < PERSONAL < SOCIAL_CLOSE < SOCIAL
True
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = [
    "CONTACT_DISTANCE",
    "INTIMATE",
    "PERSONAL",
    "PERSONAL_CLOSE",
    "PERSON_BODY_RADIUS",
    "ROBOT_RADIUS",
    "SOCIAL",
    "SOCIAL_CLOSE",
    "PersonalSpace",
]

#: The robot's radius (m): it is a disc this wide.
ROBOT_RADIUS = 0.3
#: About half a person's shoulder-to-chest depth (m): the body around their tracked centre.
PERSON_BODY_RADIUS = 0.15
#: Centres closer than this (m) touch: the robot's radius plus a person's body.
CONTACT_DISTANCE = round(ROBOT_RADIUS + PERSON_BODY_RADIUS, 6)

#: Hall's intimate zone ends here (m): closer is for embracing and whispering.
INTIMATE = 0.45
#: The close phase of Hall's personal zone ends here (m): within reach, "among friends".
PERSONAL_CLOSE = 0.75
#: Hall's personal zone ends here (m): the distance of a conversation, of being together.
PERSONAL = 1.2
#: The close phase of Hall's social zone ends here (m): people working together.
SOCIAL_CLOSE = 2.1
#: Hall's social zone ends here (m): beyond it people are not dealing with each other.
SOCIAL = 3.6


@dataclass(frozen=True, eq=False)
class PersonalSpace:
    """A person's predicted motion and the margin a plan keeps from it.

    ``states`` (F, 2) are where the person is predicted to be from now on, at the
    planner's step ((N, F, 2), one row per robot path, for someone who moves with the
    robot: they come along behind it); ``soft_margin`` (m) is the distance
    inside which the plan pays for crowding them (:data:`PERSONAL` for a bystander,
    :data:`PERSONAL_CLOSE` for someone the command asks the robot to approach). Closer
    than :data:`CONTACT_DISTANCE` is contact, whatever the margin. ``weight`` is how likely
    this future is, when a person has several (one per branch of the way ahead); a plan
    pays that share of its cost.

    Examples
    --------
    >>> import numpy as np
    >>> space = PersonalSpace(np.zeros((3, 2)), PERSONAL)
    >>> space.states.shape, space.soft_margin, space.weight
    ((3, 2), 1.2, 1.0)
    """

    states: np.ndarray
    soft_margin: float = PERSONAL
    weight: float = 1.0
