"""A layer's whole style as XML, to read what Python cannot reach (QGIS returns a layer's
3D renderer as its abstract base class, without its symbols)."""

import xml.etree.ElementTree as ElementTree


def style_xml(layer):
    """The style of ``layer`` (every category, 3D included) as an ElementTree element."""
    from qgis.PyQt.QtXml import QDomDocument

    document = QDomDocument()
    layer.exportNamedStyle(document)
    return ElementTree.fromstring(document.toString())


def renderer_3d(layer):
    """The ``<renderer-3d>`` element of ``layer``'s style (None without a 3D renderer)."""
    return style_xml(layer).find("renderer-3d")
