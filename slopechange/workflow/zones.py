"""Cluster Zones (thesis 4.3, Routine 2): significant change grouped into zones."""

from __future__ import annotations

import dataclasses

import numpy as np

from ..engine import WHOLE_ZONE_FACTOR, ClusterResult, Progress, Zone, cluster_zones
from ..errors import ParameterError
from ..i18n import tr, translatable
from .guard import engine_refusals
from .log import Log
from .settings import ZoneSettings
from .survey import Survey

#: the kind of change of each sign: written into the zones' ``kind`` field (English, as
#: data) and shown translated in the reports
KIND = {-1: translatable("detachment / depletion"), 1: translatable("deformation / accumulation")}

#: the zones layer's fields and their kinds ("int", "double", "string"), in order
ZONE_FIELDS = {
    "zone_id": "int",
    "sign": "int",
    "kind": "string",
    "n_points": "int",
    "area_m2": "double",
    "map_area_m2": "double",
    "mean_dist": "double",
    "min_dist": "double",
    "max_dist": "double",
    "mean_dx": "double",
    "mean_dy": "double",
    "mean_dz": "double",
    "volume_m3": "double",
    "volume_error_m3": "double",
    "azimuth": "double",
    "slope": "double",
    "mean_roughness": "double",
    "mean_density": "double",
    "centroid_x": "double",
    "centroid_y": "double",
    "centroid_z": "double",
    "lod": "double",
    "factor": "double",
}

#: the fields copied from the engine's Zone as they are
ZONE_MEASURES = tuple(
    name
    for name in ZONE_FIELDS
    if name in {f.name for f in dataclasses.fields(Zone)}
    and name not in ("zone_id", "sign", "n_points")
)


def find_zones(
    survey: Survey,
    values: np.ndarray,
    lod: float,
    field: str,
    settings: ZoneSettings,
    log: Log,
    progress: Progress,
) -> ClusterResult:
    """The zones of ``values`` (m; the attribute ``field``) beyond ``lod`` (m) on
    ``survey``; logs what was found, dropped and not drawable, and warns of an F too small
    to keep zones whole."""
    check_lod(lod)
    attributes = survey.cloud.attributes
    components = None
    if all(f"distance_{axis}" in attributes for axis in "xyz"):
        components = np.column_stack([attributes[f"distance_{axis}"] for axis in "xyz"])
        components = components.astype(float)
    with engine_refusals():
        result = cluster_zones(
            survey.xyz_metres,
            values,
            lod,
            **settings.metadata(),
            components=components,
            roughness=_optional(attributes, "roughness"),
            density=_optional(attributes, "density"),
            progress=progress,
        )
    log_zones(result, settings, lod, field, log)
    return result


def check_lod(lod: float) -> None:
    """Refuse a level of detection (m) that is not positive."""
    if not lod > 0:
        raise ParameterError(
            tr(
                "The level of detection must be greater than 0 m (got {lod}): compute it with "
                "Level of Detection, or give the noise level of your surveys."
            ).format(lod=lod)
        )


def log_zones(result: ClusterResult, settings: ZoneSettings, lod: float, field: str, log: Log):
    """Tell the user what was found, dropped and not drawable."""
    if settings.factor < WHOLE_ZONE_FACTOR:
        log.warning(
            tr(
                "F = {factor:g} is below {whole:g}, the factor from which a randomly sampled "
                "zone of 200–20,000 points stays one zone (with probability 95 %): zones may "
                "break into fragments and lose area. Use F ≥ {whole:g} (the thesis used "
                "12.8–13)."
            ).format(factor=settings.factor, whole=WHOLE_ZONE_FACTOR)
        )
    for sign, label in ((-1, tr("negative")), (1, tr("positive"))):
        log.info(
            tr(
                "{sign}: {count:,} significant points, link distance {link:.3f} m, {zones} "
                "zones, {dropped} clusters smaller than {min_points} points dropped"
            ).format(
                sign=label,
                count=result.n_significant[sign],
                link=result.link_distance[sign],
                zones=zones_of_sign(result, sign),
                dropped=result.dropped_small[sign],
                min_points=settings.min_zone_points,
            )
        )
    for zone in result.degenerate:
        log.warning(
            tr("A zone of {count} points was not drawn: {reason}").format(
                count=zone.get("n_points", "?"), reason=tr(zone.get("reason", ""))
            )
        )
    if not result.zones:
        log.info(no_zone_reason(result, settings, lod, field))


def zones_of_sign(result: ClusterResult, sign: int) -> int:
    """How many zones of ``sign`` (-1 or 1) ``result`` has."""
    return sum(1 for zone in result.zones if zone.sign == sign)


def no_zone_reason(result: ClusterResult, settings: ZoneSettings, lod: float, field: str) -> str:
    """Why a run found no zone, in words."""
    significant = sum(result.n_significant.values())
    if significant == 0:
        return tr(
            "No zone: no change exceeds the level of detection of {lod} m in '{field}'. The "
            "zones layer is empty."
        ).format(lod=lod, field=field)
    return tr(
        "No zone: the {count:,} significant points form only clusters smaller than "
        "{min_points} points, which were dropped. Lower the minimum points per zone or raise "
        "F. The zones layer is empty."
    ).format(count=significant, min_points=settings.min_zone_points)


def zone_attributes(zone: Zone, survey: Survey, lod: float, factor: float) -> dict:
    """The zones layer's attribute values of one zone, by field name (the centroid in the
    cloud's file units, measures in metres)."""
    centroid = survey.to_file_units(np.asarray([zone.centroid]))[0]
    values = {name: attribute_value(getattr(zone, name)) for name in ZONE_MEASURES}
    values.update(
        zone_id=int(zone.zone_id),
        sign=int(zone.sign),
        kind=KIND[int(zone.sign)],
        n_points=int(zone.n_points),
        centroid_x=float(centroid[0]),
        centroid_y=float(centroid[1]),
        centroid_z=float(centroid[2]),
        volume_error_m3=volume_error(zone, lod),
        lod=lod,
        factor=factor,
    )
    return values


def volume_error(zone: Zone, lod: float) -> float:
    """The uncertainty (m³) of a zone's volume: LoD × its true area, as GCD's error volume
    (Wheaton et al. 2010): every point of the zone may be off by up to the LoD."""
    return float(lod) * float(zone.area_m2)


def zone_outline(zone: Zone, survey: Survey) -> np.ndarray:
    """The zone's outline ring (k, 3) in the cloud's file units."""
    return survey.to_file_units(zone.ring)


def zone_totals(zones: list[Zone]) -> dict:
    """Number, area (m²) and volume (m³) of the zones of each sign."""
    totals = {}
    for sign, label in ((-1, "NEGATIVE"), (1, "POSITIVE")):
        selected = [zone for zone in zones if zone.sign == sign]
        totals[f"{label}_ZONES"] = len(selected)
        totals[f"{label}_AREA"] = round(sum(float(zone.area_m2) for zone in selected), 3)
        totals[f"{label}_VOLUME"] = round(sum(float(zone.volume_m3) for zone in selected), 3)
    return totals


def attribute_value(value):
    """``value`` for an attribute table: numpy numbers as Python numbers, NaN as None."""
    value = value.item() if hasattr(value, "item") else value
    return None if isinstance(value, float) and value != value else value


def _optional(attributes, name):
    values = attributes.get(name)
    return None if values is None else values.astype(float)
