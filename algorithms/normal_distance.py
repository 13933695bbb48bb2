"""Processing algorithm ``slopechange:normaldistance`` (thesis 4.1.2.2, Routine 1 second half)."""

from qgis.core import QgsProcessingException

from . import parameters as p
from .base import FeedbackLog, SlopeChangeAlgorithm, style_on_load


class NormalDistanceAlgorithm(SlopeChangeAlgorithm):
    """Signed change along the reference's normals, to the compared cloud's prism barycentre."""

    ALGORITHM_ID = "normaldistance"
    DISPLAY_NAME = "Normal Distance"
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
        from slopechange.io import write_point_cloud
        from slopechange.workflow import (
            change_summary,
            distance_report,
            measure_change,
        )
        from slopechange.workflow.tiled import DISTANCE_BYTES_PER_POINT

        settings = p.read_distance_parameters(self, parameters, context)
        output_path = self.point_cloud_output(parameters, p.OUTPUT, context)
        report_path = self.parameterAsFileOutput(parameters, p.REPORT, context)
        reference_path = self.point_cloud_path(parameters, p.REFERENCE, context)
        compared_path = self.point_cloud_path(parameters, p.COMPARED, context)
        self.check_outputs(parameters, context, [reference_path, compared_path], [p.OUTPUT])
        progress = self.progress(feedback)
        tiled = p.read_scaling_parameters(self, parameters, context)
        paths = [reference_path, compared_path]
        if self.runs_in_tiles(paths, DISTANCE_BYTES_PER_POINT, tiled, output_path, feedback):
            return self.run_in_tiles(
                parameters, context, feedback, paths, output_path, settings, tiled
            )

        reference = self.survey(
            reference_path, "reference", parameters, context, feedback, progress.sub(0.0, 0.05)
        )
        compared = self.survey(
            compared_path, "compared", parameters, context, feedback, progress.sub(0.05, 0.1)
        )
        feedback.pushInfo(
            self.tr("Reference: {:,} points; compared: {:,} points").format(
                reference.cloud.n, compared.cloud.n
            )
        )
        log = FeedbackLog(feedback)
        attributes = measure_change(reference, compared, settings, log, progress.sub(0.1, 0.85))
        summary = change_summary(attributes, reference.cloud.n)
        self.log_summary(summary, feedback)
        write_point_cloud(
            output_path,
            reference.cloud,
            attributes,
            metadata={
                "algorithm": "normaldistance",
                "compared": compared_path,
                **settings.metadata(),
            },
            crs_wkt=reference.crs_wkt,
            progress=progress.sub(0.85, 0.98),
        )
        style_on_load(context, output_path, "distance.qml")
        if report_path:
            source = f"{reference_path} → {compared_path}"
            distance_report(source, settings, attributes).write(report_path)
        feedback.setProgress(100)
        return self.results(output_path, report_path, summary)

    def run_in_tiles(self, parameters, context, feedback, paths, output_path, settings, tiled):
        """Normal Distance of surveys too large for memory, tile by tile (workflow.tiled)."""
        import numpy as np

        from slopechange.workflow import check_same_crs, distance_report
        from slopechange.workflow.tiled import normal_distance_tiled

        report_path = self.parameterAsFileOutput(parameters, p.REPORT, context)
        reference, compared = (
            self.header_survey(path, label, parameters, context, feedback)
            for path, label in zip(paths, ("reference", "compared"))
        )
        check_same_crs(reference, compared)
        metadata = {"algorithm": "normaldistance", "compared": paths[1], **settings.metadata()}
        result = normal_distance_tiled(
            reference, compared, output_path, settings, tiled, metadata, self.progress(feedback)
        )
        self.log_tiles(result, feedback)
        if result.points == result.counts.get("no_data", 0):
            raise QgsProcessingException(
                self.tr(
                    "No reference point found any compared point in its prism: the clouds {} "
                    "and {} do not overlap. Check that both clouds are in the same CRS and cover "
                    "the same area, or lengthen the prism (Za)."
                ).format(*paths)
            )
        distances = result.sample.get("distance", np.zeros(0))
        summary = {
            **result.counts,
            "points": result.points,
            "median": float(np.nanmedian(distances)) if np.isfinite(distances).any() else None,
        }
        self.log_summary(summary, feedback)
        style_on_load(context, output_path, "distance.qml")
        if report_path:
            source = f"{paths[0]} → {paths[1]}"
            distance_report(source, settings, result.sample).write(report_path)
        feedback.setProgress(100)
        return self.results(output_path, report_path, summary)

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
