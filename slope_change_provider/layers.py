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
    QgsProcessingFeatureSource,
    QgsVectorLayer,
    QgsWkbTypes,
)

from slopechange.errors import InputError
from slopechange.i18n import tr

from .compat import POLYGON_GEOMETRY, SKIP_VALIDITY_CHECKS
from .layer_outputs import new_field
from .resources import STYLES_DIR
from .styles import add_3d_renderer, style_on_load
from .surveys import qgis_crs

ZONES_STYLE = os.path.join(STYLES_DIR, "zones.qml")


def read_stable_areas(source, survey, context, feedback):
    """The polygons of the feature source ``source`` in the CRS of ``survey`` (selected
    features only when the user asked so; None without a source), with their names; a
    self-intersecting polygon is repaired, with a warning."""
    if source is None:
        return None
    if source.featureCount() == 0:
        raise InputError(tr("The stable-area layer has no feature: draw at least one polygon."))
    areas = _read_polygons(source, survey, context, feedback, tr("stable areas"))
    if not areas.names:
        raise InputError(tr("The stable-area layer has no polygon: draw at least one."))
    return areas


def read_exclusion_areas(source, survey, context, feedback):
    """Clean Cloud's EXCLUDE_AREAS as :func:`read_stable_areas` reads stable areas, but an
    empty layer (or one without a polygon) excludes nothing: None, said in the log."""
    if source is None:
        return None
    areas = None
    if source.featureCount() != 0:
        areas = _read_polygons(source, survey, context, feedback, tr("exclusion areas"))
    if areas is None or not areas.names:
        feedback.pushInfo(tr("The exclusion-area layer has no polygon: no point is excluded."))
        return None
    return areas


def _read_polygons(source, survey, context, feedback, role):
    """The polygons of ``source`` as :class:`StableAreas` in the CRS of ``survey``; ``role``
    (the parameter's name in words) names the layer in messages."""
    if QgsWkbTypes.geometryType(source.wkbType()) != POLYGON_GEOMETRY:
        holds = QgsWkbTypes.displayString(source.wkbType())
        raise InputError(
            tr(
                "The {role} must be polygons, but the layer holds {holds}. Draw the {role} as "
                "polygons."
            ).format(role=role, holds=holds)
        )
    import numpy as np

    from slopechange.workflow import StableAreas

    request = QgsFeatureRequest()
    crs = qgis_crs(survey)
    if crs.isValid():
        request.setDestinationCrs(crs, context.transformContext())
    elif source.sourceCrs().isValid():
        feedback.pushWarning(tr("The cloud has no CRS: the polygons are used in their own CRS."))
    areas = StableAreas([], [], [])
    # QGIS's own check stops at a self-intersecting polygon, drops it or lets it through, as
    # Processing's options say: every run repairs it the same way instead
    features = (
        source.getFeatures(request, SKIP_VALIDITY_CHECKS)
        if isinstance(source, QgsProcessingFeatureSource)
        else source.getFeatures(request)
    )
    for feature in features:
        geometry = feature.geometry()
        if geometry.isEmpty():
            continue
        geometry = QgsGeometry(geometry.constGet().segmentize())
        name = _polygon_name(feature)
        if not geometry.isGeosValid():
            geometry = _repaired(geometry)
            feedback.pushWarning(
                tr(
                    "The {role} polygon {name} crosses itself: it is repaired (as QGIS's Fix "
                    "geometries does), and the points inside the repaired polygon are used. "
                    "Check it and correct it if the repair is not what you meant."
                ).format(role=role, name=name)
            )
        geometry.convertToMultiType()
        index = len(areas.names)
        areas.names.append(name)
        for part in geometry.asMultiPolygon():
            areas.parts.append(
                [np.array([(p.x(), p.y()) for p in ring], dtype=float) for ring in part]
            )
            areas.part_owner.append(index)
    return areas


def _repaired(geometry):
    """``geometry`` made valid (GEOS's make-valid), keeping its polygon parts only (a
    repair may add the lines or points where a ring touched itself)."""
    repaired = geometry.makeValid()
    if repaired.type() != POLYGON_GEOMETRY:
        repaired.convertGeometryCollectionToSubclass(POLYGON_GEOMETRY)
    return repaired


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


#: the words a training polygon's class may be written with, and their LAS codes
CLASS_WORDS = {"ground": 2, "rock": 2, "vegetation": 5}


def read_training_areas(source, field, survey, context, feedback):
    """The training polygons of ``source`` (as :func:`read_stable_areas`) and the LAS class
    of each from its attribute ``field``: a code (2 ground or rock, 3–5 vegetation) or the
    word ground, rock or vegetation; any other value is 0 (ignored)."""
    if not field or source.fields().indexOf(field) < 0:
        names = ", ".join(source.fields().names()) or "none"
        raise InputError(
            f"The training areas have no class field '{field}': choose the field (CLASS_FIELD) "
            f"that holds each polygon's class (2 ground or rock, 3 to 5 vegetation). Their "
            f"fields: {names}."
        )
    areas = read_stable_areas(source, survey, context, feedback)
    classes = []
    for feature in source.getFeatures():
        if feature.geometry().isEmpty():
            continue
        value = feature[field]
        text = str(value).strip().lower() if value is not None else ""
        if text in CLASS_WORDS:
            classes.append(CLASS_WORDS[text])
        else:
            try:
                classes.append(int(float(text)))
            except ValueError:
                classes.append(0)
    return areas, classes
