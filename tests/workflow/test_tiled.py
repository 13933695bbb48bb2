"""Tiles with halos give every point exactly its in-memory result (issue 10): Morphometry
and Normal Distance forced into many small tiles, from LAS and from COPC inputs, compared
point by point with the engine run on the whole clouds. No QGIS needed."""

from __future__ import annotations

import glob
import os

import numpy as np
import pytest
from clouds import read_las, write_las

from slopechange.engine.morphometry import morphometry
from slopechange.engine.normal_distance import normal_distance
from slopechange.engine.progress import Canceled, Progress
from slopechange.execution import ExecutionSettings
from slopechange.io import read_point_cloud, write_point_cloud
from slopechange.workflow.change import MorphometryStep, NormalDistanceStep
from slopechange.workflow.tiled import (
    TiledSettings,
    TileInput,
    plan_run,
    run_tiled,
    run_to_output,
)

DENSITY = 62.5  # points per m²: a cube of half-side 1 m holds about 250 points


def _slope(count, seed, changed=False):
    rng = np.random.default_rng(seed)
    side = np.sqrt(count / DENSITY)
    x, y = rng.uniform(0, side, (2, count))
    z = 0.45 * x + 1.5 * np.sin(x / 9.0) * np.cos(y / 7.0) + rng.normal(0, 0.01, count)
    if changed:
        z -= 0.5 * np.exp(-(((x - 0.3 * side) ** 2 + (y - 0.5 * side) ** 2) / (0.1 * side) ** 2))
    return np.column_stack([x + 500_000.0, y + 4_600_000.0, z + 300.0])


def _stored(path):
    """The coordinates as the file stores them (the LAS grid), for the in-memory run."""
    return read_point_cloud(path).xyz


class LasTiles:
    """An encoder (as a tiled writer's) that writes each tile as a LAS file."""

    def encode(self, cloud, attributes, path):
        write_point_cloud(f"{path}.las", cloud, attributes)
        return f"{path}.las"


def _tiles_by_point(folder, names):
    """Every written tile's points as {stored (x, y, z): attribute values}."""
    rows = {}
    for path in sorted(glob.glob(os.path.join(folder, "tile_*.las"))):
        data = read_las(path)
        xyz = np.column_stack([data.x, data.y, data.z])
        values = np.column_stack([np.asarray(data[name], dtype=float) for name in names])
        for point, row in zip(map(tuple, xyz), values):
            assert point not in rows, "a point was written by two tiles"
            rows[point] = row
    return rows


def _assert_same(rows, xyz, expected, names):
    assert len(rows) == len(xyz), "every point is written exactly once"
    got = np.array([rows[tuple(point)] for point in xyz])
    for column, name in enumerate(names):
        want = np.asarray(expected[name], dtype=float)
        np.testing.assert_allclose(got[:, column], want, rtol=0, atol=0, err_msg=name)


SMALL = TiledSettings(memory_limit_gb=0.02, execution=ExecutionSettings(threads=2))


@pytest.mark.parametrize("extension", [".las", ".copc.laz"])
def test_morphometry_in_many_tiles_equals_the_whole_cloud(tmp_path, extension):
    source = write_las(tmp_path / "slope.las", _slope(60_000, 1))
    if extension != ".las":
        path = str(tmp_path / f"slope{extension}")
        write_point_cloud(path, read_point_cloud(source), {})
        source = path
    step = MorphometryStep(cube_half_side=1.0, min_points=10)
    inputs = [TileInput(source, (1.0, 1.0, 1.0), step.halo_m)]
    _, tiles = plan_run(inputs, SMALL, bytes_per_point=300)
    assert len(tiles) >= 9
    folder = tmp_path / "tiles"
    folder.mkdir()
    results = run_tiled(step, inputs, tiles, str(folder), LasTiles(), SMALL)
    assert sum(result.points for result in results) == 60_000
    xyz = _stored(source)
    expected = morphometry(xyz, 1.0, 10)
    names = ["normal_x", "normal_y", "normal_z", "azimuth", "slope", "roughness", "neighbours"]
    _assert_same(_tiles_by_point(str(folder), names), xyz, expected, names)
    assert not [name for name in os.listdir(folder) if not name.startswith("tile_")]


def test_normal_distance_with_averaging_in_many_tiles_equals_the_whole_clouds(tmp_path):
    reference = write_las(tmp_path / "a.las", _slope(40_000, 2))
    compared = write_las(tmp_path / "b.las", _slope(40_000, 3, changed=True))
    step = NormalDistanceStep(
        MorphometryStep(1.0, 10), base_half_side=0.5, full_length=4.0, average_half_side=1.5
    )
    reference_halo, compared_halo = step.halos_m()
    inputs = [
        TileInput(reference, (1.0, 1.0, 1.0), reference_halo),
        TileInput(compared, (1.0, 1.0, 1.0), compared_halo),
    ]
    _, tiles = plan_run(inputs, SMALL, bytes_per_point=300)
    assert len(tiles) >= 4
    folder = tmp_path / "tiles"
    folder.mkdir()
    run_tiled(step, inputs, tiles, str(folder), LasTiles(), SMALL)
    xyz, other = _stored(reference), _stored(compared)
    planes = morphometry(xyz, 1.0, 10)
    normals = np.column_stack([planes[f"normal_{axis}"] for axis in "xyz"]).astype(float)
    expected = normal_distance(xyz, other, normals, 0.5, 4.0, 1.5)
    names = [
        "distance",
        "distance_x",
        "avg_distance",
        "compared_points",
        "reference_points",
        "spread_compared",
        "lod95",
        "significant",
    ]
    _assert_same(_tiles_by_point(str(folder), names), xyz, expected, names)
    assert np.nanmin(expected["avg_distance"]) < -0.3  # the scar is there, and averaged


def _points_of(path, names):
    """Every point of an output (COPC or VPC) as {stored (x, y, z): attribute values}."""
    cloud = read_point_cloud(path)
    values = np.column_stack([np.asarray(cloud.attributes[name], dtype=float) for name in names])
    rows = dict(zip(map(tuple, cloud.xyz), values))
    assert len(rows) == cloud.n, "a point was written twice"
    return rows


@pytest.mark.parametrize("extension", [".copc.laz", ".vpc"])
def test_a_tiled_run_writes_one_output_equal_to_the_whole_cloud_run(tmp_path, extension):
    import copclib

    source = write_las(tmp_path / "slope.las", _slope(60_000, 5))
    step = MorphometryStep(cube_half_side=1.0, min_points=10)
    inputs = [TileInput(source, (1.0, 1.0, 1.0), step.halo_m)]
    output = str(tmp_path / f"out{extension}")
    dtypes = {
        "normal_x": np.float32,
        "normal_y": np.float32,
        "normal_z": np.float32,
        "azimuth": np.float32,
        "slope": np.float32,
        "roughness": np.float32,
        "density": np.float32,
        "neighbours": np.int32,
    }
    summary = run_to_output(
        step, inputs, output, dtypes, {"metadata": {"run": "tiled"}}, SMALL, bytes_per_point=300
    )
    assert summary.tiles >= 4 and summary.points == 60_000
    xyz = _stored(source)
    expected = morphometry(xyz, 1.0, 10)
    names = ["normal_x", "azimuth", "slope", "roughness", "neighbours"]
    _assert_same(_points_of(output, names), xyz, expected, names)
    leftovers = [name for name in os.listdir(tmp_path) if name.startswith(".")]
    assert leftovers == [], leftovers
    if extension == ".copc.laz":
        reader = copclib.FileReader(output)
        assert reader.ValidateSpatialBounds()
        assert read_point_cloud(output).metadata == {"run": "tiled"}


def test_a_failing_tiled_run_leaves_nothing(tmp_path):
    source = write_las(tmp_path / "slope.las", _slope(20_000, 6))
    step = MorphometryStep(cube_half_side=1.0, min_points=10)
    inputs = [TileInput(source, (1.0, 1.0, 1.0), step.halo_m)]
    with pytest.raises(Canceled):
        run_to_output(
            step,
            inputs,
            str(tmp_path / "out.copc.laz"),
            {"slope": np.float32},
            {},
            SMALL,
            300,
            Progress(None, lambda: True),
        )
    assert sorted(os.listdir(tmp_path)) == ["slope.las"]
