"""Processing algorithm ``slopechange:levelofdetection`` (thesis 4.2 and 5.1.4.3)."""

from . import parameters as p
from .base import FeedbackLog, SlopeChangeAlgorithm, style_on_load
from .layers import read_stable_areas


class LevelOfDetectionAlgorithm(SlopeChangeAlgorithm):
    """The threshold between real change and noise, from areas known to be stable."""

    ALGORITHM_ID = "levelofdetection"
    DISPLAY_NAME = "Level of Detection"
    TAGS = "lod,level of detection,threshold,noise,stable areas,uncertainty,registration"

    def initAlgorithm(self, config=None):
        self.add_point_cloud_input(p.INPUT, self.tr("Normal Distance output"))
        p.add_lod_parameters(self, cloud=p.INPUT)
        self.add_crs_override()
        p.add_scaling_parameters(self)
        self.add_point_cloud_output(
            p.OUTPUT, self.tr("Cloud with stable and significant flags"), optional=True
        )
        self.add_report_output()
        self.add_number_outputs(
            {
                "LOD": self.tr("Level of detection (m)"),
                "STABLE_POINTS": self.tr("Stable points used"),
                "MEAN": self.tr("Mean stable distance (m)"),
                "STD": self.tr("Standard deviation of the stable distances (m)"),
                "RMSE": self.tr("RMSE of the stable distances (m)"),
            }
        )

    def run_algorithm(self, parameters, context, feedback):
        from slopechange.workflow import level_of_detection, lod_report
        from slopechange.workflow.tiled_zones import ZONES_BYTES_PER_POINT

        settings = p.read_lod_parameters(self, parameters, context)
        output_path = self.point_cloud_output(parameters, p.OUTPUT, context, required=False)
        report_path = self.parameterAsFileOutput(parameters, p.REPORT, context)
        input_path = self.point_cloud_path(parameters, p.INPUT, context)
        stable_path = self.layer_path(parameters, p.STABLE_AREAS, context)
        self.check_outputs(parameters, context, [input_path, stable_path], [p.OUTPUT])
        progress = self.progress(feedback)
        tiled = p.read_scaling_parameters(self, parameters, context)
        if self.runs_in_tiles([input_path], ZONES_BYTES_PER_POINT, tiled, output_path, feedback):
            return self.run_in_tiles(
                parameters, context, feedback, input_path, output_path, settings, tiled
            )

        survey = self.survey(
            input_path, "input", parameters, context, feedback, progress.sub(0, 0.3)
        )
        source = self.parameterAsSource(parameters, p.STABLE_AREAS, context)
        areas = read_stable_areas(source, survey, context, feedback)
        values, stable, result = level_of_detection(
            survey, areas, settings, FeedbackLog(feedback), progress.sub(0.3, 0.6)
        )
        if output_path:
            from slopechange.io import write_point_cloud

            write_point_cloud(
                output_path,
                survey.cloud,
                result.flags(settings.field, values, stable.inside),
                metadata=self.flags_metadata(survey, settings, result),
                crs_wkt=survey.crs_wkt,
                progress=progress.sub(0.6, 0.95),
            )
        if report_path:
            lod_report(input_path, settings, result, values[stable.inside]).write(report_path)
        return self.results(context, feedback, output_path, report_path, result)

    def run_in_tiles(self, parameters, context, feedback, input_path, output_path, settings, tiled):
        """Level of Detection of a cloud too large for memory, tile by tile (see
        workflow.tiled_zones): the same numbers, flagged cloud and report."""
        from slopechange.workflow import lod_report
        from slopechange.workflow.tiled_zones import (
            level_of_detection_tiled,
            write_flags_tiled,
        )

        report_path = self.parameterAsFileOutput(parameters, p.REPORT, context)
        progress = self.progress(feedback)
        survey = self.header_survey(input_path, "input", parameters, context, feedback)
        source = self.parameterAsSource(parameters, p.STABLE_AREAS, context)
        areas = read_stable_areas(source, survey, context, feedback)
        with self.scratch_folder([output_path, report_path]) as folder:
            result, stable_values, summary = level_of_detection_tiled(
                survey, areas, settings, tiled, FeedbackLog(feedback), folder, progress.sub(0, 0.5)
            )
        if output_path:
            metadata = self.flags_metadata(survey, settings, result)
            summary = write_flags_tiled(
                survey, areas, settings, result, output_path, tiled, metadata, progress.sub(0.5, 1)
            )
        self.log_tiles(summary, feedback)
        if report_path:
            lod_report(input_path, settings, result, stable_values).write(report_path)
        return self.results(context, feedback, output_path, report_path, result)

    def flags_metadata(self, survey, settings, result):
        """The flagged cloud's metadata: the input's, with the level of detection."""
        return {
            **survey.cloud.metadata,
            "level_of_detection": result.lod,
            "lod_field": settings.field,
        }

    def results(self, context, feedback, output_path, report_path, result):
        """The outputs of a run (the flagged cloud styled with the LoD band)."""
        style_on_load(context, output_path, "distance.qml", lod=result.lod)
        feedback.setProgress(100)
        return {
            p.OUTPUT: output_path,
            p.REPORT: report_path,
            "LOD": result.lod,
            "STABLE_POINTS": result.stable_points,
            "MEAN": result.mean,
            "STD": result.std,
            "RMSE": result.rmse,
        }
