"""Processing algorithm ``slopechange:levelofdetection`` (thesis 4.2 and 5.1.4.3)."""

from qgis.core import (
    QgsFeatureRequest,
    QgsGeometry,
    QgsProcessingException,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterNumber,
    QgsProcessingParameterString,
    QgsWkbTypes,
)

from .base import SlopeChangeAlgorithm, style_on_load
from .compat import DOUBLE, POLYGON_GEOMETRY, POLYGON_LAYER

METHODS = ["std", "1.96std", "p95abs", "user"]

#: the distance attributes Normal Distance writes (m)
DISTANCE_FIELDS = ("avg_distance", "distance", "distance_x", "distance_y", "distance_z")

#: fewer stable points than this give a warning: the statistics are unreliable
FEW_STABLE_POINTS = 30


class LevelOfDetectionAlgorithm(SlopeChangeAlgorithm):
    """The threshold between real change and noise, from areas known to be stable."""

    INPUT = "INPUT"
    STABLE_AREAS = "STABLE_AREAS"
    FIELD = "FIELD"
    METHOD = "METHOD"
    LOD_VALUE = "LOD_VALUE"
    CORRECT_BIAS = "CORRECT_BIAS"
    OUTPUT = "OUTPUT"

    ALGORITHM_ID = "levelofdetection"
    DISPLAY_NAME = "Level of Detection"
    TAGS = "lod,level of detection,threshold,noise,stable areas,uncertainty,registration"

    def initAlgorithm(self, config=None):
        self.add_point_cloud_input(self.INPUT, self.tr("Normal Distance output"))
        add_lod_parameters(self)
        self.add_crs_override()
        self.add_point_cloud_output(
            self.OUTPUT, self.tr("Cloud with stable and significant flags"), optional=True
        )
        self.add_report_output()
        self.add_number_outputs(
            {
                "LOD": self.tr("Level of detection (m)"),
                "STABLE_POINTS": self.tr("Stable points used"),
                "MEAN": self.tr("Mean stable distance (m)"),
                "STD": self.tr("Standard deviation of the stable distances (m)"),
                "RMSE": self.tr("RMSE of the stable distances (m)"),
            }
        )

    def run_algorithm(self, parameters, context, feedback):
        import numpy as np

        from ..slope_change_provider.io import read_point_cloud, write_point_cloud

        lod_settings = read_lod_parameters(self, parameters, context)
        field = lod_settings["field"]
        output_path = self.point_cloud_output(parameters, self.OUTPUT, context, required=False)
        report_path = self.parameterAsFileOutput(parameters, "REPORT", context)
        input_path = self.point_cloud_path(parameters, self.INPUT, context)
        stable_path = self.layer_path(parameters, self.STABLE_AREAS, context)
        self.check_outputs(parameters, context, [input_path, stable_path], [self.OUTPUT])
        progress = self.progress(feedback)

        cloud = self.run_engine(read_point_cloud, input_path, progress.sub(0.0, 0.3))
        units = self.cloud_units(cloud, parameters, context, feedback, self.tr("input"))
        values = distance_field(self, cloud, field)
        if field not in DISTANCE_FIELDS:
            feedback.pushWarning(
                self.tr(
                    "'{}' is not one of Normal Distance's distances ({}): the level of detection "
                    "is in the units of '{}'."
                ).format(field, ", ".join(DISTANCE_FIELDS), field)
            )
        source = self.parameterAsSource(parameters, self.STABLE_AREAS, context)
        polygon_index, names = stable_point_index(
            self, cloud, units, source, lod_settings, context, feedback, progress.sub(0.3, 0.6)
        )
        result, statistics = compute_lod(self, values, polygon_index, names, lod_settings, feedback)
        lod = float(result["lod"])
        corrected = values - stable_bias(result, lod_settings)
        if output_path:
            self.run_engine(
                write_point_cloud,
                output_path,
                cloud,
                {
                    field: corrected.astype(np.float32),
                    "stable": (polygon_index >= 0).astype(np.uint8),
                    "significant": (np.abs(np.nan_to_num(corrected)) > lod).astype(np.uint8),
                },
                metadata={**cloud.metadata, "level_of_detection": lod, "lod_field": field},
                crs_wkt=units.wkt,
                progress=progress.sub(0.6, 0.95),
            )
        style_on_load(context, output_path, "distance.qml")
        if report_path:
            report = lod_report(
                self,
                input_path,
                lod_settings,
                result,
                statistics,
                names,
                values[polygon_index >= 0],
            )
            self.run_engine(report.write, report_path)
        feedback.setProgress(100)
        return {
            self.OUTPUT: output_path,
            "REPORT": report_path,
            "LOD": lod,
            "STABLE_POINTS": int(result["stable_points"]),
            "MEAN": float(result["mean"]),
            "STD": float(result["std"]),
            "RMSE": float(result["rmse"]),
        }


def add_lod_parameters(algorithm, method_name=LevelOfDetectionAlgorithm.METHOD):
    """Stable areas, distance field, LoD method (parameter ``method_name``), user value and
    bias correction: shared by Level of Detection and Change Series."""
    tr = algorithm.tr
    algorithm.addParameter(
        QgsProcessingParameterFeatureSource(
            LevelOfDetectionAlgorithm.STABLE_AREAS,
            tr("Stable areas (polygons)"),
            [POLYGON_LAYER],
            optional=True,
        )
    )
    algorithm.addParameter(
        QgsProcessingParameterString(
            LevelOfDetectionAlgorithm.FIELD, tr("Distance attribute"), defaultValue="avg_distance"
        )
    )
    algorithm.add_choice(
        method_name,
        tr("Level of detection"),
        [
            tr("Standard deviation σ of the stable distances (thesis)"),
            tr("1.96 σ (95 % confidence)"),
            tr("95th percentile of |distance| on the stable areas"),
            tr("User value"),
        ],
    )
    algorithm.addParameter(
        QgsProcessingParameterNumber(
            LevelOfDetectionAlgorithm.LOD_VALUE,
            tr("User level of detection (m)"),
            DOUBLE,
            optional=True,
            minValue=0.0,
        )
    )
    algorithm.addParameter(
        QgsProcessingParameterBoolean(
            LevelOfDetectionAlgorithm.CORRECT_BIAS,
            tr("Subtract the mean stable distance (registration offset)"),
            defaultValue=False,
        )
    )


def read_lod_parameters(
    algorithm, parameters, context, method_name=LevelOfDetectionAlgorithm.METHOD
):
    """The values of :func:`add_lod_parameters` (but the polygons) as a plain dict."""
    method = METHODS[algorithm.parameterAsEnum(parameters, method_name, context)]
    user_value = None
    if method == "user":
        if parameters.get(LevelOfDetectionAlgorithm.LOD_VALUE) in (None, ""):
            raise QgsProcessingException(
                algorithm.tr(
                    "The method 'User value' needs the level of detection in metres: set "
                    "LOD_VALUE (the thesis chose 0.2 m by hand at Ricasoli)."
                )
            )
        user_value = algorithm.parameterAsDouble(
            parameters, LevelOfDetectionAlgorithm.LOD_VALUE, context
        )
    return {
        "field": algorithm.parameterAsString(
            parameters, LevelOfDetectionAlgorithm.FIELD, context
        ).strip(),
        "method": method,
        "user_value": user_value,
        "correct_bias": algorithm.parameterAsBool(
            parameters, LevelOfDetectionAlgorithm.CORRECT_BIAS, context
        ),
    }


def stable_point_index(algorithm, cloud, units, source, lod_settings, context, feedback, progress):
    """For each point of ``cloud``, the index of the stable polygon it lies in (-1: none), and
    the polygons' names. Points count once where polygons overlap."""
    import numpy as np

    from ..slope_change_provider.engine.stable_areas import points_in_polygons

    tr = algorithm.tr
    if source is None:
        if lod_settings["method"] != "user":
            raise QgsProcessingException(
                tr(
                    "Draw the stable areas as polygons (areas known not to have moved) and give "
                    "them as STABLE_AREAS, or choose the method 'User value'."
                )
            )
        return np.full(cloud.n, -1, dtype=np.int32), []
    polygons, part_owner, names = stable_polygons(algorithm, source, units, context, feedback)
    part_index = algorithm.run_engine(points_in_polygons, cloud.xyz[:, :2], polygons, progress)
    polygon_index = np.full(cloud.n, -1, dtype=np.int32)
    inside = part_index >= 0
    polygon_index[inside] = np.asarray(part_owner, dtype=np.int32)[part_index[inside]]
    if not inside.any():
        raise QgsProcessingException(
            tr(
                "None of the {} stable-area polygons contains a point of the cloud {}. "
                "The cloud's extent is x {:.1f}–{:.1f}, y {:.1f}–{:.1f} (in its CRS {}): "
                "draw the polygons over that area, or check the layers' CRSs."
            ).format(
                len(names),
                cloud.source,
                cloud.xyz[:, 0].min(),
                cloud.xyz[:, 0].max(),
                cloud.xyz[:, 1].min(),
                cloud.xyz[:, 1].max(),
                units.crs.authid() or tr("unknown"),
            )
        )
    return polygon_index, names


def compute_lod(algorithm, values, polygon_index, names, lod_settings, feedback):
    """The level of detection from the ``values`` inside the stable polygons (or the user's
    value), with the statistics per polygon; logs what it found."""
    import numpy as np

    from ..slope_change_provider.engine.stable_areas import (
        lod_from_stable_values,
        stable_statistics,
    )

    tr = algorithm.tr
    field, method = lod_settings["field"], lod_settings["method"]
    statistics = stable_statistics(values, polygon_index, len(names))
    stable = polygon_index >= 0
    valid = int(np.isfinite(values[stable]).sum())
    if names and valid == 0:
        raise QgsProcessingException(
            tr(
                "The {:,} points inside the stable areas all have no-data in '{}' (no "
                "compared point in their prism). Draw the stable areas where both surveys "
                "have points."
            ).format(int(stable.sum()), field)
        )
    if names and valid < FEW_STABLE_POINTS:
        feedback.pushWarning(
            tr(
                "Only {} stable points have a distance: the level of detection is unreliable "
                "with fewer than {}. Draw larger stable areas if you can."
            ).format(valid, FEW_STABLE_POINTS)
        )
    result = algorithm.run_engine(
        lod_from_stable_values,
        values[stable],
        method,
        user_value=lod_settings["user_value"],
        correct_bias=lod_settings["correct_bias"],
    )
    if not names:
        feedback.pushInfo(
            tr("Level of detection {:.4f} m (user value; no stable areas)").format(result["lod"])
        )
        return result, statistics
    feedback.pushInfo(
        tr(
            "Stable points: {:,}; mean {:.4f} m, σ {:.4f} m, RMSE {:.4f} m → level of "
            "detection {:.4f} m ({})"
        ).format(
            result["stable_points"],
            result["mean"],
            result["std"],
            result["rmse"],
            result["lod"],
            method,
        )
    )
    offset = abs(result["mean"]) > 0.5 * result["std"] and valid >= FEW_STABLE_POINTS
    if offset and not lod_settings["correct_bias"]:
        feedback.pushWarning(
            tr(
                "The stable areas moved by {:.3f} m on average: a registration offset. "
                "Consider CORRECT_BIAS, or registering the clouds better."
            ).format(result["mean"])
        )
    return result, statistics


def stable_bias(result, lod_settings):
    """The mean stable distance (m) that CORRECT_BIAS subtracts from every distance; 0 when
    it is off or there is no stable distance."""
    mean = float(result["mean"])
    return mean if lod_settings["correct_bias"] and mean == mean else 0.0


def stable_polygons(algorithm, source, units, context, feedback):
    """The polygons' parts as engine rings in the cloud's CRS, the feature of each part,
    and the features' names."""
    if source.featureCount() == 0:
        raise QgsProcessingException(
            algorithm.tr("The stable-area layer has no feature: draw at least one polygon.")
        )
    if QgsWkbTypes.geometryType(source.wkbType()) != POLYGON_GEOMETRY:
        raise QgsProcessingException(
            algorithm.tr(
                "The stable areas must be polygons, but the layer holds {}. Draw the stable "
                "areas as polygons."
            ).format(QgsWkbTypes.displayString(source.wkbType()))
        )
    import numpy as np

    request = QgsFeatureRequest()
    if units.crs.isValid():
        request.setDestinationCrs(units.crs, context.transformContext())
    elif source.sourceCrs().isValid():
        feedback.pushWarning(
            algorithm.tr("The cloud has no CRS: the polygons are used in their own CRS.")
        )
    polygons, part_owner, names = [], [], []
    for feature in source.getFeatures(request):
        geometry = feature.geometry()
        if geometry.isEmpty():
            continue
        geometry = QgsGeometry(geometry.constGet().segmentize())
        geometry.convertToMultiType()
        index = len(names)
        names.append(_polygon_name(feature))
        for part in geometry.asMultiPolygon():
            rings = [np.array([(p.x(), p.y()) for p in ring], dtype=float) for ring in part]
            polygons.append(rings)
            part_owner.append(index)
    if not names:
        raise QgsProcessingException(
            algorithm.tr("The stable-area layer has no polygon: draw at least one.")
        )
    return polygons, part_owner, names


def lod_report(algorithm, source, lod_settings, result, statistics, names, stable_values):
    """Histogram of the stable distances with mean and ±σ, statistics per polygon."""
    from ..slope_change_provider.report import Report

    field = lod_settings["field"]
    report = Report(algorithm.tr("Level of Detection"), subtitle=source)
    report.add_parameters({**lod_settings, "level of detection (m)": result["lod"]})
    mean, std = result["mean"], result["std"]
    report.add_histogram(
        field,
        stable_values,
        "m",
        lines={
            "mean": mean,
            "−σ": mean - std,
            "+σ": mean + std,
            "−LoD": -result["lod"],
            "+LoD": result["lod"],
        },
        diverging=True,
    )
    columns = ["points", "valid", "no_data", "mean", "std", "rmse", "p95_abs", "median"]
    rows = [
        [name] + [part[c] for c in columns] for name, part in zip(names, statistics["polygons"])
    ]
    rows.append([algorithm.tr("all stable areas")] + [statistics["overall"][c] for c in columns])
    report.add_table(
        [algorithm.tr("area")] + columns,
        rows,
        caption=algorithm.tr(
            "Statistics of '{}' (m) per stable polygon and overall. A polygon whose σ or "
            "mean stands out from the others is probably not stable."
        ).format(field),
    )
    return report


def _polygon_name(feature):
    """The polygon's ``name`` attribute and feature id when the layer has names, else
    "polygon <feature id>"."""
    if feature.fields().indexOf("name") >= 0 and feature["name"] not in (None, ""):
        return f"{feature['name']} ({feature.id()})"
    return f"polygon {feature.id()}"


def distance_field(algorithm, cloud, field):
    """The numeric attribute ``field`` of ``cloud`` as float64, or a clear error."""
    import numpy as np

    numeric = sorted(
        name for name, values in cloud.attributes.items() if np.issubdtype(values.dtype, np.number)
    )
    if field not in cloud.attributes:
        raise QgsProcessingException(
            algorithm.tr(
                "The cloud has no attribute '{}'. Run Normal Distance first, or choose one of its "
                "numeric attributes: {}."
            ).format(field, ", ".join(numeric) or algorithm.tr("none"))
        )
    if field not in numeric:
        raise QgsProcessingException(
            algorithm.tr("The attribute '{}' is not numeric; choose one of: {}.").format(
                field, ", ".join(numeric)
            )
        )
    if cloud.attributes[field].ndim != 1:
        raise QgsProcessingException(
            algorithm.tr(
                "The attribute '{}' holds {} numbers per point, not one distance: choose a "
                "single-valued attribute such as avg_distance or distance."
            ).format(field, cloud.attributes[field].shape[1])
        )
    return cloud.attributes[field].astype(np.float64)
