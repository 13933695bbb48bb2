"""Slope Change: change detection on repeat point-cloud surveys of unstable slopes.

The QGIS-free core of the Slope Change QGIS plugin, usable on its own (a script, a
notebook, a Dask worker). The method follows the PhD thesis "Semi-automatic analysis of
landslide spatio-temporal evolution" (University of Florence), chapter 4.

Packages: ``slopechange.engine`` (numpy/numba kernels on arrays), ``slopechange.io``
(point clouds in and out), ``slopechange.workflow`` (the method's steps with typed
settings). Importing this package loads neither numba nor laspy.
"""

__version__ = "0.1.0"

#: the public API (slopechange.api), imported on first use so that importing this package
#: stays light
_API = (
    "ChangeSeries",
    "LevelOfDetection",
    "Morphometry",
    "NormalDistance",
    "Survey",
    "Zones",
    "change_series",
    "cluster_zones",
    "level_of_detection",
    "morphometry",
    "normal_distance",
    "read_stable_areas",
    "read_survey",
    "write_survey",
)
__all__ = ["__version__", *_API]


def __getattr__(name):
    """The public name ``name`` of :mod:`slopechange.api`, imported on first use."""
    if name not in _API:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    from . import api

    return getattr(api, name)
