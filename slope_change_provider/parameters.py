"""Every parameter name of the Slope Change algorithms, and the groups that add them to an
algorithm and read them back as the workflow's settings.

A reader finds where a parameter goes in one hop: here it becomes a field of a settings
dataclass (``slopechange/workflow/settings.py``), which the workflow passes on to
the engine.
"""

from qgis.core import (
    QgsProcessingParameterBoolean,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterFile,
    QgsProcessingParameterNumber,
    QgsProcessingParameterPointCloudAttribute,
    QgsProcessingParameterString,
)

from slopechange.workflow import (
    CLUSTER_METHODS,
    HULLS,
    LOD_METHODS,
    MOTIONS,
    NORMAL_MODES,
    ORIENTATIONS,
    REGISTRATION_METHODS,
    RETURN_CHOICES,
    SERIES_MODES,
    CleaningSettings,
    CoregistrationSettings,
    DistanceSettings,
    LodSettings,
    NormalSettings,
    SeriesSettings,
    ZoneSettings,
    parse_sensor_position,
)

from .compat import ADVANCED, DOUBLE, INTEGER, POLYGON_LAYER
from .declarations import LONGEST_LENGTH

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
REGISTER = "REGISTER"  # Change Series: register each later survey first
# the co-registration (CoregistrationSettings)
MOTION = "MOTION"
REGISTRATION_METHOD = "REGISTRATION_METHOD"  # METHOD's name in Change Series
MAX_DISTANCE = "MAX_DISTANCE"
MAX_ITERATIONS = "MAX_ITERATIONS"
CONVERGENCE = "CONVERGENCE"
INITIAL_TRANSFORM = "INITIAL_TRANSFORM"
UNDETERMINED = "UNDETERMINED"  # directions of the motion the stable areas do not fix
UNDETERMINED_CHOICES = ("leave", "refuse")
TRANSFORM = "TRANSFORM"
RMS_BEFORE = "RMS_BEFORE"
RMS_AFTER = "RMS_AFTER"
REGISTERED_PATH = "REGISTERED_PATH"  # OUTPUT's file as text: a model's expressions read it
# the cleaning (CleaningSettings)
CLASSES = "CLASSES"
RETURNS = "RETURNS"
SOR_NEIGHBOURS = "SOR_NEIGHBOURS"
SOR_STD_RATIO = "SOR_STD_RATIO"
RADIUS = "RADIUS"
EXCLUDE_AREAS = "EXCLUDE_AREAS"
REMOVED = "REMOVED"

LOD_SCOPES = ("period", "shared")
# the size of a run (TiledSettings)
MEMORY_LIMIT = "MEMORY_LIMIT"
DASK_SCHEDULER = "DASK_SCHEDULER"
#: the provider setting (Options → Processing → Providers → Slope change) that gives
#: DASK_SCHEDULER its default
DASK_SCHEDULER_SETTING = "SLOPECHANGE_DASK_SCHEDULER"

#: every parameter's default is its settings field's default, written once in
#: slopechange/workflow/settings.py
NORMAL_DEFAULTS = NormalSettings()
DISTANCE_DEFAULTS = DistanceSettings()
ZONE_DEFAULTS = ZoneSettings()

#: the largest alert rate (mm/h) a parameter takes: 10 m/h is a collapse, not a rate to watch
LARGEST_RATE = 10000.0


def add_normal_parameters(algorithm):
    """R, N_min and the normals' orientation (:class:`NormalSettings`)."""
    tr = algorithm.tr
    algorithm.add_length(
        CUBE_HALF_SIDE,
        tr("Neighbourhood cube half-side R (m)"),
        NORMAL_DEFAULTS.cube_half_side,
        minimum=1e-6,
    )
    algorithm.add_count(
        MIN_POINTS, tr("Minimum number of neighbours N_min"), NORMAL_DEFAULTS.min_points, 3
    )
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
    algorithm.add_length(
        BASE_HALF_SIDE,
        tr("Prism base half-side r (m)"),
        DISTANCE_DEFAULTS.base_half_side,
        minimum=1e-6,
    )
    algorithm.add_length(
        MAX_LENGTH,
        tr("Prism length Za (m; change up to ±Za/2 is found)"),
        DISTANCE_DEFAULTS.prism_full_length,
        minimum=1e-6,
    )
    algorithm.add_length(
        AVERAGE_HALF_SIDE,
        tr("Averaging cube half-side Ra (m; 0 = no averaging)"),
        DISTANCE_DEFAULTS.average_half_side,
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
    add_polygons_parameter(algorithm, STABLE_AREAS, tr("Stable areas (polygons)"))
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


def add_polygons_parameter(algorithm, name, description):
    """An optional polygon layer (stable areas, exclusion areas), in any CRS."""
    algorithm.addParameter(
        QgsProcessingParameterFeatureSource(name, description, [POLYGON_LAYER], optional=True)
    )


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
    algorithm.add_decimal(
        FACTOR, tr("Multiplication factor F"), ZONE_DEFAULTS.factor, 0.0, LONGEST_LENGTH, 1
    )
    algorithm.add_count(
        MIN_NEIGHBOURS,
        tr("DBSCAN: minimum neighbours of a core point"),
        ZONE_DEFAULTS.min_neighbours,
        1,
    )
    algorithm.add_count(
        MIN_ZONE_POINTS, tr("Minimum points per zone"), ZONE_DEFAULTS.min_zone_points, 3
    )
    algorithm.add_choice(HULL, tr("Zone outline"), [tr("Convex hull (thesis)"), tr("Concave hull")])
    algorithm.add_decimal(
        CONCAVE_RATIO,
        tr("Concave hull ratio (0 = tightest, 1 = convex)"),
        ZONE_DEFAULTS.concave_ratio,
        0.0,
        1.0,
        2,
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
    algorithm.addParameter(
        QgsProcessingParameterBoolean(
            REGISTER,
            tr(
                "Register each later survey to the reference on the stable areas first (its "
                "registration error then replaces REGISTRATION_ERROR)"
            ),
            defaultValue=False,
        )
    )
    add_registration_parameters(algorithm, REGISTRATION_METHOD, with_normals=False)
    for name, description in (
        (PRE_ALARM_RATE, tr("Pre-alarm rate (mm/h; empty: no alert levels)")),
        (ALARM_RATE, tr("Alarm rate (mm/h)")),
    ):
        algorithm.add_decimal(name, description, None, 0.0, LARGEST_RATE, 2, optional=True)


def read_series_parameters(algorithm, parameters, context) -> SeriesSettings:
    """The values of :func:`add_series_parameters`."""
    scope = LOD_SCOPES[algorithm.parameterAsEnum(parameters, LOD_SCOPE, context)]
    distance = read_distance_parameters(algorithm, parameters, context)
    registration = None
    if algorithm.parameterAsBool(parameters, REGISTER, context):
        registration = read_registration_parameters(
            algorithm, parameters, context, REGISTRATION_METHOD, distance.normal
        )
    return SeriesSettings(
        distance=distance,
        registration=registration,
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


def add_scaling_parameters(algorithm):
    """MEMORY_LIMIT (GB) and DASK_SCHEDULER, advanced: how a survey too large for memory is
    cut into tiles, and where the tiles are computed (:class:`TiledSettings`)."""
    tr = algorithm.tr
    memory = QgsProcessingParameterNumber(
        MEMORY_LIMIT,
        tr("Memory limit (GB; larger surveys are processed tile by tile)"),
        DOUBLE,
        defaultValue=2.0,
        minValue=0.001,
        maxValue=4096.0,
    )
    scheduler = QgsProcessingParameterString(
        DASK_SCHEDULER,
        tr("Dask scheduler (e.g. tcp://10.0.0.5:8786; empty: this computer)"),
        optional=True,
    )
    for parameter in (memory, scheduler):
        parameter.setFlags(parameter.flags() | ADVANCED)
        algorithm.addParameter(parameter)


def read_scaling_parameters(algorithm, parameters, context):
    """The values of :func:`add_scaling_parameters`; an empty scheduler takes the provider
    setting's address; a malformed address is refused."""
    from slopechange.execution import ExecutionSettings, check_address
    from slopechange.workflow.tiled import TiledSettings

    address = algorithm.parameterAsString(parameters, DASK_SCHEDULER, context).strip()
    if not address:
        address = provider_setting(DASK_SCHEDULER_SETTING).strip()
    if address:
        check_address(address)  # a malformed address is refused before any work
    return TiledSettings(
        memory_limit_gb=algorithm.parameterAsDouble(parameters, MEMORY_LIMIT, context),
        execution=ExecutionSettings(scheduler_address=address),
    )


def provider_setting(name) -> str:
    """A Processing setting of the provider as text ('' when Processing has none)."""
    try:
        from processing.core.ProcessingConfig import ProcessingConfig
    except ImportError:
        return ""
    return str(ProcessingConfig.getSetting(name) or "").strip()


def add_registration_parameters(algorithm, method_name=METHOD, with_normals=True):
    """Motion, ICP method (parameter ``method_name``), R of the reference's normals (unless
    the algorithm adds it already), largest correspondence distance, iterations,
    convergence (:class:`CoregistrationSettings`; INITIAL_TRANSFORM is added apart)."""
    tr = algorithm.tr
    algorithm.add_choice(
        MOTION,
        tr("Motion"),
        [tr("Rigid (rotation and translation, 6 DOF)"), tr("Translation only")],
    )
    algorithm.add_choice(
        UNDETERMINED,
        tr("Directions of the motion the stable areas do not determine"),
        [tr("Leave them unmoved, with a warning"), tr("Refuse the registration")],
    )
    algorithm.add_choice(
        method_name,
        tr("Registration method"),
        [tr("Point-to-plane ICP (default)"), tr("Point-to-point ICP")],
    )
    if with_normals:
        algorithm.add_length(
            CUBE_HALF_SIDE,
            tr("Cube half-side R of the reference's normals (m)"),
            1.0,
            minimum=1e-6,
        )
    algorithm.add_length(MAX_DISTANCE, tr("Largest correspondence distance (m)"), 1.0, minimum=1e-6)
    algorithm.add_count(MAX_ITERATIONS, tr("Largest number of iterations"), 50, 1)
    parameter = QgsProcessingParameterNumber(
        CONVERGENCE,
        tr("Convergence: stop when the last step moved no point more than (m)"),
        DOUBLE,
        defaultValue=1e-4,
        minValue=1e-9,
        maxValue=1.0,
    )
    parameter.setMetadata({"widget_wrapper": {"decimals": 6}})
    algorithm.addParameter(parameter)


def add_initial_transform_parameter(algorithm):
    """``INITIAL_TRANSFORM``: an optional 4×4 text file (e.g. from a coarse alignment)."""
    algorithm.addParameter(
        QgsProcessingParameterFile(
            INITIAL_TRANSFORM,
            algorithm.tr(
                "Initial transformation (4×4 text file, e.g. from CloudCompare, or its 16 "
                "numbers typed row by row)"
            ),
            optional=True,
            fileFilter=algorithm.tr("Text files (*.txt *.mat *.csv);;All files (*)"),
        )
    )


def read_registration_parameters(
    algorithm, parameters, context, method_name=METHOD, normal=None
) -> CoregistrationSettings:
    """The values of :func:`add_registration_parameters` and INITIAL_TRANSFORM; ``normal``
    the planes' settings when the algorithm has its own (else R only)."""
    from slopechange.workflow import read_initial_transform

    number = algorithm.parameterAsDouble
    initial = None
    value = ""
    if algorithm.parameterDefinition(INITIAL_TRANSFORM) is not None:
        value = algorithm.parameterAsFile(parameters, INITIAL_TRANSFORM, context).strip()
    if value:
        initial = read_initial_transform(value)
    if normal is None:
        normal = NormalSettings(cube_half_side=number(parameters, CUBE_HALF_SIDE, context))
    return CoregistrationSettings(
        normal=normal,
        motion=MOTIONS[algorithm.parameterAsEnum(parameters, MOTION, context)],
        method=REGISTRATION_METHODS[algorithm.parameterAsEnum(parameters, method_name, context)],
        max_distance=number(parameters, MAX_DISTANCE, context),
        max_iterations=algorithm.parameterAsInt(parameters, MAX_ITERATIONS, context),
        convergence=number(parameters, CONVERGENCE, context),
        initial_transform=initial,
        undetermined=UNDETERMINED_CHOICES[
            algorithm.parameterAsEnum(parameters, UNDETERMINED, context)
        ],
    )


def add_cleaning_parameters(algorithm):
    """Classes, returns, statistical outlier removal (k, n), isolated points (N, radius) and
    exclusion polygons (:class:`CleaningSettings`; the polygons are read by the algorithm)."""
    tr = algorithm.tr
    algorithm.addParameter(
        QgsProcessingParameterString(
            CLASSES,
            tr("LAS classes kept, e.g. 2 or 2, 3 (empty: every class)"),
            optional=True,
        )
    )
    algorithm.add_choice(
        RETURNS,
        tr("Returns kept"),
        [
            tr("All"),
            tr("First (return number 1)"),
            tr("Last (return number = number of returns)"),
            tr("Single (one return)"),
        ],
    )
    for name, description in (
        (SOR_NEIGHBOURS, tr("Statistical outlier removal: neighbours k (empty: off)")),
        (
            MIN_NEIGHBOURS,
            tr("Isolated points: fewer neighbours than N within the radius (empty: off)"),
        ),
    ):
        algorithm.addParameter(
            QgsProcessingParameterNumber(name, description, INTEGER, optional=True)
        )
    algorithm.addParameter(
        QgsProcessingParameterNumber(
            SOR_STD_RATIO,
            tr("Statistical outlier removal: limit mean + n·σ, n"),
            DOUBLE,
            defaultValue=2.0,
            minValue=0.0,
        )
    )
    algorithm.add_length(RADIUS, tr("Isolated points: radius (m)"), 1.0, minimum=1e-6)
    add_polygons_parameter(
        algorithm, EXCLUDE_AREAS, tr("Exclusion areas (polygons, e.g. vegetation drawn by hand)")
    )


def read_cleaning_parameters(algorithm, parameters, context) -> CleaningSettings:
    """The values of :func:`add_cleaning_parameters` but the polygons."""
    from slopechange.errors import ParameterError

    text = algorithm.parameterAsString(parameters, CLASSES, context) or ""
    parts = text.replace(";", " ").replace(",", " ").split()
    try:
        classes = tuple(int(part) for part in parts) or None
    except ValueError:
        raise ParameterError(
            f"CLASSES must be LAS class numbers separated by commas, e.g. 2 or 2, 3 (got '{text}')."
        ) from None
    if classes is not None and not all(0 <= value <= 255 for value in classes):
        raise ParameterError(f"LAS classes are numbers from 0 to 255 (got '{text}').")
    return CleaningSettings(
        classes=classes,
        returns=RETURN_CHOICES[algorithm.parameterAsEnum(parameters, RETURNS, context)],
        sor_neighbours=optional_count(algorithm, parameters, SOR_NEIGHBOURS, context),
        sor_std_ratio=algorithm.parameterAsDouble(parameters, SOR_STD_RATIO, context),
        min_neighbours=optional_count(algorithm, parameters, MIN_NEIGHBOURS, context),
        radius=algorithm.parameterAsDouble(parameters, RADIUS, context),
    )


def optional_count(algorithm, parameters, name, context):
    """A whole-number parameter's value, None when left empty."""
    if parameters.get(name) in (None, ""):
        return None
    return algorithm.parameterAsInt(parameters, name, context)


# the ground filter and the vegetation classifier
CELL_SIZE = "CELL_SIZE"
MAX_WINDOW = "MAX_WINDOW"
TERRAIN_SLOPE = "TERRAIN_SLOPE"
HEIGHT_THRESHOLD = "HEIGHT_THRESHOLD"
SLOPE_SCALAR = "SLOPE_SCALAR"
SCALES = "SCALES"
TRAINING_CLOUD = "TRAINING_CLOUD"
TRAINING_AREAS = "TRAINING_AREAS"
CLASS_FIELD = "CLASS_FIELD"
CLASSIFIER = "CLASSIFIER"  # a saved classifier, read
CLASSIFIER_OUTPUT = "CLASSIFIER_OUTPUT"  # the trained classifier, saved
CLASSIFIER_FILTER = "Slope Change classifier (*.json)"


def add_ground_parameters(algorithm, advanced=False):
    """The ground filter's cell, window, slope and thresholds (:class:`GroundSettings`);
    all advanced when ``advanced`` (the classifier's height feature)."""
    from slopechange.workflow.vegetation_settings import GroundSettings

    tr = algorithm.tr
    default = GroundSettings()
    algorithm.add_length(
        CELL_SIZE,
        tr("Ground filter: cell size (m; about the ground points' spacing)"),
        default.cell_size,
        minimum=1e-3,
    )
    algorithm.add_length(
        MAX_WINDOW,
        tr("Ground filter: largest window (m; wider than the widest tree or bush)"),
        default.max_window,
        minimum=1e-3,
    )
    algorithm.add_decimal(
        TERRAIN_SLOPE,
        tr("Ground filter: steepest slope of the terrain (degrees)"),
        default.terrain_slope,
        1.0,
        89.0,
        1,
    )
    algorithm.add_length(
        HEIGHT_THRESHOLD,
        tr("Ground filter: height threshold above the ground surface (m)"),
        default.height_threshold,
        minimum=1e-3,
    )
    algorithm.add_decimal(
        SLOPE_SCALAR,
        tr("Ground filter: threshold added per unit of surface slope (m)"),
        default.slope_scalar,
        0.0,
        100.0,
        2,
    )
    algorithm.mark_advanced(
        *((CELL_SIZE, MAX_WINDOW, TERRAIN_SLOPE, HEIGHT_THRESHOLD) if advanced else ()),
        SLOPE_SCALAR,
    )


def read_ground_parameters(algorithm, parameters, context):
    """The values of :func:`add_ground_parameters`."""
    from slopechange.workflow.vegetation_settings import GroundSettings

    settings = GroundSettings(
        *(
            algorithm.parameterAsDouble(parameters, name, context)
            for name in (CELL_SIZE, MAX_WINDOW, TERRAIN_SLOPE, HEIGHT_THRESHOLD, SLOPE_SCALAR)
        )
    )
    settings.check()
    return settings


def add_feature_parameters(algorithm):
    """SCALES and the ground filter of the height feature (:class:`FeatureSettings`)."""
    algorithm.addParameter(
        QgsProcessingParameterString(
            SCALES,
            algorithm.tr("Scales: cube half-sides of the neighbourhoods (m, comma-separated)"),
            defaultValue="0.5, 1, 2",
        )
    )
    add_ground_parameters(algorithm, advanced=True)


def read_feature_parameters(algorithm, parameters, context):
    """The values of :func:`add_feature_parameters`; scales that are not positive numbers
    are refused with a message."""
    from slopechange.errors import ParameterError
    from slopechange.workflow.vegetation_settings import FeatureSettings

    text = algorithm.parameterAsString(parameters, SCALES, context)
    try:
        scales = tuple(float(item) for item in text.replace(";", ",").split(",") if item.strip())
    except ValueError:
        raise ParameterError(
            algorithm.tr(
                "The scales '{}' are not numbers: give cube half-sides in metres separated by "
                "commas, for example 0.5, 1, 2."
            ).format(text)
        ) from None
    settings = FeatureSettings(scales, read_ground_parameters(algorithm, parameters, context))
    settings.check()
    return settings
