"""What the stable areas determine of a registration's motion, and how well (issue 22).

The ICP's last fit is a linear least-squares problem in the six small parameters of the
motion about the centroid c of the fitted points: the rotation θ = ω · L (radians times the
lever L, the RMS distance of the points from c, so that all six are in metres) and the
shift t of c. Each residual r_i (the signed distance to the reference's local plane, point
to plane; the three components of p − q, point to point) changes by J_i · (θ, t), with

    J_i = [((p_i − c) × n_i) / L, n_i]            (point to plane, Chen & Medioni 1992)
    J_i = [−[p_i − c]× / L, I]                      (point to point, 3 rows per point)

The normal matrix N = Jᵀ J holds what the stable areas determine: an eigenvector whose
eigenvalue is below :data:`UNDETERMINED_RATIO` of the largest is a motion the residuals
hardly see (one plane: the two shifts within it and the rotation about its normal). Those
directions are left out of the fit (the motion is solved on the others only), and the
covariance of the parameters is C = D · σ² · N⁺ on the determined ones, σ² = Σ r² / (m − f)
(m residuals, f determined directions) and D ≥ 1 the design effect of residuals correlated
within cubes of the correspondence distance (1 for independent noise).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.stats import chi2, norm

from ..i18n import tr

#: a direction of the motion whose normal-matrix eigenvalue is below this fraction of the
#: largest is not determined by the stable areas: its standard error would be 32 times
#: (1 / sqrt(0.001)) that of the best-determined direction, or more. One noisy plane gives
#: about 1e-6 for its in-plane shifts, the sample's three polygons 0.006 at the least, the
#: synthetic rough slope 0.002
UNDETERMINED_RATIO = 0.001
#: confidence of the displacement uncertainty and of the test of the motion's significance
CONFIDENCE = 0.95


def skew(vector: np.ndarray) -> np.ndarray:
    """The 3×3 matrix [v]× with [v]× · u = v × u."""
    x, y, z = vector
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def rotation_vector(rotation: np.ndarray) -> np.ndarray:
    """Rotation vector (axis × angle in radians) of a rotation matrix."""
    skew = 0.5 * np.array(
        [
            rotation[2, 1] - rotation[1, 2],
            rotation[0, 2] - rotation[2, 0],
            rotation[1, 0] - rotation[0, 1],
        ]
    )
    sine = float(np.linalg.norm(skew))
    angle = float(np.arctan2(sine, 0.5 * (np.trace(rotation) - 1.0)))
    return skew * (angle / sine) if sine > 0 else skew


@dataclass
class Linearised:
    """The last fit's least-squares problem: residuals ``r`` ≈ ``jacobian`` · x, x the
    motion's parameters (θ in metres at the ``lever`` L about ``centre``, then t; t only
    for a translation)."""

    jacobian: np.ndarray  # (m, k)
    residual: np.ndarray  # (m,)
    centre: np.ndarray  # (3,) m
    lever: float  # m
    rows_per_point: int  # 1 point to plane, 3 point to point

    @classmethod
    def of(cls, points, residual, normals, rigid: bool) -> Linearised:
        """The problem of the fitted ``points`` (n, 3) with their residuals: scalars with the
        reference ``normals`` (point to plane), or vectors p − q (n, 3) without (point to
        point)."""
        centre = points.mean(axis=0)
        arm = points - centre
        lever = float(np.sqrt(np.mean(np.einsum("ij,ij->i", arm, arm)))) or 1.0
        if normals is not None:
            jacobian = np.hstack([np.cross(arm, normals) / lever, normals]) if rigid else normals
            return cls(jacobian, residual, centre, lever, 1)
        rows = np.zeros((len(points), 3, 6 if rigid else 3))
        rows[:, :, -3:] = np.eye(3)
        if rigid:
            rows[:, :, :3] = -np.stack([skew(a) for a in arm]) / lever
        return cls(rows.reshape(-1, rows.shape[2]), residual.reshape(-1), centre, lever, 3)

    @property
    def rigid(self) -> bool:
        return self.jacobian.shape[1] == 6

    def directions(self):
        """Eigenvalues and eigenvectors (columns) of the normal matrix, the determined ones
        (eigenvalue ≥ :data:`UNDETERMINED_RATIO` of the largest) first."""
        values, vectors = np.linalg.eigh(self.jacobian.T @ self.jacobian)
        order = np.argsort(values)[::-1]
        values, vectors = values[order], vectors[:, order]
        determined = values >= UNDETERMINED_RATIO * max(values[0], np.finfo(float).tiny)
        return values[determined], vectors[:, determined], vectors[:, ~determined]

    def solve(self) -> np.ndarray:
        """The parameters minimising Σ (r + J x)², along the determined directions only."""
        values, free, _ = self.directions()
        return -free @ ((free.T @ (self.jacobian.T @ self.residual)) / values)

    def design_effect(self, points: np.ndarray, cell: float) -> float:
        """D ≥ 1: |Σ r|² summed over cubes of side ``cell`` (m), over Σ |r|²; about 1 when
        the residuals are independent, up to the points per cube when they are equal."""
        per_point = self.residual.reshape(len(points), -1)
        cells = np.floor((points - points.min(axis=0)) / cell).astype(np.int64)
        _, label = np.unique(cells, axis=0, return_inverse=True)
        sums = np.zeros((label.max() + 1, per_point.shape[1]))
        np.add.at(sums, label.reshape(-1), per_point)
        total = float(np.sum(per_point * per_point))
        return max(1.0, float(np.sum(sums * sums)) / total) if total > 0 else 1.0


@dataclass
class MotionUncertainty:
    """How well the stable areas fix the motion: the parameters' covariance (rotation in
    radians about x, y, z, then the shift of ``centre`` in m), the 95 % bound of the
    displacement of any survey point (m), the significance test of the fitted motion and
    the directions left undetermined (described in words)."""

    covariance: np.ndarray  # (6, 6) or (3, 3) translation only
    centre: np.ndarray
    displacement_95: float  # m
    statistic: float  # Wald statistic of the fitted motion
    limit: float  # its 95 % quantile (χ² with one degree per determined direction)
    design_effect: float
    undetermined: list[str]

    @property
    def significant(self) -> bool:
        return self.statistic > self.limit


def motion_parameters(increment: np.ndarray, problem: Linearised) -> np.ndarray:
    """The parameters (θ · L, t; t only for a translation) of the 4×4 ``increment`` about
    the problem's centre."""
    shift = increment[:3, :3] @ problem.centre + increment[:3, 3] - problem.centre
    if not problem.rigid:
        return shift
    return np.concatenate([rotation_vector(increment[:3, :3]) * problem.lever, shift])


def kept_variance(trimmed: float) -> float:
    """Variance of a unit normal residual once the ``trimmed`` fraction with the largest
    |r| is left out: 1 − 2 z φ(z) / (2 Φ(z) − 1), z = Φ⁻¹(1 − trimmed / 2) (0.62 for 10 %);
    the kept residuals' σ² divided by it estimates the untrimmed σ²."""
    if trimmed <= 0.0:
        return 1.0
    z = norm.ppf(1.0 - trimmed / 2.0)
    return float(1.0 - 2.0 * z * norm.pdf(z) / (1.0 - trimmed))


def uncertainty(
    problem: Linearised, points: np.ndarray, increment: np.ndarray, cell: float, box, trimmed
) -> MotionUncertainty:
    """The uncertainty of the motion ``increment`` (4×4, from the start) fitted on
    ``problem`` (``points`` its fitted points, m, the ``trimmed`` fraction of the largest
    residuals left out): covariance C = D σ² N⁺, the displacement bound over the survey's
    ``box`` (low, high corners, m) and the Wald test W = xᵀ C⁺ x of the motion's
    parameters x against χ²(f) at 95 %."""
    values, free, fixed = problem.directions()
    rows, count = problem.jacobian.shape[0], free.shape[1]
    sigma2 = float(problem.residual @ problem.residual) / max(rows - count, 1)
    sigma2 /= kept_variance(trimmed)
    effect = problem.design_effect(points, cell)
    scaled = effect * sigma2 * (free / values) @ free.T
    x = free.T @ motion_parameters(increment, problem)
    if sigma2 > 0:
        statistic = float(np.sum(values * x * x) / (effect * sigma2))
    else:  # residuals all zero (a survey onto itself): any motion would be significant
        statistic = np.inf if np.any(x) else 0.0
    unscale = np.ones(scaled.shape[0])
    if problem.rigid:
        unscale[:3] = 1.0 / problem.lever
    return MotionUncertainty(
        covariance=scaled * np.outer(unscale, unscale),
        centre=problem.centre,
        displacement_95=_displacement_bound(scaled, problem, box),
        statistic=statistic,
        limit=float(chi2.ppf(CONFIDENCE, max(count, 1))),
        design_effect=effect,
        undetermined=describe(fixed),
    )


def _displacement_bound(scaled: np.ndarray, problem: Linearised, box) -> float:
    """sqrt(χ²₃(95 %) · the largest eigenvalue of the displacement covariance A C Aᵀ over
    the corners of ``box``), A(x) = [−[x − c]× / L, I]: a convex function of x, so the
    corners bound it over the whole survey. Conservative: on 40 noisy trials of the
    synthetic slope the survey's true worst error was inside it 40 times, at 0.56 of it
    (median); the exact 95 % quantile of |A δ| at the worst corner held only 31 times,
    the worst error over the survey being larger than that at one corner."""
    low, high = (np.asarray(corner, dtype=float) for corner in box)
    largest = 0.0
    for corner in np.array(np.meshgrid(*zip(low, high))).reshape(3, -1).T:
        jacobian = np.eye(3)
        if problem.rigid:
            jacobian = np.hstack([-skew(corner - problem.centre) / problem.lever, np.eye(3)])
        largest = max(largest, float(np.linalg.eigvalsh(jacobian @ scaled @ jacobian.T)[-1]))
    return float(np.sqrt(chi2.ppf(CONFIDENCE, 3) * largest))


def _orientation(axis: np.ndarray) -> str:
    """'vertical', 'horizontal at azimuth 35°' or 'plunging 40° towards azimuth 210°' (the
    azimuth clockwise from the y axis, north in a projected CRS)."""
    axis = axis / np.linalg.norm(axis)
    if axis[2] < 0:
        axis = -axis
    plunge = float(np.degrees(np.arcsin(min(axis[2], 1.0))))
    azimuth = round(float(np.degrees(np.arctan2(axis[0], axis[1])))) % 360
    if plunge > 80.0:
        return tr("vertical")
    if plunge < 10.0:
        return tr("horizontal at azimuth {azimuth:.0f}°").format(azimuth=azimuth % 180)
    return tr("plunging {plunge:.0f}° towards azimuth {azimuth:.0f}°").format(
        plunge=plunge, azimuth=(azimuth + 180) % 360
    )


def _plane(normal: np.ndarray) -> str:
    """'dipping 30° towards azimuth 120°' or 'horizontal' of the plane of ``normal``."""
    normal = normal / np.linalg.norm(normal)
    if normal[2] < 0:
        normal = -normal
    dip = float(np.degrees(np.arccos(min(normal[2], 1.0))))
    if dip < 10.0:
        return tr("horizontal")
    azimuth = round(float(np.degrees(np.arctan2(normal[0], normal[1])))) % 360
    return tr("dipping {dip:.0f}° towards azimuth {azimuth:.0f}°").format(dip=dip, azimuth=azimuth)


def describe(fixed: np.ndarray) -> list[str]:
    """The undetermined directions (columns of ``fixed``, parameters θ · L then t, or t
    only) in words: shifts and rotations, their axes or planes."""
    rigid = fixed.shape[0] == 6
    rotation = fixed[:3] if rigid else np.zeros((3, fixed.shape[1]))
    shift = fixed[-3:]
    is_rotation = np.linalg.norm(rotation, axis=0) > np.linalg.norm(shift, axis=0)
    texts = []
    for part, (one, two, three) in (
        (
            shift[:, ~is_rotation],
            (
                tr("shift along a line {orientation}"),
                tr("shift within a plane {plane}"),
                tr("any shift"),
            ),
        ),
        (
            rotation[:, is_rotation],
            (
                tr("rotation about an axis {orientation}"),
                tr("rotation about any axis in a plane {plane}"),
                tr("any rotation"),
            ),
        ),
    ):
        if part.shape[1] == 1:
            texts.append(one.format(orientation=_orientation(part[:, 0])))
        elif part.shape[1] == 2:
            texts.append(two.format(plane=_plane(np.cross(part[:, 0], part[:, 1]))))
        elif part.shape[1] == 3:
            texts.append(three)
    return texts
