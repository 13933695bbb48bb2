"""Co-registration on stable areas (thesis 2, 5.1.2): the compared survey moved onto the
reference by ICP driven by the points inside the stable polygons, before any comparison.

The engine fits in metres; the 4×4 matrices a user reads or writes (INITIAL_TRANSFORM,
TRANSFORM) are in the compared cloud's file units, as CloudCompare's ``-APPLY_TRANS``
applies them to the file's coordinates: ``M_file = F⁻¹ · M_metres · F``, F the diagonal of
metre factors (x, y, z, 1).
"""

from __future__ import annotations

import dataclasses
import os
from dataclasses import dataclass

import numpy as np

from ..engine.progress import Progress
from ..engine.registration import (
    NotConvergedError,
    RegistrationError,
    RegistrationResult,
    TooFewPointsError,
    apply_transform,
    register,
)
from ..engine.registration import RegistrationSettings as EngineSettings
from ..engine.stable_areas import stable_statistics
from ..errors import InputError, ParameterError
from ..i18n import tr
from ..io import PointCloud
from ..io.las import text_scales_offsets
from .change import fit_planes, reference_morphometry
from .lod import StableAreas, StablePoints, stable_points
from .log import Log
from .settings import CoregistrationSettings, LodSettings
from .survey import Survey, check_same_crs


@dataclass
class Coregistration:
    """A fitted co-registration: the engine's ``fit`` (metres), the 4×4 ``matrix_file`` in
    the compared cloud's file units (what TRANSFORM holds), the moved survey, and the
    residual statistics (m) per stable polygon before and after (``names``: the polygons,
    or "whole overlap" without stable areas)."""

    fit: RegistrationResult
    matrix_file: np.ndarray
    moved: Survey
    names: list[str]
    before: dict
    after: dict


def _scale(survey: Survey) -> np.ndarray:
    """F: the 4×4 diagonal of the survey's metre factors."""
    return np.diag([*survey.factors, 1.0])


def to_file_units(matrix_metres: np.ndarray, survey: Survey) -> np.ndarray:
    """The 4×4 acting on metres as one acting on the survey's file units (F⁻¹ M F)."""
    scale = _scale(survey)
    return np.linalg.inv(scale) @ matrix_metres @ scale


def to_metres(matrix_file: np.ndarray, survey: Survey) -> np.ndarray:
    """The inverse of :func:`to_file_units` (F M F⁻¹)."""
    scale = _scale(survey)
    return scale @ matrix_file @ np.linalg.inv(scale)


#: the largest INITIAL_TRANSFORM file read (bytes): 16 numbers take a few hundred
TRANSFORM_FILE_LIMIT = 4096
#: largest |RᵀR − I| of an initial transformation's rotation part taken as a rotation:
#: 12 decimals (CloudCompare's files) give 1e-12, 6 typed decimals about 1e-6
ORTHONORMAL_TOLERANCE = 1e-4


def read_initial_transform(value: str) -> tuple[tuple[float, ...], ...]:
    """INITIAL_TRANSFORM's 4×4 matrix: from the text file ``value`` (at most
    :data:`TRANSFORM_FILE_LIMIT` bytes read), or from its 16 numbers typed row by row, as
    CloudCompare users paste them; refuses anything else."""
    if os.path.exists(value):
        try:
            with open(value, "rb") as handle:
                data = handle.read(TRANSFORM_FILE_LIMIT + 1)
            if len(data) > TRANSFORM_FILE_LIMIT:
                raise ParameterError(
                    tr(
                        "The transformation file {file} holds more than {limit:,} bytes: a 4×4 "
                        "matrix takes a few hundred. Give the text file of the matrix (4 lines "
                        "of 4 numbers)."
                    ).format(file=value, limit=TRANSFORM_FILE_LIMIT)
                )
            text = data.decode("utf-8")
        except (OSError, UnicodeDecodeError) as error:
            raise InputError(
                tr(
                    "The transformation file {file} cannot be read ({error}): give a text file "
                    "of 4 lines of 4 numbers."
                ).format(file=value, error=error)
            ) from None
        return read_transform(text, value)
    if len(_numbers(value)) != 16:
        raise ParameterError(
            tr(
                "INITIAL_TRANSFORM '{value}' is neither a file nor 16 numbers: give the text "
                "file of a 4×4 matrix, or type its 16 numbers row by row separated by spaces, "
                "as CloudCompare shows them."
            ).format(value=value[:80])
        )
    return read_transform(value, tr("typed in INITIAL_TRANSFORM"))


def _numbers(text: str) -> list[str]:
    """The words of ``text`` split at spaces, tabs, line ends, commas and semicolons."""
    return text.replace(",", " ").replace(";", " ").split()


def read_transform(text: str, source: str) -> tuple[tuple[float, ...], ...]:
    """The 4×4 matrix of a transformation (CloudCompare's layout: 16 numbers, row by row,
    on 4 lines or one, separated by spaces, tabs, commas or semicolons); refuses anything
    else, and a rotation part that is not a rotation (|RᵀR − I| above
    :data:`ORTHONORMAL_TOLERANCE`, or a mirror)."""
    words = _numbers(text)
    try:
        matrix = np.array([float(value) for value in words], dtype=float)
    except ValueError:
        matrix = np.empty(0)
    if matrix.size != 16 or not np.all(np.isfinite(matrix)):
        raise ParameterError(
            tr(
                "The transformation file {file} is not a 4×4 matrix of numbers: it must hold 4 "
                "lines of 4 numbers separated by spaces (the last line 0 0 0 1), as CloudCompare "
                "writes them."
            ).format(file=source)
        )
    matrix = matrix.reshape(4, 4)
    if not np.allclose(matrix[3], (0.0, 0.0, 0.0, 1.0)):
        raise ParameterError(
            tr(
                "The last line of the transformation file {file} must be 0 0 0 1 (a rigid "
                "motion); it is {line}."
            ).format(file=source, line=" ".join(f"{v:g}" for v in matrix[3]))
        )
    rotation = matrix[:3, :3]
    deviation = float(np.max(np.abs(rotation.T @ rotation - np.eye(3))))
    if deviation > ORTHONORMAL_TOLERANCE or np.linalg.det(rotation) < 0:
        raise ParameterError(
            tr(
                "The first 3 rows and columns of the transformation {file} are not a rotation "
                "(RᵀR differs from the identity by up to {deviation:.2g}, tolerance {tolerance:g}, "
                "or it mirrors): it would scale, shear or mirror the survey, which a rigid "
                "co-registration cannot. Give a rigid transformation, with enough decimals "
                "(CloudCompare writes 12)."
            ).format(file=source, deviation=deviation, tolerance=ORTHONORMAL_TOLERANCE)
        )
    return tuple(tuple(float(v) for v in row) for row in matrix)


def transform_text(matrix: np.ndarray) -> str:
    """The 4×4 ``matrix`` as CloudCompare reads and writes it: 4 lines of 4 numbers
    separated by spaces (fixed-point, 12 decimals)."""
    return "".join(" ".join(f"{value:.12f}" for value in row) + "\n" for row in matrix)


def check_overlap(reference: Survey, compared: Survey, margin: float) -> None:
    """Refuse two surveys whose extents (widened by ``margin`` m) do not overlap."""
    check_boxes_overlap(
        (reference.xyz_metres.min(axis=0), reference.xyz_metres.max(axis=0)),
        (compared.xyz_metres.min(axis=0), compared.xyz_metres.max(axis=0)),
        margin,
        _extent(reference.cloud.xyz),
        _extent(compared.cloud.xyz),
    )


def check_boxes_overlap(reference_box, compared_box, margin, reference_xy, compared_xy) -> None:
    """Refuse two clouds whose boxes (low, high corners in metres, widened by ``margin``
    m) do not overlap; ``*_xy`` their x and y ranges in file units for the message."""
    (low_r, high_r), (low_c, high_c) = reference_box, compared_box
    if np.all(low_c <= high_r + margin) and np.all(low_r <= high_c + margin):
        return
    raise InputError(
        tr(
            "The reference and the compared clouds do not overlap (reference x {:.1f}–{:.1f}, "
            "y {:.1f}–{:.1f}; compared x {:.1f}–{:.1f}, y {:.1f}–{:.1f}, in their CRS): check "
            "that both are in the same CRS and cover the same slope, or give a coarse "
            "INITIAL_TRANSFORM."
        ).format(*reference_xy, *compared_xy)
    )


def _extent(xyz):
    return xyz[:, 0].min(), xyz[:, 0].max(), xyz[:, 1].min(), xyz[:, 1].max()


def reference_normals(reference: Survey, settings: CoregistrationSettings, log: Log, progress):
    """The reference's unit normals (n, 3): its Morphometry's when made with the same R
    (as Normal Distance reuses them), else fitted now; None for point-to-point."""
    if settings.method != "point_to_plane":
        return None
    attributes = reference_morphometry(reference, settings.normal, log)
    if attributes is None:
        log.info(
            tr("Fitting the reference's local planes (R = {size} m)").format(
                size=settings.normal.cube_half_side
            )
        )
        attributes = fit_planes(reference, settings.normal, progress)
    return np.column_stack(
        [attributes["normal_x"], attributes["normal_y"], attributes["normal_z"]]
    ).astype(float)


def coregister(
    reference: Survey,
    compared: Survey,
    areas: StableAreas | None,
    settings: CoregistrationSettings,
    log: Log,
    progress: Progress,
) -> Coregistration:
    """Move ``compared`` onto ``reference`` by ICP on the points of ``compared`` inside the
    stable ``areas`` (or on the whole overlap, the largest residuals trimmed): the fit, the
    matrix in file units, the moved survey and the residuals per stable polygon."""
    check_same_crs(reference, compared)
    initial = initial_metres(settings, compared)
    start = (
        compared.xyz_metres if initial is None else apply_transform(initial, compared.xyz_metres)
    )
    check_overlap(reference, dataclasses.replace(compared, _metres=start), settings.max_distance)
    stable = _stable(compared, areas, progress.sub(0.0, 0.05))
    normals = reference_normals(reference, settings, log, progress.sub(0.05, 0.35))
    fit = fit_motion(
        reference.xyz_metres,
        normals,
        compared.xyz_metres,
        engine_settings(settings, initial),
        stable,
        log,
        progress.sub(0.35, 0.95),
    )
    matrix_file = to_file_units(fit.matrix, compared)
    moved_xyz = on_file_grid(apply_transform(matrix_file, compared.cloud.xyz), compared.cloud)
    moved_cloud = dataclasses.replace(compared.cloud, xyz=np.ascontiguousarray(moved_xyz))
    moved = dataclasses.replace(compared, cloud=moved_cloud, _metres=None)
    names, before, after = residual_statistics(fit, stable, compared.cloud.n)
    log_fit(fit, log)
    return Coregistration(fit, matrix_file, moved, names, before, after)


def on_file_grid(xyz: np.ndarray, cloud: PointCloud) -> np.ndarray:
    """``xyz`` (file units) as the output of ``cloud`` moved to ``xyz`` stores them: on
    its LAS grid (scales and offsets), or for a text cloud on the grid its output gets
    from the points' own bounds: the moved survey is the one its output file holds, so
    that a Change Series measures a survey registered in memory or tile by tile alike
    (:func:`.tiled_registration.write_moved_tiled` lays its output on the same grid)."""
    header = cloud._header
    if header is None:
        scales, offsets = text_scales_offsets(xyz)
    else:
        scales, offsets = np.asarray(header.scales), np.asarray(header.offsets)
    return np.round((xyz - offsets) / scales) * scales + offsets


def initial_metres(settings: CoregistrationSettings, compared: Survey) -> np.ndarray | None:
    """INITIAL_TRANSFORM acting on metres (None without one)."""
    if settings.initial_transform is None:
        return None
    return to_metres(np.array(settings.initial_transform), compared)


def engine_settings(settings: CoregistrationSettings, initial) -> EngineSettings:
    """The engine's settings of ``settings``, the initial transformation in metres."""
    return EngineSettings(
        motion=settings.motion,
        method=settings.method,
        max_correspondence_distance=settings.max_distance,
        max_iterations=settings.max_iterations,
        convergence=settings.convergence,
        initial_transform=initial,
        undetermined=settings.undetermined,
    )


def fit_motion(reference_xyz, normals, compared_xyz, engine, stable, log, progress, box=None):
    """The engine's ICP of ``compared_xyz`` (m) onto ``reference_xyz`` (m, with its
    ``normals`` or None), driven by the ``stable`` points (every point without stable
    areas), its registration error over the survey's ``box`` (low, high corners in m;
    default the bounds of ``compared_xyz``); its refusals as the workflow's errors."""
    log.info(
        tr("Registering on {count:,} stable points").format(count=int(stable.inside.sum()))
        if stable.names
        else tr("Registering on the whole overlap (the 10 % largest residuals left out)")
    )
    try:
        return register(
            reference_xyz,
            normals,
            compared_xyz,
            engine,
            stable.inside if stable.names else None,
            progress,
            box,
        )
    except TooFewPointsError as error:
        raise InputError(f"{error}{_counts(stable)}") from None
    except NotConvergedError as error:
        raise InputError(f"{error} {tr('Nothing was written.')}") from None
    except RegistrationError as error:
        raise ParameterError(str(error)) from None


def survey_box(extent, survey: Survey) -> tuple[np.ndarray, np.ndarray]:
    """The low and high corners (m) of the survey's header ``extent`` (file units)."""
    factors = np.asarray(survey.factors, dtype=float)
    return np.asarray(extent.mins) * factors, np.asarray(extent.maxs) * factors


def _stable(compared: Survey, areas: StableAreas | None, progress) -> StablePoints:
    """The stable polygon of each compared point (Level of Detection's stable_points)."""
    if areas is None:
        return StablePoints(np.full(compared.cloud.n, -1, dtype=np.int32))
    return stable_points(compared, areas, LodSettings(), progress)


def _counts(stable: StablePoints) -> str:
    """' Points per stable polygon: a 12, b 40.' ('' without polygons)."""
    if not stable.names:
        return ""
    counts = np.bincount(stable.polygon_index[stable.inside], minlength=len(stable.names))
    listed = ", ".join(f"{name} {count:,}" for name, count in zip(stable.names, counts))
    return " " + tr("Points per stable polygon: {counts}.").format(counts=listed)


def residual_statistics(fit: RegistrationResult, stable: StablePoints, n: int):
    """Residual statistics (m) per stable polygon (or of the whole overlap), before and after."""
    names = stable.names or [tr("whole overlap")]
    index = np.full(n, -1, dtype=np.int32)
    index[fit.driving_index] = stable.polygon_index[fit.driving_index] if stable.names else 0
    tables = []
    for residuals in (fit.residuals_before, fit.residuals_after):
        values = np.full(n, np.nan)
        values[fit.driving_index] = residuals
        tables.append(stable_statistics(values, index, len(names)))
    return names, tables[0], tables[1]


def log_fit(fit: RegistrationResult, log: Log) -> None:
    """The fit in the log: the motion, the RMS, the registration error, and warnings for
    the directions the stable areas do not determine and for a motion not applied."""
    for text in fit_warnings(fit):
        log.warning(text)
    rx, ry, rz = fit.rotation_deg
    tx, ty, tz = fit.centroid_shift
    log.info(
        tr(
            "Converged in {iterations} iterations on {count:,} points: rotation {rx:.4f}°, "
            "{ry:.4f}°, {rz:.4f}° about x, y, z; stable points moved by {tx:.4f}, {ty:.4f}, "
            "{tz:.4f} m; RMS {before:.4f} m → {after:.4f} m; registration error (95 % bound of the "
            "motion's error over the survey) {error:.4f} m"
        ).format(
            iterations=fit.iterations,
            count=fit.driving_points,
            rx=rx,
            ry=ry,
            rz=rz,
            tx=tx,
            ty=ty,
            tz=tz,
            before=fit.rms_before,
            after=fit.rms_after,
            error=fit.registration_error,
        )
    )


def fit_warnings(fit: RegistrationResult) -> list[str]:
    """Sentences on what the fit left unmoved (for the log and the report)."""
    texts = []
    if fit.uncertainty is not None and fit.uncertainty.undetermined:
        texts.append(
            tr(
                "The stable areas do not determine these directions of the motion, left "
                "unmoved: {directions}. Add stable areas facing other directions to fix them."
            ).format(directions="; ".join(fit.uncertainty.undetermined))
        )
    if not fit.applied:
        texts.append(
            tr(
                "The fitted motion does not improve the fit significantly (test statistic "
                "{statistic:.3g}, 95 % limit {limit:.3g}): it is within what the residuals' "
                "noise allows, so the survey is left where it was (the initial "
                "transformation, or unmoved)."
            ).format(statistic=fit.uncertainty.statistic, limit=fit.uncertainty.limit)
        )
    return texts


def moved_metadata(cloud: PointCloud, reference_path: str, settings, fit) -> dict:
    """The metadata stored in the moved survey: its own, and the registration's."""
    return {
        **cloud.metadata,
        "registration": {
            "reference": reference_path,
            **settings.metadata(),
            "matrix_metres": fit.matrix.tolist(),
            "rms_before": fit.rms_before,
            "rms_after": fit.rms_after,
            "registration_error": fit.registration_error,
            "motion_applied": fit.applied,
            "undetermined_directions": fit.uncertainty.undetermined if fit.uncertainty else [],
        },
    }
