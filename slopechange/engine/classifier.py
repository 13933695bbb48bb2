"""A two-class classifier of points by their features, trained from examples in the manner
of CANUPO (Brodu & Lague 2012), drawn as CANUPO draws it: the examples in a plane of two
discriminant directions, with the decision boundary.

* Each feature is cut into bins at its quantiles over the examples (a missing feature,
  e.g. too few neighbours at a small scale, gets a bin of its own); the log-odds of class 1
  are a sum of one weight per feature's bin: an additive logistic regression, which learns
  that ground lies in a band of heights or of planarity, where a line in feature space
  cannot.
* The plane's axis u is those log-odds less the boundary's threshold (the boundary is
  u = 0); axis v is the linear discriminant of the standardised features (a logistic
  regression on them).
* The classes weigh the same in the fit; the threshold is 0 (even odds) for examples drawn
  in patches of any size, or the one of the best cross-validated kappa when the examples
  keep the survey's proportions (a classified part of it).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field

import numpy as np
from scipy.special import expit

from ..errors import InputError
from ..i18n import tr

#: the file format of a saved classifier and its version: a file of another version is
#: refused with a message saying so
FILE_FORMAT = "slopechange-vegetation-classifier"
FILE_VERSION = 1
#: examples of each class used to fit (a regular subsample beyond)
MAX_EXAMPLES_PER_CLASS = 20_000
#: the fewest examples a class needs
MIN_EXAMPLES_PER_CLASS = 50
RIDGE = 1e-3
#: the ridge penalty of the additive model's bin weights
ADDITIVE_RIDGE = 1e-4


def logistic_regression(x, y, ridge=RIDGE, iterations=25) -> np.ndarray:
    """Coefficients (intercept first) of the logistic regression of ``y`` (bool) on the
    columns of ``x``, each class weighing the same in all, with a small ridge penalty:
    Newton's iterations (iteratively reweighted least squares)."""
    design = np.column_stack([np.ones(len(x)), x])
    positives = max(int(y.sum()), 1)
    negatives = max(int((~y).sum()), 1)
    weights = np.where(y, 0.5 / positives, 0.5 / negatives)
    penalty = ridge * np.eye(design.shape[1])
    penalty[0, 0] = 0.0
    beta = np.zeros(design.shape[1])
    target = y.astype(float)
    for _ in range(iterations):
        p = expit(design @ beta)
        gradient = design.T @ (weights * (target - p)) - penalty @ beta
        hessian = (design * (weights * p * (1.0 - p))[:, None]).T @ design + penalty
        step = np.linalg.lstsq(hessian, gradient, rcond=None)[0]
        beta += step
        if np.max(np.abs(step)) < 1e-6:
            break
    return beta


def _unit(vector: np.ndarray) -> np.ndarray:
    length = np.linalg.norm(vector)
    return vector / length if length > 0 else vector


#: bins per feature (plus one for a missing value)
BINS = 32


def bin_edges(values: np.ndarray, bins: int = BINS) -> np.ndarray:
    """The inner edges of ``bins`` bins at the quantiles of the finite ``values``."""
    finite = values[np.isfinite(values)]
    if not finite.size:
        return np.zeros(0)
    return np.unique(np.quantile(finite, np.linspace(0, 1, bins + 1)[1:-1]))


def bin_index(values: np.ndarray, edges: np.ndarray) -> np.ndarray:
    """The bin of each value: 0 for a missing one, 1 + its bin between ``edges``."""
    index = np.searchsorted(edges, values, side="right") + 1
    return np.where(np.isfinite(values), index, 0)


@dataclass
class Classifier:
    """A trained classifier: ``names`` of its features, their bins' inner ``edges`` and
    ``weights`` (per feature, one per bin, the missing bin first), the ``intercept`` and
    the ``threshold`` of the log-odds beyond which a point is class 1; the
    plane's second axis ``axis`` (on features standardised by ``mean`` and ``std``) and
    what it was trained with (``settings``: how the features are computed; ``training``:
    counts, accuracy)."""

    names: list[str]
    edges: list[np.ndarray]
    weights: list[np.ndarray]
    intercept: float
    mean: np.ndarray
    std: np.ndarray
    axis: np.ndarray
    threshold: float = 0.0
    settings: dict = field(default_factory=dict)
    training: dict = field(default_factory=dict)

    def log_odds(self, features: np.ndarray) -> np.ndarray:
        """The log-odds of class 1 of each point, less the threshold (positive: class 1)."""
        features = np.asarray(features, dtype=np.float64)
        total = np.full(features.shape[0], self.intercept - self.threshold)
        for k, (edges, weights) in enumerate(zip(self.edges, self.weights)):
            total += weights[bin_index(features[:, k], edges)]
        return total

    def probability(self, features: np.ndarray) -> np.ndarray:
        """The probability of class 1 of each point, in [0, 1], shifted with the boundary
        (0.5 on it)."""
        return expit(self.log_odds(features))

    def project(self, features: np.ndarray) -> np.ndarray:
        """(n, 2): the points in the classifier's plane, (u, v) = (log-odds, linear
        discriminant); the decision boundary is u = 0."""
        z = (np.asarray(features, dtype=np.float64) - self.mean) / self.std
        z = np.nan_to_num(z, nan=0.0, posinf=0.0, neginf=0.0)
        return np.column_stack([self.log_odds(features), z @ self.axis])

    def to_json(self) -> str:
        """The classifier as the text of its file."""
        return json.dumps(
            {
                "format": FILE_FORMAT,
                "version": FILE_VERSION,
                "features": self.names,
                "edges": [edges.tolist() for edges in self.edges],
                "weights": [weights.tolist() for weights in self.weights],
                "intercept": self.intercept,
                "threshold": self.threshold,
                "mean": self.mean.tolist(),
                "std": self.std.tolist(),
                "axis": self.axis.tolist(),
                "settings": self.settings,
                "training": self.training,
            },
            indent=1,
        )

    @classmethod
    def from_json(cls, text: str, source: str = "") -> Classifier:
        """The classifier in ``text`` (a file's content); a damaged file, or one of another
        format or version, is refused (InputError)."""
        source = source or tr("The classifier file")
        try:
            data = json.loads(text)
        except ValueError:
            data = None
        if not isinstance(data, dict) or data.get("format") != FILE_FORMAT:
            raise InputError(
                tr(
                    "{source} is not a vegetation classifier saved by Slope Change, or it is "
                    "damaged: train the classifier again, or choose the file it saved."
                ).format(source=source)
            )
        if data.get("version") != FILE_VERSION:
            raise InputError(
                tr(
                    "{source} was saved by another version of Slope Change (classifier "
                    "format {found}, this version reads {expected}): train the classifier "
                    "again with this version."
                ).format(source=source, found=data.get("version"), expected=FILE_VERSION)
            )
        try:
            names = [str(name) for name in data["features"]]
            size = len(names)
            edges = [np.asarray(item, dtype=float).ravel() for item in data["edges"]]
            weights = [np.asarray(item, dtype=float).ravel() for item in data["weights"]]
            classifier = cls(
                names,
                edges,
                weights,
                float(data["intercept"]),
                np.asarray(data["mean"], dtype=float).reshape(size),
                np.asarray(data["std"], dtype=float).reshape(size),
                np.asarray(data["axis"], dtype=float).reshape(size),
                float(data["threshold"]),
                dict(data.get("settings", {})),
                dict(data.get("training", {})),
            )
            usable = (
                len(edges) == size
                and len(weights) == size
                and all(w.size == e.size + 2 for e, w in zip(edges, weights))
                and all(np.all(np.isfinite(w)) for w in weights)
                and np.all(classifier.std > 0)
            )
        except (KeyError, TypeError, ValueError):
            usable = False
        if not usable:
            raise InputError(
                tr(
                    "{source} is damaged (some of its numbers are missing or unreadable): "
                    "train the classifier again."
                ).format(source=source)
            )
        return classifier


def example_sample(labels: np.ndarray, balanced: bool, limit: int = MAX_EXAMPLES_PER_CLASS):
    """Indices of the examples fitted, taken regularly: at most ``limit`` of each class
    when ``balanced``, else at most twice ``limit`` in all (the classes' proportions
    kept)."""
    if not balanced:
        return np.arange(0, labels.size, max(1, int(np.ceil(labels.size / (2 * limit)))))
    picked = []
    for value in (False, True):
        members = np.flatnonzero(labels == value)
        picked.append(members[:: max(1, int(np.ceil(members.size / limit)))])
    return np.sort(np.concatenate(picked))


def fit(features: np.ndarray, labels: np.ndarray, names: list[str]) -> Classifier:
    """The classifier of ``labels`` (bool, class 1 true) from ``features`` (n, f), each
    class weighing the same (:func:`logistic_regression`), its boundary at even odds."""
    features = np.asarray(features, dtype=np.float64)
    edges = [bin_edges(features[:, k]) for k in range(features.shape[1])]
    sizes = [item.size + 2 for item in edges]
    starts = np.concatenate([[0], np.cumsum(sizes)])
    design = np.zeros((features.shape[0], int(starts[-1])))
    rows = np.arange(features.shape[0])
    for k, item in enumerate(edges):
        design[rows, starts[k] + bin_index(features[:, k], item)] = 1.0
    beta = logistic_regression(design, labels, ridge=ADDITIVE_RIDGE)
    weights = [beta[1 + starts[k] : 1 + starts[k + 1]].copy() for k in range(len(edges))]
    mean = np.nanmean(features, axis=0)
    mean = np.where(np.isfinite(mean), mean, 0.0)
    std = np.nanstd(features, axis=0)
    std = np.where(np.isfinite(std) & (std > 1e-12), std, 1.0)
    z = np.nan_to_num((features - mean) / std, nan=0.0, posinf=0.0, neginf=0.0)
    classifier = Classifier(
        list(names), edges, weights, float(beta[0]), mean, std, np.zeros(len(names))
    )
    classifier.axis = _unit(logistic_regression(z, labels)[1:])
    return classifier


def kappa(truth: np.ndarray, predicted: np.ndarray) -> float:
    """Cohen's kappa of two-class ``predicted`` against ``truth`` (bool arrays): the
    agreement beyond chance, (p_o − p_e) / (1 − p_e)."""
    truth = np.asarray(truth, dtype=bool)
    predicted = np.asarray(predicted, dtype=bool)
    observed = float(np.mean(truth == predicted))
    t, p = float(truth.mean()), float(predicted.mean())
    chance = t * p + (1 - t) * (1 - p)
    return (observed - chance) / (1 - chance) if chance < 1 else 0.0


def best_threshold(log_odds: np.ndarray, labels: np.ndarray) -> float:
    """The log-odds threshold that gives the highest kappa on these examples (each point
    then class 1 when its log-odds exceed it)."""
    candidates = np.unique(np.quantile(log_odds, np.linspace(0.01, 0.99, 197)))
    scores = [kappa(labels, log_odds > value) for value in candidates]
    return float(candidates[int(np.argmax(scores))])


def train(
    features: np.ndarray,
    labels: np.ndarray,
    names: list[str],
    proportional: bool = False,
    folds: int = 5,
) -> Classifier:
    """The classifier of ``labels`` (bool) trained on a sample of the examples
    (:func:`example_sample`), each class weighing the same, with its ``training``
    record: examples per class, and the accuracy, kappa and each class's recall of a
    ``folds``-fold cross-validation on that sample. ``proportional``: the examples'
    proportions are those of the survey (a classified part of it), and the boundary is
    moved to the log-odds of the best cross-validated kappa; else (examples drawn in
    patches of any size) it stays at even odds. Too few examples of a class is refused
    (InputError)."""
    labels = np.asarray(labels, dtype=bool)
    counts = (int((~labels).sum()), int(labels.sum()))
    if min(counts) < MIN_EXAMPLES_PER_CLASS:
        raise InputError(
            tr(
                "The training examples hold {ground:,} ground or rock points and {vegetation:,} "
                "vegetation points: each class needs at least {needed} examples. Add examples "
                "of the missing class (polygons over it, or points classified 2 for ground "
                "and 3 to 5 for vegetation)."
            ).format(ground=counts[0], vegetation=counts[1], needed=MIN_EXAMPLES_PER_CLASS)
        )
    picked = example_sample(labels, balanced=not proportional)
    x, y = features[picked], labels[picked]
    fold = np.arange(len(y)) % folds
    held_out = np.empty(len(y))
    for k in range(folds):
        held = fold == k
        held_out[held] = fit(x[~held], y[~held], names).log_odds(x[held])
    threshold = best_threshold(held_out, y) if proportional else 0.0
    predicted = held_out > threshold
    classifier = fit(x, y, names)
    classifier.threshold = threshold
    classifier.training.update(
        {
            "examples": {"ground": counts[0], "vegetation": counts[1]},
            "fitted": {"ground": int((~y).sum()), "vegetation": int(y.sum())},
            "proportional": bool(proportional),
            "cross_validated_accuracy": float(np.mean(predicted == y)),
            "cross_validated_kappa": kappa(y, predicted),
            "ground_recall": float(np.mean(~predicted[~y])),
            "vegetation_recall": float(np.mean(predicted[y])),
            "folds": folds,
        }
    )
    return classifier
