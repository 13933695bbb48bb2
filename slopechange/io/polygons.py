"""Polygons (stable areas) without GDAL: from objects with ``__geo_interface__`` (shapely
geometries, features), GeoJSON mappings and files, and GeoPackage files (read with the
standard library's sqlite3, their geometry blobs parsed here).

Every reader gives a list of named polygons, each a list of parts, each part a list of
rings ((k, 2) float arrays of x, y; the first ring the outline, the others its holes).
Coordinates are taken as they are: no reprojection.
"""

from __future__ import annotations

import json
import os
import sqlite3
import struct
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from ..i18n import tr

#: a ring: (k, 2) x, y; a part: its outline then its holes
Part = list[np.ndarray]

_POLYGON, _MULTI_POLYGON, _COLLECTION = 3, 6, 7
#: bytes of the envelope of a GeoPackage geometry by its envelope indicator (flags bits 1-3)
_ENVELOPE_BYTES = {0: 0, 1: 32, 2: 48, 3: 48, 4: 64}


@dataclass(frozen=True)
class NamedPolygon:
    """One polygon (or multipolygon) and its name."""

    name: str
    parts: list[Part]


def polygons_of(areas, layer: str | None = None) -> list[NamedPolygon]:
    """The polygons of ``areas``: a GeoJSON (``.geojson``, ``.json``) or GeoPackage
    (``.gpkg``; ``layer`` names its table when it has several) path, an object with
    ``__geo_interface__`` (a shapely geometry, a feature, a GeoDataFrame), a GeoJSON mapping,
    or a list of any of these. Names: a feature's ``name`` property, else "polygon <k>"."""
    if isinstance(areas, (str, os.PathLike)):
        path = os.fspath(areas)
        if not os.path.isfile(path):
            raise InputError(
                tr("The stable-area file '{path}' does not exist. Check the path.").format(
                    path=path
                )
            )
        if path.lower().endswith(".gpkg"):
            return _named(_geopackage_polygons(path, layer))
        with open(path, encoding="utf-8") as stream:
            try:
                mapping = json.load(stream)
            except json.JSONDecodeError as error:
                raise InputError(
                    tr(
                        "'{path}' is not a GeoJSON file ({error}). Give the stable areas as "
                        "GeoJSON or GeoPackage polygons."
                    ).format(path=path, error=error)
                ) from error
        return _named(_mapping_polygons(mapping))
    items = areas if isinstance(areas, (list, tuple)) else [areas]
    found = []
    for item in items:
        mapping = getattr(item, "__geo_interface__", item)
        found.extend(_mapping_polygons(mapping))
    return _named(found)


def _named(found: list[tuple[str | None, list[Part]]]) -> list[NamedPolygon]:
    """Named polygons, those without a name numbered; refuses an empty list."""
    polygons = [
        NamedPolygon(name or f"polygon {number + 1}", parts)
        for number, (name, parts) in enumerate(found)
        if parts
    ]
    if not polygons:
        raise InputError(tr("The stable areas hold no polygon: give at least one."))
    return polygons


def _mapping_polygons(mapping) -> list[tuple[str | None, list[Part]]]:
    """(name, parts) of each polygon of a GeoJSON mapping (FeatureCollection, Feature or
    geometry)."""
    if not isinstance(mapping, dict) or "type" not in mapping:
        raise InputError(
            tr(
                "The stable areas must be polygons: shapely geometries, GeoJSON or a "
                "GeoPackage (got {kind})."
            ).format(kind=type(mapping).__name__)
        )
    kind = mapping["type"]
    if kind == "FeatureCollection":
        return [found for feature in mapping["features"] for found in _mapping_polygons(feature)]
    if kind == "Feature":
        properties = mapping.get("properties") or {}
        name = properties.get("name")
        geometry = mapping.get("geometry")
        parts = _geometry_parts(geometry) if geometry else []
        return [(None if name in (None, "") else str(name), parts)]
    if kind == "GeometryCollection":
        return [(None, [p for g in mapping["geometries"] for p in _geometry_parts(g)])]
    return [(None, _geometry_parts(mapping))]


def _geometry_parts(geometry: dict) -> list[Part]:
    """The parts of a GeoJSON Polygon or MultiPolygon (coordinates beyond x, y dropped)."""
    kind = geometry.get("type")
    if kind == "Polygon":
        polygons = [geometry["coordinates"]]
    elif kind == "MultiPolygon":
        polygons = geometry["coordinates"]
    else:
        raise _not_polygons(kind)
    return [
        [np.asarray(ring, dtype=float)[:, :2] for ring in polygon]
        for polygon in polygons
        if polygon
    ]


def _not_polygons(kind) -> InputError:
    return InputError(
        tr(
            "The stable areas must be polygons, but they hold {kind}. Draw them as polygons."
        ).format(kind=kind)
    )


def _geopackage_polygons(path: str, layer: str | None) -> list[tuple[str | None, list[Part]]]:
    """(name, parts) of each feature of the GeoPackage ``path``'s feature table ``layer``
    (None: its only one)."""
    try:
        connection = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    except sqlite3.Error as error:
        raise _not_a_geopackage(path, error) from error
    try:
        try:
            tables = connection.execute(
                "SELECT c.table_name, g.column_name FROM gpkg_contents c JOIN "
                "gpkg_geometry_columns g ON g.table_name = c.table_name "
                "WHERE c.data_type = 'features'"
            ).fetchall()
        except sqlite3.Error as error:
            raise _not_a_geopackage(path, error) from error
        names = [table for table, _ in tables]
        if layer is None and len(tables) != 1:
            raise InputError(
                tr(
                    "'{path}' holds {count} feature layers ({names}): name the stable areas' "
                    "layer with layer=."
                ).format(path=path, count=len(tables), names=", ".join(names) or tr("none"))
            )
        if layer is not None and layer not in names:
            raise InputError(
                tr("'{path}' has no layer '{layer}'; its layers: {names}.").format(
                    path=path, layer=layer, names=", ".join(names) or tr("none")
                )
            )
        table, column = tables[names.index(layer)] if layer is not None else tables[0]
        fields = [row[1] for row in connection.execute(f'PRAGMA table_info("{table}")')]
        name = next((field for field in fields if field.lower() == "name"), None)
        selected = f'"{column}"' + (f', "{name}"' if name else "")
        rows = connection.execute(f'SELECT {selected} FROM "{table}"').fetchall()
    finally:
        connection.close()
    found = []
    for row in rows:
        if row[0] is None:
            continue
        label = row[1] if name and row[1] not in (None, "") else None
        found.append((None if label is None else str(label), geopackage_parts(bytes(row[0]))))
    return found


def _not_a_geopackage(path: str, error) -> InputError:
    return InputError(
        tr("'{path}' is not a readable GeoPackage ({error}).").format(path=path, error=error)
    )


def geopackage_parts(blob: bytes) -> list[Part]:
    """The polygon parts of a GeoPackage geometry blob: the "GP" header (version, flags,
    SRS id, envelope) then the geometry as (ISO or extended) WKB."""
    if blob[:2] != b"GP":
        raise InputError(tr("A stable-area geometry is not a GeoPackage geometry."))
    flags = blob[3]
    if flags & 0x10:  # the empty geometry flag
        return []
    start = 8 + _ENVELOPE_BYTES.get((flags >> 1) & 0x07, 0)
    parts, _ = wkb_parts(blob, start)
    return parts


def wkb_parts(data: bytes, offset: int = 0) -> tuple[list[Part], int]:
    """The polygon parts of the WKB geometry at ``offset`` of ``data`` (Polygon,
    MultiPolygon or a collection of them; Z and M dropped) and the offset after it."""
    order = "<" if data[offset] == 1 else ">"
    (code,) = struct.unpack_from(f"{order}I", data, offset + 1)
    offset += 5
    extended_z, extended_m = bool(code & 0x80000000), bool(code & 0x40000000)
    if code & 0x20000000:  # an extended WKB SRID
        offset += 4
    code &= 0x0FFFFFFF
    kind, dimension = code % 1000, code // 1000  # ISO: 1000 Z, 2000 M, 3000 ZM
    size = 2 + (dimension in (1, 3) or extended_z) + (dimension in (2, 3) or extended_m)
    if kind == _POLYGON:
        part, offset = _wkb_polygon(data, offset, order, size)
        return [part], offset
    if kind in (_MULTI_POLYGON, _COLLECTION):
        (count,) = struct.unpack_from(f"{order}I", data, offset)
        offset += 4
        parts = []
        for _ in range(count):
            more, offset = wkb_parts(data, offset)
            parts.extend(more)
        return parts, offset
    raise _not_polygons(f"WKB type {code}")


def _wkb_polygon(data: bytes, offset: int, order: str, size: int) -> tuple[Part, int]:
    """The rings of the WKB polygon body at ``offset`` (``size`` numbers per point)."""
    (count,) = struct.unpack_from(f"{order}I", data, offset)
    offset += 4
    rings = []
    for _ in range(count):
        (points,) = struct.unpack_from(f"{order}I", data, offset)
        offset += 4
        values = np.frombuffer(data, dtype=f"{order}f8", count=points * size, offset=offset)
        rings.append(values.reshape(points, size)[:, :2].astype(float))
        offset += 8 * points * size
    return rings, offset
