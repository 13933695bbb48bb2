"""The numba engine of Slope Change: the method's computations on numpy arrays, free of QGIS.

The public API is the names of ``__all__``, imported from here (``from
slopechange.engine import normal_distance``). Only :class:`Progress` and
:class:`Canceled` are imported with the package; every other name loads its module (and
numba, scipy) on first use, so that the I/O layer and the plugin load without them, and no
kernel is compiled before it is called (``jit.py``: compiled kernels are cached on disk).
"""

from __future__ import annotations

import importlib
import sys
import types

from .progress import Canceled, Progress

#: public name -> module of the engine defining it
_MODULE_OF = {
    **dict.fromkeys(
        ("morphometry", "smallest_eigenvector"),
        "morphometry",
    ),
    **dict.fromkeys(
        ("orient_normals", "azimuth_slope", "face_towards", "VERTICAL_TOLERANCE_DEG"),
        "orientation",
    ),
    **dict.fromkeys(
        (
            "normal_distance",
            "cube_average",
            "point_level_of_detection",
            "m3c2_level_of_detection",
            "Z95",
        ),
        "normal_distance",
    ),
    **dict.fromkeys(
        ("single_linkage", "dbscan", "mean_nearest_neighbour_distance"),
        "clustering",
    ),
    **dict.fromkeys(
        (
            "cluster_zones",
            "describe_zones",
            "Zone",
            "ClusterResult",
            "CLUSTER_METHODS",
            "HULLS",
            "WHOLE_ZONE_FACTOR",
        ),
        "zones",
    ),
    **dict.fromkeys(
        ("points_in_polygons", "stable_statistics", "lod_from_stable_values", "LOD_METHODS"),
        "stable_areas",
    ),
    **dict.fromkeys(
        (
            "Period",
            "epoch_order",
            "make_periods",
            "track_zones",
            "alert_level",
            "evolution_rows",
        ),
        "series",
    ),
    **dict.fromkeys(
        (
            "register",
            "apply_transform",
            "RegistrationSettings",
            "RegistrationResult",
            "RegistrationError",
            "NotConvergedError",
            "TooFewPointsError",
        ),
        "registration",
    ),
    **dict.fromkeys(
        ("clean", "CleaningSettings", "CleaningResult", "Reason"),
        "cleaning",
    ),
    **dict.fromkeys(("nearest_neighbours", "neighbour_grid"), "neighbours"),
    **dict.fromkeys(("build_grid", "Grid", "CellGrid", "prism_scratch_rows"), "grid"),
    **dict.fromkeys(
        ("plan_tiles", "Tile", "Box", "Extent", "MemoryBudgetError", "halo_points"),
        "tiles",
    ),
}

__all__ = ["Canceled", "Progress", *_MODULE_OF]


def __getattr__(name: str):
    """Load the module of a public name on first use (PEP 562)."""
    module = _MODULE_OF.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(f".{module}", __name__), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))


class _Engine(types.ModuleType):
    """The package, keeping its public functions ``morphometry`` and ``normal_distance``
    when Python's import system sets the modules of the same names on it: the functions
    are public, their modules are reached by ``from .morphometry import ...``."""

    def __setattr__(self, name, value):
        if not (isinstance(value, types.ModuleType) and _MODULE_OF.get(name) == name):
            super().__setattr__(name, value)


sys.modules[__name__].__class__ = _Engine
