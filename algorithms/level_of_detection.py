"""Processing algorithm ``slopechange:levelofdetection`` (thesis 4.2 and 5.1.4.3)."""

from ..slope_change_provider import parameters as p
from ..slope_change_provider.base import SlopeChangeAlgorithm
from ..slope_change_provider.layers import read_stable_areas
from ..slope_change_provider.styles import style_on_load
from ..slope_change_provider.surveys import FeedbackLog


class LevelOfDetectionAlgorithm(SlopeChangeAlgorithm):
    """The threshold between real change and noise, from areas known to be stable."""

    ALGORITHM_ID = "levelofdetection"
    DISPLAY_NAME = "Level of Detection"
    GROUP = "change"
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
        from slopechange.workflow.steps import Outputs, run_level_of_detection

        settings = p.read_lod_parameters(self, parameters, context)
        output_path = self.point_cloud_output(parameters, p.OUTPUT, context, required=False)
        report_path = self.parameterAsFileOutput(parameters, p.REPORT, context)
        input_path = self.point_cloud_path(parameters, p.INPUT, context)
        stable_path = self.layer_path(parameters, p.STABLE_AREAS, context)
        self.check_outputs(parameters, context, [input_path, stable_path], [p.OUTPUT])
        run = p.read_scaling_parameters(self, parameters, context)
        survey = self.header_survey(input_path, "input", parameters, context, feedback)
        source = self.parameterAsSource(parameters, p.STABLE_AREAS, context)
        areas = read_stable_areas(source, survey, context, feedback)
        done = run_level_of_detection(
            survey,
            areas,
            settings,
            run,
            Outputs(output_path, report_path),
            FeedbackLog(feedback),
            self.progress(feedback),
        )
        return self.results(context, feedback, output_path, report_path, done.result)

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
