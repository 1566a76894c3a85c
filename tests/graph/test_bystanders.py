"""People no command can name (a crowd's bystanders) never ground a phrase, but stay evidence."""

import numpy as np

from factorgraph_nl.candidates.prediction import observe_people
from factorgraph_nl.control.observations import Observation, ObservationLog
from factorgraph_nl.graph.grounded_command import ground_command
from factorgraph_nl.testing import corridor_world, sdc
from factorgraph_nl.world.entities import PersonObservation


def test_the_person_grounds_to_the_named_person_not_to_a_bystander():
    people = {
        "bob": PersonObservation("bob", np.array([[6.0, 1.0]])),
        "bystander_1": PersonObservation("bystander_1", np.array([[3.0, 1.0]]), nameless=True),
    }
    structure = ground_command([sdc("follow", None, "the person")], corridor_world(), people=people)
    assert structure.domains["landmark[0]"] == ("bob",)
    assert "bystander_1" not in structure.entities


def test_without_the_mark_a_bystander_is_a_person_like_any_other():
    # The mark is what keeps them out: the same observation unmarked is in the domain.
    people = {
        "bob": PersonObservation("bob", np.array([[6.0, 1.0]])),
        "bystander_1": PersonObservation("bystander_1", np.array([[3.0, 1.0]])),
    }
    structure = ground_command([sdc("follow", None, "the person")], corridor_world(), people=people)
    assert set(structure.domains["landmark[0]"]) == {"bob", "bystander_1"}


def test_the_controller_log_keeps_who_is_unnamed_and_marks_their_observations():
    log = ObservationLog(dt=1.0)
    log.record(
        Observation(
            0.0,
            (0.0, 0.0),
            {"person": (1.0, 0.0), "bystander_1": (2.0, 0.0)},
            unnamed=frozenset({"bystander_1"}),
        )
    )
    log.record(Observation(1.0, (0.0, 0.0), {"person": (1.5, 0.0), "bystander_1": None}))
    assert log.unnamed == {"bystander_1"}
    seen = observe_people(log.people_history(), 1, nameless=log.unnamed)
    assert seen["bystander_1"].nameless and not seen["person"].nameless
