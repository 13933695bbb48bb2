"""Processing algorithm ``slopechange:normaldistance`` (thesis 4.1.2.2, Routine 1 second half)."""

from qgis.core import (
    QgsProcessingException,
)

from .base import SlopeChangeAlgorithm, style_on_load
from .morphometry import (
    MORPHOMETRY_UNITS,
    add_normal_parameters,
    read_normal_parameters,
    sensor_in_metres,
)

NORMAL_MODES = ["local", "vertical"]

DISTANCE_UNITS = {
    "distance": "m",
    "avg_distance": "m",
    "distance_x": "m",
    "distance_y": "m",
    "distance_z": "m",
    "compared_points": "points",
    "reference_points": "points",
    "spread_reference": "m",
    "spread_compared": "m",
    "lod95": "m",
    "lod95_m3c2": "m",
}

#: the most memory (bytes) the prism search's buffers of cell columns may take per thread
PRISM_BUFFER_BYTES = 2**30

#: the Morphometry settings that must match for its normals to be reused
NORMAL_SETTINGS = ("cube_half_side", "min_points", "orientation", "sensor_position")


class NormalDistanceAlgorithm(SlopeChangeAlgorithm):
    """Signed change along the reference's normals, to the compared cloud's prism barycentre."""

    REFERENCE = "REFERENCE"
    COMPARED = "COMPARED"
    BASE_HALF_SIDE = "BASE_HALF_SIDE"
    MAX_LENGTH = "MAX_LENGTH"
    AVERAGE_HALF_SIDE = "AVERAGE_HALF_SIDE"
    NORMAL_MODE = "NORMAL_MODE"
    REGISTRATION_ERROR = "REGISTRATION_ERROR"
    OUTPUT = "OUTPUT"

    ALGORITHM_ID = "normaldistance"
    DISPLAY_NAME = "Normal Distance"
    TAGS = "point cloud,change detection,m3c2,distance,normal,prism,lidar,landslide,rockfall"

    def initAlgorithm(self, config=None):
        self.add_point_cloud_input(self.REFERENCE, self.tr("Reference cloud (e.g. first survey)"))
        self.add_point_cloud_input(self.COMPARED, self.tr("Compared cloud (e.g. later survey)"))
        add_distance_parameters(self)
        self.add_crs_override()
        self.add_point_cloud_output(self.OUTPUT, self.tr("Normal distances"))
        self.add_report_output()
        self.add_number_outputs(
            {
                "POINTS": self.tr("Reference points"),
                "NO_DATA_POINTS": self.tr("Points with an empty prism"),
                "SIGNIFICANT_POINTS": self.tr("Points with |d| > lod95"),
                "SIGNIFICANT_M3C2_POINTS": self.tr("Points with |d| > lod95_m3c2 (M3C2)"),
                "MEDIAN_DISTANCE": self.tr("Median distance"),
            }
        )

    def run_algorithm(self, parameters, context, feedback):
        import numpy as np

        from ..slope_change_provider.io import read_point_cloud, write_point_cloud

        settings = read_distance_parameters(self, parameters, context)
        output_path = self.point_cloud_output(parameters, self.OUTPUT, context)
        report_path = self.parameterAsFileOutput(parameters, "REPORT", context)
        reference_path = self.point_cloud_path(parameters, self.REFERENCE, context)
        compared_path = self.point_cloud_path(parameters, self.COMPARED, context)
        self.check_outputs(parameters, context, [reference_path, compared_path], [self.OUTPUT])
        progress = self.progress(feedback)

        reference = self.run_engine(read_point_cloud, reference_path, progress.sub(0.0, 0.05))
        compared = self.run_engine(read_point_cloud, compared_path, progress.sub(0.05, 0.1))
        units = self.cloud_units(reference, parameters, context, feedback, self.tr("reference"))
        compared_units = self.cloud_units(
            compared, parameters, context, feedback, self.tr("compared")
        )
        feedback.pushInfo(
            self.tr("Reference: {:,} points; compared: {:,} points").format(reference.n, compared.n)
        )
        attributes = measure_change(
            self,
            reference,
            compared,
            units,
            compared_units,
            settings,
            progress.sub(0.1, 0.85),
            feedback,
        )
        measured = np.isfinite(attributes["distance"])
        no_data = int((~measured).sum())
        if no_data:
            feedback.pushWarning(
                self.tr(
                    "{:,} of {:,} reference points found no compared point in their prism: "
                    "their distance is no-data (a gap, an occlusion, or change beyond ±Za/2)."
                ).format(no_data, reference.n)
            )
        self.run_engine(
            write_point_cloud,
            output_path,
            reference,
            attributes,
            metadata={"algorithm": "normaldistance", "compared": compared_path, **settings},
            crs_wkt=units.wkt,
            progress=progress.sub(0.85, 0.98),
        )
        style_on_load(context, output_path, "distance.qml")
        median = float(np.nanmedian(attributes["distance"]))
        significant = int(attributes["significant"].sum())
        significant_m3c2 = int(attributes["significant_m3c2"].sum())
        feedback.pushInfo(
            self.tr(
                "Median distance {:.3f} m; {:,} points significant (|distance| > lod95, its "
                "95 % uncertainty: {:.1%}; on unchanged ground under white noise 4.8–5.0 %) and "
                "{:,} beyond M3C2's mean-to-mean lod95_m3c2 ({:.1%}; for comparisons only: "
                "on the same unchanged ground it flags 61.7–89.1 %)"
            ).format(
                median,
                significant,
                significant / max(reference.n, 1),
                significant_m3c2,
                significant_m3c2 / max(reference.n, 1),
            )
        )
        if report_path:
            report_units = dict(DISTANCE_UNITS)
            if settings["normal_mode"] != "vertical":
                report_units.update(MORPHOMETRY_UNITS)
            self.write_report(
                report_path,
                self.tr("Normal Distance"),
                f"{reference_path} → {compared_path}",
                settings,
                attributes,
                report_units,
                histograms=["distance", "avg_distance", "lod95", "lod95_m3c2"],
                diverging=("distance", "avg_distance"),
            )
        feedback.setProgress(100)
        return {
            self.OUTPUT: output_path,
            "REPORT": report_path,
            "POINTS": reference.n,
            "NO_DATA_POINTS": no_data,
            "SIGNIFICANT_POINTS": significant,
            "SIGNIFICANT_M3C2_POINTS": significant_m3c2,
            "MEDIAN_DISTANCE": median,
        }


def add_distance_parameters(algorithm):
    """R, N_min, orientation, r, Za, Ra, direction and registration error (the comparison's
    parameters), shared by Normal Distance and Change Series."""
    tr = algorithm.tr
    add_normal_parameters(algorithm)
    algorithm.add_length(
        NormalDistanceAlgorithm.BASE_HALF_SIDE, tr("Prism base half-side r (m)"), 0.5, minimum=1e-6
    )
    algorithm.add_length(
        NormalDistanceAlgorithm.MAX_LENGTH,
        tr("Prism length Za (m; change up to ±Za/2 is found)"),
        5.0,
        minimum=1e-6,
    )
    algorithm.add_length(
        NormalDistanceAlgorithm.AVERAGE_HALF_SIDE,
        tr("Averaging cube half-side Ra (m; 0 = no averaging)"),
        1.0,
    )
    algorithm.add_choice(
        NormalDistanceAlgorithm.NORMAL_MODE,
        tr("Direction of measurement"),
        [tr("Local normal (thesis)"), tr("Vertical (DEM of difference)")],
    )
    algorithm.add_length(
        NormalDistanceAlgorithm.REGISTRATION_ERROR, tr("Registration error (m)"), 0.0
    )


def read_distance_parameters(algorithm, parameters, context):
    """The values of :func:`add_distance_parameters` as a plain dict (stored in the output)."""
    number = algorithm.parameterAsDouble
    settings = read_normal_parameters(algorithm, parameters, context)
    settings.update(
        base_half_side=number(parameters, NormalDistanceAlgorithm.BASE_HALF_SIDE, context),
        max_length=number(parameters, NormalDistanceAlgorithm.MAX_LENGTH, context),
        average_half_side=number(parameters, NormalDistanceAlgorithm.AVERAGE_HALF_SIDE, context),
        normal_mode=NORMAL_MODES[
            algorithm.parameterAsEnum(parameters, NormalDistanceAlgorithm.NORMAL_MODE, context)
        ],
        registration_error=number(parameters, NormalDistanceAlgorithm.REGISTRATION_ERROR, context),
    )
    return settings


def measure_change(
    algorithm, reference, compared, units, compared_units, settings, progress, feedback
):
    """Morphometry (or vertical normals) of ``reference`` and the normal distances to
    ``compared``: the attributes of a Normal Distance output, all in metres."""
    import numpy as np

    from ..slope_change_provider.engine.morphometry import morphometry
    from ..slope_change_provider.engine.normal_distance import normal_distance

    tr = algorithm.tr
    algorithm.check_same_crs(units, compared_units)
    reference_xyz = units.to_metres(reference.xyz)
    if settings["normal_mode"] == "vertical":
        attributes = {}
        normals = np.zeros((reference.n, 3))
        normals[:, 2] = 1.0
    else:
        attributes = reference_morphometry(algorithm, reference, settings, feedback)
        if attributes is None:
            feedback.pushInfo(tr("Fitting the reference's local planes"))
            attributes = algorithm.run_engine(
                morphometry,
                reference_xyz,
                settings["cube_half_side"],
                settings["min_points"],
                settings["orientation"],
                sensor_in_metres(settings, units),
                progress.sub(0.0, 0.4),
            )
        normals = np.column_stack(
            [attributes["normal_x"], attributes["normal_y"], attributes["normal_z"]]
        ).astype(float)
    check_prism_shape(algorithm, settings)
    feedback.pushInfo(tr("Measuring along the normals in the prisms"))
    distances = algorithm.run_engine(
        normal_distance,
        reference_xyz,
        compared_units.to_metres(compared.xyz),
        normals,
        settings["base_half_side"],
        settings["max_length"],
        settings["average_half_side"],
        settings["registration_error"],
        progress.sub(0.4, 1.0),
    )
    if not np.isfinite(distances["distance"]).any():
        raise QgsProcessingException(
            tr(
                "No reference point found any compared point in its prism: the clouds {} and {} "
                "do not overlap. Check that both clouds are in the same CRS and cover the same "
                "area (reference x {:.1f}–{:.1f}, y {:.1f}–{:.1f}; compared x {:.1f}–{:.1f}, "
                "y {:.1f}–{:.1f}), or lengthen the prism (Za)."
            ).format(
                reference.source, compared.source, *_extent(reference.xyz), *_extent(compared.xyz)
            )
        )
    attributes.update(distances)
    return attributes


def check_prism_shape(algorithm, settings):
    """Refuse a prism so long for its base that the search's buffers of cell columns
    (:data:`PRISM_BUFFER_BYTES` per thread at most) would not fit in memory."""
    from ..slope_change_provider.engine.grid import prism_scratch_rows

    half_base, length = settings["base_half_side"], settings["max_length"]
    needed = 32 * prism_scratch_rows(half_base, 0.5 * length, half_base)
    if needed > PRISM_BUFFER_BYTES:
        raise QgsProcessingException(
            algorithm.tr(
                "The prism is too long for its base: Za = {:g} m on r = {:g} m would need "
                "{:.3g} GB of search buffers per thread. Shorten MAX_LENGTH (Za) or widen "
                "BASE_HALF_SIDE (r); Za up to about 5000 × r works."
            ).format(length, half_base, needed / 1e9)
        )


def reference_morphometry(algorithm, reference, settings, feedback):
    """The reference's Morphometry attributes when it is a Morphometry output made with
    the same R, N_min and orientation; None when they have to be computed."""
    tr = algorithm.tr
    metadata = reference.metadata or {}
    names = ("normal_x", "normal_y", "normal_z") + tuple(MORPHOMETRY_UNITS)
    if metadata.get("algorithm") not in ("morphometry", "normaldistance"):
        return None
    if any(metadata.get(key) != settings[key] for key in NORMAL_SETTINGS):
        feedback.pushInfo(
            tr(
                "The reference is a Morphometry output made with other parameters: its "
                "planes are computed again with R = {} m."
            ).format(settings["cube_half_side"])
        )
        return None
    if not all(name in reference.attributes for name in names):
        return None
    feedback.pushInfo(tr("Reusing the reference's Morphometry normals"))
    return {name: reference.attributes[name] for name in names}


def _extent(xyz):
    return xyz[:, 0].min(), xyz[:, 0].max(), xyz[:, 1].min(), xyz[:, 1].max()
