"""A COPC written by Slope Change opens in the QGIS 3.40 copc provider (no PDAL needed)."""

from __future__ import annotations

import os

import numpy as np
import pytest
from locations import SHARED_DATA, needs_shared_data

from slopechange.io import read_point_cloud, write_point_cloud

DATA = SHARED_DATA
HEXBIN = os.path.join(DATA, "pdal_hexbin_crop_mountain_als", "hexbin-crop.las")
AUTZEN = os.path.join(DATA, "pdal_autzen_bmx_2010_2023", "autzen-bmx-2010.las")


@pytest.fixture(scope="module")
def qgis():
    """A headless QGIS application (just the core; no plugin needed)."""
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    qgis_testing = pytest.importorskip("qgis.testing")
    return qgis_testing.start_app()


def many_points(n):
    """A synthetic cloud big enough for a multi-level octree, in the hexbin CRS."""
    cloud = read_point_cloud(HEXBIN)
    rng = np.random.default_rng(0)
    pick = rng.integers(0, cloud.n, n)
    cloud.xyz = np.round(cloud.xyz[pick] + rng.normal(0, 0.5, (n, 3)), 2)
    cloud.attributes = {k: v[pick] for k, v in cloud.attributes.items()}
    return cloud


@needs_shared_data
@pytest.mark.parametrize("source", ["hexbin", "autzen", "octree"])
def test_copc_loads_in_qgis(qgis, tmp_path, source):
    from qgis.core import QgsCoordinateReferenceSystem, QgsPointCloudLayer

    cloud = {"hexbin": lambda: read_point_cloud(HEXBIN), "autzen": lambda: read_point_cloud(AUTZEN)}
    cloud = cloud.get(source, lambda: many_points(400_000))()
    path = str(tmp_path / "result.copc.laz")
    distance = np.linspace(-1, 1, cloud.n).astype(np.float32)
    distance[::3] = np.nan
    write_point_cloud(path, cloud, {"distance": distance, "lod95": np.ones(cloud.n)})

    layer = QgsPointCloudLayer(path, "result", "copc")
    assert layer.isValid(), layer.error().summary()
    assert layer.pointCount() == cloud.n
    expected = QgsCoordinateReferenceSystem.fromWkt(cloud.crs_wkt)
    assert layer.crs().isValid() and layer.crs() == expected
    names = [a.name() for a in layer.attributes().attributes()]
    assert {"distance", "lod95", "Classification", "Intensity"} <= set(names)
    extent = layer.extent()
    lo, hi = cloud.xyz.min(axis=0), cloud.xyz.max(axis=0)
    assert extent.xMinimum() == pytest.approx(lo[0], abs=0.01)
    assert extent.yMaximum() == pytest.approx(hi[1], abs=0.01)


@pytest.fixture(scope="module")
def slope_copc(tmp_path_factory, textured_slope, computed_results):
    """A 1.2 M-point COPC with a three-level octree (see test_copc_independent)."""
    cloud = textured_slope(1_200_000)
    path = str(tmp_path_factory.mktemp("qgis_copc") / "slope.copc.laz")
    write_point_cloud(path, cloud, computed_results(cloud.n))
    return path, cloud


@pytest.mark.parametrize(
    "box",
    [
        (431050.0005, 5210020.0005, 431120.0005, 5210090.0005),
        (431149.9995, 5210149.9995, 431151.5005, 5210151.5005),
        (431290.0005, 5210010.0005, 431300.0005, 5210299.0005),
    ],
)
def test_qgis_identify_in_a_box_finds_every_point_of_the_box(qgis, slope_copc, box):
    """QGIS culls octree nodes by their cubes: a point outside its node's cube is missed."""
    from qgis.core import QgsDoubleRange, QgsGeometry, QgsPointCloudLayer, QgsRectangle

    path, cloud = slope_copc
    layer = QgsPointCloudLayer(path, "slope", "copc")
    assert layer.isValid(), layer.error().summary()
    rectangle = QgsGeometry.fromRect(QgsRectangle(*box))
    points = layer.dataProvider().identify(1e-9, rectangle, QgsDoubleRange(), 10_000_000)
    x, y = np.round(cloud.xyz[:, 0], 3), np.round(cloud.xyz[:, 1], 3)
    inside = (x >= box[0]) & (x <= box[2]) & (y >= box[1]) & (y <= box[3])
    assert inside.sum() > 0 and len(points) == inside.sum()
    np.testing.assert_allclose(np.sort([p["X"] for p in points]), np.sort(x[inside]), atol=1e-6)


@needs_shared_data
@pytest.mark.parametrize("source", [HEXBIN, AUTZEN])
def test_input_wkt1_is_kept_when_the_algorithms_pass_qgis_wkt2(qgis, tmp_path, source):
    from qgis.core import Qgis, QgsCoordinateReferenceSystem

    cloud = read_point_cloud(source)
    qgis_wkt = QgsCoordinateReferenceSystem.fromWkt(cloud.crs_wkt).toWkt(
        Qgis.CrsWktVariant.Preferred
    )
    assert qgis_wkt != cloud.crs_wkt
    path = str(tmp_path / "out.copc.laz")
    write_point_cloud(path, cloud, {}, crs_wkt=qgis_wkt)
    with open(path, "rb") as stream:
        assert cloud.crs_wkt.encode() in stream.read(100_000)
    assert read_point_cloud(path).crs_wkt == cloud.crs_wkt
