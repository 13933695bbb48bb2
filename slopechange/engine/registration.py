"""Co-registration of a survey onto the reference by ICP on stable areas (thesis 2, 5.1.2).

Iterative Closest Point: each driving point of the compared survey (inside the stable areas,
or the whole overlap with the largest residuals trimmed) is paired with its nearest reference
point within the largest correspondence distance; the motion that best fits the pairs is
applied and the pairing repeated until the last increment moves no driving point by more
than the convergence distance.

* Point-to-plane (Chen & Medioni, 1992), the default: minimises Σ ((R p + t − q) · n)², n the
  reference normal at q, linearised for small angles (R ≈ I + [ω]×) and solved by least
  squares about the centroid of the pairs; the rotation is rebuilt exactly from ω (Rodrigues),
  so it stays orthonormal.
* Point-to-point (Besl & McKay, 1992): minimises Σ |R p + t − q|², solved in closed form by
  the SVD of the cross-covariance of the centred pairs (Kabsch).

Both fit a rigid motion (6 degrees of freedom) or a translation only. On noisy surveys the
pairs can flip back and forth between two sets, each step undoing the last (a weakly
constrained rotation, e.g. about the normal of a gentle slope); from the first step that
turns back, every later step is shortened to half of the one before, so the fit settles in
the middle of the swing instead of cycling.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import numpy as np

from ..i18n import tr
from .grid import build_grid
from .motion_uncertainty import Linearised, MotionUncertainty, rotation_vector, uncertainty
from .neighbours import nearest_neighbours, neighbour_grid, typical_spacing
from .progress import Progress

MOTIONS = ("rigid", "translation")
METHODS = ("point_to_plane", "point_to_point")
#: what to do with the directions of the motion the stable areas do not determine
UNDETERMINED = ("leave", "refuse")

#: Driving points needed per unknown of the motion (6 for a rigid motion, 3 for a
#: translation): fewer pairs fit the noise, not the motion.
POINTS_PER_UNKNOWN = 10


class RegistrationError(ValueError):
    """A registration that cannot be done; the message is written for a geologist."""


class NotConvergedError(RegistrationError):
    """The fit still moved the points by more than the convergence distance at the last
    iteration; ``last_rms`` (m) is the RMS of the residuals at that iteration."""

    def __init__(self, message: str, last_rms: float, iterations: int):
        super().__init__(message)
        self.last_rms = last_rms
        self.iterations = iterations


class UndeterminedError(RegistrationError):
    """The stable areas leave directions of the motion undetermined and the user chose to
    refuse such a fit."""


class TooFewPointsError(RegistrationError):
    """Fewer driving points (``found``) than the fit needs (``needed``)."""

    def __init__(self, message: str, found: int, needed: int):
        super().__init__(message)
        self.found = found
        self.needed = needed


@dataclass
class RegistrationSettings:
    """How to register. Distances in metres."""

    motion: str = "rigid"  # "rigid" (rotation and translation, 6 DOF) or "translation"
    method: str = "point_to_plane"  # or "point_to_point"
    max_correspondence_distance: float = 1.0  # farthest reference point paired (m)
    max_iterations: int = 50
    convergence: float = 1e-4  # stop when no driving point moved more by the last step (m)
    trim_fraction: float = 0.1  # largest residuals left out at each step, without stable mask
    initial_transform: np.ndarray | None = None  # 4×4, e.g. from a coarse alignment
    #: directions the stable areas do not determine: "leave" them unmoved, or "refuse"
    undetermined: str = "leave"


@dataclass
class RegistrationResult:
    """The fitted motion and how well it fits. Distances in metres, angles in degrees."""

    matrix: np.ndarray  # (4, 4): moved point = matrix @ (x, y, z, 1)
    rotation_deg: np.ndarray  # (3,) angles about x, y, z: R = Rz · Ry · Rx
    translation: np.ndarray  # (3,) last column of the matrix (motion of the origin)
    centroid_shift: np.ndarray  # (3,) displacement of the centroid of the driving points
    iterations: int  # increments applied
    rms_curve: np.ndarray  # RMS of the fitted residuals before each increment, and after
    rms_before: float  # on the driving points as surveyed (no motion)
    rms_after: float  # on the driving points moved by ``matrix``
    registration_error: float  # m, see :func:`register`
    driving_points: int  # pairs used in the last fit (after trimming)
    residuals_before: np.ndarray = field(repr=False)  # per driving point, NaN when unpaired
    residuals_after: np.ndarray = field(repr=False)
    driving_index: np.ndarray = field(repr=False)  # compared row of each residual
    #: the farthest a driving point was moved from its start (after the initial
    #: transformation) where it was paired, over every iteration (m)
    largest_motion: float = 0.0
    #: the motion's covariance, its 95 % displacement bound and significance test
    uncertainty: MotionUncertainty | None = field(default=None, repr=False)
    #: False when the fitted motion did not improve the fit significantly and the initial
    #: transformation (the identity without one) was kept
    applied: bool = True


def apply_transform(matrix: np.ndarray, xyz: np.ndarray) -> np.ndarray:
    """The points ``xyz`` (n, 3) moved by the 4×4 ``matrix`` (new = R · p + t)."""
    matrix = np.asarray(matrix, dtype=np.float64)
    return xyz @ matrix[:3, :3].T + matrix[:3, 3]


def rotation_angles(rotation: np.ndarray) -> np.ndarray:
    """Angles (degrees) about x, y and z of a rotation matrix R = Rz(γ) · Ry(β) · Rx(α)."""
    beta = np.arcsin(np.clip(-rotation[2, 0], -1.0, 1.0))
    alpha = np.arctan2(rotation[2, 1], rotation[2, 2])
    gamma = np.arctan2(rotation[1, 0], rotation[0, 0])
    return np.degrees([alpha, beta, gamma])


def _rodrigues(omega: np.ndarray) -> np.ndarray:
    """Rotation matrix of the rotation vector ``omega`` (axis × angle in radians)."""
    angle = float(np.linalg.norm(omega))
    if angle == 0.0:
        return np.eye(3)
    k = omega / angle
    cross = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + np.sin(angle) * cross + (1.0 - np.cos(angle)) * cross @ cross


@dataclass
class _Step:
    """An increment of the motion: x ↦ R(fraction · ω)(x − centre) + centre + fraction · shift."""

    omega: np.ndarray  # rotation vector (radians)
    centre: np.ndarray
    shift: np.ndarray

    def matrix(self, fraction: float = 1.0) -> np.ndarray:
        """4×4 of this increment, or of the given fraction of it."""
        rotation = _rodrigues(fraction * self.omega)
        step = np.eye(4)
        step[:3, :3] = rotation
        step[:3, 3] = self.centre + fraction * self.shift - rotation @ self.centre
        return step


def _point_to_plane_step(p, n, residual, rigid: bool) -> _Step:
    """Linearised least-squares increment minimising Σ (residual + (ω × (p − c) + t) · n)²,
    i.e. the distances of R p + t to the planes of normals ``n`` (c: centroid of ``p``),
    along the directions the pairs determine only (the others left unmoved)."""
    problem = Linearised.of(p, residual, n, rigid)
    solution = problem.solve()
    omega = solution[:3] / problem.lever if rigid else np.zeros(3)
    return _Step(omega, problem.centre, solution[-3:])


def _point_to_point_step(p, q, rigid: bool) -> _Step:
    """Closed-form increment minimising Σ |R p + t − q|² (Kabsch: SVD of the centred pairs)."""
    p_mean = p.mean(axis=0)
    q_mean = q.mean(axis=0)
    if not rigid:
        return _Step(np.zeros(3), p_mean, q_mean - p_mean)
    u, _, vt = np.linalg.svd((p - p_mean).T @ (q - q_mean))
    sign = np.sign(np.linalg.det(vt.T @ u.T)) or 1.0
    rotation = vt.T @ np.diag([1.0, 1.0, sign]) @ u.T
    return _Step(rotation_vector(rotation), p_mean, q_mean - p_mean)


class _Pairs:
    """Nearest reference point of moved driving points, and their residuals."""

    def __init__(self, reference_xyz, reference_normals, settings, progress):
        progress = Progress.optional(progress)
        self.grid = neighbour_grid(reference_xyz, 1, progress=progress.sub(0.0, 0.3))
        self.max_distance = float(settings.max_correspondence_distance)
        self.plane = settings.method == "point_to_plane"
        #: typical spacing of the reference points (m), and the driving points last paired
        #: with a reference point that has no normal
        self.spacing = typical_spacing(reference_xyz)
        self.without_normal = 0
        if self.plane:
            self.normals = reference_normals[self.grid.order]

    def match(self, points, progress=None):
        """Paired reference points and normals, residual vectors (to the tangent plane along
        n, or p − q) and scalar residuals (signed distance (p − q) · n to the tangent plane
        of the paired reference point q, or |p − q| point to point):
        NaN where no reference point lies within the largest correspondence distance."""
        distance, index = nearest_neighbours(self.grid, points, 1, self.max_distance, progress)
        paired = index[:, 0] >= 0
        j = np.where(paired, index[:, 0], 0)
        q = self.grid.xyz[j]
        gap = points - q
        if self.plane:
            n = self.normals[j]
            residual = np.einsum("ij,ij->i", gap, n)
            self.without_normal = int(np.count_nonzero(paired & np.isnan(residual)))
            vectors = residual[:, None] * n
        else:
            n = None
            residual = distance[:, 0].copy()
            vectors = gap
        residual[~paired] = np.nan
        return q, n, vectors, residual


def _check(settings: RegistrationSettings, reference_normals, compared_count, mask):
    if settings.motion not in MOTIONS:
        raise RegistrationError(f"Unknown motion {settings.motion!r}; use one of {MOTIONS}.")
    if settings.method not in METHODS:
        raise RegistrationError(f"Unknown method {settings.method!r}; use one of {METHODS}.")
    if settings.undetermined not in UNDETERMINED:
        raise RegistrationError(
            f"Unknown choice {settings.undetermined!r}; use one of {UNDETERMINED}."
        )
    if not (np.isfinite(settings.max_correspondence_distance)):
        raise RegistrationError(tr("The largest correspondence distance must be a number."))
    if settings.max_correspondence_distance <= 0:
        raise RegistrationError(tr("The largest correspondence distance must be positive (m)."))
    if int(settings.max_iterations) < 1:
        raise RegistrationError(tr("At least one iteration is needed."))
    if not settings.convergence > 0:
        raise RegistrationError(tr("The convergence distance must be positive (m)."))
    if not 0.0 <= settings.trim_fraction < 0.5:
        raise RegistrationError(tr("The trimmed fraction must be between 0 and 0.5."))
    if settings.method == "point_to_plane" and reference_normals is None:
        raise RegistrationError(tr("Point-to-plane ICP needs the normals of the reference."))
    if mask is not None and np.shape(mask) != (compared_count,):
        raise RegistrationError("The stable mask must hold one value per compared point.")
    initial = settings.initial_transform
    if initial is not None:
        initial = np.asarray(initial, dtype=np.float64)
        if initial.shape != (4, 4) or not np.all(np.isfinite(initial)):
            raise RegistrationError(
                tr("The initial transformation must be a 4×4 matrix of numbers.")
            )
        if not np.allclose(initial[3], (0.0, 0.0, 0.0, 1.0)):
            raise RegistrationError(
                tr("The last row of the initial transformation must be 0 0 0 1.")
            )
    return np.eye(4) if initial is None else initial


def _rms(values: np.ndarray) -> float:
    return float(np.sqrt(np.mean(values * values))) if values.size else float("nan")


def _driving_points(compared_xyz, stable_mask, needed, where, settings):
    """Indices (n,) and coordinates (n, 3) of the compared points that drive the fit,
    nearby points next to each other in memory (faster searches); too few are refused."""
    driving = (
        np.arange(compared_xyz.shape[0])
        if stable_mask is None
        else np.flatnonzero(np.asarray(stable_mask, dtype=bool))
    )
    if driving.size < needed:
        raise TooFewPointsError(
            tr(
                "Only {count} compared points lie {where}; the registration needs at least "
                "{needed}. Draw larger or more stable areas."
            ).format(count=driving.size, where=where, needed=needed),
            int(driving.size),
            needed,
        )
    spatial = build_grid(compared_xyz[driving], 16.0 * settings.max_correspondence_distance)
    return driving[spatial.order], spatial.xyz


def _fitted(residual, needed, where, settings, trim, pairs, strict=True):
    """Paired driving points kept for the fit (the largest |residual| trimmed when ``trim``);
    too few are refused when ``strict``, else none is kept."""
    keep = np.isfinite(residual)
    found = int(np.count_nonzero(keep))
    if found < needed and not strict:
        return np.zeros_like(keep)
    if found < needed and pairs.without_normal:
        raise TooFewPointsError(
            tr(
                "Only {count} compared points {where} have a reference point with a normal "
                "within {distance:g} m; {missing:,} more are paired with reference points "
                "that have no normal: the normals' cube holds too few reference points at "
                "their spacing of about {spacing:.2g} m. Give a larger cube half-side R "
                "(about {suggested:g} m here) and run again."
            ).format(
                count=found,
                where=where,
                distance=settings.max_correspondence_distance,
                missing=pairs.without_normal,
                spacing=pairs.spacing,
                suggested=np.ceil(2.0 * np.sqrt(5.0) * pairs.spacing) / 2.0,
            ),
            found,
            needed,
        )
    if found < needed:
        raise TooFewPointsError(
            tr(
                "Only {count} compared points {where} have a reference point within "
                "{distance:g} m; the registration needs at least {needed}. Check that the "
                "surveys overlap, give a coarse initial transformation or a larger "
                "correspondence distance."
            ).format(
                count=found,
                where=where,
                distance=settings.max_correspondence_distance,
                needed=needed,
            ),
            found,
            needed,
        )
    if trim:
        limit = np.quantile(np.abs(residual[keep]), 1.0 - settings.trim_fraction)
        keep &= np.abs(residual) <= limit
    return keep


def _iterate(pairs, points, matrix, surveyed, fitted, settings, progress, motion):
    """The ICP steps from ``matrix`` until the largest displacement of a step is below the
    convergence distance: (matrix, RMS of each step, number of steps). ``surveyed``: the
    pairs of the unmoved ``points``; a step undoing the last one is halved; ``motion``
    follows how far the paired points moved from their start."""
    rigid = settings.motion == "rigid"
    steps = int(settings.max_iterations)
    curve = []
    previous = None
    fraction = 1.0
    for iteration in range(steps):
        step_progress = progress.sub(iteration / steps, (iteration + 1) / steps)
        moved = motion(apply_transform(matrix, points))
        unmoved = iteration == 0 and np.array_equal(matrix, np.eye(4))
        q, n, _, residual = surveyed if unmoved else pairs.match(moved, step_progress)
        keep = fitted(residual)
        curve.append(_rms(residual[keep]))
        if settings.method == "point_to_plane":
            step = _point_to_plane_step(moved[keep], n[keep], residual[keep], rigid)
        else:
            step = _point_to_point_step(moved[keep], q[keep], rigid)
        displacement = apply_transform(step.matrix(), moved) - moved
        if previous is not None and np.einsum("ij,ij->", displacement, previous) < 0:
            fraction *= 0.5  # the step undoes the last one: pairs flip back and forth
            displacement = apply_transform(step.matrix(fraction), moved) - moved
        matrix = step.matrix(fraction) @ matrix
        previous = displacement
        largest = float(np.max(np.linalg.norm(displacement, axis=1)))
        if largest < settings.convergence:
            return matrix, curve, iteration + 1
    raise NotConvergedError(
        tr(
            "The registration did not converge in {steps} iterations: the last step still "
            "moved points by {largest:.2g} m (convergence {convergence:g} m), with an RMS of "
            "{rms:.4g} m. Allow more iterations, a larger convergence distance, or give a "
            "coarse initial transformation."
        ).format(steps=steps, largest=largest, convergence=settings.convergence, rms=curve[-1]),
        float(curve[-1]),
        steps,
    )


def register(
    reference_xyz: np.ndarray,
    reference_normals: np.ndarray | None,
    compared_xyz: np.ndarray,
    settings: RegistrationSettings | None = None,
    stable_mask: np.ndarray | None = None,
    progress: Progress | None = None,
    survey_box: tuple | None = None,
) -> RegistrationResult:
    """Motion bringing ``compared_xyz`` (n, 3, m) onto ``reference_xyz`` (m, 3) by ICP.

    ``reference_normals`` (m, 3) unit normals (Morphometry's), needed by point-to-plane;
    a compared point paired with a NaN normal is left out. ``stable_mask`` (n,) bool: the
    compared points that drive the fit (inside the stable areas); without it every compared
    point drives it and, at each step, the ``trim_fraction`` with the largest |residual| is
    left out (robust to real change in the overlap).

    Residuals are signed distances to the tangent plane of the paired (nearest) reference
    point q, (p − q) · n (point-to-plane), or distances to the nearest reference point
    (point-to-point): unbiased where the surface is curved (a plane through the centroid
    of q's neighbours is not, and on the mountain sample that bias alone made a 6 cm
    motion look significant), and none for a survey registered onto itself. RMS values
    are over the fitted (paired, trimmed) driving points.

    The fit moves the survey only along the directions the stable areas determine (see
    :mod:`.motion_uncertainty`); the others are reported in ``uncertainty.undetermined``
    and refused when ``settings.undetermined`` is "refuse". A motion whose Wald statistic
    (its parameters against their covariance) stays below the 95 % quantile of χ² does not
    improve the fit significantly: the start (the initial transformation, or the identity)
    is kept and ``applied`` is False.

    ``registration_error`` (m), for Normal Distance's REGISTRATION_ERROR: the 95 % bound
    of the displacement error the fitted motion leaves at any point of the survey's
    ``survey_box`` (low, high corners in metres, default the bounds of ``compared_xyz``).

    Raises :class:`TooFewPointsError` when fewer than 10 paired driving points per unknown
    are found, :class:`NotConvergedError` when ``max_iterations`` steps do not converge,
    :class:`UndeterminedError` (see above).
    """
    settings = settings or RegistrationSettings()
    progress = Progress.optional(progress)
    reference_xyz = np.ascontiguousarray(reference_xyz, dtype=np.float64)
    compared_xyz = np.ascontiguousarray(compared_xyz, dtype=np.float64)
    if reference_normals is not None:
        reference_normals = np.asarray(reference_normals, dtype=np.float64)
        if reference_normals.shape != reference_xyz.shape:
            raise RegistrationError(tr("There must be one normal (x, y, z) per reference point."))
    start = matrix = _check(settings, reference_normals, compared_xyz.shape[0], stable_mask)
    rigid = settings.motion == "rigid"
    needed = POINTS_PER_UNKNOWN * (6 if rigid else 3)
    where = (
        tr("inside the stable areas") if stable_mask is not None else tr("in the compared survey")
    )
    driving, points = _driving_points(compared_xyz, stable_mask, needed, where, settings)
    pairs = _Pairs(reference_xyz, reference_normals, settings, progress.sub(0.0, 0.1))
    fitted = functools.partial(
        _fitted,
        needed=needed,
        where=where,
        settings=settings,
        trim=stable_mask is None and settings.trim_fraction > 0,
        pairs=pairs,
    )
    surveyed = pairs.match(points)
    residuals_before = surveyed[3]
    rms_before = _rms(residuals_before[fitted(residuals_before, strict=False)])
    motion = _Motion(apply_transform(matrix, points))
    matrix, curve, iterations = _iterate(
        pairs, points, matrix, surveyed, fitted, settings, progress.sub(0.1, 0.95), motion
    )
    moved = motion(apply_transform(matrix, points))
    q, n, vectors, residuals_after = pairs.match(moved)
    keep = fitted(residuals_after)
    problem = Linearised.of(
        moved[keep],
        residuals_after[keep] if n is not None else vectors[keep],
        None if n is None else n[keep],
        rigid,
    )
    box = survey_box or (compared_xyz.min(axis=0), compared_xyz.max(axis=0))
    box = tuple(apply_transform(matrix, np.asarray(box, dtype=float)))
    motion_uncertainty = uncertainty(
        problem,
        moved[keep],
        matrix @ np.linalg.inv(start),
        settings.max_correspondence_distance,
        box,
        settings.trim_fraction if stable_mask is None else 0.0,
    )
    _refuse_undetermined(motion_uncertainty, settings)
    applied = motion_uncertainty.significant
    if not applied:  # no better than the start: the start is kept
        matrix = start
        moved = apply_transform(matrix, points)
        _, _, vectors, residuals_after = pairs.match(moved)
        keep = fitted(residuals_after)
    rms_after = _rms(residuals_after[keep])
    curve.append(rms_after)
    progress.step(1.0)
    return RegistrationResult(
        matrix=matrix,
        rotation_deg=rotation_angles(matrix[:3, :3]),
        translation=matrix[:3, 3].copy(),
        centroid_shift=apply_transform(matrix, points.mean(axis=0)[None])[0] - points.mean(axis=0),
        iterations=iterations,
        rms_curve=np.asarray(curve),
        rms_before=rms_before,
        rms_after=rms_after,
        registration_error=motion_uncertainty.displacement_95,
        driving_points=int(np.count_nonzero(keep)),
        residuals_before=residuals_before,
        residuals_after=residuals_after,
        driving_index=driving,
        largest_motion=motion.largest,
        uncertainty=motion_uncertainty,
        applied=applied,
    )


def _refuse_undetermined(motion_uncertainty: MotionUncertainty, settings) -> None:
    """Refuse a fit with undetermined directions when the user chose so."""
    if not motion_uncertainty.undetermined or settings.undetermined != "refuse":
        return
    raise UndeterminedError(
        tr(
            "The stable areas do not determine the motion fully: {directions}. Add stable "
            "areas that face other directions (ground sloping another way, a rock face across "
            "the first one), or choose to leave these directions unmoved."
        ).format(directions="; ".join(motion_uncertainty.undetermined))
    )


class _Motion:
    """The largest distance (m) of the driving points from their ``start``, over the
    positions it is called with (each returned unchanged)."""

    def __init__(self, start: np.ndarray):
        self.start = start
        self.largest = 0.0

    def __call__(self, moved: np.ndarray) -> np.ndarray:
        gap = moved - self.start
        self.largest = max(self.largest, float(np.sqrt(np.max(np.einsum("ij,ij->i", gap, gap)))))
        return moved
