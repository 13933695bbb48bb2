"""The method's settings as typed values (lengths in metres), one dataclass per step.

``metadata()`` gives the names stored in the outputs and shown in the reports (they are
the names of earlier versions, so that an output of one version is reused by the next).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

from ..errors import ParameterError
from ..i18n import tr

ORIENTATIONS = ("up", "sensor")
NORMAL_MODES = ("local", "vertical")
LOD_METHODS = ("std", "1.96std", "p95abs", "user")
CLUSTER_METHODS = ("linkage", "dbscan")
HULLS = ("convex", "concave")
SERIES_MODES = ("reference", "previous")
MOTIONS = ("rigid", "translation")
REGISTRATION_METHODS = ("point_to_plane", "point_to_point")
RETURN_CHOICES = ("all", "first", "last", "single")

#: the attributes Normal Distance writes that are distances (m)
DISTANCE_FIELDS = ("avg_distance", "distance", "distance_x", "distance_y", "distance_z")


@dataclass(frozen=True)
class NormalSettings:
    """The local planes (thesis 4.1.2.1): cube half-side R (m), N_min, the normals'
    orientation ("up" or "sensor") and the sensor position (x, y, z in the cloud's CRS)."""

    cube_half_side: float = 1.0
    min_points: int = 10
    orientation: str = "up"
    sensor_position: tuple[float, float, float] | None = None

    def __post_init__(self):
        if self.orientation == "sensor" and self.sensor_position is None:
            raise ParameterError(
                tr(
                    "Orienting the normals towards the sensor needs the sensor position as "
                    "three finite numbers 'x, y, z' in the cloud's CRS."
                )
            )

    def metadata(self) -> dict:
        position = self.sensor_position
        return {**asdict(self), "sensor_position": None if position is None else list(position)}


@dataclass(frozen=True)
class DistanceSettings:
    """The comparison (thesis 4.1.2.2): the planes, the prism's base half-side r (m) and
    full length Za (m; change up to ±Za/2 is found), the averaging cube half-side Ra (m; 0 =
    none), the direction ("local" normal or "vertical") and the registration error (m)."""

    normal: NormalSettings = field(default_factory=NormalSettings)
    base_half_side: float = 0.5
    prism_full_length: float = 5.0
    average_half_side: float = 1.0
    normal_mode: str = "local"
    registration_error: float = 0.0

    def metadata(self) -> dict:
        return {
            **self.normal.metadata(),
            "base_half_side": self.base_half_side,
            "max_length": self.prism_full_length,
            "average_half_side": self.average_half_side,
            "normal_mode": self.normal_mode,
            "registration_error": self.registration_error,
        }


@dataclass(frozen=True)
class LodSettings:
    """The level of detection (thesis 4.2): the distance attribute, the method (std,
    1.96std, p95abs or user), the user's value (m) and whether the mean stable distance
    (a registration offset) is subtracted from every distance."""

    field: str = "avg_distance"
    method: str = "std"
    user_value: float | None = None
    correct_bias: bool = False

    def __post_init__(self):
        if self.method == "user" and self.user_value is None:
            raise ParameterError(
                tr(
                    "The method 'User value' needs the level of detection in metres: set "
                    "LOD_VALUE (the thesis chose 0.2 m by hand at Ricasoli)."
                )
            )

    def metadata(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class ZoneSettings:
    """The zones (thesis 4.3): clustering method, multiplication factor F, DBSCAN's
    minimum neighbours, minimum points per zone and the outline (convex or concave, with
    its ratio 0–1)."""

    method: str = "linkage"
    factor: float = 10.0
    min_neighbours: int = 5
    min_zone_points: int = 10
    hull: str = "convex"
    concave_ratio: float = 0.3

    def __post_init__(self):
        if not self.factor > 0:
            raise ParameterError(
                tr(
                    "The multiplication factor F must be greater than 0 (got {factor}); the "
                    "thesis found 12.8–13 best at San Leo."
                ).format(factor=self.factor)
            )

    def metadata(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class CoregistrationSettings:
    """Co-registration of a survey onto the reference by ICP (thesis 2, 5.1.2): the
    reference's planes (for point-to-plane), the motion ("rigid" or "translation"), the
    method ("point_to_plane" or "point_to_point"), the largest correspondence distance (m),
    the iterations, the convergence distance (m), an initial 4×4 transformation (rows,
    in the compared cloud's file units; None: identity) and what to do with directions of
    the motion the stable areas do not determine ("leave" them unmoved, or "refuse")."""

    normal: NormalSettings = field(default_factory=NormalSettings)
    motion: str = "rigid"
    method: str = "point_to_plane"
    max_distance: float = 1.0
    max_iterations: int = 50
    convergence: float = 1e-4
    initial_transform: tuple[tuple[float, ...], ...] | None = None
    undetermined: str = "leave"

    def metadata(self) -> dict:
        return {
            "cube_half_side": self.normal.cube_half_side,
            "motion": self.motion,
            "registration_method": self.method,
            "max_distance": self.max_distance,
            "max_iterations": self.max_iterations,
            "convergence": self.convergence,
            "initial_transform": None
            if self.initial_transform is None
            else [list(row) for row in self.initial_transform],
            "undetermined_directions": self.undetermined,
        }


@dataclass(frozen=True)
class CleaningSettings:
    """Which points of a survey to keep (engine.cleaning): LAS classes (None: all), returns
    ("all", "first", "last", "single"), statistical outlier removal (k neighbours, None:
    off; limit mean + n·σ) and isolated points (fewer than N neighbours, None: off, within
    the radius in m)."""

    classes: tuple[int, ...] | None = None
    returns: str = "all"
    sor_neighbours: int | None = None
    sor_std_ratio: float = 2.0
    min_neighbours: int | None = None
    radius: float = 1.0

    def __post_init__(self):
        for value, what in (
            (self.sor_neighbours, "SOR_NEIGHBOURS (k)"),
            (self.min_neighbours, "MIN_NEIGHBOURS (N)"),
        ):
            if value is not None and value <= 0:
                raise ParameterError(
                    tr(
                        "{name} must be a whole number of at least 1 (got {value}); leave it "
                        "empty to switch that filter off."
                    ).format(name=what, value=value)
                )

    def metadata(self) -> dict:
        return {**asdict(self), "classes": None if self.classes is None else list(self.classes)}


@dataclass(frozen=True)
class SeriesSettings:
    """A series: every step's settings, the periods ("reference": each survey against the
    first; "previous": against the one before), one LoD per period or one shared, and
    the alert rates (mm/h; None: no alert levels)."""

    distance: DistanceSettings = field(default_factory=DistanceSettings)
    lod: LodSettings = field(default_factory=LodSettings)
    zones: ZoneSettings = field(default_factory=ZoneSettings)
    mode: str = "reference"
    shared_lod: bool = False
    pre_alarm: float | None = None
    alarm: float | None = None
    registration: CoregistrationSettings | None = None  # None: the surveys as they are

    def __post_init__(self):
        if self.pre_alarm is not None and self.alarm is not None and self.pre_alarm >= self.alarm:
            raise ParameterError(
                tr(
                    "The pre-alarm rate ({pre_alarm} mm/h) must be below the alarm rate "
                    "({alarm} mm/h); Calatabiano used 0.5 and 1.0 mm/h."
                ).format(pre_alarm=self.pre_alarm, alarm=self.alarm)
            )

    def metadata(self) -> dict:
        return {
            "mode": self.mode,
            **self.distance.metadata(),
            **self.lod.metadata(),
            **self.zones.metadata(),
            "pre_alarm_mm_per_h": self.pre_alarm,
            "alarm_mm_per_h": self.alarm,
            "register": self.registration is not None,
            **(self.registration.metadata() if self.registration is not None else {}),
        }


def parse_sensor_position(text: str | None) -> tuple[float, float, float]:
    """``"x, y, z"`` (commas, spaces or semicolons) as three finite numbers."""
    parts = (text or "").replace(";", " ").replace(",", " ").split()
    try:
        values = [float(part) for part in parts]
    except ValueError:
        values = []
    if len(values) != 3 or not all(math.isfinite(value) for value in values):
        raise ParameterError(
            tr(
                "Orienting the normals towards the sensor needs the sensor position as three "
                "finite numbers 'x, y, z' in the cloud's CRS (got '{text}')."
            ).format(text=text or "")
        )
    return tuple(values)
