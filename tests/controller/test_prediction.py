"""People's observations on the planner's grid (factorgraph_nl.candidates.prediction)."""

import numpy as np

from factorgraph_nl.candidates.prediction import last_seen, moved_within, observe_people, subsample


def test_subsample_ends_at_the_current_row_and_steps_back():
    track = np.arange(20.0).reshape(10, 2)  # rows 0..9
    # every 3 from the last row: 9, 6, 3, 0
    assert subsample(track, 3)[:, 0].tolist() == [0.0, 6.0, 12.0, 18.0]
    # starting at row 4: only rows >= 4 on the grid ending at 9 -> 6, 9
    assert subsample(track, 3, start=4)[:, 0].tolist() == [12.0, 18.0]
    assert subsample(track, 1, start=9).tolist() == [[18.0, 19.0]]


def test_last_seen_fills_a_vanished_person_with_the_last_sighting():
    nan = [np.nan, np.nan]
    track = np.array([nan, [1.0, 2.0], [3.0, 4.0], nan, nan])
    assert last_seen(track).tolist() == [[1.0, 2.0], [1.0, 2.0], [3.0, 4.0], [3.0, 4.0], [3.0, 4.0]]


def test_moved_within_is_the_largest_distance_from_the_last_row():
    track = np.array([[0.0, 0.0], [0.0, 3.0], [4.0, 3.0], [4.0, 3.0]])
    assert moved_within(track, 2) == 0.0
    assert moved_within(track, 3) == 4.0
    assert moved_within(track, 4) == 5.0  # (0, 0) to (4, 3)


def test_observe_people_keeps_speaker_and_drops_the_never_seen():
    tracks = {
        "ann": np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]),
        "ghost": np.full((3, 2), np.nan),
    }
    seen = observe_people(tracks, 2, speaker="ann")
    assert list(seen) == ["ann"]
    assert seen["ann"].speaker
    assert seen["ann"].observed.tolist() == [[0.0, 0.0], [2.0, 0.0]]
