"""The scales of the multi-scale features (cube half-sides, m) and the features' names,
without numba or scipy: the plugin's parameters read them before the engine is needed."""

from __future__ import annotations

import math

from ..i18n import tr

#: the names of the three dimensionality features of one scale, in the order stored
DIMENSIONALITY = ("linearity", "planarity", "scattering")


def feature_names(scales) -> list[str]:
    """The names of the dimensionality features of ``scales`` (m), e.g. ``planarity_0.5``."""
    return [f"{name}_{scale:g}" for scale in scales for name in DIMENSIONALITY]


def check_scales(scales) -> list[float]:
    """The scales (cube half-sides, m) sorted and without repeats; a scale that is not a
    positive number, or no scale at all, is refused (ValueError)."""
    values = [float(scale) for scale in scales]
    if not values or not all(math.isfinite(value) for value in values) or min(values) <= 0:
        raise ValueError(
            tr(
                "The scales must be positive cube half-sides in metres (for example "
                "0.5, 1, 2); got {scales}."
            ).format(scales=", ".join(f"{value:g}" for value in values) or tr("none"))
        )
    return sorted(set(values))
