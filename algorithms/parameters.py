"""Every parameter name of the Slope Change algorithms, and the groups that add them to an
algorithm and read them back as the workflow's settings.

A reader finds where a parameter goes in one hop: here it becomes a field of a settings
dataclass (``slope_change_provider/workflow/settings.py``), which the workflow passes on to
the engine.
"""

from qgis.core import (
    QgsProcessingParameterBoolean,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterPointCloudAttribute,
    QgsProcessingParameterString,
)

from ..slope_change_provider.workflow import (
    CLUSTER_METHODS,
    HULLS,
    LOD_METHODS,
    NORMAL_MODES,
    ORIENTATIONS,
    SERIES_MODES,
    DistanceSettings,
    LodSettings,
    NormalSettings,
    SeriesSettings,
    ZoneSettings,
    parse_sensor_position,
)
from .base import LONGEST_LENGTH
from .compat import POLYGON_LAYER

# inputs and outputs
INPUT = "INPUT"
REFERENCE = "REFERENCE"
COMPARED = "COMPARED"
EPOCHS = "EPOCHS"
CRS = "CRS"
OUTPUT = "OUTPUT"
ZONES = "ZONES"
EVOLUTION = "EVOLUTION"
OUTPUT_FOLDER = "OUTPUT_FOLDER"
REPORT = "REPORT"
# the planes (NormalSettings)
CUBE_HALF_SIDE = "CUBE_HALF_SIDE"
MIN_POINTS = "MIN_POINTS"
NORMAL_ORIENTATION = "NORMAL_ORIENTATION"
SENSOR_POSITION = "SENSOR_POSITION"
# the comparison (DistanceSettings)
BASE_HALF_SIDE = "BASE_HALF_SIDE"
MAX_LENGTH = "MAX_LENGTH"  # the prism's full length Za (DistanceSettings.prism_full_length)
AVERAGE_HALF_SIDE = "AVERAGE_HALF_SIDE"
NORMAL_MODE = "NORMAL_MODE"
REGISTRATION_ERROR = "REGISTRATION_ERROR"
# the level of detection (LodSettings)
STABLE_AREAS = "STABLE_AREAS"
FIELD = "FIELD"
METHOD = "METHOD"
LOD_METHOD = "LOD_METHOD"  # METHOD's name in Change Series
LOD_VALUE = "LOD_VALUE"
CORRECT_BIAS = "CORRECT_BIAS"
LOD_SCOPE = "LOD_SCOPE"
# the zones (ZoneSettings)
LOD = "LOD"
FACTOR = "FACTOR"
CLUSTER_METHOD = "CLUSTER_METHOD"  # METHOD's name in Change Series
MIN_NEIGHBOURS = "MIN_NEIGHBOURS"
MIN_ZONE_POINTS = "MIN_ZONE_POINTS"
HULL = "HULL"
CONCAVE_RATIO = "CONCAVE_RATIO"
# the series (SeriesSettings)
DATES = "DATES"
MODE = "MODE"
PRE_ALARM_RATE = "PRE_ALARM_RATE"
ALARM_RATE = "ALARM_RATE"

LOD_SCOPES = ("period", "shared")

#: the largest alert rate (mm/h) a parameter takes: 10 m/h is a collapse, not a rate to watch
LARGEST_RATE = 10000.0


def add_normal_parameters(algorithm):
    """R, N_min and the normals' orientation (:class:`NormalSettings`)."""
    tr = algorithm.tr
    algorithm.add_length(
        CUBE_HALF_SIDE, tr("Neighbourhood cube half-side R (m)"), 1.0, minimum=1e-6
    )
    algorithm.add_count(MIN_POINTS, tr("Minimum number of neighbours N_min"), 10, 3)
    algorithm.add_choice(
        NORMAL_ORIENTATION,
        tr("Orientation of the normals"),
        [tr("Upward"), tr("Towards the sensor position")],
    )
    algorithm.addParameter(
        QgsProcessingParameterString(
            SENSOR_POSITION,
            tr("Sensor position x, y, z (in the cloud's CRS; for 'towards the sensor')"),
            optional=True,
        )
    )
    algorithm.mark_advanced(MIN_POINTS, NORMAL_ORIENTATION, SENSOR_POSITION)


def read_normal_parameters(algorithm, parameters, context) -> NormalSettings:
    """The values of :func:`add_normal_parameters`."""
    orientation = ORIENTATIONS[algorithm.parameterAsEnum(parameters, NORMAL_ORIENTATION, context)]
    sensor = None
    if orientation == "sensor":
        text = algorithm.parameterAsString(parameters, SENSOR_POSITION, context)
        sensor = parse_sensor_position(text)
    return NormalSettings(
        cube_half_side=algorithm.parameterAsDouble(parameters, CUBE_HALF_SIDE, context),
        min_points=algorithm.parameterAsInt(parameters, MIN_POINTS, context),
        orientation=orientation,
        sensor_position=sensor,
    )


def add_distance_parameters(algorithm):
    """The planes, r, Za, Ra, direction and registration error (:class:`DistanceSettings`)."""
    tr = algorithm.tr
    add_normal_parameters(algorithm)
    algorithm.add_length(BASE_HALF_SIDE, tr("Prism base half-side r (m)"), 0.5, minimum=1e-6)
    algorithm.add_length(
        MAX_LENGTH, tr("Prism length Za (m; change up to ±Za/2 is found)"), 5.0, minimum=1e-6
    )
    algorithm.add_length(
        AVERAGE_HALF_SIDE, tr("Averaging cube half-side Ra (m; 0 = no averaging)"), 1.0
    )
    algorithm.add_choice(
        NORMAL_MODE,
        tr("Direction of measurement"),
        [tr("Local normal (thesis)"), tr("Vertical (DEM of difference)")],
    )
    algorithm.add_length(REGISTRATION_ERROR, tr("Registration error (m)"), 0.0)
    algorithm.mark_advanced(AVERAGE_HALF_SIDE, NORMAL_MODE, REGISTRATION_ERROR)


def read_distance_parameters(algorithm, parameters, context) -> DistanceSettings:
    """The values of :func:`add_distance_parameters`."""
    number = algorithm.parameterAsDouble
    return DistanceSettings(
        normal=read_normal_parameters(algorithm, parameters, context),
        base_half_side=number(parameters, BASE_HALF_SIDE, context),
        prism_full_length=number(parameters, MAX_LENGTH, context),
        average_half_side=number(parameters, AVERAGE_HALF_SIDE, context),
        normal_mode=NORMAL_MODES[algorithm.parameterAsEnum(parameters, NORMAL_MODE, context)],
        registration_error=number(parameters, REGISTRATION_ERROR, context),
    )


def add_lod_parameters(algorithm, method_name=METHOD, cloud=None):
    """Stable areas, distance field (an attribute of the input ``cloud``, or a name when the
    field is computed), method (parameter ``method_name``), user value and bias correction
    (:class:`LodSettings`; the polygons are read by the algorithm)."""
    tr = algorithm.tr
    algorithm.addParameter(
        QgsProcessingParameterFeatureSource(
            STABLE_AREAS, tr("Stable areas (polygons)"), [POLYGON_LAYER], optional=True
        )
    )
    add_field_parameter(algorithm, cloud)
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
    algorithm.add_length(LOD_VALUE, tr("User level of detection (m)"), None, optional=True)
    algorithm.addParameter(
        QgsProcessingParameterBoolean(
            CORRECT_BIAS,
            tr("Subtract the mean stable distance (registration offset)"),
            defaultValue=False,
        )
    )
    algorithm.mark_advanced(CORRECT_BIAS)


def add_field_parameter(algorithm, cloud=None):
    """``FIELD``: the distance attribute (m) the level of detection and the zones use,
    picked among the attributes of the point cloud input ``cloud`` (typed when the input is
    a file QGIS cannot open, or when there is no such input: then it is advanced)."""
    if cloud is None:
        algorithm.addParameter(
            QgsProcessingParameterString(
                FIELD, algorithm.tr("Distance attribute"), defaultValue="avg_distance"
            )
        )
        algorithm.mark_advanced(FIELD)
        return
    # optional: with a file input the dialog's list is empty and the value left empty
    algorithm.addParameter(
        QgsProcessingParameterPointCloudAttribute(
            FIELD,
            algorithm.tr("Distance attribute (empty: avg_distance)"),
            defaultValue="avg_distance",
            parentLayerParameterName=cloud,
            optional=True,
        )
    )


def read_field(algorithm, parameters, context) -> str:
    """The value of :func:`add_field_parameter` (a one-item list from a picked attribute);
    its default when empty, as the dialog leaves it when the input is a file QGIS cannot
    open (its attribute list is then empty)."""
    value = parameters.get(FIELD)
    if isinstance(value, (list, tuple)):
        value = value[0] if value else ""
    elif value not in (None, ""):
        value = algorithm.parameterAsString(parameters, FIELD, context)
    text = str(value or "").strip()
    return text or algorithm.parameterDefinition(FIELD).defaultValue()


def read_lod_parameters(algorithm, parameters, context, method_name=METHOD) -> LodSettings:
    """The values of :func:`add_lod_parameters` but the polygons."""
    method = LOD_METHODS[algorithm.parameterAsEnum(parameters, method_name, context)]
    user_value = None
    if method == "user" and parameters.get(LOD_VALUE) not in (None, ""):
        user_value = algorithm.parameterAsDouble(parameters, LOD_VALUE, context)
    return LodSettings(
        field=read_field(algorithm, parameters, context),
        method=method,
        user_value=user_value,
        correct_bias=algorithm.parameterAsBool(parameters, CORRECT_BIAS, context),
    )


def add_clustering_parameters(algorithm, method_name=METHOD):
    """Clustering method (parameter ``method_name``), F, DBSCAN's neighbours, minimum zone
    size and outline (:class:`ZoneSettings`)."""
    tr = algorithm.tr
    algorithm.add_choice(
        method_name,
        tr("Clustering"),
        [
            tr("Linkage: F × mean nearest-neighbour distance (thesis)"),
            tr("DBSCAN: linkage plus a minimum number of neighbours (noisy slopes)"),
        ],
    )
    algorithm.add_decimal(FACTOR, tr("Multiplication factor F"), 10.0, 0.0, LONGEST_LENGTH, 1)
    algorithm.add_count(MIN_NEIGHBOURS, tr("DBSCAN: minimum neighbours of a core point"), 5, 1)
    algorithm.add_count(MIN_ZONE_POINTS, tr("Minimum points per zone"), 10, 3)
    algorithm.add_choice(HULL, tr("Zone outline"), [tr("Convex hull (thesis)"), tr("Concave hull")])
    algorithm.add_decimal(
        CONCAVE_RATIO, tr("Concave hull ratio (0 = tightest, 1 = convex)"), 0.3, 0.0, 1.0, 2
    )
    algorithm.mark_advanced(MIN_NEIGHBOURS, HULL, CONCAVE_RATIO)


def read_clustering_parameters(algorithm, parameters, context, method_name=METHOD):
    """The values of :func:`add_clustering_parameters` as :class:`ZoneSettings`."""
    enum = algorithm.parameterAsEnum
    return ZoneSettings(
        method=CLUSTER_METHODS[enum(parameters, method_name, context)],
        factor=algorithm.parameterAsDouble(parameters, FACTOR, context),
        min_neighbours=algorithm.parameterAsInt(parameters, MIN_NEIGHBOURS, context),
        min_zone_points=algorithm.parameterAsInt(parameters, MIN_ZONE_POINTS, context),
        hull=HULLS[enum(parameters, HULL, context)],
        concave_ratio=algorithm.parameterAsDouble(parameters, CONCAVE_RATIO, context),
    )


def add_series_parameters(algorithm):
    """The periods, every step's parameters, the LoD's scope and the alert rates
    (:class:`SeriesSettings`)."""
    tr = algorithm.tr
    algorithm.add_choice(
        MODE,
        tr("Periods"),
        [
            tr("Each survey against the reference (thesis periods A, B, C…)"),
            tr("Each survey against the one before"),
        ],
    )
    add_distance_parameters(algorithm)
    add_lod_parameters(algorithm, LOD_METHOD)
    algorithm.add_choice(
        LOD_SCOPE,
        tr("Level of detection"),
        [
            tr("One per period (from that period's stable distances)"),
            tr("One for the whole series (all periods' stable distances pooled)"),
        ],
    )
    add_clustering_parameters(algorithm, CLUSTER_METHOD)
    for name, description in (
        (PRE_ALARM_RATE, tr("Pre-alarm rate (mm/h; empty: no alert levels)")),
        (ALARM_RATE, tr("Alarm rate (mm/h)")),
    ):
        algorithm.add_decimal(name, description, None, 0.0, LARGEST_RATE, 2, optional=True)


def read_series_parameters(algorithm, parameters, context) -> SeriesSettings:
    """The values of :func:`add_series_parameters`."""
    scope = LOD_SCOPES[algorithm.parameterAsEnum(parameters, LOD_SCOPE, context)]
    return SeriesSettings(
        distance=read_distance_parameters(algorithm, parameters, context),
        lod=read_lod_parameters(algorithm, parameters, context, LOD_METHOD),
        zones=read_clustering_parameters(algorithm, parameters, context, CLUSTER_METHOD),
        mode=SERIES_MODES[algorithm.parameterAsEnum(parameters, MODE, context)],
        shared_lod=scope == "shared",
        pre_alarm=optional_number(algorithm, parameters, PRE_ALARM_RATE, context),
        alarm=optional_number(algorithm, parameters, ALARM_RATE, context),
    )


def optional_number(algorithm, parameters, name, context):
    """A number parameter's value, None when left empty."""
    if parameters.get(name) in (None, ""):
        return None
    return algorithm.parameterAsDouble(parameters, name, context)
