"""Slope Change: a QGIS Processing provider for point-cloud change detection on unstable slopes."""


def classFactory(iface):
    """Return the plugin object QGIS loads; nothing heavy is imported here."""
    from .slope_change_provider.plugin import SlopeChangePlugin

    return SlopeChangePlugin(iface)
