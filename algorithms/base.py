"""What every Slope Change algorithm shares: point cloud parameters, units, errors, progress.

The algorithms stay thin: they read parameters, call one engine function and write the
outputs. Everything they have in common lives here, once.
"""

import os
import threading
import traceback

from qgis.core import (
    Qgis,
    QgsCoordinateReferenceSystem,
    QgsField,
    QgsProcessingAlgorithm,
    QgsProcessingException,
    QgsProcessingLayerPostProcessorInterface,
    QgsProcessingOutputNumber,
    QgsProcessingParameterCrs,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterNumber,
    QgsProcessingParameterPointCloudDestination,
    QgsProcessingParameterPointCloudLayer,
    QgsProcessingUtils,
    QgsProviderRegistry,
)
from qgis.PyQt import sip
from qgis.PyQt.QtCore import QCoreApplication, QMetaType, QVariant
from qgis.PyQt.QtGui import QIcon

from ..slope_change_provider.dependencies import install_hint, missing_packages
from ..slope_change_provider.provider import ICON_PATH, PLUGIN_DIR
from .compat import DOUBLE, INTEGER, WKT_PREFERRED

HELP_DIR = os.path.join(PLUGIN_DIR, "resources", "help")
STYLES_DIR = os.path.join(PLUGIN_DIR, "resources", "styles")

#: file endings read as point clouds without any QGIS provider (see pointcloud_io)
POINT_CLOUD_FILE_ENDINGS = (".las", ".laz", ".txt", ".csv", ".xyz", ".asc", ".pts", ".json", ".vpc")


def new_field(name, kind):
    """A ``QgsField`` of ``kind`` "int", "double" or "string", typed for QGIS 3.34 to 4."""
    if Qgis.versionInt() >= 33800:
        types = {
            "int": QMetaType.Type.Int,
            "double": QMetaType.Type.Double,
            "string": QMetaType.Type.QString,
        }
    else:
        types = {"int": QVariant.Int, "double": QVariant.Double, "string": QVariant.String}
    return QgsField(name, types[kind])


def attribute_value(value):
    """``value`` for a QGIS attribute: numpy numbers as Python numbers, NaN as NULL."""
    value = value.item() if hasattr(value, "item") else value
    return None if isinstance(value, float) and value != value else value


class CloudUnits:
    """How to turn a cloud's coordinates into metres, from its CRS.

    ``factors`` multiplies (x, y, z) in file units into metres; a compound CRS whose heights
    are in feet while x and y are in metres (the Autzen sample) is converted, never mixed.
    """

    def __init__(self, crs, horizontal, vertical):
        self.crs = crs
        self.factors = (horizontal, horizontal, vertical)

    @property
    def wkt(self):
        """The CRS as WKT for the output file, None when unknown."""
        if not self.crs.isValid():
            return None
        return self.crs.toWkt(WKT_PREFERRED)

    @property
    def is_metric(self):
        return self.factors == (1.0, 1.0, 1.0)

    def to_metres(self, xyz):
        """``xyz`` (n, 3) in file units as metres (the same array when already metric)."""
        if self.is_metric:
            return xyz
        return xyz * self.factors

    def to_file_units(self, xyz_metres):
        """The inverse of :meth:`to_metres`."""
        if self.is_metric:
            return xyz_metres
        return xyz_metres / self.factors


class SlopeChangeAlgorithm(QgsProcessingAlgorithm):
    """Base class: naming, help, point cloud parameters and engine plumbing."""

    def __init__(self):
        super().__init__()
        # names of the point cloud input parameters, filled by add_point_cloud_input
        self._point_cloud_inputs = []

    # --- identity -------------------------------------------------------------------------
    #: set by each algorithm: its id, the name shown, comma-separated search tags; the help
    #: text is resources/help/<id>.html
    ALGORITHM_ID = ""
    DISPLAY_NAME = ""
    TAGS = ""

    def tr(self, text):
        return QCoreApplication.translate(type(self).__name__, text)

    def name(self):
        return self.ALGORITHM_ID

    def displayName(self):
        return self.tr(self.DISPLAY_NAME)

    def tags(self):
        return self.tr(self.TAGS).split(",")

    def shortHelpString(self):
        """resources/help/<id>.html on one line: the dialog makes a paragraph of every line."""
        path = os.path.join(HELP_DIR, f"{self.ALGORITHM_ID}.html")
        with open(path, encoding="utf-8") as help_file:
            return " ".join(self.tr(help_file.read()).split())

    def createInstance(self):
        return type(self)()

    def group(self):
        return ""

    def groupId(self):
        return ""

    def icon(self):
        return QIcon(ICON_PATH)

    def helpUrl(self):
        return "https://github.com/slope-change/slope-change#algorithms"

    def processAlgorithm(self, parameters, context, feedback):
        """Run :meth:`run_algorithm`; an unexpected error becomes a message (traceback: debug)."""
        self.require_dependencies()
        try:
            return self.run_algorithm(parameters, context, feedback)
        except QgsProcessingException:
            raise
        except Exception as error:  # noqa: BLE001 (the user must never see a traceback)
            feedback.pushDebugInfo(traceback.format_exc())
            raise QgsProcessingException(
                self.tr(
                    "Unexpected error in {}: {}. This is a fault of Slope Change, not of your "
                    "data: please report it with the log (run with --verbose or the debug log)."
                ).format(self.displayName(), error)
            ) from None

    def run_algorithm(self, parameters, context, feedback):
        """The algorithm itself; returns the outputs dict."""
        raise NotImplementedError

    # --- parameters -----------------------------------------------------------------------
    def add_point_cloud_input(self, name, description, optional=False):
        """A point cloud input: a loaded layer (any provider) or a LAS/LAZ/COPC/text file.

        QGIS builds without PDAL cannot turn a plain LAS/LAZ into a layer, so a file path is
        accepted as it is (see :meth:`checkParameterValues`) and read by the plugin itself.
        """
        self._point_cloud_inputs.append(name)
        self.addParameter(
            QgsProcessingParameterPointCloudLayer(name, description, optional=optional)
        )

    def add_crs_override(self):
        """``CRS``: replaces the CRS read from the cloud(s); needed when a file has none."""
        self.addParameter(
            QgsProcessingParameterCrs(
                "CRS",
                self.tr("Coordinate reference system (overrides the one in the file)"),
                optional=True,
            )
        )

    def add_length(self, name, description, default, minimum=0.0, optional=False):
        """A length in metres (a decimal number parameter)."""
        parameter = QgsProcessingParameterNumber(
            name,
            description,
            DOUBLE,
            defaultValue=default,
            optional=optional,
            minValue=minimum,
        )
        parameter.setMetadata({"widget_wrapper": {"decimals": 3}})
        self.addParameter(parameter)

    def add_count(self, name, description, default, minimum):
        """A whole number parameter (points, neighbours)."""
        self.addParameter(
            QgsProcessingParameterNumber(
                name,
                description,
                INTEGER,
                defaultValue=default,
                minValue=minimum,
            )
        )

    def add_choice(self, name, description, options, default=0):
        """A choice among ``options`` (shown in this order; the value is the index)."""
        self.addParameter(
            QgsProcessingParameterEnum(name, description, options=options, defaultValue=default)
        )

    def add_point_cloud_output(self, name, description, optional=False):
        """A point cloud written by the plugin; the extension chooses COPC, LAS, LAZ or text.
        An optional one is written only when asked for."""
        self.addParameter(
            QgsProcessingParameterPointCloudDestination(
                name, description, optional=optional, createByDefault=not optional
            )
        )

    def add_number_outputs(self, outputs):
        """Number outputs (a model can pass them on), from {name: description}."""
        for name, description in outputs.items():
            self.addOutput(QgsProcessingOutputNumber(name, description))

    def add_report_output(self):
        """``REPORT``: the HTML report shown in the Results Viewer."""
        self.addParameter(
            QgsProcessingParameterFileDestination(
                "REPORT",
                self.tr("Report"),
                fileFilter=self.tr("HTML files (*.html)"),
                optional=True,
                createByDefault=True,
            )
        )

    def checkParameterValues(self, parameters, context):
        """Accept point cloud files that this QGIS cannot open as layers; check the rest."""
        missing = missing_packages()  # refused here, the install command is printed once
        if missing:
            return False, install_hint(missing)
        for definition in self.parameterDefinitions():
            name = definition.name()
            value = parameters.get(name)
            if name in self._point_cloud_inputs and isinstance(value, str) and value:
                if os.path.isfile(value):
                    continue
                if os.path.isdir(value) and not value.lower().endswith(".json"):
                    return False, self.tr(
                        "{} is a folder; give a point cloud file (for an EPT, its ept.json)."
                    ).format(value)
                if _looks_like_path(value) and not _is_layer(value, context):
                    return False, self.tr(
                        "The point cloud file {} does not exist. Check the path and the name."
                    ).format(value)
            if not definition.checkValueIsAcceptable(value, context):
                return False, self._rejection(definition, value)
        return True, ""

    def _rejection(self, definition, value):
        """Why ``value`` is not acceptable for ``definition``, in words."""
        if value in (None, ""):
            return self.tr("{} is required: give it a value.").format(definition.description())
        if isinstance(definition, QgsProcessingParameterNumber):
            try:
                float(value)
            except (TypeError, ValueError):
                return self.tr("{}: '{}' is not a number.").format(definition.description(), value)
            low, high = definition.minimum(), definition.maximum()
            bounds = self.tr("at least {:g}").format(low) if low > -1e300 else ""
            if high < 1e300:
                bounds = self.tr("between {:g} and {:g}").format(low, high)
            if low == 1e-6:
                bounds = self.tr("greater than 0")
            return self.tr("{}: {} is out of range; it must be {}.").format(
                definition.description(), value, bounds
            )
        return self.tr("Incorrect parameter value for {}: {}").format(
            definition.description(), value
        )

    # --- reading and writing --------------------------------------------------------------
    def point_cloud_path(self, parameters, name, context):
        """The file behind a point cloud input: the path given, or the layer's file."""
        value = parameters.get(name)
        if isinstance(value, str) and os.path.isfile(value):
            return os.path.abspath(value)
        layer = self.parameterAsPointCloudLayer(parameters, name, context)
        if layer is None:
            raise QgsProcessingException(self.invalidPointCloudError(parameters, name))
        parts = QgsProviderRegistry.instance().decodeUri(layer.providerType(), layer.source())
        return parts.get("path") or layer.source()

    def point_cloud_output(self, parameters, name, context, required=True):
        """Where to write the point cloud output ``name``; a temporary COPC file when a
        required output was left empty (as a model does with outputs nobody asked for).
        A path with an unknown extension is refused before any work (see also
        :meth:`check_outputs`)."""
        from ..slope_change_provider.pointcloud_io import output_format

        path = self.parameterAsOutputLayer(parameters, name, context)
        if not path and required:
            path = QgsProcessingUtils.generateTempFilename(f"{name}.copc.laz", context)
        if path:
            self.run_engine(output_format, path)  # an unknown extension stops before the work
        return path

    def require_dependencies(self):
        """Stop with an install command when laspy, lazrs, numba or scipy is missing."""
        missing = missing_packages()
        if missing:
            raise QgsProcessingException(install_hint(missing))

    def cloud_units(self, cloud, parameters, context, feedback, label):
        """The CRS of ``cloud`` (or the CRS parameter) and its conversion to metres.

        A geographic CRS (degrees) is refused: the method measures in metres.
        """
        from ..slope_change_provider.pointcloud_io import vertical_unit_factor

        crs = self.parameterAsCrs(parameters, "CRS", context)
        if crs.isValid():
            wkt = crs.toWkt(WKT_PREFERRED)
        else:
            wkt = cloud.crs_wkt
            crs = QgsCoordinateReferenceSystem.fromWkt(wkt) if wkt else crs
        if not crs.isValid():
            feedback.pushWarning(
                self.tr(
                    "The {} cloud has no coordinate reference system; its coordinates are "
                    "taken as metres. Set the CRS parameter to give it one."
                ).format(label)
            )
            return CloudUnits(QgsCoordinateReferenceSystem(), 1.0, 1.0)
        if crs.isGeographic():
            raise QgsProcessingException(
                self.tr(
                    "The {} cloud is in a geographic CRS ({}), with coordinates in degrees. "
                    "The method measures distances in metres: reproject the cloud to a "
                    "projected CRS (e.g. UTM) first, or set the CRS parameter if the file's "
                    "CRS is wrong."
                ).format(label, crs.authid() or crs.description())
            )
        horizontal, vertical = vertical_unit_factor(wkt)
        units = CloudUnits(crs, horizontal, vertical)
        if not units.is_metric:
            feedback.pushInfo(
                self.tr(
                    "The {} cloud's CRS ({}) has x/y in units of {:g} m and heights in units of "
                    "{:g} m: coordinates are converted to metres for the computation; all "
                    "lengths, distances and areas in the results are in metres."
                ).format(label, crs.description(), horizontal, vertical)
            )
        return units

    def write_report(
        self, path, title, source, settings, attributes, units, histograms, diverging=()
    ):
        """An HTML report: parameters, statistics of ``attributes`` and their histograms."""
        from ..slope_change_provider.report import Report

        report = Report(title, subtitle=source)
        report.add_parameters(settings)
        report.add_summary_table({name: attributes[name] for name in units}, units)
        for name in histograms:
            report.add_histogram(
                name, attributes[name], units.get(name, ""), diverging=name in diverging
            )
        self.run_engine(report.write, path)

    def check_same_crs(self, units, compared_units):
        """Refuse two clouds in different CRSs: distances across them would be meaningless."""
        first, second = units.crs, compared_units.crs
        if first.isValid() and second.isValid() and first != second:
            raise QgsProcessingException(
                self.tr(
                    "The reference cloud is in {} but the compared cloud is in {}. Reproject one "
                    "of them so that both use the same CRS (e.g. with PDAL or CloudCompare), or "
                    "set the CRS parameter if a file's CRS is wrong."
                ).format(
                    first.authid() or first.description(), second.authid() or second.description()
                )
            )

    def progress(self, feedback):
        """An engine :class:`Progress` that drives ``feedback``."""
        from ..slope_change_provider.engine.progress import Progress

        return Progress(feedback.setProgress, feedback.isCanceled)

    def run_engine(self, function, *args, **kwargs):
        """Call the engine; its errors become messages, a cancel leaves nothing behind."""
        from ..slope_change_provider.engine.progress import Canceled
        from ..slope_change_provider.pointcloud_io import PointCloudError

        try:
            return function(*args, **kwargs)
        except Canceled:
            raise QgsProcessingException(self.tr("Cancelled: no output was written.")) from None
        except (PointCloudError, ValueError) as error:
            raise QgsProcessingException(str(error)) from None
        except MemoryError:
            raise QgsProcessingException(
                self.tr(
                    "Not enough memory for this cloud. Close other programs, or split the cloud "
                    "into tiles and run the tiles one by one."
                )
            ) from None
        except OSError as error:
            raise QgsProcessingException(
                self.tr(
                    "{}: {}. Check that the file or folder exists and that you may write there."
                ).format(error.strerror or error, error.filename or "")
            ) from None

    def layer_path(self, parameters, name, context):
        """The file behind a vector layer input, '' when there is none."""
        layer = self.parameterAsVectorLayer(parameters, name, context)
        return layer.source().split("|")[0] if layer is not None else ""

    def check_outputs(self, parameters, context, inputs, outputs=()):
        """Refuse, before any work, an output that would write over an input, a report that
        is not HTML, and an output folder that is missing or read-only. ``inputs`` are file
        paths; ``outputs`` are parameter names of file outputs (REPORT is always checked)."""
        written = {}
        for name in (*outputs, "REPORT"):
            if name not in parameters or not self.parameterDefinition(name):
                continue
            path = self.parameterAsOutputLayer(parameters, name, context) or ""
            if name == "REPORT":
                path = self.parameterAsFileOutput(parameters, name, context)
                if path and not path.lower().endswith((".html", ".htm")):
                    raise QgsProcessingException(
                        self.tr("The report {} must be an .html file.").format(path)
                    )
            if path and not path.startswith(("memory:", "ogr:", "postgres:", "TEMPORARY")):
                written[name] = os.path.realpath(path.split("|")[0])
        sources = {os.path.realpath(path) for path in inputs if path}
        for name, path in written.items():
            if path in sources:
                raise QgsProcessingException(
                    self.tr(
                        "The output {} would write over the input {}. Choose another file name "
                        "for {}."
                    ).format(name, path, self.parameterDefinition(name).description())
                )
            folder = os.path.dirname(path)
            if not os.path.isdir(folder):
                raise QgsProcessingException(
                    self.tr("The output folder {} does not exist. Create it first.").format(folder)
                )
            if not os.access(folder, os.W_OK):
                raise QgsProcessingException(
                    self.tr("The output folder {} is read-only: choose another one.").format(folder)
                )
        if len(set(written.values())) < len(written):
            raise QgsProcessingException(
                self.tr("Two outputs have the same file name: give each output its own file.")
            )


class LayerStyler(QgsProcessingLayerPostProcessorInterface):
    """Applies a QML style of resources/styles to an output when QGIS loads it.

    QGIS owns a post-processor and deletes it with the run's context: each output of each
    run gets a new one (see :func:`style_on_load`)."""

    def __init__(self, style_path):
        super().__init__()
        self.style_path = style_path

    def postProcessLayer(self, layer, context, feedback):
        if layer is not None and layer.isValid():
            layer.loadNamedStyle(self.style_path)
            layer.triggerRepaint()


#: the stylers whose run's context QGIS has not deleted yet. QGIS deletes the C++ side with
#: the context but does not keep the Python side alive: without this reference the styler
#: would lose its ``postProcessLayer`` before the layer is loaded. Stylers QGIS has deleted
#: are dropped whenever a new one is added.
_STYLERS = []
_STYLERS_LOCK = threading.Lock()  # algorithms run in background threads


def style_on_load(context, output, style_name):
    """Style ``output`` with resources/styles/``style_name`` when QGIS loads it on completion
    (the toolbox does; ``qgis_process`` does not load outputs)."""
    if output and context.willLoadLayerOnCompletion(output):
        styler = LayerStyler(os.path.join(STYLES_DIR, style_name))
        with _STYLERS_LOCK:
            _STYLERS[:] = [kept for kept in _STYLERS if not sip.isdeleted(kept)] + [styler]
        context.layerToLoadOnCompletionDetails(output).setPostProcessor(styler)


def _looks_like_path(value):
    """True when ``value`` reads as a file path rather than a layer name or id."""
    return value.lower().endswith(POINT_CLOUD_FILE_ENDINGS) or "/" in value or os.sep in value


def _is_layer(value, context):
    """True when ``value`` names a layer already in the project or the context."""
    return (
        QgsProcessingUtils.mapLayerFromString(value, context, allowLoadingNewLayers=False)
        is not None
    )
