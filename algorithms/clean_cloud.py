"""Processing algorithm ``slopechange:cleancloud`` (thesis 2, 5.1.2): a survey cleaned of
unwanted classes and returns, vegetation drawn by hand and outliers."""

import math

from ..slope_change_provider import parameters as p
from ..slope_change_provider.base import SlopeChangeAlgorithm
from ..slope_change_provider.layers import read_exclusion_areas
from ..slope_change_provider.surveys import FeedbackLog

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
    GROUP = "preparation"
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
        from slopechange.io.regions import cloud_extent
        from slopechange.workflow.cleaning import check_neighbour_counts
        from slopechange.workflow.steps import Outputs, run_clean_cloud

        settings = p.read_cleaning_parameters(self, parameters, context)
        output_path = self.point_cloud_output(parameters, p.OUTPUT, context)
        removed_path = self.point_cloud_output(parameters, p.REMOVED, context, required=False)
        report_path = self.parameterAsFileOutput(parameters, p.REPORT, context)
        input_path = self.point_cloud_path(parameters, p.INPUT, context)
        exclude_path = self.layer_path(parameters, p.EXCLUDE_AREAS, context)
        self.check_outputs(parameters, context, [input_path, exclude_path], [p.OUTPUT, p.REMOVED])
        check_neighbour_counts(settings, cloud_extent(input_path).point_count)
        run = p.read_scaling_parameters(self, parameters, context)
        survey = self.header_survey(input_path, "input", parameters, context, feedback)
        source = self.parameterAsSource(parameters, p.EXCLUDE_AREAS, context)
        areas = read_exclusion_areas(source, survey, context, feedback)
        cleaned = run_clean_cloud(
            survey,
            settings,
            areas,
            run,
            Outputs(output_path, report_path, removed_path),
            FeedbackLog(feedback),
            self.progress(feedback),
        )
        return self.results(output_path, removed_path, report_path, cleaned.result, feedback)

    def results(self, output_path, removed_path, report_path, result, feedback):
        """The outputs of a run."""
        feedback.setProgress(100)
        counts = {why.name: count for why, count in result.counts.items()}
        return {
            p.OUTPUT: output_path,
            p.REMOVED: removed_path,
            p.REPORT: report_path,
            **{f"{name}_POINTS": counts[name] for name in COUNT_OUTPUTS},
            # None when statistical outlier removal is off
            "OUTLIER_LIMIT": None if math.isnan(result.outlier_limit) else result.outlier_limit,
        }
