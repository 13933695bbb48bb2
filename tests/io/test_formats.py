"""The one table of formats: the accepted endings, the output formats and the readers and
writers all come from it; every ending it lists is written and read back."""

import subprocess
import sys

import numpy as np
import pytest
from locations import REPO

from slopechange.errors import InputError, SlopeChangeError
from slopechange.io import (
    FORMATS,
    INPUT_FILE_ENDINGS,
    PointCloudError,
    collections,
    formats,
    las,
    output_format,
    read_point_cloud,
    text,
    tiled_output,
    write_point_cloud,
)

WRITTEN = [(kind.name, ending) for kind in FORMATS if kind.writer for ending in kind.endings]


def test_the_accepted_endings_are_those_of_the_table():
    endings = [ending for kind in FORMATS for ending in kind.endings]
    assert INPUT_FILE_ENDINGS == tuple(endings)
    assert len(set(endings)) == len(endings)
    assert all(e.startswith(".") and e == e.lower() for e in endings)
    assert {".copc.laz", ".las", ".laz", ".txt", ".csv", ".json", ".vpc"} <= set(endings)


def test_an_ending_that_ends_another_is_tried_first():
    """``.copc.laz`` ends in ``.laz``: the table lists it before, so it is found as COPC."""
    endings = [(ending, i) for i, kind in enumerate(FORMATS) for ending in kind.endings]
    for ending, index in endings:
        for other, other_index in endings:
            if other != ending and ending.endswith(other):
                assert index < other_index, (ending, other)


def test_the_readers_and_writers_of_the_table_are_the_modules_functions():
    found = {kind.name: (kind.read(), kind.write() if kind.writer else None) for kind in FORMATS}
    assert found == {
        "copc": (las.read_las, las.write_las),
        "las": (las.read_las, las.write_las),
        "laz": (las.read_las, las.write_las),
        "text": (text.read_text, text.write_text),
        "ept": (collections.read_collection, None),
        "vpc": (collections.read_collection, tiled_output.write_vpc),
    }


@pytest.mark.parametrize("name, ending", WRITTEN)
def test_every_written_ending_round_trips(tmp_path, textured_slope, name, ending):
    cloud = textured_slope(3000, seed=11)
    distance = np.random.default_rng(12).normal(0.0, 0.1, cloud.n).astype(np.float32)
    path = str(tmp_path / f"cloud{ending.upper() if name == 'las' else ending}")
    assert output_format(path) == name
    write_point_cloud(path, cloud, {"distance": distance})
    back = read_point_cloud(path)
    order, back_order = np.lexsort(cloud.xyz.T), np.lexsort(back.xyz.T)  # COPC: octree order
    np.testing.assert_allclose(back.xyz[back_order], cloud.xyz[order], rtol=0, atol=5e-4)
    np.testing.assert_allclose(back.attributes["distance"][back_order], distance[order], rtol=1e-6)
    separator = "," if ending == ".csv" else " "
    if name == "text":
        with open(path, encoding="utf-8") as lines:
            assert next(lines).split(separator)[:3] == ["x", "y", "z"]


def test_read_only_formats_and_unknown_endings_are_refused_as_outputs(tmp_path):
    writable = [kind for kind in FORMATS if kind.writer]
    for kind in FORMATS:
        for ending in kind.endings:
            if kind.writer is None:
                with pytest.raises(PointCloudError, match="unknown point cloud extension"):
                    output_format(f"out{ending}")
    with pytest.raises(PointCloudError) as error:
        output_format("out.ply")
    assert all(ending in str(error.value) for kind in writable for ending in kind.endings)
    unknown = tmp_path / "points.ply"
    unknown.write_text("1 2 3\n")
    with pytest.raises(PointCloudError, match="unknown point cloud extension"):
        read_point_cloud(str(unknown))
    assert formats.file_format(str(unknown)) is None


def test_the_io_error_is_an_input_error():
    assert issubclass(PointCloudError, InputError) and issubclass(InputError, SlopeChangeError)
    assert not issubclass(PointCloudError, OSError)


def test_the_package_and_its_table_load_without_laspy():
    """The plugin must load (and name the install command) in a QGIS without laspy."""
    script = (
        "import sys; sys.modules['laspy'] = None; sys.modules['lazrs'] = None\n"
        "from slopechange import io\n"
        "print(io.output_format('a.copc.laz'), len(io.INPUT_FILE_ENDINGS))\n"
        "try:\n"
        "    io.read_point_cloud(sys.argv[1])\n"
        "except ImportError:\n"
        "    print('laspy needed to read')\n"
    )
    completed = subprocess.run(
        [sys.executable, "-c", script, f"{REPO}/resources/sample/mountain_2021.laz"],
        capture_output=True,
        text=True,
        cwd=REPO,
        timeout=120,
    )
    assert completed.stdout.split("\n")[:2] == [
        f"copc {len(INPUT_FILE_ENDINGS)}",
        "laspy needed to read",
    ], completed.stderr
