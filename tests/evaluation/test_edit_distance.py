"""Edit distance against hand-computed cases; pathlet sequences collapse repeats."""

import itertools

import numpy as np
import pytest

from factorgraph_nl.evaluation.edit_distance import levenshtein, path_distance, pathlet_sequence


@pytest.mark.parametrize(
    ("a", "b", "expected"),
    [
        ("", "", 0),
        ("abc", "", 3),  # three deletions
        ("", "ab", 2),  # two insertions
        ("kitten", "sitting", 3),  # k->s, e->i, +g
        ("flaw", "lawn", 2),  # -f, +n
        ("ab", "ba", 2),  # no transpositions: two substitutions
        ("sunday", "saturday", 3),  # +a, +t, n->r
        ([1, 2, 3, 4], [1, 3, 4], 1),
        ([7, 7, 7], [7, 7, 7], 0),
    ],
)
def test_levenshtein_hand_cases(a, b, expected):
    assert levenshtein(a, b) == expected
    assert levenshtein(b, a) == expected


def test_pathlet_sequence_collapses_repeats_and_follows_the_path():
    from factorgraph_nl.world import load_world

    roadmap = load_world("willow").roadmap
    # Along the north hallway, then staying put: repeats collapse, staying adds nothing.
    line = np.column_stack([np.linspace(21, 41, 200), np.full(200, 51.3)])
    sequence = pathlet_sequence(roadmap, np.vstack([line, np.repeat(line[-1:], 50, axis=0)]))
    assert all(a != b for a, b in itertools.pairwise(sequence))
    assert sequence == pathlet_sequence(roadmap, line)
    assert path_distance(roadmap, line, line) == 0
    # Standing at the start is one pathlet: all the others must be inserted.
    assert len(sequence) >= 2
    assert path_distance(roadmap, line, line[:1]) == len(sequence) - 1
