"""The checks before any work: point cloud files this QGIS cannot open as layers, numbers
in range, CRSs that parse, missing packages, and destinations that can be written (no
input written over, no folder, one file per output)."""

import math
import os

from qgis.core import (
    QgsProcessingException,
    QgsProcessingParameterCrs,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterNumber,
    QgsProcessingParameters,
    QgsProcessingUtils,
)

from .compat import INTEGER
from .dependencies import install_hint, missing_packages
from .help import _tr


class InputChecks:
    """The checks of :class:`.base.SlopeChangeAlgorithm`."""

    def checkParameterValues(self, parameters, context):
        """Accept point cloud files that this QGIS cannot open as layers; refuse missing
        packages (the install command is printed once here), a number that is not finite or
        out of its range and a CRS that does not parse; check the rest as QGIS does."""
        missing = missing_packages()
        if missing:
            return False, install_hint(missing)
        problem = numbers_problem(self, parameters)
        if problem:
            return False, problem
        for definition in self.parameterDefinitions():
            name = definition.name()
            value = parameters.get(name)
            if name in self._point_cloud_inputs and isinstance(value, str) and value:
                if os.path.isfile(value):
                    continue
                problem = self.point_cloud_problem(value, context)
                if problem:
                    return False, problem
            if name in self._point_cloud_lists and value not in (None, "", []):
                entries = value if isinstance(value, (list, tuple)) else [value]
                problems = [self.point_cloud_problem(entry, context) for entry in entries]
                if any(problems):
                    return False, next(filter(None, problems))
                continue  # every entry is a file or a layer (a LAS file is no layer here)
            if isinstance(definition, QgsProcessingParameterCrs) and isinstance(value, str):
                if value.strip() and not self.parameterAsCrs(parameters, name, context).isValid():
                    return False, self.tr(
                        "{}: '{}' is not a coordinate reference system QGIS knows. Give it as "
                        "EPSG:code (e.g. EPSG:32633) or as WKT."
                    ).format(definition.description(), value)
            if not definition.checkValueIsAcceptable(value, context):
                return False, rejection(definition, value)
        return True, ""

    def point_cloud_problem(self, value, context):
        """Why the point cloud entry ``value`` (a path, a layer name or id, a layer) can be
        neither read as a file nor found as a layer; '' when it can."""
        if not isinstance(value, str) or os.path.isfile(value):
            return ""
        if os.path.isdir(value) and not value.lower().endswith(".json"):
            return self.tr(
                "{} is a folder; give a point cloud file (for an EPT, its ept.json)."
            ).format(value)
        if _looks_like_path(value) and not _is_layer(value, context):
            return self.tr(
                "The point cloud file {} does not exist. Check the path and the name."
            ).format(value)
        if not _looks_like_path(value) and not _is_layer(value, context):
            return self.tr(
                "{} is neither a point cloud file nor a layer of the project. Check the name."
            ).format(value)
        return ""

    def require_dependencies(self):
        """Stop with an install command when laspy, lazrs, numba or scipy is missing."""
        missing = missing_packages()
        if missing:
            raise QgsProcessingException(install_hint(missing))

    def check_outputs(self, parameters, context, inputs, outputs=()):
        """Refuse, before any work, an output that would write over an input, a report that
        is not HTML, and an output that is a folder or whose folder is missing or read-only.
        ``inputs`` are file paths; ``outputs`` are parameter names of file outputs (REPORT is
        always checked)."""
        names = [name for name in (*outputs, "REPORT") if name in parameters]
        problem = destinations_problem(self, parameters, context, names, inputs)
        if problem:
            raise QgsProcessingException(problem)


def destinations_problem(algorithm, parameters, context, names, inputs=()):
    """Why the destinations ``names`` of ``algorithm`` cannot be written, in words ('' when
    they can): a report that is not HTML, a folder, a missing or read-only folder, an input
    written over, two outputs in one file. Shared by the algorithms and the workflow model."""
    written = {}
    for name in names:
        definition = algorithm.parameterDefinition(name)
        if definition is None:
            continue
        value = parameters.get(name)
        if isinstance(definition, QgsProcessingParameterFileDestination):
            path = QgsProcessingParameters.parameterAsFileOutput(definition, value, context)
            if path and "html" in definition.fileFilter().lower():
                if not path.lower().endswith((".html", ".htm")):
                    return _tr("The report {} must be an .html file.").format(path)
        else:
            path = QgsProcessingParameters.parameterAsOutputLayer(definition, value, context)
        if _is_file_destination(path or ""):
            written[name] = os.path.realpath(path.split("|")[0])
    from .inputs import input_files, written_inputs_problem

    sources = {os.path.realpath(path) for path in inputs if path}
    sources |= input_files(algorithm, parameters, context)
    for name, path in written.items():
        description = algorithm.parameterDefinition(name).description()
        problem = written_inputs_problem(path, description, sources)
        if problem:
            return problem
        if os.path.isdir(path):
            return _tr("The output {} ({}) is a folder: give a file name in that folder.").format(
                description, path
            )
        folder = os.path.dirname(path)
        if not os.path.isdir(folder):
            return _tr("The output folder {} does not exist. Create it first.").format(folder)
        if not os.access(folder, os.W_OK):
            return _tr("The output folder {} is read-only: choose another one.").format(folder)
    if len(set(written.values())) < len(written):
        return _tr("Two outputs have the same file name: give each output its own file.")
    return ""


def numbers_problem(algorithm, parameters):
    """Why a number parameter of ``algorithm`` in ``parameters`` is refused ('' when none
    is): NaN, an infinity, a value out of range or a fraction for a whole number."""
    for definition in algorithm.parameterDefinitions():
        value = parameters.get(definition.name())
        if isinstance(definition, QgsProcessingParameterNumber) and not _number_fits(
            definition, value
        ):
            return rejection(definition, value)
    return ""


def rejection(definition, value):
    """Why ``value`` is not acceptable for ``definition``, in words (with a number's bounds)."""
    if value in (None, ""):
        return _tr("{} is required: give it a value.").format(definition.description())
    if isinstance(definition, QgsProcessingParameterNumber):
        try:
            number = float(value)
        except (TypeError, ValueError):
            return _tr("{}: '{}' is not a number.").format(definition.description(), value)
        low, high = definition.minimum(), definition.maximum()
        lower = _tr("at least {}").format(_number_text(low)) if low > -1e300 else ""
        lower = _tr("greater than 0") if low == 1e-6 else lower
        upper = _tr("at most {}").format(_number_text(high)) if high < 1e300 else ""
        bounds = _tr(" and ").join(filter(None, [lower, upper]))
        if definition.dataType() == INTEGER:
            bounds = _tr("a whole number {}").format(bounds).strip()
        bounds = bounds or _tr("a finite number")
        problem = _tr("is out of range") if math.isfinite(number) else _tr("is not a finite number")
        return _tr("{}: {} {}; it must be {}.").format(
            definition.description(), value, problem, bounds
        )
    return _tr("Incorrect parameter value for {}: {}").format(definition.description(), value)


def _number_text(number):
    """``number`` as a user writes it: 1000000, 0.5."""
    return str(int(number)) if number == int(number) else f"{number:g}"


def _number_fits(definition, value):
    """False when ``value`` (a plain number or text) is NaN, infinite, out of the range of
    the number parameter ``definition`` or, for a whole number, not whole; True for an
    empty value or an expression (QGIS checks those)."""
    if value is None or value == "" or isinstance(value, bool):
        return True
    try:
        number = float(value)
    except (TypeError, ValueError):
        return True  # not a number at all: checkValueIsAcceptable says so
    if not math.isfinite(number):
        return False
    if not definition.minimum() <= number <= definition.maximum():
        return False
    return definition.dataType() != INTEGER or number == int(number)


def _is_file_destination(path):
    """True when the output destination ``path`` is a plain file (not memory, a database or
    a QGIS placeholder)."""
    return bool(path) and not path.startswith(
        ("memory:", "ogr:", "postgres:", "postgis:", "spatialite:", "TEMPORARY")
    )


def _looks_like_path(value):
    """True when ``value`` reads as a file path rather than a layer name or id."""
    from slopechange.io import INPUT_FILE_ENDINGS

    return value.lower().endswith(INPUT_FILE_ENDINGS) or "/" in value or os.sep in value


def _is_layer(value, context):
    """True when ``value`` names a layer already in the project or the context."""
    return (
        QgsProcessingUtils.mapLayerFromString(value, context, allowLoadingNewLayers=False)
        is not None
    )
