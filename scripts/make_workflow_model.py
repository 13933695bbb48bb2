"""Build resources/models/slope_change_workflow.model3: the thesis' whole framework as a model.

Morphometry → Normal Distance → Level of Detection → Cluster Zones, with the reference and
compared clouds, the stable-area polygons, R, r, Za, Ra and F as inputs. Run it again after
changing an algorithm's parameters; the Model Designer opens the result.
Usage: python3 scripts/make_workflow_model.py  (with QGIS's Python)
"""

import os
import sys

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MODEL = os.path.join(REPO, "resources", "models", "slope_change_workflow.model3")

from qgis.core import (  # noqa: E402 (QT_QPA_PLATFORM must be set first)
    QgsProcessing,
    QgsProcessingModelAlgorithm,
    QgsProcessingModelChildAlgorithm,
    QgsProcessingModelChildParameterSource,
    QgsProcessingModelOutput,
    QgsProcessingModelParameter,
    QgsProcessingParameterEnum,
    QgsProcessingParameterNumber,
    QgsProcessingParameterPointCloudLayer,
    QgsProcessingParameterVectorLayer,
)
from qgis.PyQt.QtCore import QPointF  # noqa: E402
from qgis.testing import start_app  # noqa: E402

#: model input name -> (description, default)
LENGTHS = {
    "cube_half_side": ("Neighbourhood cube half-side R (m)", 1.0),
    "base_half_side": ("Prism base half-side r (m)", 0.5),
    "max_length": ("Prism length Za (m)", 5.0),
    "average_half_side": ("Averaging cube half-side Ra (m)", 1.0),
    "factor": ("Multiplication factor F", 10.0),
}


def _source(name):
    return [QgsProcessingModelChildParameterSource.fromModelParameter(name)]


def _child_output(child, output):
    return [QgsProcessingModelChildParameterSource.fromChildOutput(child, output)]


def _child(model, algorithm_id, child_id, x, sources, outputs):
    """Add a child algorithm with its parameter sources and model outputs."""
    child = QgsProcessingModelChildAlgorithm(algorithm_id)
    child.setChildId(child_id)
    child.setDescription(child_id.replace("_", " ").capitalize())
    child.setPosition(QPointF(x, 300))
    for parameter, source in sources.items():
        child.addParameterSources(parameter, source)
    model_outputs = {}
    for name, (output_name, description) in outputs.items():
        output = QgsProcessingModelOutput(name, description)
        output.setChildOutputName(output_name)
        output.setChildId(child_id)
        output.setDefaultValue("TEMPORARY_OUTPUT")
        model_outputs[name] = output
    child.setModelOutputs(model_outputs)
    model.addChildAlgorithm(child)


def build_model():
    """The workflow model, validated."""
    model = QgsProcessingModelAlgorithm("Slope change workflow", "", "slopechange")
    model.setHelpContent(
        {
            "ALG_DESC": (
                "The thesis' whole framework on two surveys: Morphometry of the reference, "
                "Normal Distance to the compared survey, the Level of Detection from stable "
                "areas (σ of the averaged distances), and Cluster Zones of the significant "
                "change, written as hazard-map polygons with their areas."
            )
        }
    )
    inputs = [
        QgsProcessingParameterPointCloudLayer("reference", "Reference cloud (first survey)"),
        QgsProcessingParameterPointCloudLayer("compared", "Compared cloud (later survey)"),
        QgsProcessingParameterVectorLayer(
            "stable_areas",
            "Stable areas (polygons; not needed with a user LoD)",
            [QgsProcessing.TypeVectorPolygon],
            optional=True,
        ),
    ]
    for name, (description, default) in LENGTHS.items():
        inputs.append(
            QgsProcessingParameterNumber(
                name, description, QgsProcessingParameterNumber.Double, default, minValue=1e-6
            )
        )
    inputs.append(
        QgsProcessingParameterEnum(
            "lod_method",
            "Level of detection",
            options=[
                "Standard deviation σ of the stable distances (thesis)",
                "1.96 σ (95 % confidence)",
                "95th percentile of |distance| on the stable areas",
                "User value",
            ],
            defaultValue=0,
        )
    )
    inputs.append(
        QgsProcessingParameterNumber(
            "lod_value",
            "User level of detection (m; for 'User value')",
            QgsProcessingParameterNumber.Double,
            optional=True,
            minValue=0.0,
        )
    )
    inputs.append(
        QgsProcessingParameterNumber(
            "min_zone_points",
            "Minimum points per zone",
            QgsProcessingParameterNumber.Integer,
            10,
            minValue=3,
        )
    )
    for index, parameter in enumerate(inputs):
        if isinstance(parameter, QgsProcessingParameterNumber):
            parameter.setMetadata({"widget_wrapper": {"decimals": 3}})
        component = QgsProcessingModelParameter(parameter.name())
        component.setPosition(QPointF(120 + 200 * (index % 4), 80 + 60 * (index // 4)))
        model.addModelParameter(parameter, component)
    model.setParameterOrder([parameter.name() for parameter in inputs])

    _child(
        model,
        "slopechange:morphometry",
        "morphometry",
        120,
        {"INPUT": _source("reference"), "CUBE_HALF_SIDE": _source("cube_half_side")},
        {
            "morphometry": ("OUTPUT", "Morphometry cloud"),
            "morphometry_report": ("REPORT", "Morphometry report"),
        },
    )
    _child(
        model,
        "slopechange:normaldistance",
        "normal_distance",
        340,
        {
            "REFERENCE": _child_output("morphometry", "OUTPUT"),
            "COMPARED": _source("compared"),
            "CUBE_HALF_SIDE": _source("cube_half_side"),
            "BASE_HALF_SIDE": _source("base_half_side"),
            "MAX_LENGTH": _source("max_length"),
            "AVERAGE_HALF_SIDE": _source("average_half_side"),
        },
        {
            "distances": ("OUTPUT", "Normal distances cloud"),
            "distance_report": ("REPORT", "Normal Distance report"),
        },
    )
    _child(
        model,
        "slopechange:levelofdetection",
        "level_of_detection",
        560,
        {
            "INPUT": _child_output("normal_distance", "OUTPUT"),
            "STABLE_AREAS": _source("stable_areas"),
            "METHOD": _source("lod_method"),
            "LOD_VALUE": _source("lod_value"),
        },
        {"lod_report": ("REPORT", "Level of Detection report")},
    )
    _child(
        model,
        "slopechange:clusterzones",
        "cluster_zones",
        780,
        {
            "INPUT": _child_output("normal_distance", "OUTPUT"),
            "LOD": _child_output("level_of_detection", "LOD"),
            "FACTOR": _source("factor"),
            "MIN_ZONE_POINTS": _source("min_zone_points"),
        },
        {
            "zones": ("ZONES", "Zones"),
            "zones_report": ("REPORT", "Cluster Zones report"),
        },
    )
    model.updateDestinationParameters()
    ok, errors = model.validate()
    if not ok:
        raise RuntimeError("; ".join(errors))
    return model


if __name__ == "__main__":
    app = start_app()
    sys.path.insert(0, os.path.join(REPO, "build"))
    import slope_change

    plugin = slope_change.classFactory(None)
    plugin.initProcessing()
    model = build_model()
    if not model.toFile(MODEL):
        sys.exit(f"could not write {MODEL}")
    print(MODEL)
