"""Normal Distance in the real QGIS: known offsets, a model after Morphometry, bad input."""

import os
from pathlib import Path

import numpy as np
import pytest
from clouds import plane_normal, plane_points, read_las, write_las
from models import build_model

ALGORITHM = "slopechange:normaldistance"
OFFSET = 0.30  # m along the normal


@pytest.fixture(scope="module")
def shifted_pair(tmp_path_factory):
    """A plane dipping 30° towards 120° and the same plane resampled 0.30 m along its normal."""
    folder = tmp_path_factory.mktemp("normal_distance")
    reference = write_las(folder / "ref.las", plane_points(30, 120, n=8000, noise=0.01, seed=2))
    compared = write_las(
        folder / "cmp.las", plane_points(30, 120, n=8000, noise=0.01, seed=3, offset=OFFSET)
    )
    return reference, compared, folder


def _run(parameters):
    import processing

    return processing.run(ALGORITHM, parameters)


def test_known_offset_along_the_normal(qgis_app, shifted_pair, tmp_path):
    from qgis.core import QgsPointCloudLayer

    from slopechange.report import format_number

    reference, compared, _ = shifted_pair
    output = str(tmp_path / "nd.copc.laz")
    report = str(tmp_path / "nd.html")
    result = _run(
        {"REFERENCE": reference, "COMPARED": compared, "OUTPUT": output, "REPORT": report}
    )
    assert result["MEDIAN_DISTANCE"] == pytest.approx(OFFSET, abs=0.005)

    layer = QgsPointCloudLayer(output, "nd", "copc")
    assert layer.isValid() and layer.crs().authid() == "EPSG:32633"
    names = {attribute.name() for attribute in layer.attributes().attributes()}
    assert {"distance", "avg_distance", "distance_x", "lod95", "significant", "slope"} <= names
    assert {"lod95_m3c2", "significant_m3c2"} <= names

    data = read_las(output)
    normal = plane_normal(30, 120)
    inner = np.isfinite(data["distance"])
    assert inner.mean() > 0.95
    for axis, component in zip("xyz", normal):
        assert np.nanmedian(data[f"distance_{axis}"]) == pytest.approx(
            OFFSET * component, abs=0.005
        )
    assert np.nanmedian(data["avg_distance"]) == pytest.approx(OFFSET, abs=0.005)
    assert np.mean(data["significant"][inner]) > 0.95
    html = Path(report).read_text(encoding="utf-8")
    assert "avg_distance" in html and "<svg" in html
    # the share of significant points of each criterion, as counted in the output
    for name, lod in (("significant", "lod95"), ("significant_m3c2", "lod95_m3c2")):
        valid = np.isfinite(data["distance"]) & np.isfinite(data[lod])
        count = int(np.count_nonzero(data[name][valid]))
        row = f'<td class="text">{name}</td><td class="text">|distance| &gt; {lod}'
        assert row in html
        share = format_number(100.0 * count / valid.sum())
        assert (
            f"<td>{format_number(count)}</td><td>{format_number(int(valid.sum()))}</td><td>{share}</td>"
            in html
        )
    assert "frequencies on a logarithmic axis" in html and "LoD95 (median)" in html


def test_sign_reverses_when_the_epochs_are_swapped(qgis_app, shifted_pair, tmp_path):
    reference, compared, _ = shifted_pair
    result = _run(
        {"REFERENCE": compared, "COMPARED": reference, "OUTPUT": str(tmp_path / "swap.las")}
    )
    assert result["MEDIAN_DISTANCE"] == pytest.approx(-OFFSET, abs=0.005)


def test_vertical_mode_measures_height_change(qgis_app, tmp_path):
    reference = write_las(tmp_path / "flat.las", plane_points(0, 0, n=4000, seed=4))
    raised = plane_points(0, 0, n=4000, seed=5) + [0, 0, 0.25]
    compared = write_las(tmp_path / "raised.las", raised)
    result = _run(
        {
            "REFERENCE": reference,
            "COMPARED": compared,
            "NORMAL_MODE": 1,
            "OUTPUT": str(tmp_path / "v.las"),
        }
    )
    assert result["MEDIAN_DISTANCE"] == pytest.approx(0.25, abs=0.002)


def test_a_long_thin_prism_on_a_dense_cloud_is_not_refused(qgis_app, tmp_path, monkeypatch):
    """r = 0.5 m, Za = 10 m on a dense cloud (60,000 points on 8 m × 8 m, ~940 points/m²)
    with the work limit lowered to 1e9 so that the cloud can stay small: the old guard (a
    cube of half-side Za/2 = 5 m holds the whole cloud: 3.6e9 pairs) refuses it, the prism's
    own work (about 5,500 visits per point, 3.3e8) is accepted."""
    from slopechange.engine import grid

    monkeypatch.setattr(grid, "MAX_CUBE_PAIRS", 1e9)
    flat = plane_points(0, 0, n=60_000, size=8.0, noise=0.005, seed=6)
    with pytest.raises(ValueError, match="neighbours"):
        grid.check_cube_size(flat, 5.0, "prism size max(r, Za/2)")
    reference = write_las(tmp_path / "dense.las", flat)
    raised = plane_points(0, 0, n=60_000, size=8.0, noise=0.005, seed=7) + [0, 0, 0.1]
    compared = write_las(tmp_path / "dense_raised.las", raised)
    result = _run(
        {
            "REFERENCE": reference,
            "COMPARED": compared,
            "NORMAL_MODE": 1,
            "BASE_HALF_SIDE": 0.5,
            "MAX_LENGTH": 10.0,
            "AVERAGE_HALF_SIDE": 0.0,
            "OUTPUT": str(tmp_path / "dense_nd.las"),
        }
    )
    assert result["MEDIAN_DISTANCE"] == pytest.approx(0.1, abs=0.002)
    # a prism 10 times wider is still refused under the same limit
    with pytest.raises(Exception, match="smaller prism base half-side r or length Za"):
        _run(
            {
                "REFERENCE": reference,
                "COMPARED": compared,
                "NORMAL_MODE": 1,
                "BASE_HALF_SIDE": 5.0,
                "MAX_LENGTH": 10.0,
                "OUTPUT": str(tmp_path / "wide.las"),
            }
        )


def test_qgis_process_json(qgis_process, shifted_pair, tmp_path):
    reference, compared, _ = shifted_pair
    output = str(tmp_path / "nd.laz")
    code, result, stderr = qgis_process(
        ALGORITHM, REFERENCE=reference, COMPARED=compared, OUTPUT=output, AVERAGE_HALF_SIDE=0
    )
    assert code == 0, stderr
    assert result["results"]["MEDIAN_DISTANCE"] == pytest.approx(OFFSET, abs=0.005)
    data = read_las(output)
    assert np.allclose(data["avg_distance"], data["distance"], equal_nan=True)


def test_model_morphometry_then_normal_distance(qgis_app, shifted_pair, tmp_path):
    from qgis.core import QgsProcessingContext, QgsProcessingFeedback

    reference, compared, _ = shifted_pair
    model = build_model(
        ["reference", "compared"],
        [
            ("morphometry", "slopechange:morphometry", {"INPUT": ("input", "reference")}, None),
            (
                "distance",
                ALGORITHM,
                {
                    "REFERENCE": ("child", "morphometry", "OUTPUT"),
                    "COMPARED": ("input", "compared"),
                },
                "distances",
            ),
        ],
    )

    destination = str(tmp_path / "model.copc.laz")
    results, ok = model.run(
        {"reference": reference, "compared": compared, "distance:distances": destination},
        QgsProcessingContext(),
        QgsProcessingFeedback(),
    )
    assert ok
    assert np.nanmedian(read_las(destination)["distance"]) == pytest.approx(OFFSET, abs=0.005)


class _CancelMidway:
    """A feedback that cancels once the run has passed 30 %."""

    def __new__(cls):
        from qgis.core import QgsProcessingFeedback

        feedback = QgsProcessingFeedback()
        feedback.progressChanged.connect(
            lambda progress: feedback.cancel() if progress > 30 else None
        )
        return feedback


def test_cancel_in_the_middle_leaves_no_output(qgis_app, shifted_pair, tmp_path):
    import processing
    from qgis.core import QgsProcessingException

    reference, compared, _ = shifted_pair
    with pytest.raises(QgsProcessingException, match="[Cc]ancel"):
        processing.run(
            ALGORITHM,
            {"REFERENCE": reference, "COMPARED": compared, "OUTPUT": str(tmp_path / "c.las")},
            feedback=_CancelMidway(),
        )
    assert os.listdir(tmp_path) == []


@pytest.fixture(scope="module")
def bad_pairs(shifted_pair):
    reference, compared, folder = shifted_pair
    far = write_las(folder / "far.las", plane_points(30, 120, n=500) + [5000, 0, 0])
    other_crs = write_las(folder / "other.las", plane_points(30, 120, n=500), epsg=32632)
    empty = write_las(folder / "empty.las", np.zeros((0, 3)))
    return {
        "no overlap": ({"REFERENCE": reference, "COMPARED": far}, "do not overlap"),
        "different CRS": ({"REFERENCE": reference, "COMPARED": other_crs}, "reproject"),
        "r zero": (
            {"REFERENCE": reference, "COMPARED": compared, "BASE_HALF_SIDE": 0},
            "greater than 0",
        ),
        "Za negative": (
            {"REFERENCE": reference, "COMPARED": compared, "MAX_LENGTH": -1},
            "greater than 0",
        ),
        "empty compared": ({"REFERENCE": reference, "COMPARED": empty}, "no point"),
    }


@pytest.mark.parametrize(
    "case", ["no overlap", "different CRS", "r zero", "Za negative", "empty compared"]
)
def test_bad_input(qgis_app, bad_pairs, case, tmp_path):
    from qgis.core import QgsProcessingException

    parameters, words = bad_pairs[case]
    with pytest.raises(QgsProcessingException) as error:
        _run({**parameters, "OUTPUT": str(tmp_path / "out.copc.laz")})
    assert words in str(error.value).lower()
    assert os.listdir(tmp_path) == []


def test_bad_input_through_qgis_process(qgis_process, bad_pairs, tmp_path):
    parameters, words = bad_pairs["no overlap"]
    code, _, stderr = qgis_process(ALGORITHM, **parameters, OUTPUT=str(tmp_path / "o.las"))
    assert code == 1 and words in stderr.lower() and "Traceback" not in stderr
    assert os.listdir(tmp_path) == []
