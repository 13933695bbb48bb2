"""QGIS enums under one name each: scoped (QGIS ≥ 3.36, the only spelling QGIS 4 / Qt 6 has)
or the QGIS 3.34 spelling."""

from qgis.core import (
    Qgis,
    QgsCoordinateReferenceSystem,
    QgsFeatureSink,
    QgsProcessing,
    QgsProcessingFeatureSource,
    QgsProcessingParameterDefinition,
    QgsProcessingParameterNumber,
    QgsWkbTypes,
)

if Qgis.versionInt() >= 33600:
    DOUBLE = Qgis.ProcessingNumberParameterType.Double
    INTEGER = Qgis.ProcessingNumberParameterType.Integer
    POLYGON_LAYER = Qgis.ProcessingSourceType.VectorPolygon
    TABLE = Qgis.ProcessingSourceType.Vector
    POINT_CLOUDS = Qgis.ProcessingSourceType.PointCloud
    ADVANCED = Qgis.ProcessingParameterFlag.Advanced
    POLYGON_Z = Qgis.WkbType.PolygonZ
    NO_GEOMETRY = Qgis.WkbType.NoGeometry
    POLYGON_GEOMETRY = Qgis.GeometryType.Polygon
    FAST_INSERT = QgsFeatureSink.Flag.FastInsert
    WKT_PREFERRED = Qgis.CrsWktVariant.Preferred
    ADVANCED = Qgis.ProcessingParameterFlag.Advanced
    SKIP_VALIDITY_CHECKS = Qgis.ProcessingFeatureSourceFlag.SkipGeometryValidityChecks
else:
    DOUBLE = QgsProcessingParameterNumber.Double
    INTEGER = QgsProcessingParameterNumber.Integer
    POLYGON_LAYER = QgsProcessing.TypeVectorPolygon
    TABLE = QgsProcessing.TypeVector
    POINT_CLOUDS = QgsProcessing.TypePointCloud
    ADVANCED = QgsProcessingParameterDefinition.FlagAdvanced
    POLYGON_Z = QgsWkbTypes.PolygonZ
    NO_GEOMETRY = QgsWkbTypes.NoGeometry
    POLYGON_GEOMETRY = QgsWkbTypes.PolygonGeometry
    FAST_INSERT = QgsFeatureSink.FastInsert
    WKT_PREFERRED = QgsCoordinateReferenceSystem.WKT_PREFERRED
    ADVANCED = QgsProcessingParameterDefinition.FlagAdvanced
    SKIP_VALIDITY_CHECKS = QgsProcessingFeatureSource.FlagSkipGeometryValidityChecks
