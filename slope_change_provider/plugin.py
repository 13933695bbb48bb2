"""The QGIS plugin object: registers the Slope Change Processing provider."""

from qgis.core import QgsApplication

from .dependencies import add_packages_folder
from .provider import SlopeChangeProvider

#: the registered providers, kept alive here: QGIS holds only the C++ side, so a script that
#: drops the plugin object must not take the Python algorithms down with it
_REGISTERED = []


class SlopeChangePlugin:
    """Adds the provider to the Processing registry (GUI and ``qgis_process``)."""

    def __init__(self, iface):
        self.iface = iface
        self.provider = None
        add_packages_folder()  # where the install command puts laspy, lazrs and numba

    def initProcessing(self):
        """Register the provider once; ``qgis_process`` calls only this."""
        if self.provider is None:
            self.provider = SlopeChangeProvider()
            QgsApplication.processingRegistry().addProvider(self.provider)
            self.provider.attach_models()
            _REGISTERED.append(self.provider)

    def initGui(self):
        """Desktop start-up: the provider is all the plugin adds."""
        self.initProcessing()

    def unload(self):
        """Remove the provider when the plugin is disabled or reloaded."""
        if self.provider is not None:
            QgsApplication.processingRegistry().removeProvider(self.provider)
            _REGISTERED.remove(self.provider)
            self.provider = None
