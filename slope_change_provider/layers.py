"""QGIS vector layers in and out of the workflow: stable-area polygons read into the core's
plain :class:`StableAreas`, zones and the evolution table written as features, styled."""

import os

from qgis.core import (
    QgsFeature,
    QgsFeatureRequest,
    QgsFields,
    QgsGeometry,
    QgsLineString,
    QgsPolygon,
    QgsVectorLayer,
    QgsWkbTypes,
)

from slopechange.errors import InputError

from .base import new_field, qgis_crs, style_on_load
from .compat import POLYGON_GEOMETRY
from .resources import STYLES_DIR
from .styles import add_3d_renderer

ZONES_STYLE = os.path.join(STYLES_DIR, "zones.qml")


def read_stable_areas(source, survey, context, feedback):
    """The polygons of the feature source ``source`` in the CRS of ``survey`` (selected
    features only when the user asked so; None without a source), with their names."""
    if source is None:
        return None
    if source.featureCount() == 0:
        raise InputError("The stable-area layer has no feature: draw at least one polygon.")
    if QgsWkbTypes.geometryType(source.wkbType()) != POLYGON_GEOMETRY:
        holds = QgsWkbTypes.displayString(source.wkbType())
        raise InputError(
            f"The stable areas must be polygons, but the layer holds {holds}. Draw the "
            "stable areas as polygons."
        )
    import numpy as np

    from slopechange.workflow import StableAreas

    request = QgsFeatureRequest()
    crs = qgis_crs(survey)
    if crs.isValid():
        request.setDestinationCrs(crs, context.transformContext())
    elif source.sourceCrs().isValid():
        feedback.pushWarning("The cloud has no CRS: the polygons are used in their own CRS.")
    areas = StableAreas([], [], [])
    for feature in source.getFeatures(request):
        geometry = feature.geometry()
        if geometry.isEmpty():
            continue
        geometry = QgsGeometry(geometry.constGet().segmentize())
        geometry.convertToMultiType()
        index = len(areas.names)
        areas.names.append(_polygon_name(feature))
        for part in geometry.asMultiPolygon():
            areas.parts.append(
                [np.array([(p.x(), p.y()) for p in ring], dtype=float) for ring in part]
            )
            areas.part_owner.append(index)
    if not areas.names:
        raise InputError("The stable-area layer has no polygon: draw at least one.")
    return areas


def _polygon_name(feature):
    """The polygon's ``name`` attribute and feature id when the layer has names, else
    "polygon <feature id>"."""
    if feature.fields().indexOf("name") >= 0 and feature["name"] not in (None, ""):
        return f"{feature['name']} ({feature.id()})"
    return f"polygon {feature.id()}"


def fields_of(kinds):
    """``QgsFields`` from {name: "int" | "double" | "string"}, in order."""
    fields = QgsFields()
    for name, kind in kinds.items():
        fields.append(new_field(name, kind))
    return fields


def zone_feature(fields, zone, survey, lod, factor, extra=None):
    """One zone as a PolygonZ feature of ``fields`` (in the cloud's file units)."""
    from slopechange.workflow import zone_attributes, zone_outline

    feature = QgsFeature(fields)
    ring = zone_outline(zone, survey)
    feature.setGeometry(QgsGeometry(QgsPolygon(QgsLineString(ring[:, 0], ring[:, 1], ring[:, 2]))))
    values = {**(extra or {}), **zone_attributes(zone, survey, lod, factor)}
    feature.setAttributes([values[name] for name in fields.names()])
    return feature


def row_feature(fields, row):
    """A table row (a dict by field name) as a feature without geometry."""
    from slopechange.workflow.zones import attribute_value

    feature = QgsFeature(fields)
    feature.setAttributes([attribute_value(row[name]) for name in fields.names()])
    return feature


def style_zones(zones_id, context):
    """Style the zones: stored as the default style of a file output (in a GeoPackage, or as
    a .qml beside another file), and applied when QGIS loads them. The layer used to store
    the style is this thread's own (never the context's, which lives in the main thread)."""
    layer = QgsVectorLayer(zones_id, "zones", "ogr") if not zones_id.startswith("memory:") else None
    if layer is not None and layer.isValid():
        layer.loadNamedStyle(ZONES_STYLE)
        add_3d_renderer(layer)
        if layer.dataProvider().storageType() == "GPKG":
            layer.saveStyleToDatabase("zones", "Slope Change zones", True, "")
        elif layer.dataProvider().name() == "ogr":  # e.g. a shapefile: a .qml beside it
            path = layer.source().split("|")[0]
            layer.saveNamedStyle(os.path.splitext(path)[0] + ".qml")
    from slopechange.io import current_transaction

    transaction = current_transaction()  # QGIS loads the file under its final name
    final_id = transaction.final_text(zones_id) if transaction is not None else zones_id
    style_on_load(context, final_id, "zones.qml")
