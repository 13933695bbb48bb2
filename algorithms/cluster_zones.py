"""Processing algorithm ``slopechange:clusterzones`` (thesis 4.3, Routine 2)."""

from ..slope_change_provider import parameters as p
from ..slope_change_provider.base import SlopeChangeAlgorithm
from ..slope_change_provider.compat import POLYGON_LAYER, POLYGON_Z
from ..slope_change_provider.layers import fields_of, style_zones, zone_feature
from ..slope_change_provider.surveys import FeedbackLog, qgis_crs


class ClusterZonesAlgorithm(SlopeChangeAlgorithm):
    """Significant change grouped into zones, each a polygon with its true surface area."""

    ALGORITHM_ID = "clusterzones"
    DISPLAY_NAME = "Cluster Zones"
    GROUP = "change"
    TAGS = "cluster,zones,hazard map,detachment,deformation,area,volume,rockfall,landslide"

    def initAlgorithm(self, config=None):
        from qgis.core import QgsProcessingParameterFeatureSink

        self.add_point_cloud_input(p.INPUT, self.tr("Normal Distance output"))
        p.add_field_parameter(self, p.INPUT)
        self.add_length(p.LOD, self.tr("Level of detection (m)"), 0.1, minimum=0.0)
        p.add_clustering_parameters(self)
        self.add_crs_override()
        p.add_scaling_parameters(self)
        self.addParameter(
            QgsProcessingParameterFeatureSink(p.ZONES, self.tr("Zones"), POLYGON_LAYER)
        )
        self.add_point_cloud_output(p.OUTPUT, self.tr("Cloud with zone_id"), optional=True)
        self.add_report_output()
        self.add_number_outputs(
            {
                "ZONE_COUNT": self.tr("Zones"),
                "NEGATIVE_ZONES": self.tr("Negative zones (detachment / depletion)"),
                "POSITIVE_ZONES": self.tr("Positive zones (deformation / accumulation)"),
                "NEGATIVE_AREA": self.tr("Total area of the negative zones (m²)"),
                "POSITIVE_AREA": self.tr("Total area of the positive zones (m²)"),
                "NEGATIVE_VOLUME": self.tr("Total volume of the negative zones (m³)"),
                "POSITIVE_VOLUME": self.tr("Total volume of the positive zones (m³)"),
            }
        )

    def run_algorithm(self, parameters, context, feedback):
        from slopechange.workflow import ZONE_FIELDS
        from slopechange.workflow.steps import Outputs, run_cluster_zones

        input_path = self.point_cloud_path(parameters, p.INPUT, context)
        self.check_outputs(parameters, context, [input_path], [p.OUTPUT, p.ZONES])
        field = p.read_field(self, parameters, context)
        lod = self.parameterAsDouble(parameters, p.LOD, context)
        settings = p.read_clustering_parameters(self, parameters, context)
        output_path = self.point_cloud_output(parameters, p.OUTPUT, context, required=False)
        report_path = self.parameterAsFileOutput(parameters, p.REPORT, context)
        run = p.read_scaling_parameters(self, parameters, context)
        survey = self.header_survey(input_path, "input", parameters, context, feedback)
        fields = fields_of(ZONE_FIELDS)
        with self.layer_sink(
            parameters, p.ZONES, context, fields, POLYGON_Z, qgis_crs(survey)
        ) as sink:
            done = run_cluster_zones(
                survey,
                lod,
                field,
                settings,
                run,
                Outputs(output_path, report_path),
                FeedbackLog(feedback),
                self.progress(feedback),
                on_zone=lambda zone: sink.add(
                    zone_feature(fields, zone, survey, lod, settings.factor)
                ),
            )
        style_zones(sink.id, context)
        feedback.setProgress(100)
        return {
            p.ZONES: sink.id,
            p.OUTPUT: output_path,
            p.REPORT: report_path,
            "ZONE_COUNT": len(done.result.zones),
            **done.totals,
        }
