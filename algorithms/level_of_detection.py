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
        from ..slope_change_provider.workflow import level_of_detection, lod_report

        settings = p.read_lod_parameters(self, parameters, context)
        output_path = self.point_cloud_output(parameters, p.OUTPUT, context, required=False)
        report_path = self.parameterAsFileOutput(parameters, p.REPORT, context)
        input_path = self.point_cloud_path(parameters, p.INPUT, context)
        stable_path = self.layer_path(parameters, p.STABLE_AREAS, context)
        self.check_outputs(parameters, context, [input_path, stable_path], [p.OUTPUT])
        progress = self.progress(feedback)

        survey = self.survey(
            input_path, "input", parameters, context, feedback, progress.sub(0, 0.3)
        )
        source = self.parameterAsSource(parameters, p.STABLE_AREAS, context)
        areas = read_stable_areas(source, survey, context, feedback)
        values, stable, result = level_of_detection(
            survey, areas, settings, FeedbackLog(feedback), progress.sub(0.3, 0.6)
        )
        if output_path:
            self.write_flags(output_path, survey, settings, values, stable, result, progress)
        style_on_load(context, output_path, "distance.qml", lod=result.lod)
        if report_path:
            lod_report(input_path, settings, result, values[stable.inside]).write(report_path)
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

    def write_flags(self, path, survey, settings, values, stable, result, progress):
        """The cloud with the (bias-corrected) distances and its stable and significant flags."""
        import numpy as np

        from ..slope_change_provider.io import write_point_cloud

        corrected = result.corrected(values)
        write_point_cloud(
            path,
            survey.cloud,
            {
                settings.field: corrected.astype(np.float32),
                "stable": stable.inside.astype(np.uint8),
                "significant": (np.abs(np.nan_to_num(corrected)) > result.lod).astype(np.uint8),
            },
            metadata={
                **survey.cloud.metadata,
                "level_of_detection": result.lod,
                "lod_field": settings.field,
            },
            crs_wkt=survey.crs_wkt,
            progress=progress.sub(0.6, 0.95),
        )
