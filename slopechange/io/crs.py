"""Coordinate reference systems as WKT text, free of QGIS and of PROJ: the metres per
coordinate unit, whether a CRS is geographic, and the WKT a LAS output stores."""

from __future__ import annotations

import re

_WKT1_KEYWORDS = ("PROJCS[", "GEOGCS[", "GEOCCS[", "COMPD_CS[", "VERT_CS[", "LOCAL_CS[")
_EXACT_UNITS = {"us survey foot": 1200.0 / 3937.0, "foot": 0.3048, "metre": 1.0, "meter": 1.0}


def vertical_unit_factor(crs_wkt: str | None) -> tuple[float, float]:
    """Metres per coordinate unit of (x/y, z) for a WKT1/WKT2 CRS; (1.0, 1.0) if unknown.

    A compound CRS gives its vertical CRS's unit for z, otherwise z is taken in the
    horizontal unit. For a geographic CRS the horizontal value is the angular unit
    as written (radians per unit); check :func:`is_geographic` first.
    """
    root = _parse_wkt(crs_wkt)
    if root is None:
        return 1.0, 1.0
    horizontal, vertical = _horizontal_and_vertical(root)
    xy = _unit_factor(horizontal) if horizontal is not None else None
    z = _unit_factor(vertical) if vertical is not None else None
    xy = 1.0 if xy is None else xy
    if z is None:
        z = 1.0 if horizontal is None or _is_geographic_node(horizontal) else xy
    return xy, z


def is_geographic(crs_wkt: str | None) -> bool:
    """True when the horizontal CRS is geographic (longitude/latitude in angles)."""
    root = _parse_wkt(crs_wkt)
    if root is None:
        return False
    horizontal, _ = _horizontal_and_vertical(root)
    return horizontal is not None and _is_geographic_node(horizontal)


_WKT_TOKEN = re.compile(r'\s*("(?:[^"]|"")*"|[\[\]\(\),]|[^\[\]\(\),"]+)')
_VERTICAL = ("VERT_CS", "VERTCRS", "VERTICALCRS")
_COMPOUND = ("COMPD_CS", "COMPOUNDCRS")
_GEOGRAPHIC = ("GEOGCS", "GEOGCRS", "GEOGRAPHICCRS")
_UNITS = ("UNIT", "LENGTHUNIT", "ANGLEUNIT")


def _parse_wkt(text: str | None) -> list | None:
    """WKT as nested lists ``[KEYWORD, value-or-node, ...]``, None if not WKT."""
    if not text:
        return None
    tokens = [t for t in _WKT_TOKEN.findall(text) if t.strip()]
    stack: list[list] = [[]]
    try:
        for token in tokens:
            if token in "[(":
                node = [stack[-1].pop()]
                stack[-1].append(node)
                stack.append(node)
            elif token in "])":
                stack.pop()
            elif token != ",":
                stack[-1].append(token.strip())
    except (IndexError, TypeError):
        return None
    root = stack[0][0] if len(stack) == 1 and stack[0] and isinstance(stack[0][0], list) else None
    return root


def _children(node: list, keywords: tuple[str, ...]) -> list[list]:
    return [c for c in node[1:] if isinstance(c, list) and c[0].upper() in keywords]


def _horizontal_and_vertical(root: list) -> tuple[list | None, list | None]:
    if root[0].upper() == "BOUNDCRS":
        sources = _children(root, ("SOURCECRS",))
        crs = [c for c in sources[0][1:] if isinstance(c, list)] if sources else []
        root = crs[0] if crs else root
    if root[0].upper() in _COMPOUND:
        parts = [c for c in root[1:] if isinstance(c, list) and c[0].upper() != "ID"]
        vertical = next((p for p in parts if p[0].upper() in _VERTICAL), None)
        horizontal = next((p for p in parts if p[0].upper() not in _VERTICAL), None)
        return horizontal, vertical
    if root[0].upper() in _VERTICAL:
        return None, root
    return root, None


def _is_geographic_node(node: list) -> bool:
    keyword = node[0].upper()
    if keyword in _GEOGRAPHIC:
        return True
    cs = _children(node, ("CS",))
    return keyword in ("GEODCRS", "GEODETICCRS") and bool(cs) and cs[0][1].lower() == "ellipsoidal"


def _unit_factor(node: list) -> float | None:
    """Factor of the CRS's own unit (not of its base CRS), from UNIT or an AXIS unit."""
    units = _children(node, _UNITS) or [
        u for axis in _children(node, ("AXIS",)) for u in _children(axis, _UNITS)
    ]
    if not units or len(units[0]) < 3:
        return None
    name = units[0][1].strip('"').lower()
    try:
        return _EXACT_UNITS.get(name, float(units[0][2]))
    except ValueError:
        return None


def stored_wkt(crs_wkt: str | None, input_wkt: str | None) -> str | None:
    """The WKT to store: the input's own text when ``crs_wkt`` is None or the same CRS (kept
    byte for byte), otherwise ``crs_wkt`` in WKT1, the OGC 2001 WKT that LAS 1.4 cites: a
    WKT2 is converted (kept when GDAL's osr is missing or the CRS has no WKT1 form)."""
    if crs_wkt is None or crs_wkt == input_wkt:
        return input_wkt
    try:
        from osgeo import gdal, osr
    except ImportError:
        return crs_wkt
    gdal.PushErrorHandler("CPLQuietErrorHandler")
    try:
        given = osr.SpatialReference()
        if given.ImportFromWkt(crs_wkt) != 0:
            return crs_wkt
        if input_wkt:
            source = osr.SpatialReference()
            if source.ImportFromWkt(input_wkt) == 0 and source.IsSame(given):
                return input_wkt
        if crs_wkt.lstrip().upper().startswith(_WKT1_KEYWORDS):
            return crs_wkt
        return given.ExportToWkt() or crs_wkt
    except RuntimeError:  # osr.UseExceptions() was called: a WKT osr cannot read or write
        return crs_wkt
    finally:
        gdal.PopErrorHandler()
