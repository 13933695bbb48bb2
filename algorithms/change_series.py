"""Processing algorithm ``slopechange:changeseries``: many epochs, zones followed over time."""

import datetime
import os

from qgis.core import (
    QgsFeature,
    QgsProcessingException,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFolderDestination,
    QgsProcessingParameterMultipleLayers,
    QgsProcessingParameterNumber,
    QgsProcessingParameterString,
)

from .base import SlopeChangeAlgorithm, attribute_value, new_field
from .cluster_zones import (
    KIND,
    add_clustering_parameters,
    find_zones,
    read_clustering_parameters,
    style_zones,
    zone_feature,
    zone_fields,
)
from .compat import DOUBLE, FILES, NO_GEOMETRY, POLYGON_LAYER, POLYGON_Z, TABLE
from .level_of_detection import (
    LevelOfDetectionAlgorithm,
    add_lod_parameters,
    compute_lod,
    distance_field,
    read_lod_parameters,
    stable_bias,
    stable_point_index,
)
from .normal_distance import add_distance_parameters, measure_change, read_distance_parameters

MODES = ["reference", "previous"]
LOD_SCOPES = ["period", "shared"]

#: the evolution table's fields and types, in order (engine.series.evolution_rows)
EVOLUTION_FIELDS = {
    "track_id": "int",
    "period": "string",
    "start_date": "string",
    "end_date": "string",
    "days": "int",
    "zone_id": "int",
    "sign": "int",
    "n_points": "int",
    "area_m2": "double",
    "mean_dist": "double",
    "volume_m3": "double",
    "rate_m_per_day": "double",
    "rate_mm_per_h": "double",
    "cumulative_dist": "double",
    "interval_days": "int",
    "interval_change": "double",
    "interval_rate_mm_per_h": "double",
    "alert": "string",
    "lod": "double",
}

#: fields the zones layer of a series has before the usual zone fields
PERIOD_FIELDS = {
    "period": "string",
    "track_id": "int",
    "start_date": "string",
    "end_date": "string",
}


class ChangeSeriesAlgorithm(SlopeChangeAlgorithm):
    """A reference and several later epochs: change, zones and rates period by period."""

    REFERENCE = "REFERENCE"
    EPOCHS = "EPOCHS"
    DATES = "DATES"
    MODE = "MODE"
    LOD_METHOD = "LOD_METHOD"
    LOD_SCOPE = "LOD_SCOPE"
    CLUSTER_METHOD = "CLUSTER_METHOD"
    PRE_ALARM_RATE = "PRE_ALARM_RATE"
    ALARM_RATE = "ALARM_RATE"
    OUTPUT_FOLDER = "OUTPUT_FOLDER"
    ZONES = "ZONES"
    EVOLUTION = "EVOLUTION"

    ALGORITHM_ID = "changeseries"
    DISPLAY_NAME = "Change Series"
    TAGS = "epochs,series,monitoring,rate,velocity,early warning,alert,time,zones,landslide"

    def initAlgorithm(self, config=None):
        self.add_point_cloud_input(self.REFERENCE, self.tr("Reference cloud (first survey)"))
        self.addParameter(
            QgsProcessingParameterMultipleLayers(
                self.EPOCHS, self.tr("Later surveys (point cloud files)"), FILES
            )
        )
        self.addParameter(
            QgsProcessingParameterString(
                self.DATES,
                self.tr(
                    "Survey dates YYYY-MM-DD, reference first, then the later surveys in the "
                    "order given (empty: read from the files' headers)"
                ),
                optional=True,
            )
        )
        self.add_choice(
            self.MODE,
            self.tr("Periods"),
            [
                self.tr("Each survey against the reference (thesis periods A, B, C…)"),
                self.tr("Each survey against the one before"),
            ],
        )
        add_distance_parameters(self)
        add_lod_parameters(self, self.LOD_METHOD)
        self.add_choice(
            self.LOD_SCOPE,
            self.tr("Level of detection"),
            [
                self.tr("One per period (from that period's stable distances)"),
                self.tr("One for the whole series (all periods' stable distances pooled)"),
            ],
        )
        add_clustering_parameters(self, self.CLUSTER_METHOD)
        for name, description in (
            (self.PRE_ALARM_RATE, self.tr("Pre-alarm rate (mm/h; empty: no alert levels)")),
            (self.ALARM_RATE, self.tr("Alarm rate (mm/h)")),
        ):
            self.addParameter(
                QgsProcessingParameterNumber(
                    name,
                    description,
                    DOUBLE,
                    optional=True,
                    minValue=0.0,
                )
            )
        self.add_crs_override()
        self.addParameter(
            QgsProcessingParameterFolderDestination(
                self.OUTPUT_FOLDER, self.tr("Folder for the period clouds")
            )
        )
        self.addParameter(
            QgsProcessingParameterFeatureSink(
                self.ZONES, self.tr("Zones of every period"), POLYGON_LAYER
            )
        )
        self.addParameter(
            QgsProcessingParameterFeatureSink(
                self.EVOLUTION, self.tr("Zone evolution table"), TABLE
            )
        )
        self.add_report_output()
        self.add_number_outputs(
            {"PERIODS": self.tr("Periods"), "TRACKS": self.tr("Zones followed")}
        )

    def run_algorithm(self, parameters, context, feedback):
        import numpy as np

        from ..slope_change_provider.engine.series import (
            epoch_order,
            evolution_rows,
            make_periods,
            track_zones,
        )
        from ..slope_change_provider.io import (
            current_transaction,
            read_point_cloud,
            write_point_cloud,
        )

        distance_settings = read_distance_parameters(self, parameters, context)
        lod_settings = read_lod_parameters(self, parameters, context, self.LOD_METHOD)
        cluster_settings = read_clustering_parameters(
            self, parameters, context, self.CLUSTER_METHOD
        )
        mode = MODES[self.parameterAsEnum(parameters, self.MODE, context)]
        shared_lod = LOD_SCOPES[self.parameterAsEnum(parameters, self.LOD_SCOPE, context)] == (
            "shared"
        )
        pre_alarm = self.optional_number(parameters, self.PRE_ALARM_RATE, context)
        alarm = self.optional_number(parameters, self.ALARM_RATE, context)
        if pre_alarm is not None and alarm is not None and pre_alarm >= alarm:
            raise QgsProcessingException(
                self.tr(
                    "The pre-alarm rate ({} mm/h) must be below the alarm rate ({} mm/h); "
                    "Calatabiano used 0.5 and 1.0 mm/h."
                ).format(pre_alarm, alarm)
            )
        folder = self.parameterAsString(parameters, self.OUTPUT_FOLDER, context)
        report_path = self.parameterAsFileOutput(parameters, "REPORT", context)
        paths = [self.point_cloud_path(parameters, self.REFERENCE, context)]
        paths += [
            os.path.abspath(path)
            for path in self.parameterAsFileList(parameters, self.EPOCHS, context)
        ]
        if len(paths) < 2:
            raise QgsProcessingException(
                self.tr("Give at least one later survey (EPOCHS) to compare with the reference.")
            )
        for path in paths:
            if not os.path.isfile(path):
                raise QgsProcessingException(
                    self.tr("The survey file {} does not exist. Check the path.").format(path)
                )
        self.check_folder(folder)
        # the folder first, so that ZONES and EVOLUTION may lie in it; it is removed again
        # if the run fails (the outputs are committed only at the end, see atomic.py)
        created_folder = not os.path.isdir(folder)
        self.run_engine(os.makedirs, folder, exist_ok=True)
        period_files = []
        try:
            stable_path = self.layer_path(
                parameters, LevelOfDetectionAlgorithm.STABLE_AREAS, context
            )
            self.check_outputs(
                parameters, context, [*paths, stable_path], [self.ZONES, self.EVOLUTION]
            )
            progress = self.progress(feedback)
            source = self.parameterAsSource(
                parameters, LevelOfDetectionAlgorithm.STABLE_AREAS, context
            )

            # the dates come from DATES or the headers, before the long work starts
            clouds = {}
            dates = self.survey_dates(parameters, context, paths)
            order = self.run_engine(epoch_order, dates)
            if order[0] != 0:
                raise QgsProcessingException(
                    self.tr(
                        "The survey {} ({}) is older than the reference {} ({}): the reference "
                        "must be the first survey. Give the oldest survey as REFERENCE, or "
                        "correct DATES."
                    ).format(paths[order[0]], dates[order[0]], paths[0], dates[0])
                )
            if order != sorted(order):
                feedback.pushInfo(
                    self.tr(
                        "The later surveys were not in date order; they are taken in date order."
                    )
                )
            paths = [paths[index] for index in order]
            dates = [dates[index] for index in order]
            periods = make_periods(dates, mode)
            feedback.pushInfo(
                self.tr("{} periods: {}").format(
                    len(periods),
                    "; ".join(f"{p.label} {p.start} → {p.end} ({p.days} days)" for p in periods),
                )
            )

            # stable points of each reference, once; the first survey's before any long work
            stable_cache = {}
            first = self.cloud(paths[0], clouds, progress.sub(0.0, 0.05))
            self.stable_index(
                paths[0],
                first,
                self.cloud_units(first, parameters, context, feedback, self.tr("reference")),
                source,
                lod_settings,
                context,
                feedback,
                stable_cache,
            )
            # pass 1: the normal distances of every period, and their stable distances
            field = lod_settings["field"]
            stable_values = []
            for number, period in enumerate(periods):
                step = progress.sub(
                    0.05 + 0.6 * number / len(periods), 0.05 + 0.6 * (number + 1) / len(periods)
                )
                feedback.pushInfo(
                    self.tr("Period {}: {} → {}").format(
                        period.label, paths[period.reference], paths[period.compared]
                    )
                )
                reference = self.cloud(paths[period.reference], clouds, step.sub(0.0, 0.1))
                compared = self.cloud(paths[period.compared], clouds, step.sub(0.1, 0.2))
                units = self.cloud_units(
                    reference, parameters, context, feedback, self.tr("reference")
                )
                compared_units = self.cloud_units(
                    compared, parameters, context, feedback, self.tr("compared")
                )
                attributes = measure_change(
                    self,
                    reference,
                    compared,
                    units,
                    compared_units,
                    distance_settings,
                    step.sub(0.2, 0.85),
                    feedback,
                )
                path = os.path.join(folder, f"distances_{period.label}.copc.laz")
                self.run_engine(
                    write_point_cloud,
                    path,
                    reference,
                    attributes,
                    metadata={
                        "algorithm": "normaldistance",
                        "compared": paths[period.compared],
                        "period": period.label,
                        **distance_settings,
                    },
                    crs_wkt=units.wkt,
                    progress=step.sub(0.85, 1.0),
                )
                period_files.append(path)
                polygon_index, names = self.stable_index(
                    paths[period.reference],
                    reference,
                    units,
                    source,
                    lod_settings,
                    context,
                    feedback,
                    stable_cache,
                )
                values = attributes[field].astype(float) if field in attributes else None
                if values is None:
                    raise QgsProcessingException(
                        self.tr(
                            "Normal Distance writes no attribute '{}': choose avg_distance or "
                            "distance."
                        ).format(field)
                    )
                stable_values.append((values, polygon_index, names))
                # keep in memory only the cloud the next period reads again
                clouds.pop(paths[period.reference if mode == "previous" else period.compared], None)

            # the levels of detection
            if shared_lod:
                pooled = np.concatenate([v for v, _, _ in stable_values])
                pooled_index = np.concatenate(
                    [np.where(i >= 0, 0, -1) for _, i, _ in stable_values]
                )
                result, _ = compute_lod(
                    self,
                    pooled,
                    pooled_index,
                    [self.tr("all periods")] if source else [],
                    lod_settings,
                    feedback,
                )
                lods = [float(result["lod"])] * len(periods)
                biases = [stable_bias(result, lod_settings)] * len(periods)
            else:
                lods, biases = [], []
                for period, (values, polygon_index, names) in zip(periods, stable_values):
                    feedback.pushInfo(
                        self.tr("Level of detection of period {}").format(period.label)
                    )
                    result, _ = compute_lod(
                        self, values, polygon_index, names, lod_settings, feedback
                    )
                    lods.append(float(result["lod"]))
                    biases.append(stable_bias(result, lod_settings))
            stable_values.clear()

            # pass 2: the zones of every period, followed across periods
            zones_per_period, points_per_period, units_per_period = [], [], []
            for number, (period, path) in enumerate(zip(periods, period_files)):
                step = progress.sub(
                    0.65 + 0.25 * number / len(periods), 0.65 + 0.25 * (number + 1) / len(periods)
                )
                cloud = self.run_engine(
                    read_point_cloud, current_transaction().written_path(path), step.sub(0.0, 0.3)
                )
                units = self.cloud_units(cloud, parameters, context, feedback, self.tr("period"))
                values = distance_field(self, cloud, field) - biases[number]
                result = find_zones(
                    self, cloud, units, values, lods[number], cluster_settings, step.sub(0.3, 1.0)
                )
                feedback.pushInfo(
                    self.tr("Period {}: LoD {:.3f} m, {} zones").format(
                        period.label, lods[number], len(result.zones)
                    )
                )
                xyz = units.to_metres(cloud.xyz)
                zones_per_period.append(result.zones)
                points_per_period.append(
                    [(zone.sign, xyz[zone.member_index]) for zone in result.zones]
                )
                units_per_period.append(units)
            tolerance = 2.0 * distance_settings["base_half_side"]
            track_ids = track_zones(points_per_period, tolerance)
            points_per_period.clear()
            rows = evolution_rows(
                periods, zones_per_period, track_ids, lods, mode, pre_alarm, alarm
            )

            zones_id = self.write_zones(
                parameters,
                context,
                periods,
                zones_per_period,
                track_ids,
                units_per_period,
                lods,
                cluster_settings["factor"],
            )
            evolution_id = self.write_evolution(parameters, context, rows)
            if report_path:
                self.series_report(
                    report_path,
                    paths,
                    dates,
                    periods,
                    lods,
                    rows,
                    settings={
                        "mode": mode,
                        **distance_settings,
                        **lod_settings,
                        **cluster_settings,
                        "pre_alarm_mm_per_h": pre_alarm,
                        "alarm_mm_per_h": alarm,
                    },
                )
        except BaseException:
            current_transaction().rollback()
            if created_folder and not os.listdir(folder):
                os.rmdir(folder)
            raise
        feedback.setProgress(100)
        return {
            self.OUTPUT_FOLDER: folder,
            self.ZONES: zones_id,
            self.EVOLUTION: evolution_id,
            "REPORT": report_path,
            "PERIODS": len(periods),
            "TRACKS": max((max(ids) for ids in track_ids if ids), default=0),
        }

    def check_folder(self, folder):
        """Refuse, before any work, a folder for the period clouds that is a file or lies
        below one."""
        parent = os.path.abspath(folder)
        while not os.path.exists(parent) and os.path.dirname(parent) != parent:
            parent = os.path.dirname(parent)
        if not os.path.isdir(parent):
            raise QgsProcessingException(
                self.tr(
                    "The folder for the period clouds {} cannot be made: {} is a file. Choose "
                    "a folder."
                ).format(folder, parent)
            )

    def stable_index(self, path, cloud, units, source, lod_settings, context, feedback, cache):
        """The stable polygon of each point of the reference ``cloud`` read from ``path``
        (see level_of_detection.stable_point_index), computed once per reference."""
        if path not in cache:
            cache[path] = stable_point_index(
                self, cloud, units, source, lod_settings, context, feedback, None
            )
        return cache[path]

    def optional_number(self, parameters, name, context):
        """A number parameter's value, None when left empty."""
        if parameters.get(name) in (None, ""):
            return None
        return self.parameterAsDouble(parameters, name, context)

    def cloud(self, path, clouds, progress):
        """The cloud at ``path``, read once and kept in ``clouds``."""
        from ..slope_change_provider.io import read_point_cloud

        if path not in clouds:
            clouds[path] = self.run_engine(read_point_cloud, path, progress)
        return clouds[path]

    def survey_dates(self, parameters, context, paths):
        """The survey date of each file: from DATES, else from the file's header."""
        from ..slope_change_provider.io import file_survey_date

        text = self.parameterAsString(parameters, self.DATES, context).strip()
        if text:
            parts = [part for part in text.replace(";", ",").replace(" ", ",").split(",") if part]
            if len(parts) != len(paths):
                raise QgsProcessingException(
                    self.tr(
                        "DATES has {} dates but there are {} surveys (the reference and {} "
                        "later ones): give one date YYYY-MM-DD per survey, the reference first."
                    ).format(len(parts), len(paths), len(paths) - 1)
                )
            try:
                return [datetime.date.fromisoformat(part) for part in parts]
            except ValueError:
                raise QgsProcessingException(
                    self.tr("The dates must be written YYYY-MM-DD (got '{}').").format(text)
                ) from None
        dates = []
        for path in paths:
            date = self.run_engine(file_survey_date, path)
            if date is None:
                raise QgsProcessingException(
                    self.tr(
                        "The survey {} has no date in its header: give every survey's date in "
                        "DATES (YYYY-MM-DD, the reference first)."
                    ).format(path)
                )
            dates.append(date)
        return dates

    def write_zones(
        self, parameters, context, periods, zones_per_period, track_ids, units, lods, factor
    ):
        """All periods' zones in one layer, with their period and track."""
        fields = zone_fields(PERIOD_FIELDS)

        def features():
            for period, zones, ids, period_units, lod in zip(
                periods, zones_per_period, track_ids, units, lods
            ):
                extra = {
                    "period": period.label,
                    "start_date": period.start.isoformat(),
                    "end_date": period.end.isoformat(),
                }
                for zone, track in zip(zones, ids):
                    yield zone_feature(
                        fields, zone, period_units, lod, factor, {**extra, "track_id": track}
                    )

        zones_id = self.write_layer(
            parameters, self.ZONES, context, fields, POLYGON_Z, units[0].crs, features()
        )
        style_zones(zones_id, context)
        return zones_id

    def write_evolution(self, parameters, context, rows):
        """The zone evolution table (no geometry)."""
        from qgis.core import QgsCoordinateReferenceSystem, QgsFields

        fields = QgsFields()
        for name, kind in EVOLUTION_FIELDS.items():
            fields.append(new_field(name, kind))

        def features():
            for row in rows:
                feature = QgsFeature(fields)
                feature.setAttributes([attribute_value(row[name]) for name in EVOLUTION_FIELDS])
                yield feature

        return self.write_layer(
            parameters,
            self.EVOLUTION,
            context,
            fields,
            NO_GEOMETRY,
            QgsCoordinateReferenceSystem(),
            features(),
        )

    def series_report(self, path, paths, dates, periods, lods, rows, settings):
        """Periods, the evolution sheet and each zone's cumulative displacement over time."""
        from ..slope_change_provider.report import Report

        report = Report(
            self.tr("Change Series"), subtitle=", ".join(os.path.basename(p) for p in paths)
        )
        report.add_parameters(settings)
        report.add_table(
            [self.tr("survey"), self.tr("date")],
            [[os.path.basename(p), d.isoformat()] for p, d in zip(paths, dates)],
            caption=self.tr("Surveys in date order"),
        )
        report.add_table(
            [
                self.tr("period"),
                self.tr("from"),
                self.tr("to"),
                self.tr("days"),
                self.tr("LoD (m)"),
            ],
            [
                [p.label, p.start.isoformat(), p.end.isoformat(), p.days, lod]
                for p, lod in zip(periods, lods)
            ],
            caption=self.tr("Periods"),
        )
        headers = list(EVOLUTION_FIELDS)
        report.add_table(
            headers,
            [[row[name] for name in headers] for row in rows],
            caption=self.tr(
                "Zone evolution: rate = mean distance ÷ days of the period; cumulative = "
                "displacement since the first survey; {} = detachment / depletion, {} = "
                "deformation / accumulation."
            ).format(-1, 1),
        )
        series = {}
        for row in rows:
            label = self.tr("zone {} ({})").format(row["track_id"], KIND[row["sign"]].split(" ")[0])
            x, y = series.setdefault(label, ([dates[0]], [0.0]))
            x.append(datetime.date.fromisoformat(row["end_date"]))
            y.append(row["cumulative_dist"])
        if series:
            report.add_line_chart(
                series,
                self.tr("survey date"),
                self.tr("cumulative mean displacement (m)"),
                caption=self.tr("Cumulative displacement of each zone followed across periods"),
            )
        else:
            report.add_paragraph(self.tr("No zone exceeds the level of detection in any period."))
        self.run_engine(report.write, path)
