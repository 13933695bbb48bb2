"""Screenshots of Slope Change in the QGIS desktop; run by scripts/desktop_screenshots.sh.

Runs inside QGIS (``qgis --code``): the sample job (Morphometry → Normal Distance → Cluster
Zones on the mountain epochs, skipped when its outputs exist), then the Processing toolbox,
each algorithm's dialog, the styled result on the map and in a 3D map view (its count of
drawn pixels logged as ``3d view: N of M pixels drawn``), saved as PNG files. Then, as a
user tuning a parameter would, it runs every algorithm twice from its dialog with the outputs
loaded on completion, records each run (success, report, the style of each loaded layer) in
``second_runs/runs.json`` and saves the map of each second run; and exits.
Folders come from the environment: SLOPE_CHANGE_REPO, SLOPE_CHANGE_SCREENSHOTS and
SLOPE_CHANGE_OUTPUT (sample job outputs, ``second_runs`` and ``desktop_screenshots.log``).
"""

import json
import os
import time
import traceback

from qgis.core import (
    QgsApplication,
    QgsPointCloudLayer,
    QgsProject,
    QgsVectorLayer,
)
from qgis.gui import QgsProcessingAlgorithmDialogBase
from qgis.PyQt.QtCore import QEventLoop, QPoint, QSize, Qt, QThreadPool, QTimer
from qgis.utils import iface, plugins
from slope_change.slope_change_provider.styles import add_3d_renderer

REPO = os.environ["SLOPE_CHANGE_REPO"]
SCREENSHOTS = os.environ["SLOPE_CHANGE_SCREENSHOTS"]
OUTPUT = os.environ["SLOPE_CHANGE_OUTPUT"]
LOG = os.path.join(OUTPUT, "desktop_screenshots.log")
SAMPLE = os.path.join(REPO, "resources", "sample")
STYLES = os.path.join(REPO, "resources", "styles")
WINDOW = QSize(1600, 1000)
CANVAS_WIDTH = 1000  # px of the saved canvas image (keeps the PNG small)
VIEW_3D = "Slope Change 3D"

#: the workflow model's inputs for the sample (resources/sample/README.md)
with open(os.path.join(SAMPLE, "workflow.json"), encoding="utf-8") as _parameters:
    WORKFLOW = json.load(_parameters)
for _name in ("reference", "compared", "stable_areas"):
    WORKFLOW[_name] = os.path.join(SAMPLE, WORKFLOW[_name])
REFERENCE, COMPARED = WORKFLOW["reference"], WORKFLOW["compared"]
MORPHOMETRY = os.path.join(OUTPUT, "morphometry_2021.copc.laz")
DISTANCES = os.path.join(OUTPUT, "distance_2021_2022.copc.laz")
ZONES = os.path.join(OUTPUT, "zones_2021_2022.gpkg")
LENGTHS = {
    "CUBE_HALF_SIDE": WORKFLOW["cube_half_side"],
    "BASE_HALF_SIDE": WORKFLOW["base_half_side"],
    "MAX_LENGTH": WORKFLOW["max_length"],
    "AVERAGE_HALF_SIDE": WORKFLOW["average_half_side"],
}
CLUSTERING = {"FACTOR": WORKFLOW["factor"], "MIN_ZONE_POINTS": WORKFLOW["min_zone_points"]}

#: the sample job, the model's steps one by one
JOB = [
    (
        "slopechange:morphometry",
        {"INPUT": REFERENCE, "CUBE_HALF_SIDE": LENGTHS["CUBE_HALF_SIDE"], "OUTPUT": MORPHOMETRY},
    ),
    (
        "slopechange:normaldistance",
        {"REFERENCE": MORPHOMETRY, "COMPARED": COMPARED, **LENGTHS, "OUTPUT": DISTANCES},
    ),
    (
        "slopechange:clusterzones",
        {"INPUT": DISTANCES, "LOD": WORKFLOW["lod_value"], **CLUSTERING, "ZONES": ZONES},
    ),
]

#: what each algorithm's dialog is opened with: the sample job's inputs
DIALOG_PARAMETERS = {
    "slopechange:morphometry": JOB[0][1],
    "slopechange:normaldistance": {**JOB[1][1], "REFERENCE": REFERENCE},
    "slopechange:levelofdetection": {"INPUT": DISTANCES, "STABLE_AREAS": WORKFLOW["stable_areas"]},
    "slopechange:clusterzones": JOB[2][1],
    "slopechange:changeseries": {"REFERENCE": REFERENCE, **LENGTHS, **CLUSTERING},
    "slopechange:workflow": WORKFLOW,
}


#: the two runs of each algorithm: what changes from run 1 to run 2, as a user tuning it
SECOND_RUNS = os.path.join(OUTPUT, "second_runs")
#: COPC copies of the later surveys: the dialog's list of files takes only files that open as
#: layers, and without PDAL QGIS does not open a plain LAZ
LATER_SURVEYS_COPC = {
    os.path.join(SAMPLE, f"mountain_{year}.laz"): os.path.join(
        SECOND_RUNS, f"mountain_{year}.copc.laz"
    )
    for year in (2022, 2023)
}
TWICE = {
    "slopechange:morphometry": (
        {"INPUT": REFERENCE},
        [{"CUBE_HALF_SIDE": 3.0}, {"CUBE_HALF_SIDE": 4.0}],
    ),
    "slopechange:normaldistance": (
        {**JOB[1][1], "OUTPUT": None},
        [{"AVERAGE_HALF_SIDE": 3.0}, {"AVERAGE_HALF_SIDE": 2.0}],
    ),
    "slopechange:levelofdetection": (
        {"INPUT": DISTANCES, "STABLE_AREAS": WORKFLOW["stable_areas"]},
        [{"CORRECT_BIAS": False}, {"CORRECT_BIAS": True}],
    ),
    "slopechange:clusterzones": (
        {**JOB[2][1], "ZONES": None},
        [{"LOD": 0.3}, {"LOD": 0.5}],
    ),
    "slopechange:changeseries": (
        {
            "REFERENCE": REFERENCE,
            "EPOCHS": list(LATER_SURVEYS_COPC.values()),
            "STABLE_AREAS": WORKFLOW["stable_areas"],
            **LENGTHS,
            **CLUSTERING,
        },
        [{"MODE": 0}, {"MODE": 1}],
    ),
    "slopechange:workflow": (WORKFLOW, [{"cube_half_side": 3.0}, {"cube_half_side": 4.0}]),
}
WORKFLOW_STEPS = ("morphometry", "normal_distance", "level_of_detection", "cluster_zones")
#: the file outputs of each algorithm that a run writes into SECOND_RUNS (name: extension);
#: every algorithm but the workflow has one REPORT
TWICE_OUTPUTS = {
    "slopechange:morphometry": {"OUTPUT": ".copc.laz"},
    "slopechange:normaldistance": {"OUTPUT": ".copc.laz"},
    "slopechange:levelofdetection": {"OUTPUT": ".copc.laz"},
    "slopechange:clusterzones": {"ZONES": ".gpkg"},
    "slopechange:changeseries": {"OUTPUT_FOLDER": "", "ZONES": ".gpkg", "EVOLUTION": ".csv"},
    "slopechange:workflow": {
        "morphometry_cloud": ".copc.laz",
        "normal_distances_cloud": ".copc.laz",
        "zones": ".gpkg",
        **{f"{step}_report": ".html" for step in WORKFLOW_STEPS},
    },
}


def log(message):
    """Append ``message`` to the log file and print it."""
    print(message, flush=True)
    with open(LOG, "a", encoding="utf-8") as stream:
        stream.write(message + "\n")


def settle(seconds=0.5):
    """Let Qt process events (layouts, paints) for ``seconds``."""
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        QgsApplication.processEvents(QEventLoop.ProcessEventsFlag.AllEvents, 50)
        time.sleep(0.02)


def save(widget, name, width=None):
    """Save a screenshot of ``widget`` as ``name``.png, scaled down to ``width`` px if wider."""
    image = widget.grab().toImage()
    if width and image.width() > width:
        image = image.scaledToWidth(width, Qt.TransformationMode.SmoothTransformation)
    path = os.path.join(SCREENSHOTS, f"{name}.png")
    if not image.save(path, "PNG"):
        raise RuntimeError(f"could not write {path}")
    log(f"screenshot {path} ({image.width()}x{image.height()})")
    return path


def run_sample_job():
    """Morphometry, Normal Distance and Cluster Zones, unless their outputs are there."""
    import processing

    for algorithm, parameters in JOB:
        outputs = [parameters.get("OUTPUT"), parameters.get("ZONES")]
        if all(os.path.exists(path) for path in outputs if path):
            log(f"{algorithm}: outputs exist, not run again")
            continue
        start = time.monotonic()
        processing.run(algorithm, parameters)
        log(f"{algorithm}: {time.monotonic() - start:.1f} s")


def show_toolbox():
    """The Morphometry output (slope) on the map and the toolbox filtered on Slope Change."""
    add_cloud(MORPHOMETRY, "Morphometry 2021 (slope)", "slope.qml")
    zoom_to(MORPHOMETRY)
    toolbox = plugins["processing"].toolbox
    toolbox.setUserVisible(True)
    toolbox.searchBox.setText("slopechange")
    toolbox.algorithmTree.expandAll()
    wait_for_canvas()


def grab_dialogs():
    """Open each algorithm's dialog with the sample inputs and save a screenshot of it."""
    import processing

    provider = QgsApplication.processingRegistry().providerById("slopechange")
    for algorithm in provider.algorithms():
        dialog = processing.createAlgorithmDialog(
            algorithm.id(), DIALOG_PARAMETERS.get(algorithm.id(), {})
        )
        dialog.resize(1100, 800)
        dialog.show()
        settle(1.0)
        save(dialog, f"dialog_{algorithm.name()}")
        dialog.close()
        dialog.deleteLater()
        settle(0.2)


def add_cloud(path, name, style):
    """Add the COPC file ``path`` to the project styled with resources/styles/``style``."""
    cloud = QgsPointCloudLayer(path, name, "copc")
    if not cloud.isValid():
        raise RuntimeError(f"cannot load {path} as a point cloud layer")
    message, ok = cloud.loadNamedStyle(os.path.join(STYLES, style))
    if not ok:
        raise RuntimeError(f"{style}: {message}")
    add_3d_renderer(cloud)  # as the toolbox's styler does on loading an output
    QgsProject.instance().setCrs(cloud.crs())
    QgsProject.instance().addMapLayer(cloud)
    return cloud


def zoom_to(path):
    """Zoom the map canvas to the extent of the layer whose source is ``path``."""
    layer = next(
        layer for layer in QgsProject.instance().mapLayers().values() if layer.source() == path
    )
    extent = layer.extent()
    extent.scale(1.05)
    iface.mapCanvas().setExtent(extent)


def load_results():
    """The distance cloud (distance.qml) and the zones (their stored style) on the map."""
    project = QgsProject.instance()
    project.removeAllMapLayers()
    add_cloud(DISTANCES, "Normal distance 2021 → 2022", "distance.qml")
    zones = QgsVectorLayer(ZONES, "Zones (LoD 0.3 m)", "ogr")
    if not zones.isValid():
        raise RuntimeError(f"cannot load {ZONES}")
    if zones.renderer().type() != "RuleRenderer":
        log("zones layer has no stored style: loading zones.qml")
        zones.loadNamedStyle(os.path.join(STYLES, "zones.qml"))
    project.addMapLayer(zones)
    zoom_to(DISTANCES)
    wait_for_canvas()


def wait_for_canvas(timeout=60.0):
    """Refresh the map canvas and wait until it has finished rendering."""
    canvas = iface.mapCanvas()
    finished = []

    def on_refreshed():
        finished.append(True)

    canvas.mapCanvasRefreshed.connect(on_refreshed)
    try:
        canvas.refreshAllLayers()
        end = time.monotonic() + timeout
        while not finished and time.monotonic() < end:
            QgsApplication.processEvents(QEventLoop.ProcessEventsFlag.AllEvents, 100)
            time.sleep(0.05)
    finally:
        canvas.mapCanvasRefreshed.disconnect(on_refreshed)
    if not finished:
        raise RuntimeError(f"the map canvas did not finish rendering in {timeout:.0f} s")
    canvas.waitWhileRendering()
    settle(1.0)


def save_canvas():
    """The rendered map alone (no frame), at most CANVAS_WIDTH pixels wide."""
    return save(iface.mapCanvas().viewport(), "map", CANVAS_WIDTH)


def save_window(name):
    """The whole main window, without message bar notices (e.g. no network for fonts)."""
    iface.messageBar().clearWidgets()
    settle()
    return save(iface.mainWindow(), name)


def save_3d_view(timeout=120.0):
    """The map's layers in a new 3D map view (their 3D renderers from the styles), seen
    obliquely from the south without terrain; saved as map_3d.png from the screen (the view
    is drawn with OpenGL, which a widget grab misses). Logs how many pixels differ from
    the view's background colour."""
    from qgis._3d import Qgs3DMapScene
    from qgis.core import QgsVector3D

    canvas = iface.createNewMapCanvas3D(VIEW_3D)
    if canvas is None:
        raise RuntimeError("QGIS did not open a 3D map view")
    settings = canvas.mapSettings()
    settings.setTerrainRenderingEnabled(False)
    cloud = QgsProject.instance().mapLayersByName("Normal distance 2021 → 2022")[0]
    extent = cloud.extent()
    z_range = cloud.elevationProperties().calculateZRange(cloud)
    centre = settings.mapToWorldCoordinates(
        QgsVector3D(
            extent.center().x(), extent.center().y(), (z_range.lower() + z_range.upper()) / 2
        )
    )
    distance = 1.1 * max(extent.width(), extent.height())
    settle(2.0)
    canvas.cameraController().setLookingAtPoint(centre, distance, 50.0, 0.0)
    end = time.monotonic() + timeout
    scene = canvas.scene()
    while time.monotonic() < end:
        settle(1.0)
        if (
            scene.sceneState() == Qgs3DMapScene.SceneState.Ready
            and not scene.totalPendingJobsCount()
        ):
            break
    settle(3.0)
    corner = canvas.mapToGlobal(QPoint(0, 0))
    image = (
        QgsApplication.primaryScreen()
        .grabWindow(0, corner.x(), corner.y(), canvas.width(), canvas.height())
        .toImage()
    )
    path = os.path.join(SCREENSHOTS, "map_3d.png")
    if image.width() > CANVAS_WIDTH:
        image = image.scaledToWidth(CANVAS_WIDTH, Qt.TransformationMode.SmoothTransformation)
    if not image.save(path, "PNG"):
        raise RuntimeError(f"could not write {path}")
    background = settings.backgroundColor().rgb() & 0xFFFFFF
    drawn = sum(
        1
        for y in range(0, image.height(), 2)
        for x in range(0, image.width(), 2)
        if image.pixel(x, y) & 0xFFFFFF != background
    )
    total = len(range(0, image.height(), 2)) * len(range(0, image.width(), 2))
    log(f"screenshot {path} ({image.width()}x{image.height()})")
    log(f"3d view: {drawn} of {total} pixels drawn")
    settings.setLayers([])  # nothing left in the scene when QGIS removes the layers
    settle(0.5)
    iface.closeMapCanvas3D(VIEW_3D)
    settle(0.5)


def run_from_dialog(algorithm, parameters, log_path, timeout=120.0):
    """Run ``algorithm`` from its dialog as the Run button does (in a background task, the
    outputs loaded and post-processed on completion); returns (success, results).
    A list of files is taken by the dialog only as files it can open as layers (COPC)."""
    import processing

    dialog = processing.createAlgorithmDialog(algorithm, parameters)
    finished = []
    dialog.algorithmFinished.connect(lambda ok, results: finished.append((ok, dict(results))))
    dialog.show()
    settle(0.5)
    dialog.runAlgorithm()
    tasks = QgsApplication.taskManager()
    end = time.monotonic() + timeout
    idle_since = None  # a failed run ends without algorithmFinished: its task is gone
    while not finished and time.monotonic() < end:
        refused = [item.text() for item in dialog.messageBar().items()]
        if refused:  # a parameter the dialog does not accept: the run never started
            finished.append((False, {"refused": refused}))
        if tasks.countActiveTasks() == 0:
            idle_since = idle_since or time.monotonic()
            if time.monotonic() - idle_since > 2.0:
                finished.append((False, {}))
        QgsApplication.processEvents(QEventLoop.ProcessEventsFlag.AllEvents, 100)
        time.sleep(0.05)
    dialog.saveLogToFile(log_path, QgsProcessingAlgorithmDialogBase.LogFormat.FormatPlainText)
    dialog.close()
    dialog.deleteLater()
    settle(0.2)
    if not finished:
        raise RuntimeError(f"{algorithm} did not finish within {timeout:.0f} s")
    return finished[0]


def layer_style(layer):
    """What a loaded layer is drawn with: renderer type (None for a table), and the
    attribute of a ramp."""
    renderer = layer.renderer() if layer.isSpatial() else None
    style = {"name": layer.name(), "source": layer.source()}
    style["renderer"] = renderer.type() if renderer else None
    if hasattr(renderer, "attribute"):
        style["attribute"] = renderer.attribute()
    return style


def run_every_algorithm_twice():
    """Each algorithm twice, from its dialog, in this one session; the runs and the style of
    each layer loaded are written to second_runs/runs.json, the map of each second run to
    second_runs/<algorithm>.png."""
    from processing.core.ProcessingConfig import ProcessingConfig

    # no "Unmatching CRS" question: it would wait for a click
    ProcessingConfig.setSettingValue(ProcessingConfig.WARN_UNMATCHING_CRS, False)
    from slopechange.io import (
        read_point_cloud,
        write_point_cloud,
    )

    os.makedirs(SECOND_RUNS, exist_ok=True)
    for survey, copy in LATER_SURVEYS_COPC.items():
        write_point_cloud(copy, read_point_cloud(survey), {})
    project = QgsProject.instance()
    runs = []
    for algorithm, (common, changes) in TWICE.items():
        project.removeAllMapLayers()
        name = algorithm.split(":")[1]
        for number, change in enumerate(changes, start=1):
            stem = os.path.join(SECOND_RUNS, f"{name}_{number}")
            outputs = {
                output: stem + (f"_{output.lower()}" if output != "OUTPUT" else "") + ending
                for output, ending in TWICE_OUTPUTS[algorithm].items()
            }
            if algorithm != "slopechange:workflow":
                outputs["REPORT"] = stem + ".html"
            parameters = {**common, **change, **outputs}
            parameters = {key: value for key, value in parameters.items() if value is not None}
            before = set(project.mapLayers())
            start = time.monotonic()
            ok, results = run_from_dialog(algorithm, parameters, stem + ".log")
            loaded = [project.mapLayer(key) for key in project.mapLayers() if key not in before]
            runs.append(
                {
                    "algorithm": algorithm,
                    "run": number,
                    "ok": ok,
                    "refused": results.get("refused", []),
                    "seconds": round(time.monotonic() - start, 1),
                    "reports": [
                        path for key, path in outputs.items() if key.endswith(("REPORT", "report"))
                    ],
                    "log": stem + ".log",
                    "layers": [layer_style(layer) for layer in loaded],
                }
            )
            log(f"{algorithm} run {number}: {'ok' if ok else 'FAILED'}, {len(loaded)} layer(s)")
            if number == len(changes) and loaded:
                show_second_run(loaded, name)
    with open(os.path.join(SECOND_RUNS, "runs.json"), "w", encoding="utf-8") as stream:
        json.dump(runs, stream, indent=1)


def show_second_run(loaded, name):
    """The second run's layers alone on the map, saved as second_runs/``name``.png; of the
    workflow's two clouds only the distances (the slope cloud would hide them)."""
    project = QgsProject.instance()
    clouds = [layer for layer in loaded if isinstance(layer, QgsPointCloudLayer)]
    slope = [layer for layer in clouds if layer_style(layer).get("attribute") == "slope"]
    shown = [layer for layer in loaded if layer not in slope or len(clouds) == 1]
    keep = {layer.id() for layer in shown}
    project.removeMapLayers([key for key in project.mapLayers() if key not in keep])
    spatial = [layer for layer in shown if layer.isSpatial()]  # not the evolution table
    main = next((layer for layer in spatial if layer in clouds), spatial[0])
    project.setCrs(main.crs())
    extent = main.extent()
    extent.scale(1.05)
    iface.mapCanvas().setExtent(extent)
    wait_for_canvas()
    image = iface.mapCanvas().viewport().grab().toImage()
    image = image.scaledToWidth(CANVAS_WIDTH // 2, Qt.TransformationMode.SmoothTransformation)
    image.save(os.path.join(SECOND_RUNS, f"{name}.png"), "PNG")


def take_screenshots():
    """Every step; an error is logged and QGIS exits in any case."""
    try:
        window = iface.mainWindow()
        window.move(0, 0)
        window.resize(WINDOW)
        settle(1.0)
        run_sample_job()
        show_toolbox()
        save_window("toolbox")
        grab_dialogs()
        load_results()
        save_window("map_window")
        save_canvas()
        run_every_algorithm_twice()
        # last: a 3D view left open while layers are removed crashes QGIS 3.40
        # (Qgs3DMapScene::removeLayerEntity on a deleted layer)
        load_results()
        save_3d_view()
        log("done")
    except Exception:  # noqa: BLE001 (any failure must reach the log, then QGIS must exit)
        log("ERROR " + traceback.format_exc())
    finally:
        QTimer.singleShot(0, quit_qgis)


def quit_qgis():
    """Close the project unsaved and exit; force the event loop to end if that hangs."""
    QTimer.singleShot(30000, force_quit)
    # end the worker threads the runs used while QGIS is whole: a pooled thread ending
    # during QGIS's own shutdown crashed it at times (SIGSEGV in QThread::finished)
    QThreadPool.globalInstance().waitForDone(10000)
    iface.newProject(False)
    QgsProject.instance().setDirty(False)
    iface.actionExit().trigger()


def force_quit():
    """Last resort when a dialog blocks the exit."""
    log("ERROR QGIS did not exit within 30 s: forcing it")
    QgsApplication.exit(1)


os.makedirs(SCREENSHOTS, exist_ok=True)
os.makedirs(OUTPUT, exist_ok=True)
if os.path.exists(LOG):
    os.remove(LOG)
# ``qgis --code`` runs this file before the event loop starts: begin once QGIS is up.
QTimer.singleShot(2000, take_screenshots)
