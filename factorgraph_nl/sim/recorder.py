"""Record a demonstration by driving the simulated robot with the keyboard (``fgnl demonstrate``).

A :class:`DemonstrationRecorder` plays a scenario: its people move as the scenario says,
and the robot goes where the keys held down point it (arrow keys or WASD; two keys at once
drive diagonally), at the robot's top speed. Space pauses and resumes; Enter ends the
recording. :meth:`DemonstrationRecorder.show` opens a matplotlib window that steps the
simulation on a timer; tests and scripted recordings call :meth:`~DemonstrationRecorder.key`
(or send matplotlib key events to the figure) and :meth:`~DemonstrationRecorder.tick`
instead, on any backend (Agg needs no display).

:meth:`~DemonstrationRecorder.save` writes a demonstration file: the trace of the run with
schema ``factorgraph_nl/demonstration@1``, the command, and two more fields, ``verb`` and
``person`` (the person the verb is about), which ``fgnl train --demonstrations DIR`` reads.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from factorgraph_nl.errors import FgnlError
from factorgraph_nl.sim.scenario import Scenario
from factorgraph_nl.sim.simulation import Simulation

__all__ = ["DEMONSTRATION_SCHEMA", "KEY_DIRECTIONS", "DemonstrationRecorder"]

DEMONSTRATION_SCHEMA = "factorgraph_nl/demonstration@1"
#: key -> the unit direction it drives (x right, y up, as on the map).
KEY_DIRECTIONS: dict[str, tuple[float, float]] = {
    "up": (0.0, 1.0),
    "w": (0.0, 1.0),
    "down": (0.0, -1.0),
    "s": (0.0, -1.0),
    "left": (-1.0, 0.0),
    "a": (-1.0, 0.0),
    "right": (1.0, 0.0),
    "d": (1.0, 0.0),
}


class DemonstrationRecorder:
    """Drive a scenario's robot by keys and record the run as a demonstration of ``verb``.

    Parameters
    ----------
    scenario : Scenario
        Where, who, and the command shown.
    verb : str
        The verb being demonstrated (lower-cased).
    person : str, optional
        The person the verb is about; default the scenario's only person (none when it has
        no people). A scenario with several people needs it.
    world : optional
        The scenario's world, if already loaded.

    Examples
    --------
    >>> from factorgraph_nl.sim.scenario import default_scenario
    >>> recorder = DemonstrationRecorder(default_scenario("Retreat from the person."), "retreat")
    >>> recorder.key("press", "right")
    >>> for _ in range(10):
    ...     _ = recorder.tick()
    >>> moved = recorder.simulation.robot_history()[-1] - recorder.simulation.robot_history()[0]
    >>> round(float(moved[0]), 2), recorder.person
    (1.2, 'person')
    """

    def __init__(
        self, scenario: Scenario, verb: str, *, person: str | None = None, world: Any = None
    ) -> None:
        names = [spec.name for spec in scenario.people]
        if person is None and len(names) > 1:
            raise FgnlError(
                "the scenario has several people; say which one the verb is about",
                value=", ".join(names),
                choices=names,
                fix="pass --person NAME",
            )
        if person is not None and person not in names:
            raise FgnlError(
                "no such person in the scenario",
                value=person,
                choices=names,
                fix="pass --person with one of the scenario's people",
            )
        if not verb.strip() or " " in verb.strip():
            raise FgnlError("a verb is one word", value=verb, fix="pass --verb retreat")
        self.scenario = scenario
        self.world = scenario.load_world() if world is None else world
        self.verb = verb.strip().lower()
        self.person = person if person is not None else (names[0] if names else None)
        self.simulation = Simulation.from_scenario(scenario, self.world)
        self.held: set[str] = set()
        self.paused = False
        self.ended = False
        self._figure = None

    def key(self, kind: str, key: str | None) -> None:
        """Handle one key event: ``kind`` is ``"press"`` or ``"release"``.

        Examples
        --------
        >>> from factorgraph_nl.sim.scenario import default_scenario
        >>> recorder = DemonstrationRecorder(default_scenario(), "go")
        >>> recorder.key("press", " "); recorder.paused
        True
        >>> recorder.key("press", "enter"); recorder.ended
        True
        """
        key = (key or "").lower()
        if kind == "press":
            if key in KEY_DIRECTIONS:
                self.held.add(key)
            elif key == " ":
                self.paused = not self.paused
            elif key in ("enter", "return"):
                self.ended = True
        elif kind == "release":
            self.held.discard(key)

    def direction(self) -> np.ndarray:
        """The unit direction the held keys drive (zero when none, or they cancel).

        Examples
        --------
        >>> from factorgraph_nl.sim.scenario import default_scenario
        >>> recorder = DemonstrationRecorder(default_scenario(), "go")
        >>> recorder.key("press", "w"); recorder.key("press", "d")
        >>> recorder.direction().round(3).tolist()
        [0.707, 0.707]
        """
        total = np.zeros(2)
        for key in self.held:
            total += KEY_DIRECTIONS[key]
        norm = float(np.hypot(*total))
        return total / norm if norm > 1e-9 else total

    def tick(self) -> bool:
        """Advance one simulation step unless paused or ended; True if it stepped.

        The recording ends by itself when the scenario's time limit is reached.

        Examples
        --------
        >>> from factorgraph_nl.sim.scenario import default_scenario
        >>> recorder = DemonstrationRecorder(default_scenario(), "go")
        >>> recorder.tick(), recorder.key("press", " "), recorder.tick()
        (True, None, False)
        """
        if self.paused or self.ended:
            return False
        robot = self.simulation.robot
        reach = robot.top_speed * self.simulation.dt
        direction = self.direction()
        target = robot.xy + direction * reach if direction.any() else robot.xy.copy()
        self.simulation.step(robot_route=(float(target[0]), float(target[1])))
        if self.simulation.timed_out:
            self.ended = True
        self._redraw()
        return True

    def to_demonstration(self) -> dict[str, Any]:
        """The demonstration record: trace fields, ``verb`` and ``person``.

        Examples
        --------
        >>> from factorgraph_nl.sim.scenario import default_scenario
        >>> recorder = DemonstrationRecorder(default_scenario("Go to the kitchen."), "go")
        >>> _ = recorder.tick()
        >>> record = recorder.to_demonstration()
        >>> record["schema"], record["verb"], len(record["steps"]), record["command"]
        ('factorgraph_nl/demonstration@1', 'go', 2, 'Go to the kitchen.')
        """
        command = self.scenario.command or ""
        trace = self.simulation.to_trace(
            command, (), "completed", map_name=str(self.scenario.map)
        ).to_json()
        trace.update(schema=DEMONSTRATION_SCHEMA, verb=self.verb, person=self.person)
        return trace

    def save(self, out_dir: str | Path) -> Path:
        """Write the demonstration to ``out_dir`` as ``<verb>-<n>.json`` (the next free n).

        Examples
        --------
        >>> import tempfile
        >>> from factorgraph_nl.sim.scenario import default_scenario
        >>> recorder = DemonstrationRecorder(default_scenario(), "go")
        >>> _ = recorder.tick()
        >>> recorder.save(tempfile.mkdtemp()).name
        'go-1.json'
        """
        folder = Path(out_dir)
        folder.mkdir(parents=True, exist_ok=True)
        n = 1
        while (folder / f"{self.verb}-{n}.json").exists():
            n += 1
        path = folder / f"{self.verb}-{n}.json"
        path.write_text(json.dumps(self.to_demonstration(), indent=1) + "\n")
        return path

    # ---- the window -------------------------------------------------------------------

    def figure(self):  # type: ignore[no-untyped-def]
        """The matplotlib figure: the map, the places, the people and the robot.

        Key events sent to it (``key_press_event`` / ``key_release_event``) drive the robot.

        Examples
        --------
        >>> import matplotlib
        >>> matplotlib.use("Agg")
        >>> from matplotlib.backend_bases import KeyEvent
        >>> from factorgraph_nl.sim.scenario import default_scenario
        >>> recorder = DemonstrationRecorder(default_scenario(), "go")
        >>> fig = recorder.figure()
        >>> fig.canvas.callbacks.process("key_press_event",
        ...                              KeyEvent("key_press_event", fig.canvas, "enter"))
        >>> recorder.ended
        True
        """
        if self._figure is not None:
            return self._figure[0]
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(9, 7))
        grid = np.asarray(self.world.map.grid)
        xmin, xmax, ymin, ymax = self.world.map.extent()
        shade = np.where(grid < 0, 0.75, 1.0 - np.clip(grid, 0, 100) / 100.0)
        ax.imshow(
            shade,
            cmap="gray",
            vmin=0,
            vmax=1,
            origin="lower",
            extent=(xmin, xmax, ymin, ymax),
            interpolation="nearest",
        )
        for place in self.world.places.places:
            outline = np.vstack([place.polygon, place.polygon[:1]])
            ax.plot(outline[:, 0], outline[:, 1], color="tab:green", lw=1)
            ax.text(*place.centroid, place.name, fontsize=7, color="tab:green", ha="center")
        robot = ax.plot([], [], "o", color="tab:blue", ms=9, label="robot (you)")[0]
        trail = ax.plot([], [], "-", color="tab:blue", lw=1, alpha=0.6)[0]
        people = ax.plot([], [], "o", color="tab:red", ms=8, label="people")[0]
        ax.set_aspect("equal")
        ax.legend(loc="upper right", fontsize=8)
        title = ax.set_title("")
        fig.canvas.mpl_connect("key_press_event", lambda e: self.key("press", e.key))
        fig.canvas.mpl_connect("key_release_event", lambda e: self.key("release", e.key))
        self._figure = (fig, robot, trail, people, title)
        self._redraw()
        return fig

    def _redraw(self) -> None:
        if self._figure is None:
            return
        fig, robot, trail, people, title = self._figure
        history = self.simulation.robot_history()
        robot.set_data([history[-1, 0]], [history[-1, 1]])
        trail.set_data(history[:, 0], history[:, 1])
        xy = np.array([p.xy for p in self.simulation.people.values()]).reshape(-1, 2)
        people.set_data(xy[:, 0], xy[:, 1])
        state = "paused" if self.paused else ("ended" if self.ended else "recording")
        title.set_text(
            f"{self.scenario.command or ''}  [{self.verb}; {state}; t = "
            f"{self.simulation.time:.1f} s]  arrows/WASD drive, space pauses, Enter ends"
        )
        fig.canvas.draw_idle()

    def show(self) -> None:
        """Open the window and record until Enter (or the time limit, or closing the window).

        Examples
        --------
        >>> DemonstrationRecorder.show  # doctest: +ELLIPSIS
        <function DemonstrationRecorder.show at ...>
        """
        import matplotlib.pyplot as plt

        fig = self.figure()
        timer = fig.canvas.new_timer(interval=int(self.simulation.dt * 1000))

        def step() -> None:
            self.tick()
            if self.ended:
                timer.stop()
                plt.close(fig)

        timer.add_callback(step)
        fig.canvas.mpl_connect("close_event", lambda _e: setattr(self, "ended", True))
        timer.start()
        plt.show()
