"""Metrics of penafernandez_dcsv: ratios of the scalars of two runs (tracking error, violation)."""

from __future__ import annotations

from typing import Mapping

import numpy as np

from repro.metrics import Experiment, Scalar, metric, need
from repro.results import Result


@metric("scalar_ratio")
def scalar_ratio(results: Mapping[str, Result], numerator: Experiment, denominator: Experiment, name: Scalar) -> float:
    """``scalars[name]`` of one experiment over that of another."""
    num = float(need(results, numerator).scalars[name])
    den = float(need(results, denominator).scalars[name])
    if den == 0.0:
        raise ValueError(f"scalar {name!r} of {denominator!r} is zero")
    return num / den


@metric("scalar_scaled")
def scalar_scaled(results: Mapping[str, Result], experiment: Experiment, name: Scalar, scale: float = 1.0) -> float:
    """``scale * scalars[name]`` of one experiment."""
    return scale * float(need(results, experiment).scalars[name])


def printed_constraint_violation(model: object, q: np.ndarray, qd: np.ndarray) -> float:
    """||A^T(q) q'||_inf with A(q) as printed in sec. II (item ii) and fig. 6, evaluated literally in
    double precision: ``S_b = J_b^-1`` (body Jacobian of the UR5's six link angles) and
    ``A = (I - S_b (S_b^T S_b)^-1 S_b^T) S_b (S_b^T S_b)^-1``, ``q'`` the six link rates [rad/s].

    For an invertible ``J_b`` the projector is exactly zero, so the value is the rounding error of that
    product (it grows with cond(J_b)); NaN where ``J_b`` is singular to working precision,
    cond(J_b) >= 1/eps (the start q = 0 and the samples that have not yet left it measurably).
    """
    import numpy as np

    from repro.controllers.aux02 import body_jacobian

    J = body_jacobian(model, np.asarray(q, dtype=float))
    if not np.linalg.cond(J) < 1.0 / np.finfo(float).eps:
        return float("nan")
    try:
        S = np.linalg.inv(J)
        G = np.linalg.inv(S.T @ S)
    except np.linalg.LinAlgError:
        return float("nan")
    A = (np.eye(6) - S @ G @ S.T) @ S @ G
    return float(np.max(np.abs(A.T @ np.asarray(qd, dtype=float)[:6])))


def _stored_precision(x: np.ndarray) -> np.ndarray:
    """``x`` rounded to 10 significant digits, as a stored Result's CSV holds it."""
    import numpy as np

    return np.vectorize(lambda v: float(f"{v:.10g}"))(np.asarray(x, dtype=float))


def printed_violation_series(res: Result) -> np.ndarray:
    """Per sample of a run, ||A^T(q) q'||_inf with the printed A(q) evaluated literally
    (:func:`printed_constraint_violation`) on the states as stored (10 digits); NaN where J_b is
    singular to working precision. Drawn in fig. 6; no claim reads it, the values being rounding of a
    quantity zero by construction (claims.yaml, violation_printed_formula_*: not reproducible)."""
    import numpy as np

    from repro.models.ur5_flexible import UR5Flexible

    model = UR5Flexible()  # the kinematics (DH) only: K, C and J_m do not enter J_b
    d = res.data
    # the states at the precision a stored Result keeps (repro.results writes %.10g): the rounding this
    # formula shows changes with the last digits of q, and a claim's value must not depend on whether
    # its Result came from the cache
    q = _stored_precision(d[[f"q{i}" for i in range(1, 8)]].to_numpy(dtype=float))
    qd = _stored_precision(d[[f"qd{i}" for i in range(1, 7)]].to_numpy(dtype=float))
    return np.array([printed_constraint_violation(model, a, b) for a, b in zip(q, qd)])
