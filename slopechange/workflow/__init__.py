"""The method's steps composed without QGIS: Morphometry → Normal Distance → Level of
Detection → Cluster Zones, and the Change Series loop, with typed settings and results.

The QGIS algorithms (``algorithms/``) read their parameters into these settings, call one
of these functions and write what it returns; a script or a Dask worker calls them the same.

The names are imported on first use, so that the plugin loads (and says what to install)
even where numba or laspy is missing.
"""

import importlib

#: each public name and the module that defines it
_MODULES = {
    "DISTANCE_UNITS": "change",
    "MORPHOMETRY_UNITS": "change",
    "change_summary": "change",
    "check_planes": "change",
    "compute_morphometry": "change",
    "REASON_NAMES": "cleaning",
    "clean_survey": "cleaning",
    "measure_change": "change",
    "LodResult": "lod",
    "StableAreas": "lod",
    "StablePoints": "lod",
    "compute_lod": "lod",
    "distance_values": "lod",
    "level_of_detection": "lod",
    "stable_points": "lod",
    "Log": "log",
    "SilentLog": "log",
    "distance_report": "reports",
    "lod_report": "reports",
    "morphometry_report": "reports",
    "cleaning_report": "reports",
    "registration_report": "reports",
    "coregister": "registration",
    "moved_metadata": "registration",
    "read_transform": "registration",
    "read_initial_transform": "registration",
    "transform_text": "registration",
    "series_report": "reports",
    "zones_report": "reports",
    "EVOLUTION_FIELDS": "series",
    "PERIOD_FIELDS": "series",
    "SeriesIO": "series",
    "SeriesResult": "series",
    "period_attributes": "series",
    "run_series": "series",
    "survey_dates": "series",
    "CLUSTER_METHODS": "settings",
    "CleaningSettings": "settings",
    "CoregistrationSettings": "settings",
    "MOTIONS": "settings",
    "REGISTRATION_METHODS": "settings",
    "RETURN_CHOICES": "settings",
    "DistanceSettings": "settings",
    "HULLS": "settings",
    "LOD_METHODS": "settings",
    "LodSettings": "settings",
    "NORMAL_MODES": "settings",
    "NormalSettings": "settings",
    "ORIENTATIONS": "settings",
    "SERIES_MODES": "settings",
    "SeriesSettings": "settings",
    "ZoneSettings": "settings",
    "parse_sensor_position": "settings",
    "Crs": "survey",
    "Survey": "survey",
    "check_same_crs": "survey",
    "make_survey": "survey",
    "open_survey": "survey",
    "KIND": "zones",
    "ZONE_FIELDS": "zones",
    "find_zones": "zones",
    "zone_attributes": "zones",
    "zone_outline": "zones",
    "zone_totals": "zones",
}

__all__ = sorted(_MODULES)


def __getattr__(name):
    """The public name ``name``, imported from its module on first use."""
    if name not in _MODULES:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f".{_MODULES[name]}", __name__), name)
