"""The simulation substrate of the closed loop: scenarios, people, the robot, traces, the judge.

- :mod:`~factorgraph_nl.sim.scenario`: scenario files (schema ``factorgraph_nl/scenario@1``).
- :mod:`~factorgraph_nl.sim.people`: simulated people and their behaviours.
- :mod:`~factorgraph_nl.sim.robot`: the robot disc and ``achieve_state``.
- :mod:`~factorgraph_nl.sim.simulation`: the stepped simulation state.
- :mod:`~factorgraph_nl.sim.trace`: the trace file (schema ``factorgraph_nl/trace@1``).
- :mod:`~factorgraph_nl.sim.judge`: whether a run obeyed its command (see docs/judge.md).

Submodules are imported on demand; this package imports nothing heavy.
"""
