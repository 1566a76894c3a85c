"""Where the robot looks for someone it cannot see (control/person_search.py)."""

from functools import lru_cache

import numpy as np

from factorgraph_nl.control.person_search import PersonSearch
from factorgraph_nl.testing import corridor_world


@lru_cache(maxsize=1)
def _world():
    return corridor_world()


def test_the_search_goes_room_by_room_nearest_first_then_has_nowhere_left():
    # Driven to each goal in turn (looking from each), the robot in the office is sent up
    # the side branch to the lounge (nearer than the kitchen), then to the kitchen, and
    # then nowhere: every place searched. Without forgetting, it never goes back.
    world = _world()
    search = PersonSearch(world, sensor_range=6.0, forget_seconds=1e9)
    here, visited = np.array([2.0, 1.0]), []
    for t in range(20):
        search.look(float(t), here)
        goal = search.next_goal(float(t), here)
        if goal is None:
            break
        visited.append(search.place_)
        here = goal
    assert goal is None
    assert visited[:2] == ["lounge", "kitchen"] and len(set(visited)) == len(visited)
    assert all(search.searched(100.0).values())


def test_what_was_seen_long_ago_is_looked_at_again():
    world = _world()
    search = PersonSearch(world, sensor_range=6.0, forget_seconds=30.0)
    search.look(0.0, np.array([2.0, 1.0]))
    assert 0 < search.unseen(10.0).sum() < len(search.unseen(10.0))  # the far end unseen
    assert search.unseen(40.0).all()  # 40 s on, all of it may hide someone again
