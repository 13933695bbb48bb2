"""The outputs' styles: a QML style of resources/styles applied when QGIS loads an output
(:func:`style_on_load`), then a 3D renderer matching it and the LoD band of the distances.

A QGIS 3D map view shows a layer only when it has a 3D renderer: a point cloud output gets
one with the ramp of its 2D style (same attribute, colours and range) or its classes'
colours, the zones a polygon
symbol at their own altitude (they are PolygonZ on their plane), blue or red by sign.
"""

import os
import threading

from qgis.core import (
    Qgis,
    QgsColorRampShader,
    QgsPointCloudAttributeByRampRenderer,
    QgsPointCloudClassifiedRenderer,
    QgsPointCloudLayer,
    QgsProcessingLayerPostProcessorInterface,
    QgsVectorLayer,
)
from qgis.PyQt import sip
from qgis.PyQt.QtGui import QColor

from .resources import STYLES_DIR

#: the colour of changes within the level of detection (not significant)
NEUTRAL_GREY = QColor(190, 190, 190)
#: the zones' colours in 3D by sign, as their 2D style
ZONE_COLOURS = {-1: QColor(33, 102, 172), 1: QColor(202, 0, 32)}
#: point size (pixels) of the point clouds in a 3D view
POINT_SIZE_3D = 3.0


def add_3d_renderer(layer):
    """Give ``layer`` a 3D renderer matching its 2D style: the colour ramp of a point cloud
    styled by attribute, the zones' polygons coloured by sign. Other layers are left as
    they are; so is everything where QGIS has no 3D library."""
    try:
        from qgis import _3d
    except ImportError:
        return
    if isinstance(layer, QgsPointCloudLayer):
        renderer = layer.renderer()
        if isinstance(renderer, QgsPointCloudClassifiedRenderer):
            symbol = _3d.QgsClassificationPointCloud3DSymbol()
            symbol.setAttribute(renderer.attribute())
            symbol.setCategoriesList(renderer.categories())
        elif isinstance(renderer, QgsPointCloudAttributeByRampRenderer):
            symbol = _3d.QgsColorRampPointCloud3DSymbol()
            symbol.setAttribute(renderer.attribute())
            symbol.setColorRampShader(renderer.colorRampShader())
            symbol.setColorRampShaderMinMax(renderer.minimum(), renderer.maximum())
        else:
            return
        symbol.setPointSize(POINT_SIZE_3D)
        renderer_3d = _3d.QgsPointCloudLayer3DRenderer()
        renderer_3d.setSymbol(symbol)
        layer.setRenderer3D(renderer_3d)
    elif isinstance(layer, QgsVectorLayer) and layer.fields().indexOf("sign") >= 0:
        root = _3d.QgsRuleBased3DRenderer.Rule(None)
        for sign, colour in ZONE_COLOURS.items():
            symbol = _3d.QgsPolygon3DSymbol()
            symbol.setAltitudeClamping(Qgis.AltitudeClamping.Absolute)
            material = _3d.QgsPhongMaterialSettings()
            material.setDiffuse(colour)
            material.setAmbient(colour.darker(150))
            symbol.setMaterialSettings(material)
            root.appendChild(_3d.QgsRuleBased3DRenderer.Rule(symbol, f'"sign" = {sign}'))
        layer.setRenderer3D(_3d.QgsRuleBased3DRenderer(root))


def grey_lod_band(layer, lod):
    """Centre the distance ramp of ``layer`` on 0 and draw |distance| ≤ ``lod`` (m) in
    neutral grey: change within the level of detection is not significant. The ramp's
    outer colours and its extent (at least 2 × LoD) are kept."""
    renderer = layer.renderer() if isinstance(layer, QgsPointCloudLayer) else None
    if not isinstance(renderer, QgsPointCloudAttributeByRampRenderer) or not lod > 0:
        return
    shader = renderer.colorRampShader()
    items = shader.colorRampItemList()
    if len(items) < 2:
        return
    limit = max(abs(renderer.minimum()), abs(renderer.maximum()), 2.0 * lod)
    low, high = items[0].color, items[-1].color
    inner_low = items[1].color if len(items) > 3 else low
    inner_high = items[-2].color if len(items) > 3 else high
    middle = (limit + lod) / 2.0

    def item(value, colour, label):
        return QgsColorRampShader.ColorRampItem(value, colour, label)

    shader.setColorRampItemList(
        [
            item(-limit, low, f"−{limit:g} m (detachment)"),
            item(-middle, inner_low, f"−{middle:g} m"),
            item(-lod, NEUTRAL_GREY, f"−LoD = −{lod:g} m"),
            item(lod, NEUTRAL_GREY, f"+LoD = +{lod:g} m"),
            item(middle, inner_high, f"+{middle:g} m"),
            item(limit, high, f"+{limit:g} m (deformation)"),
        ]
    )
    shader.setMinimumValue(-limit)
    shader.setMaximumValue(limit)
    renderer.setColorRampShader(shader)
    renderer.setMinimum(-limit)
    renderer.setMaximum(limit)


class LayerStyler(QgsProcessingLayerPostProcessorInterface):
    """Applies a QML style of resources/styles to an output when QGIS loads it, then a 3D
    renderer matching it and, when the level of detection ``lod`` (m) is known, the grey
    band of non-significant change on the distance ramp.

    QGIS owns a post-processor and deletes it with the run's context: each output of each
    run gets a new one (see :func:`style_on_load`)."""

    def __init__(self, style_path, lod=None):
        super().__init__()
        self.style_path = style_path
        self.lod = lod

    def postProcessLayer(self, layer, context, feedback):
        if layer is not None and layer.isValid():
            layer.loadNamedStyle(self.style_path)
            if self.lod:
                grey_lod_band(layer, self.lod)
            add_3d_renderer(layer)
            layer.triggerRepaint()


#: the stylers whose run's context QGIS has not deleted yet. QGIS deletes the C++ side with
#: the context but does not keep the Python side alive: without this reference the styler
#: would lose its ``postProcessLayer`` before the layer is loaded. Stylers QGIS has deleted
#: are dropped whenever a new one is added.
_STYLERS = []

_STYLERS_LOCK = threading.Lock()  # algorithms run in background threads


def style_on_load(context, output, style_name, lod=None):
    """Style ``output`` with resources/styles/``style_name`` (and the LoD band when ``lod``,
    m, is known) when QGIS loads it on completion (the toolbox does; ``qgis_process`` does
    not load outputs)."""
    if output and context.willLoadLayerOnCompletion(output):
        styler = LayerStyler(os.path.join(STYLES_DIR, style_name), lod)
        with _STYLERS_LOCK:
            _STYLERS[:] = [kept for kept in _STYLERS if not sip.isdeleted(kept)] + [styler]
        context.layerToLoadOnCompletionDetails(output).setPostProcessor(styler)
