"""Processing algorithm ``slopechange:classifyvegetation``: vegetation told from ground and
rock by a classifier trained from examples, in the manner of CANUPO (Brodu & Lague 2012):
multi-scale dimensionality and the height above the ground."""

from qgis.core import (
    QgsProcessingParameterField,
    QgsProcessingParameterFile,
    QgsProcessingParameterFileDestination,
)

from ..slope_change_provider import parameters as p
from ..slope_change_provider.base import SlopeChangeAlgorithm
from ..slope_change_provider.layers import read_training_areas
from ..slope_change_provider.styles import style_on_load
from ..slope_change_provider.surveys import FeedbackLog


class ClassifyVegetationAlgorithm(SlopeChangeAlgorithm):
    """Classification 2 (ground, rock) or 3–5 (vegetation by height), with a confidence."""

    ALGORITHM_ID = "classifyvegetation"
    DISPLAY_NAME = "Classify Vegetation"
    GROUP = "preparation"
    TAGS = "vegetation,ground,rock,canupo,classification,dimensionality,multi-scale,training"

    def initAlgorithm(self, config=None):
        self.add_point_cloud_input(p.INPUT, self.tr("Point cloud to classify"))
        self.add_point_cloud_input(
            p.TRAINING_CLOUD,
            self.tr("Training cloud (classified: 2 ground or rock, 3 to 5 vegetation)"),
            optional=True,
        )
        p.add_polygons_parameter(
            self, p.TRAINING_AREAS, self.tr("Training areas (polygons over the input)")
        )
        self.addParameter(
            QgsProcessingParameterField(
                p.CLASS_FIELD,
                self.tr("Class field of the training areas (2 ground or rock, 3 to 5 vegetation)"),
                parentLayerParameterName=p.TRAINING_AREAS,
                optional=True,
            )
        )
        self.addParameter(
            QgsProcessingParameterFile(
                p.CLASSIFIER,
                self.tr("Saved classifier (instead of training examples)"),
                fileFilter=self.tr(p.CLASSIFIER_FILTER),
                optional=True,
            )
        )
        p.add_feature_parameters(self)
        self.add_crs_override()
        p.add_scaling_parameters(self)
        self.add_point_cloud_output(p.OUTPUT, self.tr("Classified cloud"))
        self.addParameter(
            QgsProcessingParameterFileDestination(
                p.CLASSIFIER_OUTPUT,
                self.tr("Trained classifier (to reuse on later surveys)"),
                fileFilter=self.tr(p.CLASSIFIER_FILTER),
                optional=True,
                createByDefault=False,
            )
        )
        self.add_report_output()
        self.add_number_outputs(
            {
                "GROUND_POINTS": self.tr("Ground or rock points"),
                "VEGETATION_POINTS": self.tr("Vegetation points"),
                "ACCURACY": self.tr("Cross-validated accuracy on the examples (0 to 1)"),
            }
        )

    def run_algorithm(self, parameters, context, feedback):
        from slopechange.workflow.tiled import (
            fits_one_tile,
            load_survey,
            run_step,
            survey_points,
        )
        from slopechange.workflow.vegetation import (
            CLASSIFY_BYTES_PER_POINT,
            CLASSIFY_DTYPES,
            ClassifyStep,
            classifier_report,
            save_classifier,
        )

        output_path = self.point_cloud_output(parameters, p.OUTPUT, context)
        saved_path = self.parameterAsFileOutput(parameters, p.CLASSIFIER_OUTPUT, context)
        report_path = self.parameterAsFileOutput(parameters, p.REPORT, context)
        input_path = self.point_cloud_path(parameters, p.INPUT, context)
        self.check_outputs(parameters, context, [input_path], [p.OUTPUT, p.CLASSIFIER_OUTPUT])
        progress = self.progress(feedback)
        log = FeedbackLog(feedback)
        run = p.read_scaling_parameters(self, parameters, context)
        survey = self.header_survey(input_path, "input", parameters, context, feedback)
        # read once here when one tile: the training on drawn areas needs the points too
        if fits_one_tile(survey_points(survey), CLASSIFY_BYTES_PER_POINT, run, output_path):
            survey = load_survey(survey, log, progress.sub(0, 0.1))
        classifier = self.classifier(parameters, context, feedback, survey, progress.sub(0.1, 0.4))
        if saved_path:
            save_classifier(classifier, saved_path)
        metadata = {"algorithm": "classifyvegetation", **classifier.settings}
        step = ClassifyStep(classifier)
        summary = run_step(
            step,
            [survey],
            [step.halo_m],
            output_path,
            CLASSIFY_DTYPES,
            metadata,
            run,
            CLASSIFY_BYTES_PER_POINT,
            log,
            progress.sub(0.4, 0.98),
        )
        counts = summary.counts
        ground = counts["2"]
        vegetation = sum(counts[code] for code in ("3", "4", "5"))
        log.info(
            self.tr("{:,} ground or rock points, {:,} vegetation points").format(ground, vegetation)
        )
        style_on_load(context, output_path, "classes.qml")
        if report_path:
            classifier_report(input_path, classifier, counts).write(report_path)
        feedback.setProgress(100)
        return {
            p.OUTPUT: output_path,
            p.CLASSIFIER_OUTPUT: saved_path or None,
            p.REPORT: report_path,
            "GROUND_POINTS": ground,
            "VEGETATION_POINTS": vegetation,
            "ACCURACY": classifier.training.get("cross_validated_accuracy"),
        }

    def classifier(self, parameters, context, feedback, survey, progress):
        """The saved classifier (CLASSIFIER), or one trained on TRAINING_CLOUD's classes or
        on the input's points in TRAINING_AREAS; exactly one of them must be given."""
        from slopechange.errors import ParameterError
        from slopechange.workflow.vegetation import (
            area_classes,
            load_classifier,
            train_classifier,
        )

        saved = self.parameterAsFile(parameters, p.CLASSIFIER, context)
        cloud = parameters.get(p.TRAINING_CLOUD) not in (None, "")
        areas = self.parameterAsSource(parameters, p.TRAINING_AREAS, context)
        given = [bool(saved), cloud, areas is not None]
        if sum(given) != 1:
            raise ParameterError(
                self.tr(
                    "Give exactly one source of the classes: a saved classifier (CLASSIFIER), "
                    "a classified training cloud (TRAINING_CLOUD) or training areas drawn over "
                    "the input (TRAINING_AREAS with CLASS_FIELD)."
                )
            )
        if saved:
            classifier = load_classifier(saved)
            feedback.pushInfo(self.tr("Classifier read from {}").format(saved))
            return classifier
        settings = p.read_feature_parameters(self, parameters, context)
        log = FeedbackLog(feedback)
        if cloud:
            path = self.point_cloud_path(parameters, p.TRAINING_CLOUD, context)
            training = self.survey(
                path, "training", parameters, context, feedback, progress.sub(0, 0.2)
            )
            classes = training.cloud.attributes.get("classification")
            if classes is None:
                raise ParameterError(
                    self.tr(
                        "The training cloud has no classification: classify its ground or rock "
                        "(2) and vegetation (3 to 5), or draw training areas instead."
                    )
                )
            return train_classifier(
                training.xyz_metres, classes, settings, log, True, progress.sub(0.2, 1.0)
            )
        if not survey.cloud.n:  # a tiled run reads the input's points for training here
            survey = self.survey(
                survey.cloud.source, "input", parameters, context, feedback, progress.sub(0, 0.2)
            )
        field = self.parameterAsString(parameters, p.CLASS_FIELD, context)
        polygons, codes = read_training_areas(areas, field, survey, context, feedback)
        classes = area_classes(survey, polygons, codes)
        return train_classifier(
            survey.xyz_metres, classes, settings, log, False, progress.sub(0.2, 1.0)
        )
