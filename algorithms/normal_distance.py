"""Processing algorithm ``slopechange:normaldistance`` (thesis 4.1.2.2, Routine 1 second half)."""

from ..slope_change_provider import parameters as p
from ..slope_change_provider.base import SlopeChangeAlgorithm
from ..slope_change_provider.styles import style_on_load
from ..slope_change_provider.surveys import FeedbackLog


class NormalDistanceAlgorithm(SlopeChangeAlgorithm):
    """Signed change along the reference's normals, to the compared cloud's prism barycentre."""

    ALGORITHM_ID = "normaldistance"
    DISPLAY_NAME = "Normal Distance"
    GROUP = "change"
    TAGS = "point cloud,change detection,m3c2,distance,normal,prism,lidar,landslide,rockfall"

    def initAlgorithm(self, config=None):
        self.add_point_cloud_input(p.REFERENCE, self.tr("Reference cloud (e.g. first survey)"))
        self.add_point_cloud_input(p.COMPARED, self.tr("Compared cloud (e.g. later survey)"))
        p.add_distance_parameters(self)
        self.add_crs_override()
        p.add_scaling_parameters(self)
        self.add_point_cloud_output(p.OUTPUT, self.tr("Normal distances"))
        self.add_report_output()
        self.add_number_outputs(
            {
                "POINTS": self.tr("Reference points"),
                "NO_DATA_POINTS": self.tr("Points with an empty prism"),
                "SIGNIFICANT_POINTS": self.tr("Points with |d| > lod95"),
                "SIGNIFICANT_M3C2_POINTS": self.tr("Points with |d| > lod95_m3c2 (M3C2)"),
                "MEDIAN_DISTANCE": self.tr("Median distance"),
            }
        )

    def run_algorithm(self, parameters, context, feedback):
        from slopechange.workflow.steps import Outputs, run_normal_distance

        settings = p.read_distance_parameters(self, parameters, context)
        output_path = self.point_cloud_output(parameters, p.OUTPUT, context)
        report_path = self.parameterAsFileOutput(parameters, p.REPORT, context)
        paths = [
            self.point_cloud_path(parameters, name, context) for name in (p.REFERENCE, p.COMPARED)
        ]
        self.check_outputs(parameters, context, paths, [p.OUTPUT])
        run = p.read_scaling_parameters(self, parameters, context)
        reference, compared = (
            self.header_survey(path, label, parameters, context, feedback)
            for path, label in zip(paths, ("reference", "compared"))
        )
        result = run_normal_distance(
            reference,
            compared,
            settings,
            run,
            Outputs(output_path, report_path),
            FeedbackLog(feedback),
            self.progress(feedback),
        )
        self.log_summary(result.counts, feedback)
        style_on_load(context, output_path, "distance.qml")
        feedback.setProgress(100)
        return self.results(output_path, report_path, result.counts)

    def results(self, output_path, report_path, summary):
        """The algorithm's outputs from a run's summary (see workflow.change_summary)."""
        return {
            p.OUTPUT: output_path,
            p.REPORT: report_path,
            "POINTS": summary["points"],
            "NO_DATA_POINTS": summary["no_data"],
            "SIGNIFICANT_POINTS": summary["significant"],
            "SIGNIFICANT_M3C2_POINTS": summary["significant_m3c2"],
            "MEDIAN_DISTANCE": summary["median"],
        }

    def log_summary(self, summary, feedback):
        """Points without distance, the median and the significant points, in words."""
        n = max(summary["points"], 1)
        if summary["no_data"]:
            feedback.pushWarning(
                self.tr(
                    "{:,} of {:,} reference points found no compared point in their prism: "
                    "their distance is no-data (a gap, an occlusion, or change beyond ±Za/2)."
                ).format(summary["no_data"], summary["points"])
            )
        feedback.pushInfo(
            self.tr(
                "Median distance {:.3f} m; {:,} points significant (|distance| > lod95, its "
                "95 % uncertainty: {:.1%}; on unchanged ground under white noise 4.8–5.0 %) and "
                "{:,} beyond M3C2's mean-to-mean lod95_m3c2 ({:.1%}; for comparisons only: "
                "on the same unchanged ground it flags 61.7–89.1 %)"
            ).format(
                summary["median"],
                summary["significant"],
                summary["significant"] / n,
                summary["significant_m3c2"],
                summary["significant_m3c2"] / n,
            )
        )
