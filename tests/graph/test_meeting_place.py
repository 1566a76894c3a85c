""" "Meet X | in L": L is scored where the robot meets X (RelationFactor.meeting)."""

import numpy as np
import pytest

from factorgraph_nl.candidates.breadth_first import CandidateConfig
from factorgraph_nl.control import build_graph
from factorgraph_nl.models.registry import lookup
from factorgraph_nl.testing import corridor_world, sdc

CONFIG = CandidateConfig(depth=4, max_paths=40, horizon_seconds=12, max_person_paths=4)


def _line(xs, y=1.0):
    xs = np.asarray(xs, dtype=float)
    return np.stack([xs, np.full_like(xs, y)], axis=-1)


@pytest.fixture(scope="module")
def meet_graph():
    return build_graph(
        [sdc("meet", None, "the person"), sdc(None, "in", "lounge")],
        corridor_world(),
        history=_line(np.full(4, 2.0)),
        people={"person": _line(np.linspace(16.0, 13.6, 4))},  # walking west towards it
        candidates=CONFIG,
    )


def test_the_place_clause_of_a_meet_reads_the_person(meet_graph):
    relation = next(f for f in meet_graph.factors if f.kind == "relation")
    assert relation.meeting == "landmark[0]"
    assert {"robot_path", "person_path[person]", "landmark[0]"} <= set(relation.variables)
    go = build_graph(
        [sdc("go", None, None), sdc(None, "in", "lounge")],
        corridor_world(),
        history=_line(np.full(4, 2.0)),
        candidates=CONFIG,
    )
    assert next(f for f in go.factors if f.kind == "relation").meeting == ""


def test_it_is_scored_where_robot_and_person_come_closest(meet_graph):
    relation = next(f for f in meet_graph.factors if f.kind == "relation")
    table = meet_graph.log_table(relation)
    robot = meet_graph.paths("robot_path")
    person = meet_graph.paths("person_path[person]")
    lounge = meet_graph.domain_entities("landmark[1]")[0]
    family = lookup("relation", "in")
    variables = relation.variables
    rng = np.random.default_rng(3)
    for _ in range(12):  # a reference loop over time on random (robot, person) pairs
        i, j = int(rng.integers(len(robot))), int(rng.integers(len(person)))
        now = robot.history_steps - 1
        best, where = np.inf, None
        for t in range(now, robot.states.shape[1]):
            d = np.linalg.norm(robot.states[i, t] - person.states[j, t])
            if d < best:
                best, where = d, robot.states[i, t]
        standing = np.repeat(where[None, None], meet_graph.config.segment_points, axis=1)
        expected = float(family(standing, lounge.region)[0])
        index = [0] * len(variables)
        index[variables.index("robot_path")] = i
        index[variables.index("person_path[person]")] = j
        index[variables.index("landmark[1]")] = 0
        for segment in range(len(meet_graph.variables["segment[1]"].labels)):
            index[variables.index("segment[1]")] = segment
            assert table[tuple(index)] == pytest.approx(expected)
