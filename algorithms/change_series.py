"""Processing algorithm ``slopechange:changeseries``: many epochs, zones followed over time."""

import os

from qgis.core import (
    QgsCoordinateReferenceSystem,
    QgsProcessingException,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFolderDestination,
    QgsProcessingParameterString,
)

from ..slope_change_provider import parameters as p
from ..slope_change_provider.base import SlopeChangeAlgorithm
from ..slope_change_provider.compat import NO_GEOMETRY, POLYGON_LAYER, POLYGON_Z, TABLE
from ..slope_change_provider.layers import (
    fields_of,
    read_stable_areas,
    row_feature,
    style_zones,
    zone_feature,
)
from ..slope_change_provider.surveys import FeedbackLog, qgis_crs


class ChangeSeriesAlgorithm(SlopeChangeAlgorithm):
    """A reference and several later epochs: change, zones and rates period by period."""

    ALGORITHM_ID = "changeseries"
    DISPLAY_NAME = "Change Series"
    GROUP = "timeseries"
    TAGS = "epochs,series,monitoring,rate,velocity,early warning,alert,time,zones,landslide"

    def initAlgorithm(self, config=None):
        self.add_point_cloud_input(p.REFERENCE, self.tr("Reference cloud (first survey)"))
        self.add_point_clouds_input(
            p.EPOCHS, self.tr("Later surveys (point cloud layers or files)")
        )
        self.addParameter(
            QgsProcessingParameterString(
                p.DATES,
                self.tr(
                    "Survey dates YYYY-MM-DD, reference first, then the later surveys in the "
                    "order given (empty: read from the files' headers)"
                ),
                optional=True,
            )
        )
        p.add_series_parameters(self)
        self.add_crs_override()
        p.add_scaling_parameters(self)
        self.addParameter(
            QgsProcessingParameterFolderDestination(
                p.OUTPUT_FOLDER, self.tr("Folder for the period clouds")
            )
        )
        self.addParameter(
            QgsProcessingParameterFeatureSink(
                p.ZONES, self.tr("Zones of every period"), POLYGON_LAYER
            )
        )
        self.addParameter(
            QgsProcessingParameterFeatureSink(p.EVOLUTION, self.tr("Zone evolution table"), TABLE)
        )
        self.add_report_output()
        self.add_number_outputs(
            {"PERIODS": self.tr("Periods"), "TRACKS": self.tr("Zones followed")}
        )

    def run_algorithm(self, parameters, context, feedback):
        from slopechange.io import current_transaction
        from slopechange.workflow import EVOLUTION_FIELDS, series_report, survey_dates

        settings = p.read_series_parameters(self, parameters, context)
        folder = self.parameterAsString(parameters, p.OUTPUT_FOLDER, context)
        report_path = self.parameterAsFileOutput(parameters, p.REPORT, context)
        paths = self.survey_paths(parameters, context)
        self.check_folder(folder)
        # the folder first, so that ZONES and EVOLUTION may lie in it; it is removed again
        # if the run fails (the outputs are committed only at the end, see atomic.py)
        created_folder = not os.path.isdir(folder)
        os.makedirs(folder, exist_ok=True)
        try:
            stable_path = self.layer_path(parameters, p.STABLE_AREAS, context)
            self.check_outputs(parameters, context, [*paths, stable_path], [p.ZONES, p.EVOLUTION])
            # the dates come from DATES or the headers, before the long work starts
            text = self.parameterAsString(parameters, p.DATES, context)
            dates = survey_dates(text, paths)
            series = self.run_series(folder, paths, dates, settings, parameters, context, feedback)
            zones_id = self.write_zones(parameters, context, series, settings.zones.factor)
            evolution_id = self.write_layer(
                parameters,
                p.EVOLUTION,
                context,
                fields_of(EVOLUTION_FIELDS),
                NO_GEOMETRY,
                QgsCoordinateReferenceSystem(),
                (row_feature(fields_of(EVOLUTION_FIELDS), row) for row in series.rows),
            )
            if report_path:
                series_report(series, settings).write(report_path)
        except BaseException:
            current_transaction().rollback()
            if created_folder and not os.listdir(folder):
                os.rmdir(folder)
            raise
        feedback.setProgress(100)
        return {
            p.OUTPUT_FOLDER: folder,
            p.ZONES: zones_id,
            p.EVOLUTION: evolution_id,
            p.REPORT: report_path,
            "PERIODS": len(series.periods),
            "TRACKS": series.tracks,
        }

    def survey_paths(self, parameters, context):
        """The reference's file and the later surveys' files, checked to exist."""
        paths = [self.point_cloud_path(parameters, p.REFERENCE, context)]
        paths += self.point_cloud_paths(parameters, p.EPOCHS, context)
        if len(paths) < 2:
            raise QgsProcessingException(
                self.tr("Give at least one later survey (EPOCHS) to compare with the reference.")
            )
        for path in paths:
            if not os.path.isfile(path):
                raise QgsProcessingException(
                    self.tr("The survey file {} does not exist. Check the path.").format(path)
                )
        return paths

    def check_folder(self, folder):
        """Refuse, before any work, a folder for the period clouds that is a file or lies
        below one."""
        parent = os.path.abspath(folder)
        while not os.path.exists(parent) and os.path.dirname(parent) != parent:
            parent = os.path.dirname(parent)
        if not os.path.isdir(parent):
            raise QgsProcessingException(
                self.tr(
                    "The folder for the period clouds {} cannot be made: {} is a file. Choose "
                    "a folder."
                ).format(folder, parent)
            )

    def run_series(self, folder, paths, dates, settings, parameters, context, feedback):
        """The series (see workflow.steps.run_change_series), its period clouds written
        into ``folder`` in the run's output transaction."""
        from slopechange.io import current_transaction
        from slopechange.workflow.change_series import SeriesFiles, run_change_series

        source = self.parameterAsSource(parameters, p.STABLE_AREAS, context)
        areas = {}

        def stable_areas(survey):
            if survey.crs_wkt not in areas:
                areas[survey.crs_wkt] = read_stable_areas(source, survey, context, feedback)
            return areas[survey.crs_wkt]

        files = SeriesFiles(
            self.crs_resolver(parameters, context),
            folder,
            lambda path: current_transaction().written_path(path),
            stable_areas,
        )
        run = p.read_scaling_parameters(self, parameters, context)
        return run_change_series(
            paths, dates, settings, run, files, FeedbackLog(feedback), self.progress(feedback)
        )

    def write_zones(self, parameters, context, series, factor):
        """All periods' zones in one layer, with their period and track."""
        from slopechange.workflow import PERIOD_FIELDS, ZONE_FIELDS, period_attributes

        fields = fields_of({**PERIOD_FIELDS, **ZONE_FIELDS})

        def features():
            for period, zones, ids, survey, lod in zip(
                series.periods, series.zones, series.track_ids, series.surveys, series.lods
            ):
                for zone, track in zip(zones, ids):
                    extra = period_attributes(period, track)
                    yield zone_feature(fields, zone, survey, lod, factor, extra)

        zones_id = self.write_layer(
            parameters,
            p.ZONES,
            context,
            fields,
            POLYGON_Z,
            qgis_crs(series.surveys[0]),
            features(),
        )
        style_zones(zones_id, context)
        return zones_id
