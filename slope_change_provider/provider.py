"""The Slope Change Processing provider (id ``slopechange``)."""

import configparser
import datetime
import os

from qgis.core import (
    QgsApplication,
    QgsProcessingModelAlgorithm,
    QgsProcessingOutputHtml,
    QgsProcessingOutputNumber,
    QgsProcessingParameterPointCloudLayer,
    QgsProcessingProvider,
    QgsSettings,
)
from qgis.PyQt.QtCore import QCoreApplication, QTranslator
from qgis.PyQt.QtGui import QIcon

from slopechange import i18n

from .resources import ICON_PATH, PLUGIN_DIR, WORKFLOW_MODEL

#: the translators installed, kept alive (Qt does not own them)
_TRANSLATORS = []


def _tr(text):
    return QCoreApplication.translate("SlopeChange", text)


def qgis_locale():
    """The language QGIS runs in: the user's override (Settings > Options > General), else
    the system's, as QGIS itself decides (e.g. "it")."""
    settings = QgsSettings()
    if settings.value("locale/overrideFlag", False, type=bool):
        locale = settings.value("locale/userLocale", "", type=str)
    else:
        locale = QgsApplication.locale()
    return (locale or "en")[:2]


def install_translation():
    """Load i18n/slope_change_<language>.qm for the QGIS locale, once per process, and
    translate the core's texts (errors, log, reports) with it too; False when there is none
    (English, the source language). Called when the plugin and when the provider loads."""
    if _TRANSLATORS:
        return True
    language = qgis_locale()
    path = os.path.join(PLUGIN_DIR, "i18n", f"slope_change_{language}.qm")
    translator = QTranslator()
    if not os.path.isfile(path) or not translator.load(path):
        return False
    QCoreApplication.installTranslator(translator)
    _TRANSLATORS.append(translator)
    i18n.install_translator(_tr, language)
    return True


def translatable(text):
    """``text`` unchanged, marked for scripts/update_translations.py (translated when used)."""
    return text


def plugin_version():
    """The ``version`` of metadata.txt."""
    metadata = configparser.ConfigParser()
    metadata.read(os.path.join(PLUGIN_DIR, "metadata.txt"), encoding="utf-8")
    return metadata.get("general", "version", fallback="")


class SlopeChangeProvider(QgsProcessingProvider):
    """Morphometry, Normal Distance, Level of Detection, Cluster Zones and the workflow."""

    def id(self):
        return "slopechange"

    def tr(self, text):
        return _tr(text)

    def name(self):
        return self.tr("Slope change")

    def longName(self):
        return self.tr("Slope change {}").format(plugin_version())

    def versionInfo(self):
        return plugin_version()

    def icon(self):
        return QIcon(ICON_PATH)

    def svgIconPath(self):
        return ICON_PATH

    def load(self):
        """Register the provider's settings (the default Dask scheduler), then its
        algorithms."""
        from processing.core.ProcessingConfig import ProcessingConfig, Setting

        from .parameters import DASK_SCHEDULER_SETTING

        install_translation()
        ProcessingConfig.settingIcons[self.name()] = self.icon()
        ProcessingConfig.addSetting(
            Setting(
                self.name(),
                DASK_SCHEDULER_SETTING,
                self.tr("Dask scheduler address for large surveys (empty: this computer)"),
                "",
            )
        )
        ProcessingConfig.readSettings()
        self.refreshAlgorithms()
        return True

    def unload(self):
        from processing.core.ProcessingConfig import ProcessingConfig

        from .parameters import DASK_SCHEDULER_SETTING

        ProcessingConfig.removeSetting(DASK_SCHEDULER_SETTING)

    def loadAlgorithms(self):
        from ..algorithms import algorithm_classes

        for algorithm_class in algorithm_classes():
            self.addAlgorithm(algorithm_class())
        self.addAlgorithm(WorkflowModel.from_file(WORKFLOW_MODEL))

    def attach_models(self):
        """Load the workflow model again once the provider is registered: while the provider
        loads, the model's steps (this provider's algorithms) cannot be found yet, so its
        outputs would be missing from its help."""
        workflow = self.algorithm("workflow")
        if workflow is not None:
            workflow.fromFile(WORKFLOW_MODEL)
            workflow.updateDestinationParameters()
            workflow.add_number_results()

    def defaultPointCloudFileExtension(self):
        # COPC loads as a point cloud layer in every QGIS build, with or without PDAL.
        return "copc.laz"

    def supportedOutputPointCloudLayerExtensions(self):
        return ["copc.laz", "las", "laz", "txt"]

    def defaultVectorFileExtension(self, hasGeometry=True):
        return "gpkg"


#: the workflow's number results: name -> (step, the step's output, description)
NUMBER_RESULTS = {
    "LOD": ("level_of_detection", "LOD", translatable("Level of detection (m)")),
    "ZONE_COUNT": ("cluster_zones", "ZONE_COUNT", translatable("Zones")),
    "NEGATIVE_ZONES": (
        "cluster_zones",
        "NEGATIVE_ZONES",
        translatable("Negative zones (detachment)"),
    ),
    "POSITIVE_ZONES": (
        "cluster_zones",
        "POSITIVE_ZONES",
        translatable("Positive zones (bulge, deposit)"),
    ),
    "NEGATIVE_AREA": (
        "cluster_zones",
        "NEGATIVE_AREA",
        translatable("Total area of the negative zones (m²)"),
    ),
    "POSITIVE_AREA": (
        "cluster_zones",
        "POSITIVE_AREA",
        translatable("Total area of the positive zones (m²)"),
    ),
    "REGISTRATION_ERROR": (
        "registration",
        "REGISTRATION_ERROR",
        translatable("Registration error given to Normal Distance (m; 0 without registration)"),
    ),
}
#: the results of the optional steps when they were skipped: what the model used instead
SKIPPED_STEP_RESULTS = {"REGISTRATION_ERROR": 0.0}


class WorkflowModel(QgsProcessingModelAlgorithm):
    """The shipped workflow model under a stable id, ``slopechange:workflow``; its results
    also give the steps' numbers (:data:`NUMBER_RESULTS`)."""

    @classmethod
    def from_file(cls, path):
        """The model stored in ``path`` (a .model3 file)."""
        model = cls()
        model.fromFile(path)
        model.setSourceFilePath(path)
        model.updateDestinationParameters()  # the model's outputs, for help and qgis_process
        model.add_number_results()
        model.date_reports()
        return model

    def date_reports(self):
        """Give each HTML report output the date this instance was made, as the algorithms'
        reports have it (the Results Viewer names its entry after the output's description:
        "Morphometry report, 2026-05-14"); the dialog's labels keep the plain names."""
        today = datetime.date.today().isoformat()
        for output in self.outputDefinitions():
            if isinstance(output, QgsProcessingOutputHtml):
                output.setDescription(
                    _tr("{report}, {date}").format(report=output.description(), date=today)
                )

    def add_number_results(self):
        """Declare :data:`NUMBER_RESULTS` as outputs (a model declares only its files)."""
        for name, (_, _, description) in NUMBER_RESULTS.items():
            if self.outputDefinition(name) is None:
                self.addOutput(QgsProcessingOutputNumber(name, _tr(description)))

    def processAlgorithm(self, parameters, context, feedback):
        """Run the steps; the results add the level of detection, the zone counts, the
        total areas of the zones of each sign and the registration error used. The steps'
        outputs are one output transaction: when a step fails, the outputs of the steps
        before it are removed and the files they replaced are put back."""
        from slopechange.io import OutputTransaction

        with OutputTransaction() as transaction:
            results = super().processAlgorithm(parameters, context, feedback)
            transaction.commit()
        steps = context.modelResult().childResults()
        for name, (step, output, _) in NUMBER_RESULTS.items():
            if step in steps:
                results[name] = steps[step].outputs().get(output)
            elif name in SKIPPED_STEP_RESULTS:
                results[name] = SKIPPED_STEP_RESULTS[name]
        return results

    def shortHelpString(self):
        """resources/help/workflow.html, translated (the model's own help is its English)."""
        from .help import help_text

        return help_text(self.name())

    def name(self):
        return "workflow"

    def checkParameterValues(self, parameters, context):
        """Refuse, before step 1, a number out of range and any output that could not be
        written (a report that is not HTML, a folder, a missing or read-only folder), so
        that no step runs for nothing and no step's output is left by a later refusal."""
        from .checks import destinations_problem, numbers_problem, rejection

        names = [definition.name() for definition in self.destinationParameterDefinitions()]
        problem = numbers_problem(self, parameters) or destinations_problem(
            self, parameters, context, names
        )
        if problem:
            return False, problem
        for definition in self.parameterDefinitions():
            value = parameters.get(definition.name())
            if isinstance(definition, QgsProcessingParameterPointCloudLayer):
                if isinstance(value, str) and os.path.isfile(value):
                    continue  # a LAS/LAZ file, which QGIS without PDAL cannot open: the steps can
            if not definition.checkValueIsAcceptable(value, context):
                return False, rejection(definition, value)
        return True, ""

    def displayName(self):
        return _tr("Slope change workflow (model)")

    def createInstance(self):
        return WorkflowModel.from_file(self.sourceFilePath())
