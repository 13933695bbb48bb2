"""Processing algorithm ``slopechange:cleancloud`` (thesis 2, 5.1.2): a survey cleaned of
unwanted classes and returns, vegetation drawn by hand and outliers."""

import math

from . import parameters as p
from .base import FeedbackLog, SlopeChangeAlgorithm
from .layers import read_exclusion_areas

#: the count output of each removal reason (engine.cleaning.Reason names)
COUNT_OUTPUTS = {
    "KEPT": "Points kept",
    "CLASSIFICATION": "Removed: classification not kept",
    "RETURN": "Removed: return not kept",
    "EXCLUDED_AREA": "Removed: inside an exclusion area",
    "STATISTICAL_OUTLIER": "Removed: statistical outliers",
    "ISOLATED": "Removed: isolated points",
}


class CleanCloudAlgorithm(SlopeChangeAlgorithm):
    """Keep chosen classes and returns; remove exclusion areas, outliers and isolated points."""

    ALGORITHM_ID = "cleancloud"
    DISPLAY_NAME = "Clean Cloud"
    TAGS = "cleaning,filter,outlier,noise,sor,vegetation,classification,returns,point cloud"

    def initAlgorithm(self, config=None):
        self.add_point_cloud_input(p.INPUT, self.tr("Survey to clean"))
        p.add_cleaning_parameters(self)
        self.add_crs_override()
        p.add_scaling_parameters(self)
        self.add_point_cloud_output(p.OUTPUT, self.tr("Cleaned cloud"))
        self.add_point_cloud_output(
            p.REMOVED, self.tr("Removed points (with their reason)"), optional=True
        )
        self.add_report_output()
        self.add_number_outputs(
            {
                **{f"{name}_POINTS": self.tr(text) for name, text in COUNT_OUTPUTS.items()},
                "OUTLIER_LIMIT": self.tr("Limit of statistical outlier removal (m)"),
            }
        )

    def run_algorithm(self, parameters, context, feedback):
        from slopechange.io import write_point_cloud
        from slopechange.io.regions import cloud_extent
        from slopechange.workflow import clean_survey
        from slopechange.workflow.cleaning import check_neighbour_counts
        from slopechange.workflow.tiled_cleaning import cleaning_bytes_per_point

        settings = p.read_cleaning_parameters(self, parameters, context)
        output_path = self.point_cloud_output(parameters, p.OUTPUT, context)
        removed_path = self.point_cloud_output(parameters, p.REMOVED, context, required=False)
        input_path = self.point_cloud_path(parameters, p.INPUT, context)
        exclude_path = self.layer_path(parameters, p.EXCLUDE_AREAS, context)
        self.check_outputs(parameters, context, [input_path, exclude_path], [p.OUTPUT, p.REMOVED])
        check_neighbour_counts(settings, cloud_extent(input_path).point_count)
        progress = self.progress(feedback)
        tiled = p.read_scaling_parameters(self, parameters, context)
        bytes_per_point = cleaning_bytes_per_point(settings)
        outputs = [output_path, removed_path]
        if self.runs_in_tiles([input_path], bytes_per_point, tiled, outputs, feedback):
            return self.run_in_tiles(
                parameters, context, feedback, input_path, settings, tiled, outputs
            )

        survey = self.survey(
            input_path, "input", parameters, context, feedback, progress.sub(0.0, 0.2)
        )
        source = self.parameterAsSource(parameters, p.EXCLUDE_AREAS, context)
        areas = read_exclusion_areas(source, survey, context, feedback)
        cleaned = clean_survey(
            survey, settings, areas, FeedbackLog(feedback), progress.sub(0.2, 0.7)
        )
        metadata = {**survey.cloud.metadata, "cleaning": settings.metadata()}
        write_point_cloud(
            output_path,
            cleaned.kept,
            {},
            metadata=metadata,
            crs_wkt=survey.crs_wkt,
            progress=progress.sub(0.7, 0.9),
        )
        if removed_path:
            write_point_cloud(
                removed_path,
                cleaned.removed,
                {"reason": cleaned.removed_reason},
                metadata=metadata,
                crs_wkt=survey.crs_wkt,
                progress=progress.sub(0.9, 0.98),
            )
        return self.results(
            parameters, context, feedback, input_path, settings, cleaned.result, outputs
        )

    def run_in_tiles(self, parameters, context, feedback, input_path, settings, tiled, outputs):
        """Clean Cloud of a survey too large for memory, tile by tile (see
        workflow.tiled_cleaning): the same points kept and removed, counts and report."""
        from slopechange.workflow.tiled_cleaning import clean_tiled

        survey = self.header_survey(input_path, "input", parameters, context, feedback)
        source = self.parameterAsSource(parameters, p.EXCLUDE_AREAS, context)
        areas = read_exclusion_areas(source, survey, context, feedback)
        metadata = {**survey.cloud.metadata, "cleaning": settings.metadata()}
        cleaned = clean_tiled(
            survey,
            settings,
            areas,
            *outputs,
            tiled,
            metadata,
            FeedbackLog(feedback),
            self.progress(feedback),
        )
        self.log_tiles(cleaned.summary, feedback)
        return self.results(
            parameters, context, feedback, input_path, settings, cleaned.result, outputs
        )

    def results(self, parameters, context, feedback, input_path, settings, result, outputs):
        """The report (when asked) and the outputs of a run."""
        from slopechange.workflow import cleaning_report

        report_path = self.parameterAsFileOutput(parameters, p.REPORT, context)
        if report_path:
            cleaning_report(input_path, settings, result).write(report_path)
        feedback.setProgress(100)
        counts = {why.name: count for why, count in result.counts.items()}
        return {
            p.OUTPUT: outputs[0],
            p.REMOVED: outputs[1],
            p.REPORT: report_path,
            **{f"{name}_POINTS": counts[name] for name in COUNT_OUTPUTS},
            # None when statistical outlier removal is off
            "OUTLIER_LIMIT": None if math.isnan(result.outlier_limit) else result.outlier_limit,
        }
