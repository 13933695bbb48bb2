"""The QGIS plugin object: registers the Slope Change Processing provider, loads the
translation of the QGIS locale and, at desktop start-up, offers to install missing packages."""

import subprocess

from qgis.core import Qgis, QgsApplication, QgsMessageLog, QgsTask
from qgis.PyQt.QtCore import QCoreApplication
from qgis.PyQt.QtWidgets import QPushButton

from . import dependencies
from .provider import SlopeChangeProvider, install_translation

#: the registered providers, kept alive here: QGIS holds only the C++ side, so a script that
#: drops the plugin object must not take the Python algorithms down with it
_REGISTERED = []


def _tr(text):
    return QCoreApplication.translate("SlopeChange", text)


class InstallTask(QgsTask):
    """Installs ``requirements`` with QGIS's own Python into the profile's packages folder,
    in the background; :attr:`output` keeps pip's last lines for the log."""

    def __init__(self, requirements):
        super().__init__(_tr("Installing the Python packages of Slope Change"), QgsTask.CanCancel)
        self.arguments = dependencies.install_arguments(requirements)
        self.output = ""

    def run(self):
        try:
            completed = subprocess.run(
                self.arguments, capture_output=True, text=True, timeout=1800, check=False
            )
        except (OSError, subprocess.TimeoutExpired) as error:
            self.output = str(error)
            return False
        self.output = (completed.stdout + completed.stderr)[-4000:]
        return completed.returncode == 0


class SlopeChangePlugin:
    """Adds the provider to the Processing registry (GUI and ``qgis_process``)."""

    def __init__(self, iface):
        self.iface = iface
        self.provider = None
        self.task = None
        install_translation()
        dependencies.add_packages_folder()  # where the installer puts laspy, lazrs and numba

    def initProcessing(self):
        """Register the provider once; ``qgis_process`` calls only this."""
        if self.provider is None:
            self.provider = SlopeChangeProvider()
            QgsApplication.processingRegistry().addProvider(self.provider)
            self.provider.attach_models()
            _REGISTERED.append(self.provider)

    def initGui(self):
        """Desktop start-up: the provider, and a notice when packages are missing."""
        self.initProcessing()
        missing = dependencies.missing_packages()
        if missing and self.iface is not None:
            self.show_missing_notice(missing)

    def show_missing_notice(self, missing):
        """A message-bar notice naming the missing packages, with an Install button."""
        bar = self.iface.messageBar()
        item = bar.createMessage(
            _tr("Slope Change"),
            _tr("needs the Python packages {}, which this QGIS cannot import.").format(
                ", ".join(missing)
            ),
        )
        button = QPushButton(_tr("Install"), item)
        button.clicked.connect(lambda: self.install(missing, item, button))
        item.layout().addWidget(button)
        bar.pushWidget(item, Qgis.MessageLevel.Warning)

    def install(self, missing, item=None, button=None):
        """Install ``missing`` in a background task; report the outcome in the message bar.
        Returns the task."""
        if button is not None:
            button.setEnabled(False)
        self.task = InstallTask(missing)
        self.task.taskCompleted.connect(lambda: self.installed(missing, item, True))
        self.task.taskTerminated.connect(lambda: self.installed(missing, item, False))
        QgsApplication.taskManager().addTask(self.task)
        return self.task

    def installed(self, missing, item, succeeded):
        """After the install task (main thread): the new packages made importable, and a
        message saying whether the algorithms can run now."""
        bar = self.iface.messageBar() if self.iface is not None else None
        if bar is not None and item is not None:
            bar.popWidget(item)
        dependencies.add_packages_folder()
        still_missing = dependencies.missing_packages()
        if succeeded and not still_missing:
            level = Qgis.MessageLevel.Success
            text = _tr("The packages are installed: the algorithms run now.")
        else:
            level = Qgis.MessageLevel.Critical
            QgsMessageLog.logMessage(self.task.output, "Slope Change", Qgis.MessageLevel.Info)
            text = _tr(
                "The installation failed (see the Slope Change log). Install by hand with: {}"
            ).format(dependencies.install_command(still_missing or missing))
        if bar is not None:
            bar.pushMessage(_tr("Slope Change"), text, level, 0)

    def unload(self):
        """Remove the provider when the plugin is disabled or reloaded."""
        if self.provider is not None:
            QgsApplication.processingRegistry().removeProvider(self.provider)
            _REGISTERED.remove(self.provider)
            self.provider = None
