"""Names and thresholds of the verb features (Table 2, Eq. 5-7) and the inputs they need.

:class:`VerbFeatureConfig` holds the thresholds of the six Table 2 booleans and says which
summaries :func:`~factorgraph_nl.models.features.verb_features` appends to the paper's 21
means; :func:`verb_feature_names` names the columns. The computation itself lives in
:mod:`factorgraph_nl.models.features` (booleans and summaries) and
:mod:`factorgraph_nl.models.pair_features` (all pairs at once).
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations
from typing import Protocol

import numpy as np

from factorgraph_nl.models.feature_inputs import FeatureInputError

__all__ = [
    "BOOLEAN_NAMES",
    "DISTANCE_BANK",
    "EXTREME_FEATURE_NAMES",
    "PAPER_FEATURE_NAMES",
    "TEMPORAL_FEATURE_NAMES",
    "VerbFeatureConfig",
    "Visibility",
    "bank_feature_names",
    "verb_feature_names",
    "window_half_steps",
]

BOOLEAN_NAMES: tuple[str, ...] = (
    "landmark_towards_figure",
    "figure_towards_landmark",
    "visible",
    "close",
    "landmark_moving",
    "figure_moving",
)
_PAIRS: tuple[tuple[int, int], ...] = tuple(combinations(range(len(BOOLEAN_NAMES)), 2))
PAPER_FEATURE_NAMES: tuple[str, ...] = BOOLEAN_NAMES + tuple(
    f"{BOOLEAN_NAMES[i]}_and_{BOOLEAN_NAMES[j]}" for i, j in _PAIRS
)
TEMPORAL_FEATURE_NAMES: tuple[str, ...] = (
    *(f"{name}_first_third" for name in BOOLEAN_NAMES),
    *(f"{name}_last_third" for name in BOOLEAN_NAMES),
    "distance_end_share",
)
EXTREME_FEATURE_NAMES: tuple[str, ...] = (
    *(f"{name}_ever" for name in BOOLEAN_NAMES),
    *(f"{name}_at_end" for name in BOOLEAN_NAMES),
)
_PAIR_ROWS = np.array([i for i, _ in _PAIRS])
_PAIR_COLS = np.array([j for _, j in _PAIRS])
#: Distances (m) of the distance bank: a spread from "touching" to "across a room", chosen
#: without reference to any rule that judges a verb, so the classifier weighs them itself.
DISTANCE_BANK: tuple[float, ...] = (0.5, 1.0, 2.0, 3.0, 4.0, 6.0)


def bank_feature_names(bank: tuple[float, ...]) -> tuple[str, ...]:
    """Names of the distance-bank columns: per distance d, the fraction of steps within d,
    whether any step is within d, and whether the last step is.

    Examples
    --------
    >>> bank_feature_names((0.5, 2.0))[:4]
    ('within_0.5m', 'within_0.5m_ever', 'within_0.5m_at_end', 'within_2m')
    """
    out: list[str] = []
    for d in bank:
        label = f"within_{d:g}m"
        out += [label, f"{label}_ever", f"{label}_at_end"]
    return tuple(out)


class Visibility(Protocol):
    """What the extractor needs from :class:`factorgraph_nl.world.visibility.Visibility`.

    Anything with an ``is_visible`` method of this signature works (a structural type).

    Examples
    --------
    >>> class WallEverywhere:  # nothing is ever in sight
    ...     def is_visible(self, a_xy, b_xy):
    ...         return np.zeros(len(a_xy), dtype=bool)
    >>> from factorgraph_nl.models.features import verb_booleans
    >>> figure = np.array([[[0.0, 0.0], [0.5, 0.0], [1.0, 0.0]]])
    >>> booleans, _ = verb_booleans(
    ...     figure, np.array([[2.9, 0.0]] * 3), dt=0.5, visibility=WallEverywhere()
    ... )
    >>> BOOLEAN_NAMES[2], booleans[0, :, 2].tolist()
    ('visible', [False, False, False])
    """

    def is_visible(self, a_xy: np.ndarray, b_xy: np.ndarray) -> np.ndarray:
        """Vectorised line of sight: ``(M, 2), (M, 2) or (2,) -> (M,)`` bool.

        The extractor passes a single ``(2,)`` point when the landmark never moves (a place,
        an object, a person standing still): the world's implementation then reads one
        cached visibility map instead of walking M rays (~3 ms instead of ~0.8 s for 10^5).

        Examples
        --------
        >>> from factorgraph_nl.world.maps import OccupancyMap
        >>> from factorgraph_nl.world.visibility import Visibility as GridVisibility
        >>> grid = np.zeros((3, 5), dtype=np.int8)
        >>> grid[:, 2] = 100  # a wall across the map
        >>> vis: Visibility = GridVisibility(OccupancyMap.from_array(grid, resolution=1.0))
        >>> vis.is_visible(np.array([[0.5, 1.5], [3.5, 1.5]]), np.array([4.5, 1.5])).tolist()
        [False, True]
        """
        ...


@dataclass(frozen=True)
class VerbFeatureConfig:
    """Thresholds of the Table 2 booleans.

    Parameters
    ----------
    window_seconds : float
        Width of the window centred on each step (the paper's 1 s).
    moving_speed : float
        Window speed (m/s) above which something counts as moving.
    towards_cos : float
        Minimum cosine between a mover's displacement and the direction to the other one.
    close_distance : float
        Distance (m) below which figure and landmark are close.
    temporal_thirds : bool
        Append :data:`TEMPORAL_FEATURE_NAMES` to the paper's 21 features.
    extremes : bool
        Append :data:`EXTREME_FEATURE_NAMES` (after the temporal ones).
    distance_bank : tuple of float
        Distances (m) whose :func:`bank_feature_names` columns are appended last (empty:
        none). A bank lets the classifier find which distances matter to a verb instead of
        being told one.

    Examples
    --------
    >>> VerbFeatureConfig().close_distance
    2.0
    >>> VerbFeatureConfig(moving_speed=-1)
    Traceback (most recent call last):
    ...
    factorgraph_nl.models.feature_inputs.FeatureInputError: moving_speed must be >= 0 -1; ...
    """

    window_seconds: float = 1.0
    moving_speed: float = 0.15
    towards_cos: float = 0.5
    close_distance: float = 2.0
    temporal_thirds: bool = False
    extremes: bool = False
    distance_bank: tuple[float, ...] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "distance_bank", tuple(float(d) for d in self.distance_bank))
        if any(not (np.isfinite(d) and d > 0) for d in self.distance_bank):
            raise FeatureInputError(
                "distance_bank distances must be > 0",
                value=self.distance_bank,
                fix="pass positive distances in metres, e.g. (0.5, 1, 2, 4)",
            )
        checks = (
            ("window_seconds", self.window_seconds > 0, "must be > 0"),
            ("moving_speed", self.moving_speed >= 0, "must be >= 0"),
            ("towards_cos", -1 <= self.towards_cos < 1, "must be in [-1, 1)"),
            ("close_distance", self.close_distance > 0, "must be > 0"),
        )
        for field, ok, rule in checks:
            value = getattr(self, field)
            if not (ok and np.isfinite(value)):
                raise FeatureInputError(
                    f"{field} {rule}", value=value, fix=f"pass a finite {field} that {rule}"
                )


def verb_feature_names(config: VerbFeatureConfig | None = None) -> tuple[str, ...]:
    """Names of the columns :func:`verb_features` returns for ``config``.

    Examples
    --------
    >>> names = verb_feature_names()
    >>> len(names), names[3], names[-1]
    (21, 'close', 'landmark_moving_and_figure_moving')
    >>> len(verb_feature_names(VerbFeatureConfig(temporal_thirds=True)))
    34
    >>> len(verb_feature_names(VerbFeatureConfig(temporal_thirds=True, extremes=True)))
    46
    >>> verb_feature_names(VerbFeatureConfig(distance_bank=(1.0,)))[-1]
    'within_1m_at_end'
    """
    config = config or VerbFeatureConfig()
    return (
        PAPER_FEATURE_NAMES
        + (TEMPORAL_FEATURE_NAMES if config.temporal_thirds else ())
        + (EXTREME_FEATURE_NAMES if config.extremes else ())
        + bank_feature_names(config.distance_bank)
    )


def window_half_steps(dt: float, window_seconds: float = 1.0) -> int:
    """Steps on each side of the centre: ``round(window / (2 dt))``, at least one.

    Examples
    --------
    >>> window_half_steps(0.1), window_half_steps(0.25), window_half_steps(1.0)
    (5, 2, 1)
    """
    return max(1, int(np.floor(window_seconds / (2.0 * dt) + 0.5)))


def _check_dt(dt: float) -> float:
    if not (isinstance(dt, int | float | np.floating | np.integer) and np.isfinite(dt) and dt > 0):
        raise FeatureInputError(
            "dt must be a positive number of seconds", value=dt, fix="pass dt=0.1"
        )
    return float(dt)
