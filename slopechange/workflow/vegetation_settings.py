"""The settings of the ground filter and of the vegetation classifier's features, free of
numba and scipy (the algorithms' parameters read them when the plugin loads)."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..engine.scales import check_scales, feature_names
from ..errors import ParameterError
from ..i18n import tr

HEIGHT_FEATURE = "height_above_ground"
#: the feature that is 1 where the ground filter finds ground, else 0
GROUND_FEATURE = "ground_filter"
#: the surface's cells read beyond the widest window on each side: the interpolation of a
#: tile's edge uses the ground cells that far out
MARGIN_CELLS = 4


@dataclass(frozen=True)
class GroundSettings:
    """The ground filter (SMRF): cell side c, largest window W, height threshold h (m),
    steepest terrain slope θ (degrees) and the slope scalar s."""

    cell_size: float = 2.0
    max_window: float = 18.0
    terrain_slope: float = 45.0
    height_threshold: float = 0.15
    slope_scalar: float = 0.25

    def check(self) -> None:
        """Refuse sizes that are not positive and a slope outside 0–89° (ParameterError)."""
        for value, name in (
            (self.cell_size, tr("cell size")),
            (self.max_window, tr("largest window")),
            (self.height_threshold, tr("height threshold")),
        ):
            if not value > 0:
                raise ParameterError(
                    tr("The ground filter's {name} must be positive (got {value:g} m).").format(
                        name=name, value=value
                    )
                )
        if not 0 < self.terrain_slope < 90:
            raise ParameterError(
                tr(
                    "The steepest terrain slope must be between 0 and 90 degrees (got {value:g})."
                ).format(value=self.terrain_slope)
            )

    @property
    def halo_m(self) -> float:
        """How far around a tile (m) the filter reads points: the widest window and the
        cells the surface's interpolation uses beyond it."""
        return self.max_window + MARGIN_CELLS * self.cell_size

    def metadata(self) -> dict:
        """The settings under the names stored in the outputs and shown in the reports."""
        return {
            "cell_size": self.cell_size,
            "max_window": self.max_window,
            "terrain_slope": self.terrain_slope,
            "height_threshold": self.height_threshold,
            "slope_scalar": self.slope_scalar,
        }

    @classmethod
    def of(cls, values: dict) -> GroundSettings:
        """The settings stored by :meth:`metadata`."""
        return cls(**{name: float(values[name]) for name in cls().metadata()})


@dataclass(frozen=True)
class FeatureSettings:
    """The classifier's features: the dimensionality at ``scales`` (cube half-sides, m)
    and the height above the surface of the ground filter of ``ground``."""

    scales: tuple = (0.5, 1.0, 2.0)
    ground: GroundSettings = field(default_factory=GroundSettings)

    def check(self) -> None:
        """Refuse scales that are not positive and a bad ground filter (ParameterError)."""
        try:
            check_scales(self.scales)
        except ValueError as error:
            raise ParameterError(str(error)) from None
        self.ground.check()

    @property
    def names(self) -> list[str]:
        return feature_names(check_scales(self.scales)) + [HEIGHT_FEATURE, GROUND_FEATURE]

    @property
    def halo_m(self) -> float:
        return max(max(self.scales), self.ground.halo_m)

    def metadata(self) -> dict:
        return {"scales": list(check_scales(self.scales)), "ground": self.ground.metadata()}

    @classmethod
    def of(cls, values: dict) -> FeatureSettings:
        return cls(tuple(float(s) for s in values["scales"]), GroundSettings.of(values["ground"]))
