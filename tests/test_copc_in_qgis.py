"""A COPC written by Slope Change opens in the QGIS 3.40 copc provider (no PDAL needed)."""

from __future__ import annotations

import os

import numpy as np
import pytest
from conftest import SHARED_DATA, needs_shared_data

from slope_change_provider.pointcloud_io import read_point_cloud, write_point_cloud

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
