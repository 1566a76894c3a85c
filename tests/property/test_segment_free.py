"""``segment_in_mask``'s quick acceptance never says free where the exact cell test says not."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from factorgraph_nl.world._polyline import cells_crossed
from factorgraph_nl.world._queries import segment_in_mask
from factorgraph_nl.world.maps import OccupancyMap


def _exact(occupancy_map, mask, a, b) -> bool:
    # The reference: every cell the segment touches (cells_crossed) is in the mask.
    ends = occupancy_map.world_to_local(np.array([a, b], dtype=float)) / occupancy_map.resolution
    cells = cells_crossed(ends[0], ends[1])
    rows, cols = mask.shape
    inside = (cells[:, 0] >= 0) & (cells[:, 0] < rows) & (cells[:, 1] >= 0) & (cells[:, 1] < cols)
    return bool(inside.all() and mask[cells[:, 0], cells[:, 1]].all())


@settings(max_examples=300, deadline=None)
@given(
    seed=st.integers(0, 10_000),
    blocked=st.floats(0.0, 0.1),
    ends=st.lists(st.floats(-1.0, 13.0), min_size=4, max_size=4),
    resolution=st.sampled_from([0.05, 0.0889, 0.1, 1.0]),
)
def test_quick_acceptance_agrees_with_the_exact_test(seed, blocked, ends, resolution) -> None:
    rng = np.random.default_rng(seed)
    shape = (40, 50)
    mask = rng.random(shape) >= blocked  # scattered False cells, as pillars and wall ends
    mask.setflags(write=False)  # as a roadmap's: only read-only masks take the quick path
    occupancy_map = OccupancyMap.from_array(np.zeros(shape), resolution=resolution)
    scale = resolution * 40 / 12  # ends in [-1, 13] span the map and a little beyond
    a, b = np.array(ends[:2]) * scale, np.array(ends[2:]) * scale
    assert segment_in_mask(occupancy_map, mask, a, b) == _exact(occupancy_map, mask, a, b)


def test_a_long_segment_in_open_space_is_accepted_and_one_cell_blocks_it() -> None:
    occupancy_map = OccupancyMap.from_array(np.zeros((30, 30)), resolution=0.1)
    mask = np.ones((30, 30), dtype=bool)
    a, b = np.array([0.55, 0.55]), np.array([2.45, 2.35])
    mask.setflags(write=False)
    assert segment_in_mask(occupancy_map, mask, a, b)
    cells = cells_crossed(a / 0.1, b / 0.1)
    blocked = mask.copy()
    blocked[tuple(cells[len(cells) // 2])] = False  # one touched cell, in the middle
    blocked.setflags(write=False)
    assert not segment_in_mask(occupancy_map, blocked, a, b)
    assert segment_in_mask(occupancy_map, mask, a, b)  # each mask keeps its own transform


@settings(max_examples=400, deadline=None)
@given(ends=st.lists(st.floats(5.0, 15.0), min_size=4, max_size=4))
def test_segments_grazing_one_blocked_cell(ends) -> None:
    # One False cell, segments passing near and through its corners: the exact cells
    # decide, never the quick look.
    occupancy_map = OccupancyMap.from_array(np.zeros((20, 20)), resolution=1.0)
    mask = np.ones((20, 20), dtype=bool)
    mask[10, 10] = False
    mask.setflags(write=False)
    a, b = np.array(ends[:2]), np.array(ends[2:])
    assert segment_in_mask(occupancy_map, mask, a, b) == _exact(occupancy_map, mask, a, b)
