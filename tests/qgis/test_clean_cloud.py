"""Clean Cloud in the real QGIS (issue 11): exact counts per reason on a cloud with planted
outliers, isolated points, classes and returns; the removed cloud and its ``reason``."""

import os

import numpy as np
import pytest
from clouds import ORIGIN, read_las, write_las

SIZE, STEP = 20.0, 0.2  # m: a 20 m square sampled every 0.2 m (jittered)
OUTLIERS = 20  # 5 m above the ground
ISOLATED = 10  # 5 m beside the square
VEGETATION = 500  # class 5
SECOND_RETURNS = 300  # return 1 of 2: removed by "last"
BOX = (2.1, 2.1, 6.1, 6.1)  # an exclusion area (m from ORIGIN), 7 cm or more from any point


@pytest.fixture(scope="module")
def planted(tmp_path_factory):
    """The cloud, and per point the reason it must be removed for (0: kept) when every
    filter is on with SOR off (so that outliers and isolated points are all 'isolated')."""
    rng = np.random.default_rng(3)
    gx, gy = np.meshgrid(np.arange(0, SIZE, STEP), np.arange(0, SIZE, STEP))
    ground = np.column_stack([gx.ravel(), gy.ravel()]) + rng.uniform(-0.03, 0.03, (gx.size, 2))
    ground = np.column_stack([ground, rng.normal(0.0, 0.01, len(ground))])
    above = np.column_stack([rng.uniform(1, SIZE - 1, (OUTLIERS, 2)), np.full(OUTLIERS, 5.0)])
    beside = np.column_stack(
        [np.full(ISOLATED, SIZE + 5.0), np.arange(ISOLATED) * 2.0, np.zeros(ISOLATED)]
    )
    xyz = np.vstack([ground, above, beside]) + ORIGIN
    n = len(xyz)
    classification = np.full(n, 2, dtype=np.uint8)
    chosen = rng.permutation(len(ground))
    vegetation = chosen[:VEGETATION]
    not_last = chosen[VEGETATION : VEGETATION + SECOND_RETURNS]
    classification[vegetation] = 5
    return_number = np.ones(n, dtype=np.uint8)
    number_of_returns = np.ones(n, dtype=np.uint8)
    number_of_returns[not_last] = 2
    path = str(tmp_path_factory.mktemp("clean") / "planted.las")
    write_las(path, xyz, extra={"tag": np.arange(n, dtype=np.int32)})
    data = read_las(path)
    data.classification = classification
    data.return_number = return_number
    data.number_of_returns = number_of_returns
    data.write(path)
    local = xyz - ORIGIN
    in_box = ((local[:, 0] >= BOX[0]) & (local[:, 0] <= BOX[2]) & (local[:, 1] >= BOX[1])) & (
        local[:, 1] <= BOX[3]
    )
    expected = np.zeros(n, dtype=np.uint8)
    expected[in_box] = 3  # the outliers above the box too: this filter runs first
    expected[len(ground) :][expected[len(ground) :] == 0] = 5  # no neighbour within 1 m
    expected[not_last] = 2
    expected[vegetation] = 1
    return path, expected


def box_layer(box=BOX):
    """A memory layer of one rectangle ``box`` (x0, y0, x1, y1 in m from ORIGIN)."""
    from qgis.core import QgsFeature, QgsGeometry, QgsRectangle, QgsVectorLayer

    layer = QgsVectorLayer("Polygon?crs=EPSG:32633", "vegetation", "memory")
    feature = QgsFeature()
    x0, y0, x1, y1 = box
    rectangle = QgsRectangle(ORIGIN[0] + x0, ORIGIN[1] + y0, ORIGIN[0] + x1, ORIGIN[1] + y1)
    feature.setGeometry(QgsGeometry.fromRect(rectangle))
    layer.dataProvider().addFeatures([feature])
    return layer


def test_counts_per_reason_and_the_removed_cloud(qgis_app, planted, tmp_path):
    import processing
    from qgis.core import QgsPointCloudLayer

    path, expected = planted
    output, removed = str(tmp_path / "clean.copc.laz"), str(tmp_path / "removed.las")
    result = processing.run(
        "slopechange:cleancloud",
        {
            "INPUT": path,
            "CLASSES": "2",
            "RETURNS": 2,  # last
            "EXCLUDE_AREAS": box_layer(),
            "MIN_NEIGHBOURS": 3,
            "RADIUS": 1.0,
            "OUTPUT": output,
            "REMOVED": removed,
            "REPORT": str(tmp_path / "clean.html"),
        },
    )
    counts = np.bincount(expected, minlength=6)
    assert counts[1] == VEGETATION and counts[2] == SECOND_RETURNS
    assert (
        counts[5] + np.count_nonzero(expected[-OUTLIERS - ISOLATED :] == 3) == OUTLIERS + ISOLATED
    )
    assert counts[3] > 100
    names = ["KEPT", "CLASSIFICATION", "RETURN", "EXCLUDED_AREA", "STATISTICAL_OUTLIER"]
    for code, name in enumerate([*names, "ISOLATED"]):
        assert result[f"{name}_POINTS"] == counts[code], name
    kept = read_las(output)
    assert sorted(kept["tag"]) == list(np.flatnonzero(expected == 0))
    assert set(np.asarray(kept.classification)) == {2}
    layer = QgsPointCloudLayer(output, "clean", "copc")
    assert layer.isValid() and layer.crs().authid() == "EPSG:32633"
    assert layer.pointCount() == counts[0]
    gone = read_las(removed)
    tags = np.asarray(gone["tag"])
    assert np.array_equal(np.asarray(gone["reason"]), expected[tags])
    assert sorted(tags) == list(np.flatnonzero(expected != 0))
    assert gone.header.parse_crs().to_epsg() == 32633


def test_statistical_outliers_through_qgis_process(qgis_process, planted, tmp_path):
    path, expected = planted
    output = str(tmp_path / "sor.las")
    code, result, stderr = qgis_process(
        "slopechange:cleancloud",
        INPUT=path,
        SOR_NEIGHBOURS=8,
        SOR_STD_RATIO=3.0,
        OUTPUT=output,
    )
    assert code == 0, stderr
    results = result["results"]
    planted_count = OUTLIERS + ISOLATED
    # every planted point is an outlier; at most 1 % of the ground goes with them
    assert (
        planted_count
        <= results["STATISTICAL_OUTLIER_POINTS"]
        < planted_count + 0.01 * len(expected)
    )
    kept_tags = set(np.asarray(read_las(output)["tag"]))
    assert not kept_tags & set(np.flatnonzero(expected == 5))
    assert results["KEPT_POINTS"] == len(kept_tags)


@pytest.mark.parametrize("name", ["SOR_NEIGHBOURS", "MIN_NEIGHBOURS"])
@pytest.mark.parametrize("value", [0, -3])
def test_k_or_n_not_positive_is_refused_without_a_file(qgis_app, planted, tmp_path, name, value):
    import processing
    from qgis.core import QgsProcessingException

    output = str(tmp_path / "out.las")
    with pytest.raises(QgsProcessingException, match="at least 1") as error:
        processing.run(
            "slopechange:cleancloud", {"INPUT": planted[0], name: value, "OUTPUT": output}
        )
    assert name in str(error.value)
    assert os.listdir(tmp_path) == []
