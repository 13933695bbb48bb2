"""Processing algorithm ``slopechange:morphometry`` (thesis 4.1.2.1, Routine 1 first half)."""

from . import parameters as p
from .base import FeedbackLog, SlopeChangeAlgorithm, style_on_load


class MorphometryAlgorithm(SlopeChangeAlgorithm):
    """Best-fit plane of every point's neighbourhood cube: normal, azimuth, slope, roughness."""

    ALGORITHM_ID = "morphometry"
    DISPLAY_NAME = "Morphometry"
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
        import numpy as np

        from slopechange.io import write_point_cloud
        from slopechange.workflow import compute_morphometry, morphometry_report
        from slopechange.workflow.tiled import MORPHOMETRY_BYTES_PER_POINT

        settings = p.read_normal_parameters(self, parameters, context)
        output_path = self.point_cloud_output(parameters, p.OUTPUT, context)
        report_path = self.parameterAsFileOutput(parameters, p.REPORT, context)
        input_path = self.point_cloud_path(parameters, p.INPUT, context)
        self.check_outputs(parameters, context, [input_path], [p.OUTPUT])
        progress = self.progress(feedback)
        tiled = p.read_scaling_parameters(self, parameters, context)
        if self.runs_in_tiles(
            [input_path], MORPHOMETRY_BYTES_PER_POINT, tiled, output_path, feedback
        ):
            return self.run_in_tiles(
                parameters, context, feedback, input_path, output_path, settings, tiled
            )

        feedback.pushInfo(self.tr("Reading {}").format(input_path))
        survey = self.survey(
            input_path, "input", parameters, context, feedback, progress.sub(0, 0.1)
        )
        feedback.pushInfo(self.tr("{:,} points").format(survey.cloud.n))
        log = FeedbackLog(feedback)
        attributes = compute_morphometry(survey, settings, log, progress.sub(0.1, 0.85))
        feedback.pushInfo(self.tr("Writing {}").format(output_path))
        write_point_cloud(
            output_path,
            survey.cloud,
            attributes,
            metadata={"algorithm": "morphometry", **settings.metadata()},
            crs_wkt=survey.crs_wkt,
            progress=progress.sub(0.85, 0.98),
        )
        style_on_load(context, output_path, "slope.qml")
        if report_path:
            morphometry_report(input_path, settings, attributes).write(report_path)
        feedback.setProgress(100)
        return {
            p.OUTPUT: output_path,
            p.REPORT: report_path,
            "POINTS": survey.cloud.n,
            "NO_DATA_POINTS": int(np.isnan(attributes["normal_x"]).sum()),
        }

    def run_in_tiles(self, parameters, context, feedback, input_path, output_path, settings, tiled):
        """Morphometry of a survey too large for memory, tile by tile (see workflow.tiled)."""
        from slopechange.workflow import check_planes, morphometry_report
        from slopechange.workflow.tiled import morphometry_tiled

        report_path = self.parameterAsFileOutput(parameters, p.REPORT, context)
        survey = self.header_survey(input_path, "input", parameters, context, feedback)
        metadata = {"algorithm": "morphometry", **settings.metadata()}
        summary = morphometry_tiled(
            survey, output_path, settings, tiled, metadata, self.progress(feedback)
        )
        self.log_tiles(summary, feedback)
        check_planes(summary.points, summary.counts, settings, FeedbackLog(feedback))
        style_on_load(context, output_path, "slope.qml")
        if report_path:
            morphometry_report(input_path, settings, summary.sample).write(report_path)
        feedback.setProgress(100)
        return {
            p.OUTPUT: output_path,
            p.REPORT: report_path,
            "POINTS": summary.points,
            "NO_DATA_POINTS": summary.counts["no_data"],
        }
