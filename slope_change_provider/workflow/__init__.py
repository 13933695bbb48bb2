"""The method's steps composed without QGIS: Morphometry → Normal Distance → Level of
Detection → Cluster Zones, and the Change Series loop, with typed settings and results.

The QGIS algorithms (``algorithms/``) read their parameters into these settings, call one
of these functions and write what it returns; a script or a Dask worker calls them the same.
"""

from .change import (
    DISTANCE_UNITS,
    MORPHOMETRY_UNITS,
    change_summary,
    compute_morphometry,
    measure_change,
)
from .lod import (
    LodResult,
    StableAreas,
    StablePoints,
    compute_lod,
    distance_values,
    level_of_detection,
    stable_points,
)
from .log import Log, SilentLog
from .reports import distance_report, lod_report, morphometry_report, series_report, zones_report
from .series import (
    EVOLUTION_FIELDS,
    PERIOD_FIELDS,
    SeriesIO,
    SeriesResult,
    period_attributes,
    run_series,
    survey_dates,
)
from .settings import (
    CLUSTER_METHODS,
    HULLS,
    LOD_METHODS,
    NORMAL_MODES,
    ORIENTATIONS,
    SERIES_MODES,
    DistanceSettings,
    LodSettings,
    NormalSettings,
    SeriesSettings,
    ZoneSettings,
    parse_sensor_position,
)
from .survey import Crs, Survey, make_survey, open_survey
from .zones import KIND, ZONE_FIELDS, find_zones, zone_attributes, zone_outline, zone_totals

__all__ = [
    "CLUSTER_METHODS",
    "DISTANCE_UNITS",
    "EVOLUTION_FIELDS",
    "HULLS",
    "KIND",
    "LOD_METHODS",
    "MORPHOMETRY_UNITS",
    "NORMAL_MODES",
    "ORIENTATIONS",
    "PERIOD_FIELDS",
    "SERIES_MODES",
    "ZONE_FIELDS",
    "Crs",
    "DistanceSettings",
    "LodResult",
    "LodSettings",
    "Log",
    "NormalSettings",
    "SeriesIO",
    "SeriesResult",
    "SeriesSettings",
    "SilentLog",
    "StableAreas",
    "StablePoints",
    "Survey",
    "ZoneSettings",
    "change_summary",
    "compute_lod",
    "compute_morphometry",
    "distance_report",
    "distance_values",
    "find_zones",
    "level_of_detection",
    "lod_report",
    "make_survey",
    "measure_change",
    "morphometry_report",
    "open_survey",
    "parse_sensor_position",
    "period_attributes",
    "run_series",
    "series_report",
    "stable_points",
    "survey_dates",
    "zone_attributes",
    "zone_outline",
    "zone_totals",
    "zones_report",
]
