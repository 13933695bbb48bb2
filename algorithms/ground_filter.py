"""Processing algorithm ``slopechange:groundfilter``: ground and the rest of a bare or
vegetated 2.5D slope, with no training (SMRF, Pingel et al. 2013)."""

from ..slope_change_provider import parameters as p
from ..slope_change_provider.base import SlopeChangeAlgorithm
from ..slope_change_provider.styles import style_on_load
from ..slope_change_provider.surveys import FeedbackLog


class GroundFilterAlgorithm(SlopeChangeAlgorithm):
    """Classification 2 for the ground, 1 for the rest, and the height above the ground."""

    ALGORITHM_ID = "groundfilter"
    DISPLAY_NAME = "Ground Filter"
    GROUP = "preparation"
    TAGS = "ground,vegetation,filter,smrf,csf,classification,dtm,bare earth,point cloud"

    def initAlgorithm(self, config=None):
        self.add_point_cloud_input(p.INPUT, self.tr("Point cloud (survey)"))
        p.add_ground_parameters(self)
        self.add_crs_override()
        p.add_scaling_parameters(self)
        self.add_point_cloud_output(p.OUTPUT, self.tr("Classified cloud (2 ground, 1 other)"))
        self.add_report_output()
        self.add_number_outputs(
            {"GROUND_POINTS": self.tr("Ground points"), "OTHER_POINTS": self.tr("Other points")}
        )

    def run_algorithm(self, parameters, context, feedback):
        from slopechange.workflow.tiled import run_step
        from slopechange.workflow.vegetation import (
            GROUND_BYTES_PER_POINT,
            GROUND_DTYPES,
            GroundFilterStep,
            ground_report,
        )

        settings = p.read_ground_parameters(self, parameters, context)
        output_path = self.point_cloud_output(parameters, p.OUTPUT, context)
        report_path = self.parameterAsFileOutput(parameters, p.REPORT, context)
        input_path = self.point_cloud_path(parameters, p.INPUT, context)
        self.check_outputs(parameters, context, [input_path], [p.OUTPUT])
        progress = self.progress(feedback)
        log = FeedbackLog(feedback)
        run = p.read_scaling_parameters(self, parameters, context)
        survey = self.header_survey(input_path, "input", parameters, context, feedback)
        metadata = {"algorithm": "groundfilter", **settings.metadata()}
        step = GroundFilterStep(settings)
        summary = run_step(
            step,
            [survey],
            [step.halo_m],
            output_path,
            GROUND_DTYPES,
            metadata,
            run,
            GROUND_BYTES_PER_POINT,
            log,
            progress.sub(0.0, 0.98),
        )
        counts = summary.counts
        log.info(
            self.tr("{:,} ground points, {:,} other points").format(
                counts["ground"], counts["other"]
            )
        )
        style_on_load(context, output_path, "classes.qml")
        if report_path:
            classes = {"2": counts["ground"], "1": counts["other"]}
            ground_report(input_path, settings, classes, summary.sample).write(report_path)
        feedback.setProgress(100)
        return {
            p.OUTPUT: output_path,
            p.REPORT: report_path,
            "GROUND_POINTS": counts["ground"],
            "OTHER_POINTS": counts["other"],
        }
