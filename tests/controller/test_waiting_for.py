"""Waiting for someone: the wait is over when they have come, not when the robot is still.

"Go to the kitchen and wait there for Alice" parses as "wait | there" and "for | Alice";
"Wait for the person at the elevators" as "wait for | the person" and "at | the
elevators". Either way the robot first gets to the place, and the clause is done only once
the person has come to it (control/clause_rules.py ``_awaited``); the judge reads both as
"wait for P at L" (sim/clauses.py).
"""

from __future__ import annotations

from factorgraph_nl.control import Controller
from factorgraph_nl.control.controller_config import ControllerConfig
from factorgraph_nl.control.observations import Observation
from factorgraph_nl.testing import corridor_world, sdc
from factorgraph_nl.world.path_config import CandidateConfig

CONFIG = ControllerConfig(candidates=CandidateConfig(depth=2, max_paths=20, horizon_seconds=8))
WAIT_THERE_FOR_ALICE = [sdc("wait", "at", "the kitchen"), sdc(None, "for", "alice")]


def _run(alice_at, steps: int, controller: Controller | None = None, t0: float = 0.0):
    controller = controller or Controller(WAIT_THERE_FOR_ALICE, corridor_world(), CONFIG, dt=0.5)
    for step in range(steps):
        t = t0 + 0.5 * step
        controller.tick(Observation(t, (18.0, 1.0), {"alice": alice_at(t)}))
        if controller.outcome is not None:
            break
    return controller


def test_the_wait_is_not_over_while_she_stands_far_off():
    controller = _run(lambda t: (2.0, 1.0), 30)
    assert controller.outcome is None  # 15 s of standing still: still waiting


def test_the_wait_is_over_once_she_has_come():
    controller = _run(lambda t: (2.0, 1.0), 10)
    assert controller.outcome is None
    controller = _run(lambda t: (17.0, 1.0), 20, controller, t0=5.0)  # 1 m off
    assert controller.outcome is not None and controller.outcome.status == "completed"


def test_waiting_there_for_alice_in_the_building_is_obeyed(tmp_path):
    from factorgraph_nl.sim.run import run_scenario
    from factorgraph_nl.sim.scenario import load_scenario

    path = tmp_path / "alice.yaml"
    path.write_text(
        "schema: factorgraph_nl/scenario@1\nmap: willow\n"
        'command: "Go to the kitchen and wait there for Alice"\n'
        "robot: {at: lounge}\npeople:\n  - name: alice\n    at: cubicles\n"
        "    behavior: {kind: walk_to, goal: kitchen, speed: 0.8, delay: 40}\n"
        "limits: {max_time: 240}\nseed: 0\n"
    )
    result = run_scenario(load_scenario(path))
    assert result.verdict.ok, result.verdict.summary
    waited = result.verdict.clauses[-1]
    assert waited.verb == "wait" and waited.landmark == "alice"
    assert waited.satisfied_step * 0.1 > 60.0  # not before she came (she sets off at 40 s)
