"""What every Slope Change algorithm shares: identity, help, parameter helpers, checks of
the inputs and outputs, the output transaction and the mapping of errors to messages.

The algorithms stay thin: they read parameters (parameters.py), call one workflow function
and write the outputs. Everything they have in common lives here, once.
"""

import contextlib
import datetime
import errno
import math
import os
import threading
import traceback

from qgis.core import (
    Qgis,
    QgsCoordinateReferenceSystem,
    QgsField,
    QgsProcessingAlgorithm,
    QgsProcessingContext,
    QgsProcessingException,
    QgsProcessingLayerPostProcessorInterface,
    QgsProcessingOutputHtml,
    QgsProcessingOutputLayerDefinition,
    QgsProcessingOutputNumber,
    QgsProcessingParameterCrs,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterMultipleLayers,
    QgsProcessingParameterNumber,
    QgsProcessingParameterPointCloudDestination,
    QgsProcessingParameterPointCloudLayer,
    QgsProcessingParameters,
    QgsProcessingUtils,
    QgsProperty,
    QgsProviderRegistry,
    QgsVectorLayer,
)
from qgis.PyQt import sip
from qgis.PyQt.QtCore import QCoreApplication, QMetaType, QVariant
from qgis.PyQt.QtGui import QIcon

from slopechange.engine.progress import Canceled, Progress
from slopechange.errors import SlopeChangeError
from slopechange.i18n import translatable

from .compat import ADVANCED, DOUBLE, FAST_INSERT, INTEGER, POINT_CLOUDS, WKT_PREFERRED
from .dependencies import install_hint, missing_packages
from .resources import HELP_DIR, ICON_PATH, STYLES_DIR

#: the errors of a write that found no room: no space, file too large, quota
FULL_DISK = (errno.ENOSPC, errno.EFBIG, getattr(errno, "EDQUOT", errno.ENOSPC))

#: the largest length (m) and count a parameter takes: beyond them a slope survey's
#: searches overflow, and no survey needs them
LONGEST_LENGTH = 10000.0
LARGEST_COUNT = 1000000

#: the toolbox groups, by id: preparing the surveys, measuring change, following it in time
GROUPS = {
    "preparation": translatable("Preparation"),
    "change": translatable("Change"),
    "timeseries": translatable("Time series"),
}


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


class SlopeChangeAlgorithm(QgsProcessingAlgorithm):
    """Base class: naming, help, point cloud parameters and engine plumbing."""

    def __init__(self):
        super().__init__()
        # names of the point cloud input parameters, filled by add_point_cloud_input and
        # add_point_clouds_input (several clouds)
        self._point_cloud_inputs = []
        self._point_cloud_lists = []

    # --- identity -------------------------------------------------------------------------
    #: set by each algorithm: its id, the name shown, comma-separated search tags, its
    #: toolbox group (a key of GROUPS); the help text is resources/help/<id>.html
    ALGORITHM_ID = ""
    DISPLAY_NAME = ""
    TAGS = ""
    GROUP = ""

    def tr(self, text):
        """``text`` in the language of QGIS (i18n/; one context for the whole plugin)."""
        return _tr(text)

    def name(self):
        return self.ALGORITHM_ID

    def displayName(self):
        return self.tr(self.DISPLAY_NAME)

    def tags(self):
        """The search tags in English and in the language of QGIS."""
        return list(dict.fromkeys(self.TAGS.split(",") + self.tr(self.TAGS).split(",")))

    def shortHelpString(self):
        return help_text(self.ALGORITHM_ID)

    def createInstance(self):
        return type(self)()

    def group(self):
        return self.tr(GROUPS[self.GROUP])

    def groupId(self):
        return self.GROUP

    def icon(self):
        return QIcon(ICON_PATH)

    def helpUrl(self):
        return "https://github.com/slope-change/slope-change#algorithms"

    def processAlgorithm(self, parameters, context, feedback):
        """Run :meth:`run_algorithm` in one output transaction: every output appears at the
        end, together, or none does. An error becomes one plain message; a traceback goes
        to the log (shown with ``--verbose``); in ``qgis_process`` SIGTERM cancels."""
        self.require_dependencies()
        from slopechange.engine.jit import first_compile_notice
        from slopechange.io import OutputTransaction

        notice = first_compile_notice()
        if notice:
            feedback.pushInfo(notice)

        with _cancel_on_sigterm(feedback), OutputTransaction() as transaction:
            try:
                results = self.run_algorithm(parameters, context, feedback)
                results = _final_outputs(results, context, transaction)
                transaction.commit()
                return results
            except QgsProcessingException as error:
                raise QgsProcessingException(transaction.final_text(str(error))) from None
            except Exception as error:  # noqa: BLE001 (the user must never see a traceback)
                message = self.user_message(error)
                if message is None:
                    _log_traceback(context, feedback)
                    message = self.fault_message(error)
                raise QgsProcessingException(transaction.final_text(message)) from None

    def user_message(self, error):
        """The one-sentence message of an error the user can fix (a Slope Change error, a
        cancel, no memory, a file that cannot be written); None for a fault of the plugin."""
        if isinstance(error, SlopeChangeError):
            return str(error)
        if isinstance(error, Canceled):
            return self.tr("Cancelled: no output was written.")
        if isinstance(error, MemoryError):
            return self.tr(
                "Not enough memory for this cloud. Close other programs, or split the cloud "
                "into tiles and run the tiles one by one."
            )
        if isinstance(error, OSError):
            return self.file_error(error)
        return None

    def fault_message(self, error):
        """An unexpected error as a fault of Slope Change, with its first line only."""
        cause = (str(error).strip().splitlines() or [""])[0][:300]
        return self.tr(
            "Unexpected error in {} ({}: {}). Check the inputs and parameters; if they look "
            "right, please report it with the log of a run with --verbose (in QGIS: the Log "
            "Messages panel)."
        ).format(self.displayName(), type(error).__name__, cause)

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

    def add_point_clouds_input(self, name, description):
        """Several point clouds: layers of the project or files (LAS/LAZ too without PDAL,
        see :meth:`checkParameterValues`), from the dialog, a batch or ``qgis_process``."""
        self._point_cloud_lists.append(name)
        self.addParameter(QgsProcessingParameterMultipleLayers(name, description, POINT_CLOUDS))

    def add_crs_override(self):
        """``CRS``: replaces the CRS read from the cloud(s); needed when a file has none."""
        self.addParameter(
            QgsProcessingParameterCrs(
                "CRS",
                self.tr("Coordinate reference system (overrides the one in the file)"),
                optional=True,
            )
        )
        self.mark_advanced("CRS")

    def add_length(self, name, description, default, minimum=0.0, optional=False):
        """A length in metres (mm shown: 3 decimals; at most :data:`LONGEST_LENGTH`)."""
        self.add_decimal(name, description, default, minimum, LONGEST_LENGTH, 3, optional)

    def add_decimal(self, name, description, default, minimum, maximum, decimals, optional=False):
        """A decimal number parameter whose spin box shows ``decimals`` decimals."""
        parameter = QgsProcessingParameterNumber(
            name,
            description,
            DOUBLE,
            defaultValue=default,
            optional=optional,
            minValue=minimum,
            maxValue=maximum,
        )
        parameter.setMetadata({"widget_wrapper": {"decimals": decimals}})
        self.addParameter(parameter)

    def add_count(self, name, description, default, minimum):
        """A whole number parameter (points, neighbours; at most :data:`LARGEST_COUNT`)."""
        self.addParameter(
            QgsProcessingParameterNumber(
                name,
                description,
                INTEGER,
                defaultValue=default,
                minValue=minimum,
                maxValue=LARGEST_COUNT,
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

    def mark_advanced(self, *names):
        """Show the parameters ``names`` (rarely changed) under "Advanced parameters"."""
        for name in names:
            definition = self.parameterDefinition(name)
            definition.setFlags(definition.flags() | ADVANCED)

    def add_number_outputs(self, outputs):
        """Number outputs (a model can pass them on), from {name: description}."""
        for name, description in outputs.items():
            self.addOutput(QgsProcessingOutputNumber(name, description))

    def add_report_output(self):
        """``REPORT``: the HTML report. QGIS's Results Viewer names its entry after the
        description of the HTML output of the algorithm instance the dialog holds (and adds
        only the time of day), so that output is declared here with the algorithm's name and
        the date this instance was made, i.e. the day the dialog was opened ("Cluster Zones
        report, 2026-05-14"); the parameter keeps the plain name ("Cluster Zones report")."""
        description = self.tr("{} report").format(self.displayName())
        self.addParameter(
            QgsProcessingParameterFileDestination(
                "REPORT",
                description,
                fileFilter=self.tr("HTML files (*.html)"),
                optional=True,
                createByDefault=True,
            ),
            createOutput=False,
        )
        dated = self.tr("{report}, {date}").format(
            report=description, date=datetime.date.today().isoformat()
        )
        self.addOutput(QgsProcessingOutputHtml("REPORT", dated))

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

    # --- reading and writing --------------------------------------------------------------
    def point_cloud_path(self, parameters, name, context):
        """The file behind a point cloud input: the path given, or the layer's file."""
        value = parameters.get(name)
        if isinstance(value, str) and os.path.isfile(value):
            return os.path.abspath(value)
        layer = self.parameterAsPointCloudLayer(parameters, name, context)
        if layer is None:
            raise QgsProcessingException(self.invalidPointCloudError(parameters, name))
        return _layer_file(layer)

    def point_cloud_paths(self, parameters, name, context):
        """The files behind a several-point-clouds input, in the order given: each entry's
        path, or its layer's file."""
        value = parameters.get(name)
        entries = value if isinstance(value, (list, tuple)) else [value]
        paths = []
        for entry in filter(lambda entry: entry not in (None, ""), entries):
            if isinstance(entry, str) and os.path.isfile(entry):
                paths.append(os.path.abspath(entry))
                continue
            layer = entry
            if isinstance(entry, str):
                layer = QgsProcessingUtils.mapLayerFromString(entry, context)
            if layer is None:
                raise QgsProcessingException(self.point_cloud_problem(entry, context))
            paths.append(_layer_file(layer))
        return paths

    def point_cloud_output(self, parameters, name, context, required=True):
        """Where to write the point cloud output ``name``; a temporary COPC file when a
        required output was left empty (as a model does with outputs nobody asked for).
        A path with an unknown extension is refused before any work (see also
        :meth:`check_outputs`)."""
        from slopechange.io import output_format

        path = self.parameterAsOutputLayer(parameters, name, context)
        if not path and required:
            path = QgsProcessingUtils.generateTempFilename(f"{name}.copc.laz", context)
        if path:
            output_format(path)  # an unknown extension stops before the work
        return path

    def require_dependencies(self):
        """Stop with an install command when laspy, lazrs, numba or scipy is missing."""
        missing = missing_packages()
        if missing:
            raise QgsProcessingException(install_hint(missing))

    def crs_resolver(self, parameters, context):
        """A function giving a cloud's :class:`Crs`: the CRS parameter's when set, else the
        file's; None when neither is known."""
        from slopechange.workflow import Crs

        override = self.parameterAsCrs(parameters, "CRS", context)

        def crs_of(cloud):
            crs, wkt = override, None
            if crs.isValid():
                wkt = crs.toWkt(WKT_PREFERRED)
            elif cloud.crs_wkt:
                wkt = cloud.crs_wkt
                crs = QgsCoordinateReferenceSystem.fromWkt(wkt)
            if not crs.isValid():
                return None
            return Crs(
                wkt=crs.toWkt(WKT_PREFERRED),
                name=crs.authid() or crs.description(),
                geographic=crs.isGeographic(),
                source_wkt=wkt,
            )

        return crs_of

    def survey(self, path, label, parameters, context, feedback, progress):
        """The survey in the point cloud file ``path`` (see workflow.open_survey)."""
        from slopechange.workflow import open_survey

        crs_of = self.crs_resolver(parameters, context)
        return open_survey(path, crs_of, label, FeedbackLog(feedback), progress)

    def header_survey(self, path, label, parameters, context, feedback):
        """The survey in ``path`` from its headers only (no point read): its CRS and units,
        for a run tile by tile."""
        from slopechange.io.regions import empty_cloud
        from slopechange.workflow import make_survey

        cloud = empty_cloud(path)
        crs = self.crs_resolver(parameters, context)(cloud)
        return make_survey(cloud, crs, label, FeedbackLog(feedback))

    def runs_in_tiles(self, paths, bytes_per_point, tiled, output_path, feedback):
        """True when the clouds ``paths`` are processed tile by tile (too large for the
        memory limit, a Dask scheduler given, or a .vpc output); says so in the log.
        ``output_path``: the cloud output, or a list of them."""
        from slopechange.io.regions import cloud_extent
        from slopechange.workflow.tiled import needs_tiles

        points = max(cloud_extent(path).point_count for path in paths)
        outputs = output_path if isinstance(output_path, list) else [output_path]
        tiles = needs_tiles(points, bytes_per_point, tiled) or any(
            path.lower().endswith(".vpc") for path in outputs if path
        )
        if tiles:
            where = tiled.execution.scheduler_address or self.tr("this computer")
            feedback.pushInfo(
                self.tr("{:,} points: processed tile by tile on {} (memory limit {:g} GB)").format(
                    points, where, tiled.memory_limit_gb
                )
            )
        return tiles

    def log_tiles(self, summary, feedback):
        """The tile count and size (``summary.tiles``, ``summary.tile_side_m``) and this
        process's peak memory, after a tiled run."""
        import resource

        peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024**2
        feedback.pushInfo(
            self.tr(
                "{} tiles with points, {:.1f} m a side; peak memory of this process {:.2f} GB"
            ).format(summary.tiles, summary.tile_side_m, peak)
        )

    @contextlib.contextmanager
    def scratch_folder(self, near):
        """A hidden folder for a tiled run's temporary tiles beside the first file of
        ``near`` (output paths; the system's temporary folder when none is a file), removed
        at the end, on error and on cancel."""
        import tempfile

        from slopechange.io.atomic import temporary_folder

        files = [path for path in near if path and _is_file_destination(path)]
        if files:
            with temporary_folder(files[0].split("|")[0]) as folder:
                yield folder
        else:
            with tempfile.TemporaryDirectory(prefix="slope_change-") as folder:
                yield folder

    def progress(self, feedback):
        """An engine :class:`Progress` that drives ``feedback``."""
        return Progress(feedback.setProgress, feedback.isCanceled)

    def file_error(self, error, path=None):
        """``error`` (an ``OSError``) on ``path`` in words: a full disk is said so."""
        from slopechange.io import current_transaction

        transaction = current_transaction()
        # a failed write without a file name is the one of the output that just failed
        failed = transaction.failed if transaction is not None else None
        path = getattr(error, "filename", None) or path or failed or ""
        if getattr(error, "errno", None) in FULL_DISK:
            return self.tr(
                "Could not write {}: the disk is full or the file may not grow larger ({}). "
                "Free some space or choose another folder; no output was written."
            ).format(path, error.strerror or error)
        return self.tr(
            "{}: {}. Check that the file or folder exists and that you may write there."
        ).format(error.strerror or error, path)

    def layer_path(self, parameters, name, context):
        """The file behind a vector layer input, '' when there is none."""
        layer = self.parameterAsVectorLayer(parameters, name, context)
        return layer.source().split("|")[0] if layer is not None else ""

    def write_layer(self, parameters, name, context, fields, geometry_type, crs, features):
        """Write ``features`` to the feature output ``name`` and close it; returns its
        destination id (see :meth:`layer_sink`)."""
        with self.layer_sink(parameters, name, context, fields, geometry_type, crs) as sink:
            for feature in features:
                sink.add(feature)
        return sink.id

    @contextlib.contextmanager
    def layer_sink(self, parameters, name, context, fields, geometry_type, crs):
        """The feature output ``name`` open for the block: its ``add(feature)`` writes a
        feature at once; closed after the block, then its ``id`` is the destination id. A
        file is written under a temporary name of the run's output transaction (renamed
        with the run's other outputs at the end); a failed write (a full disk) becomes one
        plain message naming the user's file."""
        from slopechange.io import current_transaction, output_extension

        destination = self.parameterAsOutputLayer(parameters, name, context) or ""
        transaction = current_transaction()
        added_name = ""
        if transaction is not None and _is_file_destination(destination):
            path, _, options = destination.partition("|")
            definition = QgsProcessingOutputLayerDefinition(parameters[name])
            definition.sink = QgsProperty.fromValue(transaction.temporary(path))
            # QGIS loads the final file on completion (registered by parameterAsOutputLayer
            # above), never the temporary one
            definition.destinationProject = None
            # the layer inside a GeoPackage is named after the user's file, not the temporary
            layer = options.partition("layername=")[2].split("|")[0]
            if layer or output_extension(path).lower() in (".gpkg", ".sqlite"):
                stem = os.path.basename(path)[: -len(output_extension(path))]
                definition.createOptions = {**definition.createOptions, "layerName": layer or stem}
                # the id names the layer only when the user did, as it does without this
                added_name = "" if layer else f"|layername={stem}"
            parameters = {**parameters, name: definition}
        failed = QgsProcessingException(
            self.tr(
                "Could not write {}: the disk may be full, or the file not allowed to grow. "
                "Free some space or choose another folder; no output was written."
            ).format(destination.split("|")[0])
        )
        try:
            sink, sink_id = self.parameterAsSink(
                parameters, name, context, fields, geometry_type, crs
            )
        except QgsProcessingException as error:
            from .outputs import creation_failure

            raise creation_failure(destination, error, failed) from None
        if sink is None:
            raise failed
        if added_name and sink_id.endswith(added_name):
            sink_id = sink_id[: -len(added_name)]
        out = _LayerSink(sink, failed)
        try:
            yield out
            if not sink.flushBuffer():
                raise failed
        finally:
            out.sink = sink = None  # closes the file
        count = out.count
        if transaction is not None and _is_file_destination(destination):
            written_path = transaction.written_path(destination.split("|")[0])
            if output_extension(written_path).lower() == ".csv":
                quote_only_text(written_path)
            # some drivers (CSV) drop a failed write silently: read the file back
            written = QgsVectorLayer(sink_id, "written", "ogr")
            if not written.isValid() or written.featureCount() != count:
                raise failed
        out.id = sink_id

    def check_outputs(self, parameters, context, inputs, outputs=()):
        """Refuse, before any work, an output that would write over an input, a report that
        is not HTML, and an output that is a folder or whose folder is missing or read-only.
        ``inputs`` are file paths; ``outputs`` are parameter names of file outputs (REPORT is
        always checked)."""
        names = [name for name in (*outputs, "REPORT") if name in parameters]
        problem = destinations_problem(self, parameters, context, names, inputs)
        if problem:
            raise QgsProcessingException(problem)


def quote_only_text(path):
    """Rewrite the CSV file ``path`` with quotes only where a value needs them (a comma, a
    quote, a line break): GDAL's CSV driver quotes whole numbers as if they were text."""
    import csv

    with open(path, newline="", encoding="utf-8") as table:
        rows = list(csv.reader(table))
    with open(path, "w", newline="", encoding="utf-8") as table:
        csv.writer(table, lineterminator=os.linesep).writerows(rows)


def help_text(algorithm_id):
    """resources/help/<id>.html in the language of QGIS, on one line (the dialog makes a
    paragraph of every line); in ``qgis_process``, which prints it as it is, plain text."""
    from qgis.core import QgsApplication

    path = os.path.join(HELP_DIR, f"{algorithm_id}.html")
    with open(path, encoding="utf-8") as help_file:
        text = " ".join(_tr(help_file.read()).split())
    return plain_text(text) if QgsApplication.platform() == "qgis_process" else text


def plain_text(html_text):
    """``html_text`` as plain text: one paragraph per <p>, "- " before each list item, the
    tags dropped and the entities (&gt;, &amp;) decoded."""
    import html
    import re

    text = re.sub(r"\s*<li>\s*", "\n- ", html_text, flags=re.IGNORECASE)
    text = re.sub(r"\s*</?(p|ul|ol|br|h\d)\b[^>]*>\s*", "\n\n", text, flags=re.IGNORECASE)
    text = html.unescape(re.sub(r"</?[a-zA-Z][^>]*>", "", text))
    text = re.sub(r"\n{3,}", "\n\n", re.sub(r"[ \t]+", " ", text))
    return "\n".join(line.strip() for line in text.strip().splitlines())


def qgis_crs(survey):
    """The QGIS CRS of ``survey`` (invalid when it has none)."""
    if survey.crs_wkt is None:
        return QgsCoordinateReferenceSystem()
    return QgsCoordinateReferenceSystem.fromWkt(survey.crs_wkt)


class FeedbackLog:
    """The workflow's :class:`~slopechange.workflow.Log` on a Processing feedback."""

    def __init__(self, feedback):
        self.feedback = feedback

    def info(self, text):
        self.feedback.pushInfo(text)

    def warning(self, text):
        self.feedback.pushWarning(text)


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


def _tr(text):
    return QCoreApplication.translate("SlopeChange", text)


class LayerStyler(QgsProcessingLayerPostProcessorInterface):
    """Applies a QML style of resources/styles to an output when QGIS loads it, then a 3D
    renderer matching it and, when the level of detection ``lod`` (m) is known, the grey
    band of non-significant change on the distance ramp.

    QGIS owns a post-processor and deletes it with the run's context: each output of each
    run gets a new one (see :func:`style_on_load`)."""

    def __init__(self, style_path, lod=None):
        super().__init__()
        self.style_path = style_path
        self.lod = lod

    def postProcessLayer(self, layer, context, feedback):
        from .styles import add_3d_renderer, grey_lod_band

        if layer is not None and layer.isValid():
            layer.loadNamedStyle(self.style_path)
            if self.lod:
                grey_lod_band(layer, self.lod)
            add_3d_renderer(layer)
            layer.triggerRepaint()


#: the stylers whose run's context QGIS has not deleted yet. QGIS deletes the C++ side with
#: the context but does not keep the Python side alive: without this reference the styler
#: would lose its ``postProcessLayer`` before the layer is loaded. Stylers QGIS has deleted
#: are dropped whenever a new one is added.
_STYLERS = []
_STYLERS_LOCK = threading.Lock()  # algorithms run in background threads


def style_on_load(context, output, style_name, lod=None):
    """Style ``output`` with resources/styles/``style_name`` (and the LoD band when ``lod``,
    m, is known) when QGIS loads it on completion (the toolbox does; ``qgis_process`` does
    not load outputs)."""
    if output and context.willLoadLayerOnCompletion(output):
        styler = LayerStyler(os.path.join(STYLES_DIR, style_name), lod)
        with _STYLERS_LOCK:
            _STYLERS[:] = [kept for kept in _STYLERS if not sip.isdeleted(kept)] + [styler]
        context.layerToLoadOnCompletionDetails(output).setPostProcessor(styler)


@contextlib.contextmanager
def _cancel_on_sigterm(feedback):
    """In ``qgis_process`` (on its main thread) SIGTERM cancels the run, so that it stops
    cleanly; the desktop and scripts keep their own signal handling."""
    import signal

    from qgis.core import QgsApplication

    if (
        QgsApplication.platform() != "qgis_process"
        or threading.current_thread() is not threading.main_thread()
    ):
        yield
        return
    previous = signal.signal(signal.SIGTERM, lambda *_: feedback.cancel())
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous if previous is not None else signal.SIG_DFL)


def _final_outputs(results, context, transaction):
    """``results`` under the final names of the outputs; the run's own handles on the
    temporary files are closed before the rename."""
    temporaries = transaction.temporaries()

    def temporary(text):
        return isinstance(text, str) and any(path in text for path in temporaries)

    store = context.temporaryLayerStore()
    for layer_id, layer in list(store.mapLayers().items()):
        if temporary(layer.source()):
            store.removeMapLayer(layer_id)
    return {
        name: transaction.final_text(value) if temporary(value) else value
        for name, value in results.items()
    }


def _log_traceback(context, feedback):
    """The current exception's traceback in the QGIS log, and in the run's log only when
    it is verbose (``qgis_process --verbose``): never on the user's screen otherwise."""
    from qgis.core import QgsMessageLog

    text = traceback.format_exc()
    QgsMessageLog.logMessage(text, "Slope Change", Qgis.MessageLevel.Info)
    if context.logLevel() == getattr(Qgis, "ProcessingLogLevel", QgsProcessingContext).Verbose:
        feedback.pushDebugInfo(text)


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


def _layer_file(layer):
    """The file of a point cloud layer (the .copc.laz, the ept.json, the .vpc)."""
    parts = QgsProviderRegistry.instance().decodeUri(layer.providerType(), layer.source())
    return parts.get("path") or layer.source()


def _is_layer(value, context):
    """True when ``value`` names a layer already in the project or the context."""
    return (
        QgsProcessingUtils.mapLayerFromString(value, context, allowLoadingNewLayers=False)
        is not None
    )


class _LayerSink:
    """A feature output open for writing (see :meth:`SlopeChangeAlgorithm.layer_sink`)."""

    def __init__(self, sink, failed: QgsProcessingException):
        self.sink, self.failed, self.count, self.id = sink, failed, 0, ""

    def add(self, feature) -> None:
        """Write ``feature`` now."""
        try:
            added = self.sink.addFeature(feature, FAST_INSERT)
        except QgsProcessingException:
            added = False
        if not added:
            raise self.failed
        self.count += 1
