"""Run the workflow model on the bundled mountain sample with qgis_process; print a summary.

The sample (resources/sample/README.md) is real airborne lidar of a mountain slope (2021) and
a later epoch (2022) with a detachment scar and a bulge of known size. The parameters are
those of resources/sample/workflow.json, after the sample's README: R = 3 m, r = 2 m,
Za = 8 m, Ra = 3 m, F = 5, LoD 0.3 m chosen by hand (as the thesis did at Ricasoli), zones
of at least 50 points.
"""

import json
import os
import subprocess
import sys
import sysconfig
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SAMPLE = os.path.join(REPO, "resources", "sample")
BUILD = os.path.join(REPO, "build")
PLUGIN_NAME = "slope_change"

with open(os.path.join(SAMPLE, "workflow.json"), encoding="utf-8") as _parameters:
    WORKFLOW = json.load(_parameters)
for _name in ("reference", "compared", "stable_areas"):
    WORKFLOW[_name] = os.path.join(SAMPLE, WORKFLOW[_name])
OUTPUTS = {
    "morphometry_cloud": "morphometry.copc.laz",
    "morphometry_report": "morphometry.html",
    "normal_distances_cloud": "normal_distances.copc.laz",
    "normal_distance_report": "normal_distance.html",
    "level_of_detection_report": "level_of_detection.html",
    "zones": "zones.gpkg",
    "cluster_zones_report": "cluster_zones.html",
}


def qgis_process_environment():
    """qgis_process with this plugin enabled in a throw-away profile and the venv's packages."""
    os.makedirs(BUILD, exist_ok=True)
    link = os.path.join(BUILD, PLUGIN_NAME)
    if not os.path.islink(link):
        os.symlink(os.path.relpath(REPO, BUILD), link)
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen", QGIS_PLUGINPATH=BUILD)
    env["QGIS_CUSTOM_CONFIG_PATH"] = tempfile.mkdtemp(prefix="slope-change-profile-")
    env["PYTHONPATH"] = os.pathsep.join(
        filter(None, [sysconfig.get_paths()["purelib"], env.get("PYTHONPATH")])
    )
    subprocess.run(
        ["qgis_process", "plugins", "enable", PLUGIN_NAME], env=env, check=True, capture_output=True
    )
    return env


def run_workflow(folder, env):
    """Run slopechange:workflow; returns qgis_process's JSON answer."""
    arguments = [f"{key}={value}" for key, value in WORKFLOW.items()]
    arguments += [f"{key}={os.path.join(folder, name)}" for key, name in OUTPUTS.items()]
    command = ["qgis_process", "--json", "run", "slopechange:workflow", "--", *arguments]
    print("$ " + " ".join(command), flush=True)
    completed = subprocess.run(command, env=env, capture_output=True, text=True)
    if completed.returncode != 0:
        sys.exit(f"The workflow failed:\n{completed.stderr}")
    return json.loads(completed.stdout)


def zone_rows(path):
    """The zones layer's attributes, one dict per zone."""
    from osgeo import ogr

    source = ogr.Open(path)
    layer = source.GetLayer(0)
    return [feature.items() for feature in layer]


def summary(zones):
    """Zones per sign with their total areas and volumes, and the LoD used."""
    lines = []
    for sign, kind in ((-1, "detachment / depletion"), (1, "deformation / accumulation")):
        selected = [zone for zone in zones if zone["sign"] == sign]
        area = sum(zone["area_m2"] for zone in selected)
        volume = sum(zone["volume_m3"] for zone in selected)
        lines.append(
            f"  {'negative' if sign < 0 else 'positive'} ({kind}): {len(selected)} zone(s), "
            f"{area:,.1f} m², {volume:+,.1f} m³"
        )
        for zone in selected:
            lines.append(
                f"    zone {zone['zone_id']}: {zone['area_m2']:,.1f} m² "
                f"(map {zone['map_area_m2']:,.1f} m²), mean distance {zone['mean_dist']:+.2f} m, "
                f"centre {zone['centroid_x']:.1f}, {zone['centroid_y']:.1f}"
            )
    if zones:
        lines.append(f"  level of detection: {zones[0]['lod']:.3f} m, F = {zones[0]['factor']:g}")
    return "\n".join(lines)


def main():
    folder = os.path.abspath(
        sys.argv[1] if len(sys.argv) > 1 else os.path.join(REPO, "output", "sample")
    )
    os.makedirs(folder, exist_ok=True)
    answer = run_workflow(folder, qgis_process_environment())
    print("\nSlope change workflow on the mountain sample (2021 → 2022):")
    print(summary(zone_rows(answer["results"]["zones"])))
    print(
        "  (truth, resources/sample/README.md: scar −2.0 m, 1215.9 m² above 0.3 m; "
        "bulge +1.5 m, 714.1 m²)"
    )
    print(f"\nOutputs and reports are in {folder}:")
    for name in sorted(os.listdir(folder)):
        print(f"  {name}")


if __name__ == "__main__":
    main()
