"""Processing algorithm ``slopechange:morphometry`` (thesis 4.1.2.1, Routine 1 first half)."""

import math

from qgis.core import (
    QgsProcessingException,
    QgsProcessingParameterString,
)

from .base import SlopeChangeAlgorithm, style_on_load

ORIENTATIONS = ["up", "sensor"]

MORPHOMETRY_UNITS = {
    "azimuth": "°",
    "slope": "°",
    "roughness": "m",
    "density": "points/m³",
    "neighbours": "points",
}


class MorphometryAlgorithm(SlopeChangeAlgorithm):
    """Best-fit plane of every point's neighbourhood cube: normal, azimuth, slope, roughness."""

    INPUT = "INPUT"
    CUBE_HALF_SIDE = "CUBE_HALF_SIDE"
    MIN_POINTS = "MIN_POINTS"
    NORMAL_ORIENTATION = "NORMAL_ORIENTATION"
    SENSOR_POSITION = "SENSOR_POSITION"
    OUTPUT = "OUTPUT"

    ALGORITHM_ID = "morphometry"
    DISPLAY_NAME = "Morphometry"
    TAGS = "point cloud,lidar,normals,azimuth,dip direction,slope,roughness,density,svd,cliff"

    def initAlgorithm(self, config=None):
        self.add_point_cloud_input(self.INPUT, self.tr("Point cloud (reference survey)"))
        add_normal_parameters(self)
        self.add_crs_override()
        self.add_point_cloud_output(self.OUTPUT, self.tr("Morphometry"))
        self.add_report_output()
        self.add_number_outputs(
            {
                "POINTS": self.tr("Points"),
                "NO_DATA_POINTS": self.tr("Points with too few neighbours"),
            }
        )

    def run_algorithm(self, parameters, context, feedback):
        import numpy as np

        from ..slope_change_provider.engine.morphometry import morphometry
        from ..slope_change_provider.io import read_point_cloud, write_point_cloud

        settings = read_normal_parameters(self, parameters, context)
        output_path = self.point_cloud_output(parameters, self.OUTPUT, context)
        report_path = self.parameterAsFileOutput(parameters, "REPORT", context)
        input_path = self.point_cloud_path(parameters, self.INPUT, context)
        self.check_outputs(parameters, context, [input_path], [self.OUTPUT])
        progress = self.progress(feedback)

        feedback.pushInfo(self.tr("Reading {}").format(input_path))
        cloud = self.run_engine(read_point_cloud, input_path, progress.sub(0.0, 0.1))
        units = self.cloud_units(cloud, parameters, context, feedback, self.tr("input"))
        feedback.pushInfo(self.tr("{:,} points").format(cloud.n))

        attributes = self.run_engine(
            morphometry,
            units.to_metres(cloud.xyz),
            settings["cube_half_side"],
            settings["min_points"],
            settings["orientation"],
            sensor_in_metres(settings, units),
            progress.sub(0.1, 0.85),
        )
        sparse = int((attributes["neighbours"] < settings["min_points"]).sum())
        no_data = int(np.isnan(attributes["normal_x"]).sum())
        if sparse == cloud.n:
            raise QgsProcessingException(
                self.tr(
                    "No point has {} neighbours within {} m: the cloud is too sparse for this "
                    "cube. Increase the cube half-side R or lower the minimum number of points."
                ).format(settings["min_points"], settings["cube_half_side"])
            )
        if no_data == cloud.n:
            raise QgsProcessingException(
                self.tr(
                    "No plane could be fitted: around every point the neighbours lie on one "
                    "line or at one spot (duplicated or gridded points?). Check the cloud, or "
                    "increase the cube half-side R."
                )
            )
        if sparse:
            feedback.pushWarning(
                self.tr(
                    "{:,} of {:,} points have fewer than {} neighbours in the cube: their "
                    "attributes are no-data."
                ).format(sparse, cloud.n, settings["min_points"])
            )
        if no_data > sparse:
            feedback.pushWarning(
                self.tr(
                    "{:,} points have neighbours on one line or at one spot only: their "
                    "attributes are no-data."
                ).format(no_data - sparse)
            )
        feedback.pushInfo(self.tr("Writing {}").format(output_path))
        self.run_engine(
            write_point_cloud,
            output_path,
            cloud,
            attributes,
            metadata={"algorithm": "morphometry", **settings},
            crs_wkt=units.wkt,
            progress=progress.sub(0.85, 0.98),
        )
        style_on_load(context, output_path, "slope.qml")
        if report_path:
            self.write_report(
                report_path,
                self.tr("Morphometry"),
                input_path,
                settings,
                attributes,
                MORPHOMETRY_UNITS,
                histograms=["azimuth", "slope", "roughness", "density"],
            )
        feedback.setProgress(100)
        return {
            self.OUTPUT: output_path,
            "REPORT": report_path,
            "POINTS": cloud.n,
            "NO_DATA_POINTS": no_data,
        }


def add_normal_parameters(algorithm):
    """R, N_min and the normals' orientation: shared by Morphometry and Normal Distance."""
    tr = algorithm.tr
    algorithm.add_length(
        MorphometryAlgorithm.CUBE_HALF_SIDE,
        tr("Neighbourhood cube half-side R (m)"),
        1.0,
        minimum=1e-6,
    )
    algorithm.add_count(
        MorphometryAlgorithm.MIN_POINTS, tr("Minimum number of neighbours N_min"), 10, 3
    )
    algorithm.add_choice(
        MorphometryAlgorithm.NORMAL_ORIENTATION,
        tr("Orientation of the normals"),
        [tr("Upward"), tr("Towards the sensor position")],
    )
    algorithm.addParameter(
        QgsProcessingParameterString(
            MorphometryAlgorithm.SENSOR_POSITION,
            tr("Sensor position x, y, z (in the cloud's CRS; for 'towards the sensor')"),
            optional=True,
        )
    )


def read_normal_parameters(algorithm, parameters, context):
    """The values of :func:`add_normal_parameters` as a plain dict (stored in the output)."""
    orientation = ORIENTATIONS[
        algorithm.parameterAsEnum(parameters, MorphometryAlgorithm.NORMAL_ORIENTATION, context)
    ]
    settings = {
        "cube_half_side": algorithm.parameterAsDouble(
            parameters, MorphometryAlgorithm.CUBE_HALF_SIDE, context
        ),
        "min_points": algorithm.parameterAsInt(
            parameters, MorphometryAlgorithm.MIN_POINTS, context
        ),
        "orientation": orientation,
        "sensor_position": None,
    }
    text = algorithm.parameterAsString(parameters, MorphometryAlgorithm.SENSOR_POSITION, context)
    if orientation == "sensor":
        settings["sensor_position"] = parse_sensor_position(algorithm, text)
    return settings


def parse_sensor_position(algorithm, text):
    """``"x, y, z"`` (commas, spaces or semicolons) as three floats, or a clear error."""
    parts = (text or "").replace(";", " ").replace(",", " ").split()
    try:
        values = [float(part) for part in parts]
    except ValueError:
        values = []
    if len(values) != 3 or not all(math.isfinite(value) for value in values):
        raise QgsProcessingException(
            algorithm.tr(
                "Orienting the normals towards the sensor needs the sensor position as three "
                "finite numbers 'x, y, z' in the cloud's CRS (got '{}')."
            ).format(text or "")
        )
    return values


def sensor_in_metres(settings, units):
    """The sensor position converted like the cloud's coordinates, or None."""
    if settings["sensor_position"] is None:
        return None
    import numpy as np

    return units.to_metres(np.asarray([settings["sensor_position"]], dtype=float))[0]
