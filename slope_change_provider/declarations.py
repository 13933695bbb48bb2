"""The parameters an algorithm declares: point clouds (files too, without PDAL), lengths in
metres, counts, choices, outputs and the dated report."""

import datetime

from qgis.core import (
    QgsProcessingOutputHtml,
    QgsProcessingOutputNumber,
    QgsProcessingParameterCrs,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterMultipleLayers,
    QgsProcessingParameterNumber,
    QgsProcessingParameterPointCloudDestination,
    QgsProcessingParameterPointCloudLayer,
)

from .compat import ADVANCED, DOUBLE, INTEGER, POINT_CLOUDS

#: the largest length (m) and count a parameter takes: beyond them a slope survey's
#: searches overflow, and no survey needs them
LONGEST_LENGTH = 10000.0

LARGEST_COUNT = 1000000


class ParameterDeclarations:
    """The ``add_*`` helpers of :class:`.base.SlopeChangeAlgorithm`."""

    def add_point_cloud_input(self, name, description, optional=False):
        """A point cloud input: a loaded layer (any provider) or a LAS/LAZ/COPC/text file.

        QGIS builds without PDAL cannot turn a plain LAS/LAZ into a layer, so a file path is
        accepted as it is (see :meth:`checkParameterValues`) and read by the plugin itself.
        """
        self._point_cloud_inputs.append(name)
        self.addParameter(
            QgsProcessingParameterPointCloudLayer(name, description, optional=optional)
        )

    def add_point_clouds_input(self, name, description):
        """Several point clouds: layers of the project or files (LAS/LAZ too without PDAL,
        see :meth:`checkParameterValues`), from the dialog, a batch or ``qgis_process``."""
        self._point_cloud_lists.append(name)
        self.addParameter(QgsProcessingParameterMultipleLayers(name, description, POINT_CLOUDS))

    def add_crs_override(self):
        """``CRS``: replaces the CRS read from the cloud(s); needed when a file has none."""
        self.addParameter(
            QgsProcessingParameterCrs(
                "CRS",
                self.tr("Coordinate reference system (overrides the one in the file)"),
                optional=True,
            )
        )
        self.mark_advanced("CRS")

    def add_length(self, name, description, default, minimum=0.0, optional=False):
        """A length in metres (mm shown: 3 decimals; at most :data:`LONGEST_LENGTH`)."""
        self.add_decimal(name, description, default, minimum, LONGEST_LENGTH, 3, optional)

    def add_decimal(self, name, description, default, minimum, maximum, decimals, optional=False):
        """A decimal number parameter whose spin box shows ``decimals`` decimals."""
        parameter = QgsProcessingParameterNumber(
            name,
            description,
            DOUBLE,
            defaultValue=default,
            optional=optional,
            minValue=minimum,
            maxValue=maximum,
        )
        parameter.setMetadata({"widget_wrapper": {"decimals": decimals}})
        self.addParameter(parameter)

    def add_count(self, name, description, default, minimum):
        """A whole number parameter (points, neighbours; at most :data:`LARGEST_COUNT`)."""
        self.addParameter(
            QgsProcessingParameterNumber(
                name,
                description,
                INTEGER,
                defaultValue=default,
                minValue=minimum,
                maxValue=LARGEST_COUNT,
            )
        )

    def add_choice(self, name, description, options, default=0):
        """A choice among ``options`` (shown in this order; the value is the index)."""
        self.addParameter(
            QgsProcessingParameterEnum(name, description, options=options, defaultValue=default)
        )

    def add_point_cloud_output(self, name, description, optional=False):
        """A point cloud written by the plugin; the extension chooses COPC, LAS, LAZ or text.
        An optional one is written only when asked for."""
        self.addParameter(
            QgsProcessingParameterPointCloudDestination(
                name, description, optional=optional, createByDefault=not optional
            )
        )

    def mark_advanced(self, *names):
        """Show the parameters ``names`` (rarely changed) under "Advanced parameters"."""
        for name in names:
            definition = self.parameterDefinition(name)
            definition.setFlags(definition.flags() | ADVANCED)

    def add_number_outputs(self, outputs):
        """Number outputs (a model can pass them on), from {name: description}."""
        for name, description in outputs.items():
            self.addOutput(QgsProcessingOutputNumber(name, description))

    def add_report_output(self):
        """``REPORT``: the HTML report. QGIS's Results Viewer names its entry after the
        description of the HTML output of the algorithm instance the dialog holds (and adds
        only the time of day), so that output is declared here with the algorithm's name and
        the date this instance was made, i.e. the day the dialog was opened ("Cluster Zones
        report, 2026-05-14"); the parameter keeps the plain name ("Cluster Zones report")."""
        description = self.tr("{} report").format(self.displayName())
        self.addParameter(
            QgsProcessingParameterFileDestination(
                "REPORT",
                description,
                fileFilter=self.tr("HTML files (*.html)"),
                optional=True,
                createByDefault=True,
            ),
            createOutput=False,
        )
        dated = self.tr("{report}, {date}").format(
            report=description, date=datetime.date.today().isoformat()
        )
        self.addOutput(QgsProcessingOutputHtml("REPORT", dated))
