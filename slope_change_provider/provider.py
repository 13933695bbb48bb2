"""The Slope Change Processing provider (id ``slopechange``)."""

import configparser
import os

from qgis.core import QgsProcessingModelAlgorithm, QgsProcessingProvider
from qgis.PyQt.QtCore import QCoreApplication
from qgis.PyQt.QtGui import QIcon

from .resources import ICON_PATH, PLUGIN_DIR, WORKFLOW_MODEL


def plugin_version():
    """The ``version`` of metadata.txt."""
    metadata = configparser.ConfigParser()
    metadata.read(os.path.join(PLUGIN_DIR, "metadata.txt"), encoding="utf-8")
    return metadata.get("general", "version", fallback="")


class SlopeChangeProvider(QgsProcessingProvider):
    """Morphometry, Normal Distance, Level of Detection, Cluster Zones and the workflow."""

    def id(self):
        return "slopechange"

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

        from ..algorithms.parameters import DASK_SCHEDULER_SETTING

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

        from ..algorithms.parameters import DASK_SCHEDULER_SETTING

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

    def defaultPointCloudFileExtension(self):
        # COPC loads as a point cloud layer in every QGIS build, with or without PDAL.
        return "copc.laz"

    def supportedOutputPointCloudLayerExtensions(self):
        return ["copc.laz", "las", "laz", "txt"]

    def defaultVectorFileExtension(self, hasGeometry=True):
        return "gpkg"


class WorkflowModel(QgsProcessingModelAlgorithm):
    """The shipped workflow model under a stable id, ``slopechange:workflow``."""

    @classmethod
    def from_file(cls, path):
        """The model stored in ``path`` (a .model3 file)."""
        model = cls()
        model.fromFile(path)
        model.setSourceFilePath(path)
        model.updateDestinationParameters()  # the model's outputs, for help and qgis_process
        return model

    def name(self):
        return "workflow"

    def checkParameterValues(self, parameters, context):
        """Refuse, before step 1, a number out of range and any output that could not be
        written (a report that is not HTML, a folder, a missing or read-only folder), so
        that no step runs for nothing and no step's output is left by a later refusal."""
        from ..algorithms.base import destinations_problem, numbers_problem

        names = [definition.name() for definition in self.destinationParameterDefinitions()]
        problem = numbers_problem(self, parameters) or destinations_problem(
            self, parameters, context, names
        )
        if problem:
            return False, problem
        return super().checkParameterValues(parameters, context)

    def displayName(self):
        return QCoreApplication.translate("WorkflowModel", "Slope change workflow (model)")

    def createInstance(self):
        return WorkflowModel.from_file(self.sourceFilePath())
