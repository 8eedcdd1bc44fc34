"""Small linear solves on Python floats (the float routes of the closed loop: no array is built).

``solve3`` is Gaussian elimination with partial pivoting (row exchanges by the largest pivot), the method
LAPACK's ``gesv`` uses, written out for a 3x3 system; it agrees with ``numpy.linalg.solve`` to rounding
(tested), not to the bit. ``solve_spd`` is Cholesky for a symmetric positive definite matrix.
"""

from __future__ import annotations

import math
from typing import Sequence


def solve3(A: Sequence[Sequence[float]], b: Sequence[float]) -> list[float]:
    """x with A x = b for a non-singular 3x3 A (rows of floats); ZeroDivisionError when A is singular."""
    r0, r1, r2 = (A[0][0], A[0][1], A[0][2], b[0]), (A[1][0], A[1][1], A[1][2], b[1]), \
        (A[2][0], A[2][1], A[2][2], b[2])
    # column 0: the largest |a_i0| on top, eliminated from the two rows below
    if abs(r1[0]) > abs(r0[0]) and abs(r1[0]) >= abs(r2[0]):
        r0, r1 = r1, r0
    elif abs(r2[0]) > abs(r0[0]):
        r0, r2 = r2, r0
    p = r0[0]
    f1, f2 = r1[0] / p, r2[0] / p
    a11, a12, b1 = r1[1] - f1 * r0[1], r1[2] - f1 * r0[2], r1[3] - f1 * r0[3]
    a21, a22, b2 = r2[1] - f2 * r0[1], r2[2] - f2 * r0[2], r2[3] - f2 * r0[3]
    # column 1 of the remaining 2x2
    if abs(a21) > abs(a11):
        a11, a12, b1, a21, a22, b2 = a21, a22, b2, a11, a12, b1
    f = a21 / a11
    x2 = (b2 - f * b1) / (a22 - f * a12)
    x1 = (b1 - a12 * x2) / a11
    x0 = (r0[3] - r0[1] * x1 - r0[2] * x2) / p
    return [x0, x1, x2]


def solve_spd(M: Sequence[Sequence[float]], b: Sequence[float]) -> list[float]:
    """x = M^-1 b for a symmetric positive definite M (rows of floats, any size), by Cholesky: no pivoting
    needed, fewer operations than an LU (the 4 x 4 mass matrix of raouf2013's two flexible links)."""
    n = len(b)
    L = [[0.0] * n for _ in range(n)]
    for j in range(n):
        Lj = L[j]
        d = M[j][j]
        for k in range(j):
            d -= Lj[k] * Lj[k]
        Lj[j] = d = math.sqrt(d)
        for i in range(j + 1, n):
            Li = L[i]
            v = M[i][j]
            for k in range(j):
                v -= Li[k] * Lj[k]
            Li[j] = v / d
    y = [0.0] * n
    for i in range(n):
        v = b[i]
        for k in range(i):
            v -= L[i][k] * y[k]
        y[i] = v / L[i][i]
    for i in range(n - 1, -1, -1):
        v = y[i]
        for k in range(i + 1, n):
            v -= L[k][i] * y[k]
        y[i] = v / L[i][i]
    return y


__all__ = ["solve3", "solve_spd"]
