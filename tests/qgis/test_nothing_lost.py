"""Nothing of the user's is lost (issue 24, items 1-3): a virtual point cloud's tile folder
never replaces a folder or file that Slope Change did not write, the commit of a VPC and its
tiles is all or nothing, no output is written over any input (INITIAL_TRANSFORM too), and,
for every algorithm and the workflow model, every file and folder of the output folder that
the run did not write is byte-identical before and after."""

import hashlib
import json
import os
import sys

import numpy as np
import pytest
from clouds import plane_points, write_las
from locations import REPO
from test_faults import (
    DISTANCES,
    EPOCH_2021,
    EPOCH_2022,
    SERIES,
    STABLE,
    WORKFLOW,
    _refusal,
    _run,
)
from test_faults import distances as _distances

distances = _distances  # test_faults' Normal Distance output: a fixture here too

sys.path.insert(0, os.path.join(REPO, "bench"))
from synthetic import rough_slope  # noqa: E402


def _tree(folder):
    """Every file, folder and link below ``folder``: a file by its SHA-256, a folder as
    'folder', a link by its target."""
    found = {}
    for root, folders, names in os.walk(folder):
        for name in folders + names:
            path = os.path.join(root, name)
            if os.path.islink(path):
                found[path] = "link to " + os.readlink(path)
            elif os.path.isdir(path):
                found[path] = "folder"
            else:
                with open(path, "rb") as handle:
                    found[path] = hashlib.sha256(handle.read()).hexdigest()
    return found


def _users_things(folder):
    """A user's files and folders in the output folder: notes, an empty folder, a folder of
    their own with a file, a link. Returns the tree as it is."""
    folder.mkdir(exist_ok=True)
    (folder / "notes.txt").write_text("field notes, 2022\n")
    (folder / "empty").mkdir()
    (folder / "photos").mkdir()
    (folder / "photos" / "scar.jpg").write_bytes(b"\xff\xd8 not really a photo")
    os.symlink("notes.txt", folder / "link.txt")
    return _tree(folder)


def _small_cloud(folder):
    return write_las(folder / "small.las", plane_points(20, 120, n=3000, noise=0.01))


# ---------------------------------------------------------------- item 1: a user's folder


def _vpc_in_qgis_process(qgis_process, source, out):
    """Morphometry of ``source`` tile by tile into ``out``/m.vpc; (exit code, stderr)."""
    code, _, stderr = qgis_process(
        "slopechange:morphometry",
        INPUT=source,
        CUBE_HALF_SIDE=1,
        OUTPUT=str(out / "m.vpc"),
        MEMORY_LIMIT=0.002,
    )
    return code, stderr


def test_a_vpc_output_never_replaces_a_users_folder_of_its_name(qgis_process, tmp_path):
    source = _small_cloud(tmp_path)
    out = tmp_path / "out"
    out.mkdir()
    (out / "m").mkdir()
    (out / "m" / "notes.txt").write_text("my notes\n")
    before = _tree(out)
    code, stderr = _vpc_in_qgis_process(qgis_process, source, out)
    assert code != 0
    assert "holds files that are not the tiles of" in stderr and str(out / "m") in stderr, stderr
    assert "Traceback" not in stderr
    assert _tree(out) == before


def test_a_vpc_output_replaces_its_own_earlier_tiles(qgis_app, tmp_path):
    """Writing m.vpc again replaces the tiles of the earlier m.vpc (the plugin wrote them),
    and a rerun after the user added a file to that folder is refused."""
    from qgis.core import QgsPointCloudLayer

    source = _small_cloud(tmp_path)
    output = str(tmp_path / "m.vpc")
    parameters = {"INPUT": source, "CUBE_HALF_SIDE": 1, "OUTPUT": output, "MEMORY_LIMIT": 0.002}
    _run("morphometry", parameters)
    assert len(os.listdir(tmp_path / "m")) > 1
    _run("morphometry", {**parameters, "CUBE_HALF_SIDE": 2})
    with open(output, encoding="utf-8") as vpc:
        hrefs = [item["assets"]["data"]["href"] for item in json.load(vpc)["features"]]
    assert sorted(f"./m/{name}" for name in os.listdir(tmp_path / "m")) == sorted(hrefs)
    layer = QgsPointCloudLayer(output, "m", "vpc")
    assert layer.isValid() and layer.pointCount() == 3000
    (tmp_path / "m" / "readme.txt").write_text("mine\n")
    before = _tree(tmp_path)
    message = _refusal("morphometry", parameters)
    assert "holds files that are not the tiles of" in message
    assert _tree(tmp_path) == before


# ---------------------------------------------------------------- item 2: a file in the way


def test_a_file_with_the_tile_folders_name_is_refused_and_no_vpc_is_left(qgis_process, tmp_path):
    source = _small_cloud(tmp_path)
    out = tmp_path / "out"
    out.mkdir()
    (out / "m").write_text("a file of the user's, without extension\n")
    before = _tree(out)
    for _ in range(3):  # the old failure depended on the folder listing's order
        code, stderr = _vpc_in_qgis_process(qgis_process, source, out)
        assert code != 0
        assert "is in the way of the output" in stderr and ".sc" not in stderr, stderr
        assert _tree(out) == before


def test_the_commit_of_a_vpc_is_all_or_nothing_when_its_folder_appears_during_the_run(tmp_path):
    """A file of the tile folder's name created while the tiles were written: the commit
    refuses before renaming anything, and leaves no .vpc and no temporary."""
    from slopechange.engine.progress import Progress
    from slopechange.io import OutputTransaction, PointCloudError, read_point_cloud
    from slopechange.io.tiled_output import write_vpc

    cloud = read_point_cloud(_small_cloud(tmp_path))
    out = tmp_path / "out"
    out.mkdir()
    (out / "other.txt").write_text("kept\n")
    with pytest.raises(PointCloudError, match="is in the way of the output"):
        with OutputTransaction() as transaction:
            write_vpc(str(out / "m.vpc"), "vpc", cloud, {}, {}, None, Progress())
            (out / "m").write_text("appeared during the run\n")
            transaction.commit()
    assert sorted(os.listdir(out)) == ["m", "other.txt"]
    assert (out / "m").read_text() == "appeared during the run\n"


# ---------------------------------------------------------------- item 3: an input overwritten


def test_the_transform_output_may_not_write_over_the_initial_transform(qgis_app, tmp_path):
    initial = tmp_path / "initial.txt"
    np.savetxt(initial, np.eye(4))
    before = initial.read_bytes()
    message = _refusal(
        "registration",
        {
            "REFERENCE": EPOCH_2021,
            "COMPARED": EPOCH_2022,
            "STABLE_AREAS": STABLE,
            "INITIAL_TRANSFORM": str(initial),
            "OUTPUT": str(tmp_path / "moved.copc.laz"),
            "TRANSFORM": str(initial),
        },
    )
    assert "would write over the input" in message and str(initial) in message
    assert initial.read_bytes() == before
    assert sorted(os.listdir(tmp_path)) == ["initial.txt"]


def test_the_workflow_model_may_not_write_its_zones_over_the_stable_areas(qgis_app, tmp_path):
    stable = tmp_path / "stable.geojson"
    stable.write_bytes(open(STABLE, "rb").read())
    before = _tree(tmp_path)
    message = _refusal(
        "workflow",
        {
            **WORKFLOW,
            "stable_areas": str(stable),
            "morphometry_cloud": str(tmp_path / "morph.copc.laz"),
            "normal_distances_cloud": str(tmp_path / "nd.copc.laz"),
            "zones": str(stable),
        },
    )
    assert "would write over the input" in message and str(stable) in message
    assert _tree(tmp_path) == before


def test_a_vpc_output_whose_tile_folder_holds_the_input_is_refused(qgis_app, tmp_path):
    """The input is a tile of an earlier m.vpc: writing m.vpc again would replace it."""
    source = _small_cloud(tmp_path)
    output = str(tmp_path / "m.vpc")
    parameters = {"INPUT": source, "CUBE_HALF_SIDE": 1, "OUTPUT": output, "MEMORY_LIMIT": 0.002}
    _run("morphometry", parameters)
    tile = os.path.join(tmp_path, "m", sorted(os.listdir(tmp_path / "m"))[0])
    before = _tree(tmp_path)
    message = _refusal("morphometry", {**parameters, "INPUT": tile})
    assert "would write over the input" in message and tile in message
    assert _tree(tmp_path) == before


# ---------------------------------------------------------------- the general test

#: algorithm, its parameters without outputs, and its outputs {parameter: file name}
EVERY_ALGORITHM = {
    "morphometry": (
        "morphometry",
        {"INPUT": EPOCH_2021, "CUBE_HALF_SIDE": 3},
        {"OUTPUT": "m.copc.laz", "REPORT": "m.html"},
    ),
    "morphometry in tiles (vpc)": (
        "morphometry",
        {"INPUT": EPOCH_2021, "CUBE_HALF_SIDE": 3, "MEMORY_LIMIT": 0.01},
        {"OUTPUT": "m.vpc", "REPORT": "m.html"},
    ),
    "normal distance": (
        "normaldistance",
        {**DISTANCES, "REFERENCE": EPOCH_2021, "COMPARED": EPOCH_2022},
        {"OUTPUT": "nd.las", "REPORT": "nd.html"},
    ),
    "level of detection": (
        "levelofdetection",
        {"INPUT": "distances", "STABLE_AREAS": STABLE},
        {"OUTPUT": "lod.las", "REPORT": "lod.html"},
    ),
    "cluster zones": (
        "clusterzones",
        {"INPUT": "distances", "LOD": 0.3, "FACTOR": 2, "MIN_ZONE_POINTS": 50},
        {"OUTPUT": "cz.las", "ZONES": "z.gpkg", "REPORT": "cz.html"},
    ),
    "change series": (
        "changeseries",
        SERIES,
        {"ZONES": "z.gpkg", "EVOLUTION": "e.csv", "REPORT": "s.html", "OUTPUT_FOLDER": "clouds"},
    ),
    "co-registration": (
        "registration",
        {"REFERENCE": "rough 0", "COMPARED": "rough 1", "STABLE_AREAS": "rough stable"},
        {"OUTPUT": "r.copc.laz", "TRANSFORM": "T.txt", "REPORT": "r.html"},
    ),
    "clean cloud": (
        "cleancloud",
        {"INPUT": EPOCH_2021, "SOR_NEIGHBOURS": 8},
        {"OUTPUT": "c.copc.laz", "REMOVED": "removed.las", "REPORT": "c.html"},
    ),
}


@pytest.fixture(scope="module")
def rough(tmp_path_factory):
    """Two samplings of bench/synthetic.py's rough slope, the second 5 cm off, and a stable
    polygon over all of it: what Co-registration fits."""
    folder = tmp_path_factory.mktemp("rough")
    files = {
        f"rough {seed}": write_las(folder / f"{seed}.las", rough_slope(20_000, seed) + 0.05 * seed)
        for seed in (0, 1)
    }
    x0, y0, x1, y1 = 500000.0, 5000000.0, 500018.0, 5000018.0
    ring = [[x0, y0], [x1, y0], [x1, y1], [x0, y1], [x0, y0]]
    polygon = {
        "type": "Feature",
        "properties": {},
        "geometry": {"type": "Polygon", "coordinates": [ring]},
    }
    crs = {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::32633"}}
    stable = folder / "stable.geojson"
    stable.write_text(json.dumps({"type": "FeatureCollection", "crs": crs, "features": [polygon]}))
    return {**files, "rough stable": str(stable)}


@pytest.mark.parametrize("case", sorted(EVERY_ALGORITHM))
def test_every_algorithm_leaves_what_it_did_not_write_as_it_was(
    qgis_app, distances, rough, tmp_path, case
):
    algorithm, parameters, outputs = EVERY_ALGORITHM[case]
    out = tmp_path / "out"
    before = _users_things(out)
    inputs = {"distances": distances, **rough}
    parameters = {
        key: inputs.get(value, value) if isinstance(value, str) else value
        for key, value in parameters.items()
    }
    _run(algorithm, {**parameters, **{key: str(out / name) for key, name in outputs.items()}})
    after = _tree(out)
    assert {path: after.get(path) for path in before} == before
    written = {os.path.relpath(path, out).split(os.sep)[0] for path in set(after) - set(before)}
    tiles = {"m"} if outputs.get("OUTPUT") == "m.vpc" else set()
    assert written == set(outputs.values()) | tiles


def test_the_workflow_model_leaves_what_it_did_not_write_as_it_was(qgis_app, tmp_path):
    out = tmp_path / "out"
    before = _users_things(out)
    _run(
        "workflow",
        {
            **WORKFLOW,
            "morphometry_cloud": str(out / "morph.copc.laz"),
            "normal_distances_cloud": str(out / "nd.copc.laz"),
            "zones": str(out / "zones.gpkg"),
        },
    )
    after = _tree(out)
    assert {path: after.get(path) for path in before} == before
    assert {"morph.copc.laz", "nd.copc.laz", "zones.gpkg"} <= {
        os.path.basename(path) for path in set(after) - set(before)
    }


def test_an_earlier_vpc_written_by_pdal_wrench_is_replaced_with_its_tiles(qgis_app, tmp_path):
    """A VPC whose tile folder holds only the tiles it lists (as pdal_wrench writes it) is
    the user's output to replace, like any output file."""
    source = _small_cloud(tmp_path)
    (tmp_path / "m").mkdir()
    tile = write_las(tmp_path / "m" / "part.las", plane_points(20, 120, n=100, noise=0.01))
    item = {"type": "Feature", "assets": {"data": {"href": "./m/part.las"}}, "properties": {}}
    (tmp_path / "m.vpc").write_text(json.dumps({"type": "FeatureCollection", "features": [item]}))
    _run(
        "morphometry",
        {
            "INPUT": source,
            "CUBE_HALF_SIDE": 1,
            "OUTPUT": str(tmp_path / "m.vpc"),
            "MEMORY_LIMIT": 0.002,
        },
    )
    assert not os.path.exists(tile) and os.listdir(tmp_path / "m")


# ---------------------------------------------------------------- item 7: the model


def _far_survey(folder):
    """The 2022 sample moved 1 km east: it overlaps nothing."""
    from slopechange.io import read_point_cloud, write_point_cloud

    cloud = read_point_cloud(EPOCH_2022)
    cloud.xyz = cloud.xyz + (1000.0, 0.0, 0.0)
    path = str(folder / "far.copc.laz")
    write_point_cloud(path, cloud, {})
    return path


def test_a_model_whose_registration_fails_leaves_no_step_output(qgis_app, tmp_path):
    """Co-registration fails after Morphometry wrote morph.copc.laz: the model's outputs are
    committed together, so the new morph.copc.laz goes and the earlier one is back."""
    far = _far_survey(tmp_path)
    out = tmp_path / "out"
    before = _users_things(out)
    (out / "morph.copc.laz").write_bytes(b"the previous run's cloud")
    before = _tree(out)
    message = _refusal(
        "workflow",
        {
            **WORKFLOW,
            "compared": far,
            "register": True,
            "morphometry_cloud": str(out / "morph.copc.laz"),
            "normal_distances_cloud": str(out / "nd.copc.laz"),
            "zones": str(out / "zones.gpkg"),
        },
    )
    assert "Unexpected" not in message
    assert _tree(out) == before


def test_a_zones_name_that_gdal_cannot_write_names_the_cause_and_leaves_nothing(qgis_app, tmp_path):
    out = tmp_path / "out"
    before = _users_things(out)
    zones = str(out / "$(touch x).gpkg")
    message = _refusal(
        "workflow",
        {
            **WORKFLOW,
            "morphometry_cloud": str(out / "morph.copc.laz"),
            "normal_distances_cloud": str(out / "nd.copc.laz"),
            "zones": zones,
        },
    )
    assert "disk may be full" not in message, message
    assert "$(touch x)" in message and "special characters" in message  # GDAL's reason
    assert _tree(out) == before
