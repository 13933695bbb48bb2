"""Morphometry engine: plane fit in the neighbourhood cube (thesis 4.1.2.1)."""

import importlib

import brute_force
import numpy as np
import pytest

from slopechange.engine.morphometry import (
    azimuth_slope,
    morphometry,
    orient_normals,
)
from slopechange.engine.progress import Canceled, Progress

from .planes import interior, noisy_plane, plane_normal


@pytest.mark.parametrize("azimuth", [45.0, 135.0, 225.0, 315.0])
def test_dipping_planes_in_every_quadrant(azimuth):
    noise = 0.01
    xyz = noisy_plane(plane_normal(40.0, azimuth), noise=noise, seed=int(azimuth))
    out = morphometry(xyz, 1.0)
    inside = interior(xyz, 1.5)
    assert np.median(np.abs(out["slope"][inside] - 40.0)) < 0.5
    error = (out["azimuth"][inside] - azimuth + 180.0) % 360.0 - 180.0
    assert np.median(np.abs(error)) < 0.5
    assert np.all(out["normal_z"] >= 0)
    assert abs(np.median(out["roughness"][inside]) / noise - 1.0) < 0.1


def test_horizontal_plane():
    xyz = noisy_plane([0.0, 0.0, 1.0], noise=0.005, seed=3)
    out = morphometry(xyz, 1.0)
    inside = interior(xyz, 1.5)
    assert np.max(out["slope"][inside]) < 1.0
    assert abs(np.median(out["roughness"][inside]) / 0.005 - 1.0) < 0.1


@pytest.mark.parametrize(
    "facing, azimuth", [((-1.0, 0.0, 0.0), 270.0), ((1.0, 0.0, 0.0), 90.0), ((0.0, 1.0, 0.0), 0.0)]
)
def test_vertical_face_oriented_towards_the_sensor(facing, azimuth):
    facing = np.array(facing)
    xyz = noisy_plane(facing, noise=0.002, seed=5)
    sensor = 30.0 * facing + [0.0, 0.0, 2.0]
    out = morphometry(xyz, 1.0, orientation="sensor", sensor_position=sensor)
    assert np.median(out["slope"]) > 89.5
    error = (out["azimuth"] - azimuth + 180.0) % 360.0 - 180.0
    assert np.percentile(np.abs(error), 99) < 1.0


def test_azimuth_slope_definition():
    normals = np.array(
        [
            [0.0, 0.0, 1.0],
            [0.0, 0.0, -1.0],
            plane_normal(40.0, 45.0),
            -plane_normal(40.0, 45.0),  # a downward normal describes the same plane
            [-1.0, 0.0, 0.0],
            [0.0, -1.0, 0.0],
        ]
    )
    azimuth, slope = azimuth_slope(normals)
    np.testing.assert_allclose(slope, [0.0, 0.0, 40.0, 40.0, 90.0, 90.0], atol=1e-9)
    np.testing.assert_allclose(azimuth, [0.0, 0.0, 45.0, 45.0, 270.0, 180.0], atol=1e-9)


def test_orientation_towards_a_sensor():
    rng = np.random.default_rng(7)
    xyz = rng.uniform(-5, 5, (200, 3))
    normals = rng.normal(size=(200, 3))
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    sensor = np.array([3.0, -40.0, 10.0])
    oriented = orient_normals(normals, xyz, "sensor", sensor)
    assert np.all(np.einsum("ij,ij->i", oriented, sensor - xyz) >= 0)
    np.testing.assert_array_equal(np.abs(oriented), np.abs(normals))
    assert np.all(orient_normals(normals, xyz, "up", None)[:, 2] >= 0)
    with pytest.raises(ValueError):
        orient_normals(normals, xyz, "sensor", None)


def test_density_and_neighbours_on_a_regular_lattice():
    # Lattice step 0.25 m (exact in binary): the cube of half-side 0.5 m holds 5³ points,
    # boundary points included.
    steps = np.arange(11) * 0.25
    xyz = np.stack([a.ravel() for a in np.meshgrid(steps, steps, steps)], axis=1)
    out = morphometry(xyz, 0.5, min_points=3)
    centre = np.all((xyz >= 0.5) & (xyz <= 2.0), axis=1)
    assert np.all(out["neighbours"][centre] == 125)
    np.testing.assert_allclose(out["density"][centre], 125.0)
    corner = np.all(xyz == 0.0, axis=1)
    assert out["neighbours"][corner][0] == 27
    assert out["neighbours"].dtype == np.int32
    assert out["density"].dtype == np.float32


def test_fast_path_equals_brute_force():
    rng = np.random.default_rng(11)
    count = 3000
    xy = rng.uniform(0.0, 7.0, (count, 2))
    z = 0.4 * xy[:, 0] + 0.3 * np.sin(xy[:, 1]) + rng.normal(0.0, 0.02, count)
    xyz = np.column_stack([xy, z]) + [1000.0, 2000.0, 50.0]
    out = morphometry(xyz, 0.75, min_points=10)
    neighbours, normals, roughness = brute_force.plane_fit(xyz, 0.75, 10)
    np.testing.assert_array_equal(out["neighbours"], neighbours)
    ours = np.column_stack([out["normal_x"], out["normal_y"], out["normal_z"]]).astype(float)
    valid = ~np.isnan(normals[:, 0])
    assert valid.sum() > 0.9 * count
    sign = np.sign(np.einsum("ij,ij->i", ours[valid], normals[valid]))
    # float32 outputs: equal to the reference up to float32 rounding.
    np.testing.assert_allclose(ours[valid], normals[valid] * sign[:, None], atol=1e-6)
    np.testing.assert_allclose(out["roughness"][valid], roughness[valid], rtol=1e-5)
    assert np.all(np.isnan(out["roughness"][~valid]))


def test_kernel_normals_equal_brute_force_in_double_precision():
    from slopechange.engine import grid

    # the module, not the public function of the same name
    module = importlib.import_module("slopechange.engine.morphometry")

    rng = np.random.default_rng(12)
    count = 2000
    xy = rng.uniform(0.0, 6.0, (count, 2))
    xyz = np.column_stack([xy, -0.7 * xy[:, 1] + rng.normal(0.0, 0.03, count)])
    cells = grid.build_grid(xyz, 0.3)
    normal, rough = np.empty((count, 3)), np.empty(count)
    counts = np.empty(count, dtype=np.int32)
    rows = grid.box_scratch_rows(1.0, 0.3)
    module._plane_fit_kernel(cells.cells, 1.0, 10, rows, normal, rough, counts, 0, count)
    neighbours, normals, roughness = brute_force.plane_fit(cells.xyz, 1.0, 10)
    np.testing.assert_array_equal(counts, neighbours)
    valid = ~np.isnan(normals[:, 0])
    sign = np.sign(np.einsum("ij,ij->i", normal[valid], normals[valid]))
    np.testing.assert_allclose(normal[valid], normals[valid] * sign[:, None], atol=1e-9)
    np.testing.assert_allclose(rough[valid], roughness[valid], rtol=1e-9)


def test_sparse_cloud_over_a_huge_extent_equals_brute_force():
    from slopechange.engine.grid import build_grid

    # Two patches 5 km apart: too many columns for a dense index, so binary searches are used.
    first = noisy_plane(plane_normal(20.0, 10.0), side=2.0, spacing=0.1, noise=0.01, seed=1)
    second = noisy_plane(plane_normal(50.0, 250.0), side=2.0, spacing=0.1, noise=0.01, seed=2)
    xyz = np.vstack([first, second + [5000.0, 5000.0, 30.0]])
    assert build_grid(xyz, 0.25).columns.size == 0
    out = morphometry(xyz, 0.5)
    neighbours, normals, roughness = brute_force.plane_fit(xyz, 0.5, 10)
    np.testing.assert_array_equal(out["neighbours"], neighbours)
    np.testing.assert_allclose(out["roughness"], roughness, rtol=1e-5)


def test_projected_coordinates_give_the_same_result():
    xyz = noisy_plane(plane_normal(30.0, 200.0), side=5.0, noise=0.01, seed=2)
    local = morphometry(xyz, 1.0)
    utm = morphometry(xyz + [612345.0, 5123456.0, 1500.0], 1.0)
    np.testing.assert_array_equal(local["neighbours"], utm["neighbours"])
    np.testing.assert_allclose(local["slope"], utm["slope"], atol=1e-3)
    np.testing.assert_allclose(local["roughness"], utm["roughness"], rtol=1e-4)


def test_too_few_neighbours_give_nan():
    xyz = np.vstack([noisy_plane([0.0, 0.0, 1.0], side=3.0), [[100.0, 100.0, 0.0]]])
    out = morphometry(xyz, 0.5, min_points=10)
    for name in ("normal_x", "normal_y", "normal_z", "azimuth", "slope", "roughness", "density"):
        assert np.isnan(out[name][-1]), name
        assert not np.isnan(out[name][0]), name
    assert out["neighbours"][-1] == 1
    line = np.column_stack([np.linspace(0, 1, 30), np.linspace(0, 2, 30), np.zeros(30)])
    assert np.all(np.isnan(morphometry(line, 5.0)["slope"]))
    assert np.all(np.isnan(morphometry(np.zeros((20, 3)), 1.0)["normal_z"]))
    high = morphometry(xyz, 0.5, min_points=10**6)
    assert np.all(np.isnan(high["slope"]))
    np.testing.assert_array_equal(high["neighbours"], out["neighbours"])


def test_cancel_raises_canceled():
    xyz = noisy_plane([0.0, 0.0, 1.0], side=4.0)
    reports = []
    progress = Progress(reports.append, lambda: len(reports) >= 1)
    with pytest.raises(Canceled):
        morphometry(xyz, 1.0, progress=progress)
    done = []
    morphometry(xyz, 1.0, progress=Progress(done.append, lambda: False))
    assert done[-1] == pytest.approx(100.0)


def test_concurrent_callers_get_correct_results():
    from concurrent.futures import ThreadPoolExecutor

    xyz = noisy_plane(plane_normal(35.0, 60.0), side=6.0, noise=0.01, seed=9)
    expected = morphometry(xyz, 1.0)
    with ThreadPoolExecutor(3) as pool:
        results = list(pool.map(lambda _: morphometry(xyz, 1.0), range(6)))
    for result in results:
        for name, values in expected.items():
            np.testing.assert_array_equal(result[name], values, err_msg=name)


def _kernel_planes(xyz, half_side, cell_size):
    """The plane-fit kernel's float64 normals and roughness of every point of ``xyz``, in
    the input order."""
    from slopechange.engine import grid

    module = importlib.import_module("slopechange.engine.morphometry")
    cells = grid.build_grid(xyz, cell_size)
    count = len(xyz)
    normal, rough = np.empty((count, 3)), np.empty(count)
    counts = np.empty(count, dtype=np.int32)
    rows = grid.box_scratch_rows(half_side, cell_size)
    module._plane_fit_kernel(cells.cells, half_side, 10, rows, normal, rough, counts, 0, count)
    back = np.empty_like(cells.order)
    back[cells.order] = np.arange(count)
    return normal[back], rough[back]


def test_a_tile_with_its_halo_gives_the_whole_clouds_sums_to_the_last_bit():
    """The cells are those of one grid over all space, so a tile (any part of a cloud, its
    points in the cloud's order) visits each point's neighbours in the whole cloud's order:
    the float64 normals and roughness are equal bit for bit, not only to rounding (with
    cells starting at each tile's corner, their last bits differed and one roughness in
    ~10⁶ came out one float32 step apart in a tiled run)."""
    rng = np.random.default_rng(31)
    count = 20_000
    xy = rng.uniform(0.0, 12.0, (count, 2)) + (500_000.0, 4_600_000.0)
    z = 0.4 * xy[:, 0] - 0.2 * xy[:, 1] + rng.normal(0.0, 0.05, count)
    xyz = np.column_stack([xy, z])
    whole_normal, whole_rough = _kernel_planes(xyz, 1.0, 0.37)
    for low in ((500_000.3, 4_600_000.7), (500_005.1, 4_600_003.3), (500_007.9, 4_600_008.2)):
        core = np.all((xyz[:, :2] >= low) & (xyz[:, :2] < np.add(low, 3.3)), axis=1)
        halo = np.all(
            (xyz[:, :2] >= np.subtract(low, 1.0)) & (xyz[:, :2] <= np.add(low, 4.3)), axis=1
        )
        normal, rough = _kernel_planes(xyz[halo], 1.0, 0.37)
        inside = core[halo]
        np.testing.assert_array_equal(rough[inside], whole_rough[core])
        np.testing.assert_array_equal(normal[inside], whole_normal[core])
