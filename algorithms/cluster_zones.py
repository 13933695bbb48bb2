"""Processing algorithm ``slopechange:clusterzones`` (thesis 4.3, Routine 2)."""

import os
import shutil

from qgis.core import (
    QgsFeature,
    QgsFields,
    QgsGeometry,
    QgsLineString,
    QgsPolygon,
    QgsProcessingException,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterNumber,
    QgsProcessingParameterString,
    QgsVectorLayer,
)

from ..slope_change_provider.io import current_transaction
from .base import STYLES_DIR, SlopeChangeAlgorithm, attribute_value, new_field, style_on_load
from .compat import DOUBLE, POLYGON_LAYER, POLYGON_Z
from .level_of_detection import distance_field

METHODS = ["linkage", "dbscan"]
HULLS = ["convex", "concave"]
ZONES_STYLE = os.path.join(STYLES_DIR, "zones.qml")

KIND = {-1: "detachment / depletion", 1: "deformation / accumulation"}

#: the zones layer's fields and their types, in order
ZONE_FIELDS = {
    "zone_id": "int",
    "sign": "int",
    "kind": "string",
    "n_points": "int",
    "area_m2": "double",
    "map_area_m2": "double",
    "mean_dist": "double",
    "min_dist": "double",
    "max_dist": "double",
    "mean_dx": "double",
    "mean_dy": "double",
    "mean_dz": "double",
    "volume_m3": "double",
    "azimuth": "double",
    "slope": "double",
    "mean_roughness": "double",
    "mean_density": "double",
    "centroid_x": "double",
    "centroid_y": "double",
    "centroid_z": "double",
    "lod": "double",
    "factor": "double",
}

#: the fields copied from the engine's Zone as they are
ZONE_MEASURES = tuple(
    name
    for name in ZONE_FIELDS
    if name.startswith(("area", "map_area", "mean_", "min_", "max_", "volume", "azimuth", "slope"))
)


class ClusterZonesAlgorithm(SlopeChangeAlgorithm):
    """Significant change grouped into zones, each a polygon with its true surface area."""

    INPUT = "INPUT"
    FIELD = "FIELD"
    LOD = "LOD"
    METHOD = "METHOD"
    FACTOR = "FACTOR"
    MIN_NEIGHBOURS = "MIN_NEIGHBOURS"
    MIN_ZONE_POINTS = "MIN_ZONE_POINTS"
    HULL = "HULL"
    CONCAVE_RATIO = "CONCAVE_RATIO"
    ZONES = "ZONES"
    OUTPUT = "OUTPUT"

    ALGORITHM_ID = "clusterzones"
    DISPLAY_NAME = "Cluster Zones"
    TAGS = "cluster,zones,hazard map,detachment,deformation,area,volume,rockfall,landslide"

    def initAlgorithm(self, config=None):
        self.add_point_cloud_input(self.INPUT, self.tr("Normal Distance output"))
        self.addParameter(
            QgsProcessingParameterString(
                self.FIELD, self.tr("Distance attribute"), defaultValue="avg_distance"
            )
        )
        self.add_length(self.LOD, self.tr("Level of detection (m)"), 0.1, minimum=0.0)
        add_clustering_parameters(self)
        self.add_crs_override()
        self.addParameter(
            QgsProcessingParameterFeatureSink(self.ZONES, self.tr("Zones"), POLYGON_LAYER)
        )
        self.add_point_cloud_output(self.OUTPUT, self.tr("Cloud with zone_id"), optional=True)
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

        from ..slope_change_provider.io import read_point_cloud, write_point_cloud

        field = self.parameterAsString(parameters, self.FIELD, context).strip()
        lod = self.parameterAsDouble(parameters, self.LOD, context)
        settings = read_clustering_parameters(self, parameters, context)
        input_path = self.point_cloud_path(parameters, self.INPUT, context)
        self.check_outputs(parameters, context, [input_path], [self.OUTPUT, self.ZONES])
        output_path = self.point_cloud_output(parameters, self.OUTPUT, context, required=False)
        report_path = self.parameterAsFileOutput(parameters, "REPORT", context)
        progress = self.progress(feedback)

        cloud = self.run_engine(read_point_cloud, input_path, progress.sub(0.0, 0.2))
        units = self.cloud_units(cloud, parameters, context, feedback, self.tr("input"))
        values = distance_field(self, cloud, field)
        result = find_zones(self, cloud, units, values, lod, settings, progress.sub(0.2, 0.8))
        settings.update(field=field, lod=lod)
        self.log_result(result, settings, feedback)

        fields = zone_fields()
        zones_id = self.write_layer(
            parameters,
            self.ZONES,
            context,
            fields,
            POLYGON_Z,
            units.crs,
            (zone_feature(fields, zone, units, lod, settings["factor"]) for zone in result.zones),
        )
        style_zones(zones_id, context)
        if output_path:
            self.run_engine(
                write_point_cloud,
                output_path,
                cloud,
                {"zone_id": result.point_zone_id.astype(np.int32)},
                metadata={**cloud.metadata, "cluster_zones": settings},
                crs_wkt=units.wkt,
                progress=progress.sub(0.8, 0.95),
            )
        totals = zone_totals(result.zones)
        if report_path:
            self.zones_report(report_path, input_path, settings, result, totals)
        feedback.setProgress(100)
        return {
            self.ZONES: zones_id,
            self.OUTPUT: output_path,
            "REPORT": report_path,
            "ZONE_COUNT": len(result.zones),
            **totals,
        }

    def log_result(self, result, settings, feedback):
        """Tell the user what was found, dropped and not drawable."""
        from ..slope_change_provider.engine.zones import WHOLE_ZONE_FACTOR

        if settings["factor"] < WHOLE_ZONE_FACTOR:
            feedback.pushWarning(
                self.tr(
                    "F = {:g} is below {:g}, the factor from which a randomly sampled zone of "
                    "200–20,000 points stays one zone (with probability 95 %): zones may break "
                    "into fragments and lose area. Use F ≥ {:g} (the thesis used 12.8–13)."
                ).format(settings["factor"], WHOLE_ZONE_FACTOR, WHOLE_ZONE_FACTOR)
            )
        for sign, label in ((-1, self.tr("negative")), (1, self.tr("positive"))):
            feedback.pushInfo(
                self.tr(
                    "{}: {:,} significant points, link distance {:.3f} m, {} zones, {} clusters "
                    "smaller than {} points dropped"
                ).format(
                    label,
                    result.n_significant[sign],
                    result.link_distance[sign],
                    sum(1 for zone in result.zones if zone.sign == sign),
                    result.dropped_small[sign],
                    settings["min_zone_points"],
                )
            )
        for zone in result.degenerate:
            feedback.pushWarning(
                self.tr("A zone of {} points was not drawn: {}").format(
                    zone.get("n_points", "?"), zone.get("reason", "")
                )
            )
        if not result.zones:
            feedback.pushInfo(no_zone_reason(self, result, settings))

    def zones_report(self, path, source, settings, result, totals):
        """The thesis' tables 3–4 as one table, zones per sign and a bar chart of areas."""
        from ..slope_change_provider.report import Report

        report = Report(self.tr("Cluster Zones"), subtitle=source)
        report.add_parameters(settings)
        report.add_table(
            [
                self.tr("sign"),
                self.tr("significant points"),
                self.tr("link distance (m)"),
                self.tr("zones"),
                self.tr("clusters dropped (too small)"),
            ],
            [
                [
                    KIND[sign],
                    result.n_significant[sign],
                    result.link_distance[sign],
                    sum(1 for zone in result.zones if zone.sign == sign),
                    result.dropped_small[sign],
                ]
                for sign in (-1, 1)
            ],
            caption=self.tr(
                "Clustering: link distance = F × mean nearest-neighbour distance of the "
                "significant points of that sign"
            ),
        )
        report.add_table(
            [self.tr("sign"), self.tr("zones"), self.tr("area (m²)"), self.tr("volume (m³)")],
            [
                [
                    KIND[-1],
                    totals["NEGATIVE_ZONES"],
                    totals["NEGATIVE_AREA"],
                    totals["NEGATIVE_VOLUME"],
                ],
                [
                    KIND[1],
                    totals["POSITIVE_ZONES"],
                    totals["POSITIVE_AREA"],
                    totals["POSITIVE_VOLUME"],
                ],
            ],
            caption=self.tr("Zones per sign"),
        )
        headers = [
            "zone",
            "kind",
            "points",
            "area (m²)",
            "map area (m²)",
            "volume (m³)",
            "mean d (m)",
            "min d (m)",
            "max d (m)",
            "azimuth (°)",
            "slope (°)",
        ]
        rows = [
            [
                zone.zone_id,
                KIND[zone.sign],
                zone.n_points,
                *(
                    zone.area_m2,
                    zone.map_area_m2,
                    zone.volume_m3,
                    zone.mean_dist,
                    zone.min_dist,
                    zone.max_dist,
                    zone.azimuth,
                    zone.slope,
                ),
            ]
            for zone in result.zones
        ]
        report.add_table(headers, rows, caption=self.tr("Zones (as the thesis' tables 3–4)"))
        if result.zones:
            report.add_bar_chart(
                [str(zone.zone_id) for zone in result.zones],
                [float(zone.area_m2) for zone in result.zones],
                unit="m²",
                colors=["#2166ac" if zone.sign < 0 else "#b2182b" for zone in result.zones],
                caption=self.tr("Area of each zone (blue: negative, red: positive)"),
            )
        else:
            report.add_paragraph(no_zone_reason(self, result, settings))
        if result.degenerate:
            report.add_table(
                [self.tr("points"), self.tr("why it was not drawn")],
                [[zone.get("n_points", ""), zone.get("reason", "")] for zone in result.degenerate],
                caption=self.tr("Degenerate zones"),
            )
        self.run_engine(report.write, path)


def add_clustering_parameters(algorithm, method_name=ClusterZonesAlgorithm.METHOD):
    """Clustering method (parameter ``method_name``), F, DBSCAN's neighbours, minimum zone
    size and outline: shared by Cluster Zones and Change Series."""
    tr = algorithm.tr
    algorithm.add_choice(
        method_name,
        tr("Clustering"),
        [
            tr("Linkage: F × mean nearest-neighbour distance (thesis)"),
            tr("DBSCAN: linkage plus a minimum number of neighbours (noisy slopes)"),
        ],
    )
    algorithm.add_length(
        ClusterZonesAlgorithm.FACTOR, tr("Multiplication factor F"), 10.0, minimum=0.0
    )
    algorithm.add_count(
        ClusterZonesAlgorithm.MIN_NEIGHBOURS, tr("DBSCAN: minimum neighbours of a core point"), 5, 1
    )
    algorithm.add_count(ClusterZonesAlgorithm.MIN_ZONE_POINTS, tr("Minimum points per zone"), 10, 3)
    algorithm.add_choice(
        ClusterZonesAlgorithm.HULL,
        tr("Zone outline"),
        [tr("Convex hull (thesis)"), tr("Concave hull")],
    )
    concave_ratio = QgsProcessingParameterNumber(
        ClusterZonesAlgorithm.CONCAVE_RATIO,
        tr("Concave hull ratio (0 = tightest, 1 = convex)"),
        DOUBLE,
        defaultValue=0.3,
        minValue=0.0,
        maxValue=1.0,
    )
    algorithm.addParameter(concave_ratio)


def read_clustering_parameters(
    algorithm, parameters, context, method_name=ClusterZonesAlgorithm.METHOD
):
    """The values of :func:`add_clustering_parameters`, checked, as a plain dict."""
    factor = algorithm.parameterAsDouble(parameters, ClusterZonesAlgorithm.FACTOR, context)
    if factor <= 0:
        raise QgsProcessingException(
            algorithm.tr(
                "The multiplication factor F must be greater than 0 (got {}); the thesis "
                "found 12.8–13 best at San Leo."
            ).format(factor)
        )
    enum = algorithm.parameterAsEnum
    return {
        "method": METHODS[enum(parameters, method_name, context)],
        "factor": factor,
        "min_neighbours": algorithm.parameterAsInt(
            parameters, ClusterZonesAlgorithm.MIN_NEIGHBOURS, context
        ),
        "min_zone_points": algorithm.parameterAsInt(
            parameters, ClusterZonesAlgorithm.MIN_ZONE_POINTS, context
        ),
        "hull": HULLS[enum(parameters, ClusterZonesAlgorithm.HULL, context)],
        "concave_ratio": algorithm.parameterAsDouble(
            parameters, ClusterZonesAlgorithm.CONCAVE_RATIO, context
        ),
    }


def find_zones(algorithm, cloud, units, values, lod, settings, progress):
    """The engine's zones of ``values`` (m) above ``lod`` (m) on ``cloud``."""
    import numpy as np

    from ..slope_change_provider.engine.zones import cluster_zones

    if lod <= 0:
        raise QgsProcessingException(
            algorithm.tr(
                "The level of detection must be greater than 0 m (got {}): compute it with "
                "Level of Detection, or give the noise level of your surveys."
            ).format(lod)
        )
    components = None
    if all(f"distance_{axis}" in cloud.attributes for axis in "xyz"):
        components = np.column_stack(
            [cloud.attributes[f"distance_{axis}"] for axis in "xyz"]
        ).astype(float)
    return algorithm.run_engine(
        cluster_zones,
        units.to_metres(cloud.xyz),
        values,
        lod,
        **settings,
        components=components,
        roughness=_optional(cloud, "roughness"),
        density=_optional(cloud, "density"),
        progress=progress,
    )


def zone_fields(extra=None):
    """The zones layer's fields, after ``extra`` (name -> kind) fields."""
    fields = QgsFields()
    for name, kind in {**(extra or {}), **ZONE_FIELDS}.items():
        fields.append(new_field(name, kind))
    return fields


def zone_feature(fields, zone, units, lod, factor, extra=None):
    """One zone as a PolygonZ feature of ``fields`` (in the cloud's file units)."""
    feature = QgsFeature(fields)
    ring = units.to_file_units(zone.ring)
    feature.setGeometry(QgsGeometry(QgsPolygon(QgsLineString(ring[:, 0], ring[:, 1], ring[:, 2]))))
    values = {**(extra or {}), **zone_attributes(zone, units, lod, factor)}
    feature.setAttributes([values[name] for name in fields.names()])
    return feature


def zone_attributes(zone, units, lod, factor):
    """The zones layer's attribute values of one engine zone, by field name."""
    import numpy as np

    centroid = units.to_file_units(np.asarray([zone.centroid]))[0]
    values = {name: attribute_value(getattr(zone, name)) for name in ZONE_MEASURES}
    values.update(
        zone_id=int(zone.zone_id),
        sign=int(zone.sign),
        kind=KIND[int(zone.sign)],
        n_points=int(zone.n_points),
        centroid_x=float(centroid[0]),
        centroid_y=float(centroid[1]),
        centroid_z=float(centroid[2]),
        lod=lod,
        factor=factor,
    )
    return values


def no_zone_reason(algorithm, result, settings):
    """Why a run found no zone, in words."""
    if sum(result.n_significant.values()) == 0:
        return algorithm.tr(
            "No zone: no change exceeds the level of detection of {} m in '{}'. The zones layer "
            "is empty."
        ).format(settings["lod"], settings["field"])
    return algorithm.tr(
        "No zone: the {:,} significant points form only clusters smaller than {} points, which "
        "were dropped. Lower the minimum points per zone or raise F. The zones layer is empty."
    ).format(sum(result.n_significant.values()), settings["min_zone_points"])


def zone_totals(zones):
    """Number, area (m²) and volume (m³) of the zones of each sign."""
    totals = {}
    for sign, label in ((-1, "NEGATIVE"), (1, "POSITIVE")):
        selected = [zone for zone in zones if zone.sign == sign]
        totals[f"{label}_ZONES"] = len(selected)
        totals[f"{label}_AREA"] = round(sum(float(zone.area_m2) for zone in selected), 3)
        totals[f"{label}_VOLUME"] = round(sum(float(zone.volume_m3) for zone in selected), 3)
    return totals


def style_zones(zones_id, context):
    """Style the zones: stored as the default style of a file output (in a GeoPackage, or as
    a .qml beside another file), and applied when QGIS loads them. The layer used to store
    the style is this thread's own (never the context's, which lives in the main thread)."""
    layer = QgsVectorLayer(zones_id, "zones", "ogr") if not zones_id.startswith("memory:") else None
    if layer is not None and layer.isValid():
        layer.loadNamedStyle(ZONES_STYLE)
        if layer.dataProvider().storageType() == "GPKG":
            layer.saveStyleToDatabase("zones", "Slope Change zones", True, "")
        elif layer.dataProvider().name() == "ogr":  # e.g. a shapefile: a .qml beside it
            path = layer.source().split("|")[0]
            shutil.copyfile(ZONES_STYLE, os.path.splitext(path)[0] + ".qml")
    transaction = current_transaction()  # QGIS loads the file under its final name
    final_id = transaction.final_text(zones_id) if transaction is not None else zones_id
    style_on_load(context, final_id, "zones.qml")


def _optional(cloud, name):
    values = cloud.attributes.get(name)
    return None if values is None else values.astype(float)
