"""The tutorial's "retreat" example declares a judge rule the judge then uses."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from _sim_helpers import DT, path, sdc

from factorgraph_nl.models.registry import load_plugin, unregister
from factorgraph_nl.sim.judge import Motion, judge
from factorgraph_nl.sim.judge_rules import lookup_rule, unregister_rule

EXAMPLE = Path(__file__).resolve().parents[2] / "docs" / "examples" / "retreat_verb.py"


def test_the_example_rule_judges_retreat_and_without_it_retreat_is_not_judged():
    person = np.repeat([[2.0, 0.0]], 11, axis=0)
    far = path((-5, 0, 5))  # 2 m -> 7 m from the person: 5 m farther, >= 3 m
    near = path((-1, 0, 5))  # 2 m -> 3 m: 1 m farther
    command = [sdc("retreat", "from", "the person")]

    def verdict(robot):
        return judge(Motion(np.arange(len(robot)) * DT, robot, {"person": person}), command)

    assert verdict(far).ok is None  # no rule yet: not judged
    load_plugin(str(EXAMPLE))
    try:
        assert lookup_rule("retreat") is not None
        assert verdict(far).ok is True
        failed = verdict(near)
        assert failed.ok is False and "2.0 m from the person -> 3.0 m" in failed.summary
    finally:
        unregister_rule("retreat")
        unregister("verb", "retreat")
