"""Stable-area polygons without GDAL (slopechange/io/polygons.py): GeoPackages written by
GDAL (the reference) read with sqlite3 and our WKB parser give the rings GDAL reads back,
as the GeoJSON of the same polygons does; objects with ``__geo_interface__`` (as shapely's)
are taken as they are; what is not polygons is refused with a sentence."""

import json
import os

import numpy as np
import pytest

from slopechange.errors import InputError
from slopechange.io.polygons import geopackage_parts, polygons_of, wkb_parts

SAMPLE_AREAS = os.path.join(
    os.path.dirname(__file__), "..", "..", "resources", "sample", "stable_areas.geojson"
)

#: a polygon with a hole and a two-part multipolygon, with heights (Z dropped on reading)
SQUARE = [[0, 0, 5], [10, 0, 5], [10, 10, 6], [0, 10, 6], [0, 0, 5]]
HOLE = [[2, 2, 5], [2, 4, 5], [4, 4, 5], [4, 2, 5], [2, 2, 5]]
FAR = [[[100, 0, 1], [101, 0, 1], [101, 1, 1], [100, 0, 1]]]
FEATURES = [
    ("slab", {"type": "Polygon", "coordinates": [SQUARE, HOLE]}),
    (None, {"type": "MultiPolygon", "coordinates": [[SQUARE], FAR]}),
]


def _write_geopackage(path, features, layers=("areas",), with_names=True):
    """The features as a GDAL GeoPackage (one table per layer name), EPSG:32642."""
    from osgeo import ogr, osr

    srs = osr.SpatialReference()
    srs.ImportFromEPSG(32642)
    source = ogr.GetDriverByName("GPKG").CreateDataSource(str(path))
    for name in layers:
        layer = source.CreateLayer(name, srs, ogr.wkbUnknown)
        if with_names:
            layer.CreateField(ogr.FieldDefn("name", ogr.OFTString))
        for label, geometry in features:
            feature = ogr.Feature(layer.GetLayerDefn())
            if with_names and label is not None:
                feature.SetField("name", label)
            feature.SetGeometry(ogr.CreateGeometryFromJson(json.dumps(geometry)))
            layer.CreateFeature(feature)
    source = None  # closes the file


def _gdal_rings(path):
    """Every feature's rings (x, y) as GDAL reads the GeoPackage ``path``."""
    from osgeo import ogr

    source = ogr.Open(str(path))
    found = []
    for feature in source.GetLayer(0):
        geometry = json.loads(feature.GetGeometryRef().ExportToJson())
        polygons = (
            [geometry["coordinates"]]
            if geometry["type"] == "Polygon"
            else (geometry["coordinates"])
        )
        found.append([[np.asarray(ring)[:, :2] for ring in polygon] for polygon in polygons])
    return found


def _assert_same_parts(polygons, expected):
    assert len(polygons) == len(expected)
    for polygon, parts in zip(polygons, expected):
        assert len(polygon.parts) == len(parts)
        for part, rings in zip(polygon.parts, parts):
            assert len(part) == len(rings)
            for ring, want in zip(part, rings):
                np.testing.assert_array_equal(ring, want)


def test_a_gdal_geopackage_reads_as_gdal_reads_it(tmp_path):
    path = tmp_path / "areas.gpkg"
    _write_geopackage(path, FEATURES)
    polygons = polygons_of(str(path))
    _assert_same_parts(polygons, _gdal_rings(path))
    assert [p.name for p in polygons] == ["slab", "polygon 2"]
    assert [len(p.parts) for p in polygons] == [1, 2] and len(polygons[0].parts[0]) == 2
    np.testing.assert_array_equal(polygons[0].parts[0][1], np.asarray(HOLE)[:, :2])


def test_geojson_file_mapping_and_geo_interface_give_the_geopackage_polygons(tmp_path):
    collection = {
        "type": "FeatureCollection",
        "features": [
            {"type": "Feature", "properties": {"name": name}, "geometry": geometry}
            for name, geometry in FEATURES
        ],
    }
    path = tmp_path / "areas.geojson"
    path.write_text(json.dumps(collection), encoding="utf-8")
    _write_geopackage(tmp_path / "areas.gpkg", FEATURES)
    expected = polygons_of(str(tmp_path / "areas.gpkg"))

    class Shape:  # what shapely geometries offer
        def __init__(self, geometry):
            self.__geo_interface__ = geometry

    for given in (str(path), collection, [Shape(g) for _, g in FEATURES]):
        polygons = polygons_of(given)
        _assert_same_parts(polygons, [[list(part) for part in p.parts] for p in expected])
    assert [p.name for p in polygons_of(collection)] == ["slab", "polygon 2"]


def test_the_sample_stable_areas_read_from_geojson_and_geopackage_alike(tmp_path):
    from osgeo import gdal

    gpkg = str(tmp_path / "sample.gpkg")
    gdal.VectorTranslate(gpkg, SAMPLE_AREAS, format="GPKG")
    from_json, from_gpkg = polygons_of(SAMPLE_AREAS), polygons_of(gpkg)
    assert [p.name for p in from_json] == [p.name for p in from_gpkg]
    assert [p.name for p in from_json] == ["northeast", "south", "west"]
    _assert_same_parts(from_gpkg, [p.parts for p in from_json])


def test_big_endian_and_extended_wkb_with_srid_and_z():
    """A polygon in big-endian ISO WKB (type 1003, Z) and in little-endian EWKB with SRID."""
    import struct

    ring = np.asarray(SQUARE, dtype=float)
    body = struct.pack(">II", 1, len(ring)) + ring.astype(">f8").tobytes()
    iso = b"\x00" + struct.pack(">I", 1003) + body
    ewkb = (
        b"\x01"
        + struct.pack("<II", 3 | 0x80000000 | 0x20000000, 32642)
        + struct.pack("<II", 1, len(ring))
        + ring.astype("<f8").tobytes()
    )
    for blob in (iso, ewkb):
        parts, end = wkb_parts(blob)
        assert end == len(blob)
        np.testing.assert_array_equal(parts[0][0], ring[:, :2])
    header = b"GP\x00" + bytes([0x01 | (1 << 1)]) + struct.pack("<i", 32642) + bytes(32)
    np.testing.assert_array_equal(geopackage_parts(header + iso)[0][0], ring[:, :2])


def test_what_is_not_polygons_is_refused_with_a_sentence(tmp_path):
    line = {"type": "LineString", "coordinates": [[0, 0], [1, 1]]}
    with pytest.raises(InputError, match="must be polygons, but they hold LineString"):
        polygons_of(line)
    with pytest.raises(InputError, match="must be polygons"):
        polygons_of(42)
    with pytest.raises(InputError, match="does not exist"):
        polygons_of(str(tmp_path / "missing.gpkg"))
    (tmp_path / "bad.geojson").write_text("{not json", encoding="utf-8")
    with pytest.raises(InputError, match="is not a GeoJSON file"):
        polygons_of(str(tmp_path / "bad.geojson"))
    (tmp_path / "bad.gpkg").write_bytes(b"not a database at all" * 10)
    with pytest.raises(InputError, match="is not a readable GeoPackage"):
        polygons_of(str(tmp_path / "bad.gpkg"))
    with pytest.raises(InputError, match="hold no polygon"):
        polygons_of({"type": "FeatureCollection", "features": []})
    two = tmp_path / "two.gpkg"
    _write_geopackage(two, FEATURES, layers=("first", "second"))
    with pytest.raises(InputError, match="2 feature layers \\(first, second\\).*layer="):
        polygons_of(str(two))
    with pytest.raises(InputError, match="no layer 'third'"):
        polygons_of(str(two), layer="third")
    assert len(polygons_of(str(two), layer="second")) == 2
