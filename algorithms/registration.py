"""Processing algorithm ``slopechange:registration`` (thesis 2, 5.1.2): co-registration of a
survey onto the reference by ICP on stable areas."""

from qgis.core import QgsProcessingOutputString, QgsProcessingParameterFileDestination

from ..slope_change_provider import parameters as p
from ..slope_change_provider.base import SlopeChangeAlgorithm
from ..slope_change_provider.layers import read_stable_areas
from ..slope_change_provider.surveys import FeedbackLog


class RegistrationAlgorithm(SlopeChangeAlgorithm):
    """Move the compared survey onto the reference, fitted on the stable areas."""

    ALGORITHM_ID = "registration"
    DISPLAY_NAME = "Co-registration on Stable Areas"
    GROUP = "preparation"
    TAGS = "registration,icp,alignment,co-registration,stable areas,point cloud,lidar,transform"

    def initAlgorithm(self, config=None):
        self.add_point_cloud_input(p.REFERENCE, self.tr("Reference cloud (stays in place)"))
        self.add_point_cloud_input(p.COMPARED, self.tr("Compared cloud (the survey to move)"))
        p.add_polygons_parameter(
            self,
            p.STABLE_AREAS,
            self.tr("Stable areas (polygons; empty: the whole overlap, robustly)"),
        )
        p.add_registration_parameters(self)
        p.add_initial_transform_parameter(self)
        self.add_crs_override()
        p.add_scaling_parameters(self)
        self.add_point_cloud_output(p.OUTPUT, self.tr("Registered (moved) compared cloud"))
        self.addParameter(
            QgsProcessingParameterFileDestination(
                p.TRANSFORM,
                self.tr("Transformation (4×4 text, CloudCompare's layout)"),
                fileFilter=self.tr("Text files (*.txt)"),
                optional=True,
                createByDefault=True,
            )
        )
        self.add_report_output()
        self.add_number_outputs(
            {
                p.RMS_BEFORE: self.tr("RMS of the stable residuals before (m)"),
                p.RMS_AFTER: self.tr("RMS of the stable residuals after (m)"),
                p.REGISTRATION_ERROR: self.tr(
                    "Registration error (m), for Normal Distance's REGISTRATION_ERROR"
                ),
                "ITERATIONS": self.tr("Iterations"),
                "FITTED_POINTS": self.tr("Points that drove the fit"),
            }
        )
        # a model's expressions see text and number outputs, not point cloud ones (QGIS 3.40):
        # the workflow model's Normal Distance reads the registered survey from this
        self.addOutput(
            QgsProcessingOutputString(
                p.REGISTERED_PATH, self.tr("File of the registered cloud (for models)")
            )
        )

    def run_algorithm(self, parameters, context, feedback):
        from slopechange.io import write_point_cloud
        from slopechange.workflow import coregister, moved_metadata
        from slopechange.workflow.tiled import (
            fits_one_tile,
            load_survey,
            log_plan,
            log_tiles,
            scratch_folder,
            survey_points,
        )
        from slopechange.workflow.tiled_registration import (
            IN_MEMORY_BYTES_PER_POINT,
            coregister_tiled,
            write_moved_tiled,
        )

        settings = p.read_registration_parameters(self, parameters, context)
        output_path = self.point_cloud_output(parameters, p.OUTPUT, context)
        reference_path = self.point_cloud_path(parameters, p.REFERENCE, context)
        compared_path = self.point_cloud_path(parameters, p.COMPARED, context)
        stable_path = self.layer_path(parameters, p.STABLE_AREAS, context)
        self.check_outputs(
            parameters,
            context,
            [reference_path, compared_path, stable_path],
            [p.OUTPUT, p.TRANSFORM],
        )
        progress = self.progress(feedback)
        log = FeedbackLog(feedback)
        tiled = p.read_scaling_parameters(self, parameters, context)
        paths = [reference_path, compared_path]
        reference, compared = (
            self.header_survey(path, label, parameters, context, feedback)
            for path, label in zip(paths, ("reference", "compared"))
        )
        points = max(survey_points(survey) for survey in (reference, compared))
        source = self.parameterAsSource(parameters, p.STABLE_AREAS, context)
        if fits_one_tile(points, IN_MEMORY_BYTES_PER_POINT, tiled, output_path):
            reference = load_survey(reference, log, progress.sub(0.0, 0.05))
            compared = load_survey(compared, log, progress.sub(0.05, 0.1))
            areas = read_stable_areas(source, compared, context, feedback)
            result = coregister(reference, compared, areas, settings, log, progress.sub(0.1, 0.85))
            write_point_cloud(
                output_path,
                result.moved.cloud,
                {},
                metadata=moved_metadata(compared.cloud, reference_path, settings, result.fit),
                crs_wkt=compared.crs_wkt,
                progress=progress.sub(0.85, 0.98),
            )
            return self.finish(parameters, context, feedback, paths, settings, result)
        log_plan(points, tiled, log)
        areas = read_stable_areas(source, compared, context, feedback)
        with scratch_folder([output_path]) as folder:
            result = coregister_tiled(
                reference, compared, areas, settings, tiled, folder, log, progress.sub(0, 0.6)
            )
        metadata = moved_metadata(compared.cloud, paths[0], settings, result.fit)
        summary = write_moved_tiled(
            compared, result.matrix_file, output_path, metadata, tiled, progress.sub(0.6, 0.98)
        )
        log_tiles(summary, log)
        return self.finish(parameters, context, feedback, paths, settings, result)

    def finish(self, parameters, context, feedback, paths, settings, result):
        """The TRANSFORM file, the report and the results of a run (in memory or tiled)."""
        from slopechange.io import atomic_destination
        from slopechange.workflow import registration_report, transform_text

        output_path = self.point_cloud_output(parameters, p.OUTPUT, context)
        transform_path = self.parameterAsFileOutput(parameters, p.TRANSFORM, context)
        report_path = self.parameterAsFileOutput(parameters, p.REPORT, context)
        fit = result.fit
        if transform_path:
            with atomic_destination(transform_path) as temporary:
                with open(temporary, "w", encoding="utf-8") as handle:
                    handle.write(transform_text(result.matrix_file))
        if report_path:
            source_text = f"{paths[1]} → {paths[0]}"
            registration_report(source_text, settings, result).write(report_path)
        feedback.setProgress(100)
        return {
            p.OUTPUT: output_path,
            p.REGISTERED_PATH: output_path,
            p.TRANSFORM: transform_path,
            p.REPORT: report_path,
            p.RMS_BEFORE: fit.rms_before,
            p.RMS_AFTER: fit.rms_after,
            p.REGISTRATION_ERROR: fit.registration_error,
            "ITERATIONS": fit.iterations,
            "FITTED_POINTS": fit.driving_points,
        }
