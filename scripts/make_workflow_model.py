"""Build resources/models/slope_change_workflow.model3: the thesis' whole framework as a model.

Morphometry → (optional Co-registration) → Normal Distance → Level of Detection → Cluster
Zones, with the reference and compared clouds, the stable-area polygons, R, r, Za, Ra and F
as inputs, and the memory limit (advanced) that every step tiles its surveys by. The help
is resources/help/workflow.html. Run it again after changing an
algorithm's parameters; the Model Designer opens the result.

The registration step is optional through a "Conditional branch" (native:condition), the
only branching a QGIS 3.40 model has: its branch ``register`` is true when the model input
``register`` is; Co-registration depends on that branch, so it is skipped when the box is
off. Normal Distance takes its compared survey and its REGISTRATION_ERROR from expressions
(:data:`COMPARED_SURVEY`, :data:`REGISTRATION_ERROR`): a step whose parameters come from a
skipped step's outputs is skipped too, but one that only reads them in an expression runs
after it, with NULL for its outputs when it was skipped. So one chain of steps serves both
cases, and with the box off the model runs exactly the steps it ran without the option.
(Expressions see a step's text and number outputs, not its point clouds: Co-registration
gives its output's file also as the text REGISTERED_PATH.)
Usage: python3 scripts/make_workflow_model.py  (with QGIS's Python)
"""

import os
import sys

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MODEL = os.path.join(REPO, "resources", "models", "slope_change_workflow.model3")
sys.path.insert(0, REPO)

from qgis.core import (  # noqa: E402 (QT_QPA_PLATFORM must be set first)
    QgsProcessing,
    QgsProcessingModelAlgorithm,
    QgsProcessingModelChildAlgorithm,
    QgsProcessingModelChildDependency,
    QgsProcessingModelChildParameterSource,
    QgsProcessingModelOutput,
    QgsProcessingModelParameter,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterDefinition,
    QgsProcessingParameterEnum,
    QgsProcessingParameterNumber,
    QgsProcessingParameterPointCloudLayer,
    QgsProcessingParameterVectorLayer,
)
from qgis.PyQt.QtCore import QPointF  # noqa: E402
from qgis.testing import start_app  # noqa: E402

from slopechange.workflow.settings import DistanceSettings, ZoneSettings  # noqa: E402

HELP = os.path.join(REPO, "resources", "help", "workflow.html")
#: Normal Distance's compared survey: the registered one, or the model's input when the
#: registration was skipped; its REGISTRATION_ERROR: the registration's, or 0
COMPARED_SURVEY = "coalesce(@Registration_REGISTERED_PATH, parameter('compared'))"
REGISTRATION_ERROR = "coalesce(@Registration_REGISTRATION_ERROR, 0)"

#: model input name -> (description, default)
#: (the defaults are the settings', written once in slopechange/workflow/settings.py)
DISTANCE, ZONES = DistanceSettings(), ZoneSettings()
LENGTHS = {
    "cube_half_side": ("Neighbourhood cube half-side R (m)", DISTANCE.normal.cube_half_side),
    "base_half_side": ("Prism base half-side r (m)", DISTANCE.base_half_side),
    "max_length": ("Prism length Za (m)", DISTANCE.prism_full_length),
    "average_half_side": ("Averaging cube half-side Ra (m)", DISTANCE.average_half_side),
    "factor": ("Multiplication factor F", ZONES.factor),
}


def _source(name):
    return [QgsProcessingModelChildParameterSource.fromModelParameter(name)]


def _child_output(child, output):
    return [QgsProcessingModelChildParameterSource.fromChildOutput(child, output)]


def _expression(text):
    return [QgsProcessingModelChildParameterSource.fromExpression(text)]


def _child(model, algorithm_id, child_id, position, sources, outputs, **options):
    """Add a child algorithm with its parameter sources and model outputs; ``options``:
    ``configuration`` (e.g. a conditional branch's conditions), ``branch`` (the
    (child id, branch) it depends on)."""
    child = QgsProcessingModelChildAlgorithm(algorithm_id)
    child.setChildId(child_id)
    child.setDescription(child_id.replace("_", " ").capitalize())
    child.setPosition(QPointF(*position))
    if "configuration" in options:
        child.setConfiguration(options["configuration"])
    if "branch" in options:
        child.setDependencies([QgsProcessingModelChildDependency(*options["branch"])])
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
    with open(HELP, encoding="utf-8") as page:
        model.setHelpContent({"ALG_DESC": " ".join(page.read().split())})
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
            ZONES.min_zone_points,
            minValue=3,
        )
    )
    inputs.append(
        QgsProcessingParameterBoolean(
            "register", "Co-register the compared survey on the stable areas first", False
        )
    )
    inputs.append(
        QgsProcessingParameterNumber(
            "registration_max_distance",
            "Co-registration: largest correspondence distance (m)",
            QgsProcessingParameterNumber.Double,
            1.0,
            minValue=1e-6,
        )
    )
    memory = QgsProcessingParameterNumber(
        "memory_limit",
        "Memory limit (GB; larger surveys are processed tile by tile)",
        QgsProcessingParameterNumber.Double,
        2.0,
        minValue=0.001,
        maxValue=4096.0,
    )
    memory.setFlags(memory.flags() | QgsProcessingParameterDefinition.FlagAdvanced)
    inputs.append(memory)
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
        (120, 300),
        {
            "INPUT": _source("reference"),
            "CUBE_HALF_SIDE": _source("cube_half_side"),
            "MEMORY_LIMIT": _source("memory_limit"),
        },
        {
            "morphometry": ("OUTPUT", "Morphometry cloud"),
            "morphometry_report": ("REPORT", "Morphometry report"),
        },
    )
    _child(
        model,
        "native:condition",
        "register_first",
        (120, 440),
        {},
        {},
        configuration={"conditions": [{"name": "register", "expression": "@register"}]},
    )
    _child(
        model,
        "slopechange:registration",
        "registration",
        (340, 440),
        {
            "REFERENCE": _child_output("morphometry", "OUTPUT"),
            "COMPARED": _source("compared"),
            "STABLE_AREAS": _source("stable_areas"),
            "CUBE_HALF_SIDE": _source("cube_half_side"),
            "MAX_DISTANCE": _source("registration_max_distance"),
            "MEMORY_LIMIT": _source("memory_limit"),
        },
        {
            "registration_transform": ("TRANSFORM", "Co-registration transformation"),
            "registration_report": ("REPORT", "Co-registration report"),
        },
        branch=("register_first", "register"),
    )
    _child(
        model,
        "slopechange:normaldistance",
        "normal_distance",
        (560, 300),
        {
            "REFERENCE": _child_output("morphometry", "OUTPUT"),
            "COMPARED": _expression(COMPARED_SURVEY),
            "CUBE_HALF_SIDE": _source("cube_half_side"),
            "BASE_HALF_SIDE": _source("base_half_side"),
            "MAX_LENGTH": _source("max_length"),
            "AVERAGE_HALF_SIDE": _source("average_half_side"),
            "REGISTRATION_ERROR": _expression(REGISTRATION_ERROR),
            "MEMORY_LIMIT": _source("memory_limit"),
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
        (780, 300),
        {
            "INPUT": _child_output("normal_distance", "OUTPUT"),
            "STABLE_AREAS": _source("stable_areas"),
            "METHOD": _source("lod_method"),
            "LOD_VALUE": _source("lod_value"),
            "MEMORY_LIMIT": _source("memory_limit"),
        },
        {"lod_report": ("REPORT", "Level of Detection report")},
    )
    _child(
        model,
        "slopechange:clusterzones",
        "cluster_zones",
        (1000, 300),
        {
            "INPUT": _child_output("normal_distance", "OUTPUT"),
            "LOD": _child_output("level_of_detection", "LOD"),
            "FACTOR": _source("factor"),
            "MIN_ZONE_POINTS": _source("min_zone_points"),
            "MEMORY_LIMIT": _source("memory_limit"),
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
    sys.path.append("/usr/share/qgis/python/plugins")
    from processing.core.Processing import Processing

    Processing.initialize()  # the native algorithms (the conditional branch)
    import slope_change

    plugin = slope_change.classFactory(None)
    plugin.initProcessing()
    model = build_model()
    if not model.toFile(MODEL):
        sys.exit(f"could not write {MODEL}")
    print(MODEL)
