"""Inputs as the core takes them: the files behind point cloud parameters, their CRS,
surveys from their headers, the log and progress of a run."""

import os

from qgis.core import (
    QgsCoordinateReferenceSystem,
    QgsProcessingException,
    QgsProcessingUtils,
    QgsProviderRegistry,
)

from slopechange.engine.progress import Progress

from .compat import WKT_PREFERRED


class SurveyInputs:
    """The input readers of :class:`.base.SlopeChangeAlgorithm`."""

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

    def progress(self, feedback):
        """An engine :class:`Progress` that drives ``feedback``."""
        return Progress(feedback.setProgress, feedback.isCanceled)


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


def _layer_file(layer):
    """The file of a point cloud layer (the .copc.laz, the ept.json, the .vpc)."""
    parts = QgsProviderRegistry.instance().decodeUri(layer.providerType(), layer.source())
    return parts.get("path") or layer.source()
