"""The method as a Python library: surveys in, arrays and dataclasses out (no QGIS).

A script or a notebook works as with py4dgeo::

    import slopechange as sc

    first = sc.read_survey("mountain_2021.laz")
    later = sc.read_survey("mountain_2022.laz")
    change = sc.normal_distance(first, later, base_half_side=2.0, max_length=8.0)
    lod = sc.level_of_detection(change, "stable_areas.geojson")
    zones = sc.cluster_zones(lod, factor=5.0)

Every length is in metres (a cloud in feet is converted, as in QGIS), angles in degrees.
Each function is one step of the thesis' method and runs the same code as the QGIS
algorithm of the same name, in memory; messages go to ``log`` (a ``workflow.Log``; by default
kept in a ``SilentLog``) and bad input raises :class:`~slopechange.errors.InputError` or
:class:`~slopechange.errors.ParameterError` with one sentence saying what to do.
"""

from __future__ import annotations

import dataclasses
import datetime
import os
import re
from dataclasses import dataclass

import numpy as np

from . import _API, workflow
from .engine import Progress, Zone
from .errors import ParameterError
from .i18n import tr
from .io import PointCloud, is_geographic, read_point_cloud, write_point_cloud
from .io.polygons import polygons_of
from .workflow import (
    DistanceSettings,
    LodSettings,
    NormalSettings,
    SeriesSettings,
    StableAreas,
    Survey,
    ZoneSettings,
)

__all__ = list(_API)  # the names the package re-exports


def _log(log):
    return workflow.SilentLog() if log is None else log


def read_survey(path, crs=None, label: str = "survey", log=None) -> Survey:
    """The point cloud file ``path`` (LAS, LAZ, COPC, EPT, VPC or text) as a
    :class:`~slopechange.workflow.Survey`: ``survey.cloud.xyz`` (n, 3, file units),
    ``survey.cloud.attributes`` (every dimension), ``survey.factors`` (metres per file unit).
    ``crs``: its CRS as WKT or an object with ``to_wkt()`` (a pyproj CRS), None: the file's;
    a cloud without CRS is taken in metres, one in degrees is refused."""
    return _read(os.fspath(path), crs, label, _log(log))


def _crs(crs, cloud: PointCloud) -> workflow.Crs | None:
    """The :class:`~slopechange.workflow.Crs` of ``crs`` (WKT, or with ``to_wkt()``), else of
    the cloud's file; None when neither is known."""
    wkt = crs.to_wkt() if hasattr(crs, "to_wkt") else crs
    wkt = wkt or cloud.crs_wkt
    if not wkt:
        return None
    name = re.search(r'"([^"]*)"', wkt)
    label = name.group(1) if name else tr("a CRS without a name")
    return workflow.Crs(wkt, label, is_geographic(wkt), wkt)


def write_survey(path, survey: Survey, attributes: dict | None = None, metadata=None) -> None:
    """Write ``survey``'s cloud with ``attributes`` (arrays by name, one value per point;
    e.g. ``result.attributes``) to ``path`` (format by its extension, as in QGIS), in its
    CRS; the file appears only when complete."""
    write_point_cloud(
        os.fspath(path), survey.cloud, attributes or {}, metadata, crs_wkt=survey.crs_wkt
    )


def _with(survey: Survey, attributes: dict, metadata: dict) -> Survey:
    """``survey`` with ``attributes`` added to its cloud (as a QGIS output holds them)."""
    cloud = dataclasses.replace(
        survey.cloud, attributes={**survey.cloud.attributes, **attributes}, metadata=metadata
    )
    return dataclasses.replace(survey, cloud=cloud)


# ----------------------------------------------------------------------------- steps


@dataclass(frozen=True)
class Morphometry:
    """Morphometry of every point (thesis 4.1.2.1): ``normals`` (n, 3, unit vectors),
    ``azimuth`` and ``slope`` (°) of the local plane, ``roughness`` (m, the points' spread
    about it), ``density`` (points/m³) and ``neighbours`` (points in the cube); NaN where
    no plane fits. ``attributes``: every array by the name the QGIS output gives it;
    ``survey``: the survey with them (what Normal Distance reuses)."""

    normals: np.ndarray
    azimuth: np.ndarray
    slope: np.ndarray
    roughness: np.ndarray
    density: np.ndarray
    neighbours: np.ndarray
    attributes: dict
    survey: Survey


def morphometry(
    survey: Survey,
    cube_half_side: float = NormalSettings.cube_half_side,
    min_points: int = NormalSettings.min_points,
    orientation: str = NormalSettings.orientation,
    sensor_position=None,
    log=None,
    progress: Progress | None = None,
) -> Morphometry:
    """The best-fit plane of each point's neighbourhood cube of half-side R =
    ``cube_half_side`` (m) with at least N_min = ``min_points`` points (thesis eqs 14–17);
    normals point ``orientation`` "up" or towards the ``sensor_position`` (x, y, z in the
    cloud's CRS)."""
    settings = NormalSettings(cube_half_side, min_points, orientation, sensor_position)
    attributes = workflow.compute_morphometry(survey, settings, _log(log), progress or Progress())
    metadata = {"algorithm": "morphometry", **settings.metadata()}
    return Morphometry(
        _normals(attributes),
        attributes["azimuth"],
        attributes["slope"],
        attributes["roughness"],
        attributes["density"],
        attributes["neighbours"],
        attributes,
        _with(survey, attributes, metadata),
    )


def _normals(attributes: dict) -> np.ndarray:
    return np.column_stack([attributes[f"normal_{axis}"] for axis in "xyz"])


@dataclass(frozen=True)
class NormalDistance:
    """The change of every reference point along its normal (thesis 4.1.2.2): ``distance``
    (m, signed: + towards the normal), ``avg_distance`` (m, averaged over the cube of
    half-side Ra), ``lod95`` (m, its 95 % uncertainty), ``significant`` (|distance| >
    lod95), ``normals`` (n, 3); NaN where the prism holds no compared point. ``median`` (m)
    and ``no_data`` and ``significant_points`` (counts) summarise them; ``attributes`` holds
    every array by its QGIS name and ``survey`` the reference with them."""

    distance: np.ndarray
    avg_distance: np.ndarray
    lod95: np.ndarray
    significant: np.ndarray
    normals: np.ndarray
    median: float
    no_data: int
    significant_points: int
    attributes: dict
    survey: Survey


def normal_distance(
    reference: Survey | Morphometry,
    compared: Survey,
    base_half_side: float = DistanceSettings.base_half_side,
    max_length: float = DistanceSettings.prism_full_length,
    average_half_side: float = DistanceSettings.average_half_side,
    cube_half_side: float = NormalSettings.cube_half_side,
    min_points: int = NormalSettings.min_points,
    normal_mode: str = DistanceSettings.normal_mode,
    registration_error: float = DistanceSettings.registration_error,
    log=None,
    progress: Progress | None = None,
) -> NormalDistance:
    """The distance from each ``reference`` point to the ``compared`` cloud along its
    normal, in a square prism of half-base r = ``base_half_side`` (m) and full length Za =
    ``max_length`` (m), averaged over Ra = ``average_half_side`` (m; 0: none). Normals from
    planes of R = ``cube_half_side`` (m) and N_min = ``min_points`` (reused from a
    :class:`Morphometry` given as ``reference``), or vertical (``normal_mode`` "vertical");
    ``registration_error`` (m) widens lod95."""
    if isinstance(reference, Morphometry):
        reference = reference.survey
    settings = _distance_settings(
        base_half_side=base_half_side,
        max_length=max_length,
        average_half_side=average_half_side,
        cube_half_side=cube_half_side,
        min_points=min_points,
        normal_mode=normal_mode,
        registration_error=registration_error,
    )
    attributes = workflow.measure_change(
        reference, compared, settings, _log(log), progress or Progress()
    )
    summary = workflow.change_summary(attributes, reference.cloud.n)
    metadata = {"algorithm": "normaldistance", **settings.metadata()}
    normals = (
        _normals(attributes)
        if "normal_x" in attributes
        else np.tile([0.0, 0.0, 1.0], (reference.cloud.n, 1))
    )
    return NormalDistance(
        attributes["distance"],
        attributes["avg_distance"],
        attributes["lod95"],
        attributes["significant"].astype(bool),
        normals,
        summary["median"],
        summary["no_data"],
        summary["significant"],
        attributes,
        _with(reference, attributes, metadata),
    )


def read_stable_areas(areas, layer: str | None = None) -> StableAreas:
    """Stable areas from shapely geometries (or anything with ``__geo_interface__``),
    GeoJSON mappings, a GeoJSON file or a GeoPackage file (``layer``: its table when it has
    several), in the cloud's CRS; names from a ``name`` property."""
    if isinstance(areas, StableAreas):
        return areas
    stable = StableAreas([], [], [])
    for index, polygon in enumerate(polygons_of(areas, layer)):
        stable.names.append(polygon.name)
        stable.parts.extend(polygon.parts)
        stable.part_owner.extend([index] * len(polygon.parts))
    return stable


@dataclass
class LevelOfDetection(workflow.LodResult):
    """The level of detection (thesis 4.2): ``lod`` (m) and the stable points' ``mean``,
    ``std``, ``rmse`` (m) and count (``stable_points``); ``bias`` (m) subtracted with
    ``correct_bias`` (else 0); ``statistics`` per polygon (``names``). Per point:
    ``values`` (m, the distances corrected), ``stable`` (inside a stable area) and
    ``significant`` (|value| > lod); ``survey`` the cloud with ``values`` as its
    ``field``, ``stable`` and ``significant``."""

    values: np.ndarray
    stable: np.ndarray
    significant: np.ndarray
    field: str
    survey: Survey


def _distance_survey(distances) -> Survey:
    """The survey holding the distances: a Normal Distance (or Level of Detection) result's,
    or a survey read from a Normal Distance output."""
    return distances if isinstance(distances, Survey) else distances.survey


def level_of_detection(
    distances: Survey | NormalDistance,
    stable_areas=None,
    method: str = LodSettings.method,
    value: float | None = LodSettings.user_value,
    field: str = LodSettings.field,
    correct_bias: bool = LodSettings.correct_bias,
    layer: str | None = None,
    log=None,
    progress: Progress | None = None,
) -> LevelOfDetection:
    """The level of detection of the distances ``field`` from those inside
    ``stable_areas`` (see :func:`read_stable_areas`; None with ``method`` "user"):
    ``method`` "std" (σ), "1.96std", "p95abs" (95th percentile of |d|) or "user" (``value``
    m); ``correct_bias`` subtracts the stable points' mean distance (m) first."""
    survey = _distance_survey(distances)
    areas = None if stable_areas is None else read_stable_areas(stable_areas, layer)
    settings = LodSettings(field, method, value, correct_bias)
    values, stable, result = workflow.level_of_detection(
        survey, areas, settings, _log(log), progress or Progress()
    )
    flags = result.flags(field, values, stable.inside)
    metadata = {**survey.cloud.metadata, "lod": result.lod, **settings.metadata()}
    found = {item.name: getattr(result, item.name) for item in dataclasses.fields(result)}
    return LevelOfDetection(
        **found,
        values=result.corrected(values),
        stable=stable.inside,
        significant=flags["significant"].astype(bool),
        field=field,
        survey=_with(survey, flags, metadata),
    )


@dataclass(frozen=True)
class Zones:
    """The zones of significant change (thesis 4.3): ``zones`` (each with its points,
    outline ``ring`` (m), true ``area_m2``, ``map_area_m2``, ``volume_m3``, mean distance (m),
    azimuth and slope (°)...), ``zone_id`` of every point (0: none), the ``lod`` (m) and F
    (``factor``) they were found with."""

    zones: list[Zone]
    zone_id: np.ndarray
    lod: float
    factor: float
    survey: Survey

    def table(self) -> list[dict]:
        """One row per zone with the fields of the QGIS zones layer (lengths in m, areas in
        m², volumes in m³, angles in °)."""
        return [
            workflow.zone_attributes(zone, self.survey, self.lod, self.factor)
            for zone in self.zones
        ]


def cluster_zones(
    distances: Survey | NormalDistance | LevelOfDetection,
    lod: float | LevelOfDetection | None = None,
    field: str | None = None,
    method: str = ZoneSettings.method,
    factor: float = ZoneSettings.factor,
    min_neighbours: int = ZoneSettings.min_neighbours,
    min_zone_points: int = ZoneSettings.min_zone_points,
    hull: str = ZoneSettings.hull,
    concave_ratio: float = ZoneSettings.concave_ratio,
    log=None,
    progress: Progress | None = None,
) -> Zones:
    """Zones of the points whose distance ``field`` (default: the Level of Detection's
    field, else avg_distance) is beyond ``lod`` (m; default: the Level of Detection
    result's), clustered by ``method`` "linkage" (link distance F × the mean spacing,
    ``factor`` F) or "dbscan" (``min_neighbours``); zones of fewer than ``min_zone_points``
    dropped; outlines ``hull`` "convex" or "concave" (``concave_ratio`` 0–1)."""
    if lod is None and isinstance(distances, LevelOfDetection):
        lod = distances
    if lod is None:
        raise ParameterError(
            tr(
                "cluster_zones needs the level of detection: give lod in metres, or the "
                "result of level_of_detection."
            )
        )
    level = lod.lod if isinstance(lod, LevelOfDetection) else lod
    field = field or (lod.field if isinstance(lod, LevelOfDetection) else "avg_distance")
    survey = _distance_survey(distances)
    settings = ZoneSettings(method, factor, min_neighbours, min_zone_points, hull, concave_ratio)
    values = workflow.distance_values(survey, field)
    result = workflow.find_zones(
        survey, values, level, field, settings, _log(log), progress or Progress()
    )
    return Zones(result.zones, result.point_zone_id, level, factor, survey)


@dataclass(frozen=True)
class ChangeSeries:
    """A series of surveys: their ``paths`` and ``dates`` in date order, the periods' labels,
    each period's ``lods`` (m) and ``zones`` (engine Zones, outlines in m), the evolution
    table's ``rows`` (each zone's track, rates in m/day and mm/h, alert level) and the
    number of ``tracks`` (zones followed across periods)."""

    paths: list[str]
    dates: list[datetime.date]
    periods: list[str]
    lods: list[float]
    zones: list[list[Zone]]
    rows: list[dict]
    tracks: int


def change_series(
    paths: list,
    dates: list | None = None,
    stable_areas=None,
    mode: str = SeriesSettings.mode,
    distance: dict | None = None,
    lod: dict | None = None,
    zones: dict | None = None,
    shared_lod: bool = SeriesSettings.shared_lod,
    pre_alarm: float | None = None,
    alarm: float | None = None,
    crs=None,
    log=None,
    progress: Progress | None = None,
) -> ChangeSeries:
    """Change Series (thesis 5.1): Normal Distance, Level of Detection and Cluster Zones of
    every period of the surveys ``paths`` (the reference first), ``mode`` "reference"
    (each against the first) or "previous", zones followed across periods, rates and the
    alert levels (``pre_alarm``, ``alarm`` in mm/h). ``dates``: datetime.date or
    "YYYY-MM-DD" per survey (None: from the headers); ``distance``, ``lod`` and ``zones``:
    the keywords of :func:`normal_distance`, :func:`level_of_detection` and
    :func:`cluster_zones` (e.g. ``{"factor": 5.0}``); ``shared_lod``: one LoD for all."""
    paths = [os.fspath(path) for path in paths]
    if dates is None or isinstance(dates, str):
        dates = workflow.survey_dates(dates or "", paths)
    else:
        dates = [
            d if isinstance(d, datetime.date) else datetime.date.fromisoformat(d) for d in dates
        ]
    settings = SeriesSettings(
        _distance_settings(**(distance or {})),
        _lod_settings(**(lod or {})),
        ZoneSettings(**(zones or {})),
        mode,
        shared_lod,
        pre_alarm,
        alarm,
    )
    areas = None if stable_areas is None else read_stable_areas(stable_areas)
    log = _log(log)

    def load(path, label, progress):
        return _read(path, crs, label, log, progress)

    def write_period(period, survey, attributes, metadata, progress):
        return _with(survey, attributes, metadata)

    io = workflow.SeriesIO(load, write_period, lambda handle, progress: handle, lambda s: areas)
    series = workflow.run_series(paths, dates, settings, io, log, progress or Progress())
    return ChangeSeries(
        series.paths,
        series.dates,
        [period.label for period in series.periods],
        series.lods,
        series.zones,
        series.rows,
        series.tracks,
    )


def _read(path, crs, label, log, progress=None) -> Survey:
    """The survey in the file ``path`` with the CRS ``crs`` (see :func:`read_survey`)."""
    cloud = read_point_cloud(path, progress)
    return workflow.make_survey(cloud, _crs(crs, cloud), label, log)


def _distance_settings(**keywords) -> DistanceSettings:
    """The settings of :func:`normal_distance`'s keywords (those not given: the defaults)."""
    normal = {
        name: keywords.pop(name) for name in ("cube_half_side", "min_points") if name in keywords
    }
    if "max_length" in keywords:
        keywords["prism_full_length"] = keywords.pop("max_length")
    return DistanceSettings(NormalSettings(**normal), **keywords)


def _lod_settings(**keywords) -> LodSettings:
    """The settings of :func:`level_of_detection`'s keywords (``value``: the user's LoD)."""
    if "value" in keywords:
        keywords["user_value"] = keywords.pop("value")
    return LodSettings(**keywords)
