"""Processing algorithm ``slopechange:morphometry`` (thesis 4.1.2.1, Routine 1 first half)."""

from ..slope_change_provider import parameters as p
from ..slope_change_provider.base import SlopeChangeAlgorithm
from ..slope_change_provider.styles import style_on_load
from ..slope_change_provider.surveys import FeedbackLog


class MorphometryAlgorithm(SlopeChangeAlgorithm):
    """Best-fit plane of every point's neighbourhood cube: normal, azimuth, slope, roughness."""

    ALGORITHM_ID = "morphometry"
    DISPLAY_NAME = "Morphometry"
    GROUP = "change"
    TAGS = "point cloud,lidar,normals,azimuth,dip direction,slope,roughness,density,svd,cliff"

    def initAlgorithm(self, config=None):
        self.add_point_cloud_input(p.INPUT, self.tr("Point cloud (reference survey)"))
        p.add_normal_parameters(self)
        self.add_crs_override()
        p.add_scaling_parameters(self)
        self.add_point_cloud_output(p.OUTPUT, self.tr("Morphometry"))
        self.add_report_output()
        self.add_number_outputs(
            {
                "POINTS": self.tr("Points"),
                "NO_DATA_POINTS": self.tr("Points with too few neighbours"),
            }
        )

    def run_algorithm(self, parameters, context, feedback):
        from slopechange.workflow.steps import Outputs, run_morphometry

        settings = p.read_normal_parameters(self, parameters, context)
        output_path = self.point_cloud_output(parameters, p.OUTPUT, context)
        report_path = self.parameterAsFileOutput(parameters, p.REPORT, context)
        input_path = self.point_cloud_path(parameters, p.INPUT, context)
        self.check_outputs(parameters, context, [input_path], [p.OUTPUT])
        run = p.read_scaling_parameters(self, parameters, context)
        survey = self.header_survey(input_path, "input", parameters, context, feedback)
        summary = run_morphometry(
            survey,
            settings,
            run,
            Outputs(output_path, report_path),
            FeedbackLog(feedback),
            self.progress(feedback),
        )
        style_on_load(context, output_path, "slope.qml")
        feedback.setProgress(100)
        return {
            p.OUTPUT: output_path,
            p.REPORT: report_path,
            "POINTS": summary.points,
            "NO_DATA_POINTS": summary.counts["no_data"],
        }
