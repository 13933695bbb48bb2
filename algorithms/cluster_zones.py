"""Processing algorithm ``slopechange:clusterzones`` (thesis 4.3, Routine 2)."""

from . import parameters as p
from .base import FeedbackLog, SlopeChangeAlgorithm, qgis_crs
from .compat import POLYGON_LAYER, POLYGON_Z
from .layers import fields_of, style_zones, zone_feature


class ClusterZonesAlgorithm(SlopeChangeAlgorithm):
    """Significant change grouped into zones, each a polygon with its true surface area."""

    ALGORITHM_ID = "clusterzones"
    DISPLAY_NAME = "Cluster Zones"
    TAGS = "cluster,zones,hazard map,detachment,deformation,area,volume,rockfall,landslide"

    def initAlgorithm(self, config=None):
        from qgis.core import QgsProcessingParameterFeatureSink

        self.add_point_cloud_input(p.INPUT, self.tr("Normal Distance output"))
        p.add_field_parameter(self, p.INPUT)
        self.add_length(p.LOD, self.tr("Level of detection (m)"), 0.1, minimum=0.0)
        p.add_clustering_parameters(self)
        self.add_crs_override()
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
        import numpy as np

        from ..slope_change_provider.io import write_point_cloud
        from ..slope_change_provider.workflow import (
            ZONE_FIELDS,
            distance_values,
            find_zones,
            zone_totals,
            zones_report,
        )

        field = p.read_field(self, parameters, context)
        lod = self.parameterAsDouble(parameters, p.LOD, context)
        settings = p.read_clustering_parameters(self, parameters, context)
        input_path = self.point_cloud_path(parameters, p.INPUT, context)
        self.check_outputs(parameters, context, [input_path], [p.OUTPUT, p.ZONES])
        output_path = self.point_cloud_output(parameters, p.OUTPUT, context, required=False)
        report_path = self.parameterAsFileOutput(parameters, p.REPORT, context)
        progress = self.progress(feedback)

        survey = self.survey(
            input_path, "input", parameters, context, feedback, progress.sub(0, 0.2)
        )
        values = distance_values(survey, field)
        log = FeedbackLog(feedback)
        result = find_zones(survey, values, lod, field, settings, log, progress.sub(0.2, 0.8))

        fields = fields_of(ZONE_FIELDS)
        zones_id = self.write_layer(
            parameters,
            p.ZONES,
            context,
            fields,
            POLYGON_Z,
            qgis_crs(survey),
            (zone_feature(fields, zone, survey, lod, settings.factor) for zone in result.zones),
        )
        style_zones(zones_id, context)
        if output_path:
            write_point_cloud(
                output_path,
                survey.cloud,
                {"zone_id": result.point_zone_id.astype(np.int32)},
                metadata={
                    **survey.cloud.metadata,
                    "cluster_zones": {**settings.metadata(), "field": field, "lod": lod},
                },
                crs_wkt=survey.crs_wkt,
                progress=progress.sub(0.8, 0.95),
            )
        totals = zone_totals(result.zones)
        if report_path:
            report = zones_report(input_path, settings, field, lod, result, totals, survey, values)
            report.write(report_path)
        feedback.setProgress(100)
        return {
            p.ZONES: zones_id,
            p.OUTPUT: output_path,
            p.REPORT: report_path,
            "ZONE_COUNT": len(result.zones),
            **totals,
        }
