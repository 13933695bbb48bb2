"""Processing algorithm ``slopechange:clusterzones`` (thesis 4.3, Routine 2)."""

from typing import NamedTuple

from . import parameters as p
from .base import FeedbackLog, SlopeChangeAlgorithm, qgis_crs
from .compat import POLYGON_LAYER, POLYGON_Z
from .layers import fields_of, style_zones, zone_feature


class _Run(NamedTuple):
    """What a run reads from its parameters."""

    field: str
    lod: float
    settings: object  # ZoneSettings
    input_path: str
    output_path: str
    report_path: str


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
        import numpy as np

        from slopechange.workflow import distance_values, find_zones
        from slopechange.workflow.tiled_zones import ZONES_BYTES_PER_POINT

        input_path = self.point_cloud_path(parameters, p.INPUT, context)
        self.check_outputs(parameters, context, [input_path], [p.OUTPUT, p.ZONES])
        job = _Run(
            p.read_field(self, parameters, context),
            self.parameterAsDouble(parameters, p.LOD, context),
            p.read_clustering_parameters(self, parameters, context),
            input_path,
            self.point_cloud_output(parameters, p.OUTPUT, context, required=False),
            self.parameterAsFileOutput(parameters, p.REPORT, context),
        )
        progress = self.progress(feedback)
        tiled = p.read_scaling_parameters(self, parameters, context)
        if self.runs_in_tiles(
            [input_path], ZONES_BYTES_PER_POINT, tiled, job.output_path, feedback
        ):
            return self.run_in_tiles(parameters, context, feedback, job, tiled)

        survey = self.survey(
            input_path, "input", parameters, context, feedback, progress.sub(0, 0.2)
        )
        values = distance_values(survey, job.field)
        log = FeedbackLog(feedback)
        result = find_zones(
            survey, values, job.lod, job.field, job.settings, log, progress.sub(0.2, 0.8)
        )
        zones_id = self.write_zones(parameters, context, survey, result, job)
        if job.output_path:
            from slopechange.io import write_point_cloud

            write_point_cloud(
                job.output_path,
                survey.cloud,
                {"zone_id": result.point_zone_id.astype(np.int32)},
                metadata=self.zone_id_metadata(survey, job),
                crs_wkt=survey.crs_wkt,
                progress=progress.sub(0.8, 0.95),
            )
        return self.results(feedback, job, zones_id, survey, result, values)

    def run_in_tiles(self, parameters, context, feedback, job, tiled):
        """Cluster Zones of a cloud too large for memory, tile by tile (see
        workflow.tiled_zones): the same zones, zone ids, numbers and report; each zone is
        written to the layer as soon as it is described."""
        from slopechange.workflow import ZONE_FIELDS
        from slopechange.workflow.tiled_zones import zones_in_tiles

        zones_path = self.parameterAsOutputLayer(parameters, p.ZONES, context) or ""
        progress = self.progress(feedback)
        survey = self.header_survey(job.input_path, "input", parameters, context, feedback)
        log = FeedbackLog(feedback)
        keep = bool(job.report_path)  # the report's distributions need the zones' values
        fields = fields_of(ZONE_FIELDS)
        with (
            self.scratch_folder([job.output_path, zones_path, job.report_path]) as folder,
            self.layer_sink(
                parameters, p.ZONES, context, fields, POLYGON_Z, qgis_crs(survey)
            ) as sink,
            zones_in_tiles(
                survey,
                job.lod,
                job.field,
                job.settings,
                tiled,
                log,
                folder,
                keep,
                progress.sub(0, 0.7),
                on_zone=lambda zone: sink.add(
                    zone_feature(fields, zone, survey, job.lod, job.settings.factor)
                ),
            ) as run,
        ):
            result = run.result
            if job.output_path:
                write_settings = {
                    "metadata": self.zone_id_metadata(survey, job),
                    "crs_wkt": survey.crs_wkt,
                }
                run.write_zone_ids(job.output_path, write_settings, progress.sub(0.7, 0.95))
        style_zones(sink.id, context)
        self.log_tiles(result, feedback)
        return self.results(feedback, job, sink.id, survey, result, result.zone_values)

    def write_zones(self, parameters, context, survey, result, job):
        """The zones layer (PolygonZ, the fields of ZONE_FIELDS), styled; its id."""
        from slopechange.workflow import ZONE_FIELDS

        fields = fields_of(ZONE_FIELDS)
        features = (
            zone_feature(fields, zone, survey, job.lod, job.settings.factor)
            for zone in result.zones
        )
        zones_id = self.write_layer(
            parameters, p.ZONES, context, fields, POLYGON_Z, qgis_crs(survey), features
        )
        style_zones(zones_id, context)
        return zones_id

    def zone_id_metadata(self, survey, job):
        """The zone_id cloud's metadata: the input's, with the clustering settings."""
        settings = {**job.settings.metadata(), "field": job.field, "lod": job.lod}
        return {**survey.cloud.metadata, "cluster_zones": settings}

    def results(self, feedback, job, zones_id, survey, result, values):
        """The report (``values``: the distances the zones' ``member_index`` index) and
        the outputs of a run."""
        from slopechange.workflow import zone_totals, zones_report

        totals = zone_totals(result.zones)
        if job.report_path:
            report = zones_report(
                job.input_path, job.settings, job.field, job.lod, result, totals, survey, values
            )
            report.write(job.report_path)
        feedback.setProgress(100)
        return {
            p.ZONES: zones_id,
            p.OUTPUT: job.output_path,
            p.REPORT: job.report_path,
            "ZONE_COUNT": len(result.zones),
            **totals,
        }
