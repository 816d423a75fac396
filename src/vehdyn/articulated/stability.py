"""Stability of linear articulated-vehicle models over speed (ME 513, "Stability Analysis").

Every linear model of this package has the form ``M x' = A_i(U) x + B_i delta`` with
``A_i(U) = K0 / U + K1 U + K2`` (tire terms over U, inertia terms times U, the articulation
kinematics). :class:`SpeedDependentLTI` gives each of them the same analyses: the system matrix
``A = M^-1 A_i``, eigenvalues vectorised over speed, the characteristic polynomial, the
Routh-Hurwitz table with its verdict (slides 39-42) and the first unstable speed found by
bisection.

The eigenvalue sweep over many speeds runs in a compiled loop: per speed the characteristic
polynomial (Faddeev-LeVerrier) and its roots by the Aberth-Ehrlich iteration, warm-started from
the previous speed's roots; a speed where the iteration does not converge (a double root, say)
falls back to LAPACK. The tests hold the sweep equal to ``numpy.linalg.eigvals``.
"""

from __future__ import annotations

from abc import ABC, abstractmethod

import numpy as np
from numba import njit

from ..errors import ParameterError
from . import formulas as fm

__all__ = ["SpeedDependentLTI", "eigenvalue_sweep", "sort_eigenvalues", "speed_array",
           "scalar_speed", "DEFAULT_MAX_SPEED", "DEFAULT_MIN_SPEED"]

#: Upper end [m/s] of the speed range searched by ``instability_speed`` (the issue: 100 m/s).
DEFAULT_MAX_SPEED = 100.0
#: Lower end [m/s]: the linear models divide by U and are not defined at standstill.
DEFAULT_MIN_SPEED = 0.5


def scalar_speed(U, field="speed") -> float:
    """A forward speed [m/s] (number or string with units), finite and > 0."""
    if isinstance(U, str):
        from ..units import to_si

        U = to_si(U, "m/s", field=field)
    try:
        v = float(U)
    except (TypeError, ValueError):
        raise ParameterError(field, U, "must be a speed [m/s] > 0") from None
    if not np.isfinite(v) or v <= 0.0:
        raise ParameterError(field, U, "must be finite and > 0 [m/s] (the model divides by U)")
    return v


def speed_array(U, field="speed") -> np.ndarray:
    """Speeds [m/s] as a float array (a string with units allowed), finite and > 0."""
    if isinstance(U, str):
        return np.asarray(scalar_speed(U, field))
    try:
        arr = np.asarray(U, dtype=float)
    except (TypeError, ValueError):
        raise ParameterError(field, U, "must be a speed [m/s] or an array of speeds") from None
    if arr.size == 0 or not np.all(np.isfinite(arr)) or np.any(arr <= 0.0):
        raise ParameterError(field, U, "must be finite and > 0 [m/s] (the model divides by U)")
    return arr


# -- compiled eigenvalue sweep ------------------------------------------------------------
@njit(cache=True)
def _charpoly(A, n, Mk, tmp, coef):
    """Faddeev-LeVerrier: ``coef`` = [1, c1, ..., cn] of det(sI - A) (in place)."""
    coef[0] = 1.0
    for i in range(n):
        for j in range(n):
            Mk[i, j] = 0.0
    for k in range(1, n + 1):
        for i in range(n):
            for j in range(n):
                s = 0.0
                for m in range(n):
                    s += A[i, m] * Mk[m, j]
                tmp[i, j] = s
        for i in range(n):
            for j in range(n):
                Mk[i, j] = tmp[i, j]
            Mk[i, i] += coef[k - 1]
        tr = 0.0
        for i in range(n):
            for m in range(n):
                tr += A[i, m] * Mk[m, i]
        coef[k] = -tr / k


@njit(cache=True)
def _aberth(coef, n, z, maxit):
    """Roots of the monic polynomial ``coef`` refined in place from ``z``; True if converged."""
    for _ in range(maxit):
        big = 0.0
        for i in range(n):
            zi = z[i]
            p = complex(coef[0])
            dp = 0j
            for k in range(1, n + 1):
                dp = dp * zi + p
                p = p * zi + coef[k]
            if p == 0j:
                continue
            if dp == 0j:
                dp = complex(1e-300)
            ratio = p / dp
            s = 0j
            for j in range(n):
                if j != i:
                    dz = zi - z[j]
                    if dz == 0j:
                        dz = complex(1e-300)
                    s += 1.0 / dz
            w = ratio / (1.0 - ratio * s)
            z[i] = zi - w
            rel = abs(w) / (1.0 + abs(z[i]))
            if rel > big:
                big = rel
        if big < 1e-12:
            return True
    return False


@njit(cache=True)
def _circle_start(coef, n, z):
    rho = abs(coef[n]) ** (1.0 / n) if coef[n] != 0.0 else 1.0
    rho = max(rho, 1e-3)
    for k in range(n):
        ang = 2.0 * np.pi * k / n + 0.4
        z[k] = rho * complex(np.cos(ang), np.sin(ang))


@njit(cache=True)
def _sweep(P0, P1, P2, speeds, out, ok):
    n = P0.shape[0]
    A = np.empty((n, n))
    Mk = np.empty((n, n))
    tmp = np.empty((n, n))
    coef = np.empty(n + 1)
    z = np.empty(n, dtype=np.complex128)
    warm = False
    for s in range(speeds.shape[0]):
        U = speeds[s]
        iu = 1.0 / U
        for i in range(n):
            for j in range(n):
                A[i, j] = P0[i, j] * iu + P1[i, j] * U + P2[i, j]
        _charpoly(A, n, Mk, tmp, coef)
        if not warm:
            _circle_start(coef, n, z)
        conv = _aberth(coef, n, z, 80)
        if not conv and warm:
            _circle_start(coef, n, z)
            conv = _aberth(coef, n, z, 200)
        ok[s] = conv
        warm = conv
        for k in range(n):
            out[s, k] = z[k]


def sort_eigenvalues(lam) -> np.ndarray:
    """Sort eigenvalues along the last axis by real part, then imaginary part.

    Real parts equal to 1e-10 of the row's largest magnitude count as equal, so that the two
    members of a complex-conjugate pair (whose computed real parts may differ in the last
    bits) always come out with the negative imaginary part first.
    """
    lam = np.asarray(lam)
    flat = lam.reshape(-1, lam.shape[-1])
    scale = np.maximum(np.abs(flat).max(axis=1, keepdims=True), 1e-300)
    rr = np.round(flat.real / (1e-10 * scale))
    rows = np.broadcast_to(np.arange(flat.shape[0])[:, None], flat.shape)
    order = np.lexsort((flat.imag.ravel(), rr.ravel(), rows.ravel()))
    return flat.ravel()[order].reshape(lam.shape)


def eigenvalue_sweep(P0, P1, P2, speeds) -> np.ndarray:
    """Eigenvalues of ``P0/U + P1 U + P2`` for each speed (shape ``(N, n)``, complex).

    Each row is sorted by :func:`sort_eigenvalues`.
    """
    speeds = np.ascontiguousarray(np.asarray(speeds, dtype=float).ravel())
    n = P0.shape[0]
    out = np.empty((speeds.size, n), dtype=np.complex128)
    ok = np.zeros(speeds.size, dtype=np.bool_)
    _sweep(np.ascontiguousarray(P0), np.ascontiguousarray(P1), np.ascontiguousarray(P2),
           speeds, out, ok)
    bad = np.nonzero(~ok)[0]
    if bad.size:
        U = speeds[bad][:, None, None]
        out[bad] = np.linalg.eigvals(P0 / U + P1 * U + P2)
    return sort_eigenvalues(out)


# -- the shared analyses --------------------------------------------------------------------
class SpeedDependentLTI(ABC):
    """Analyses of a linear model ``M x' = (K0/U + K1 U + K2) x + B_i delta``.

    Subclasses provide :meth:`_pencil` returning ``(M, K0, K1, K2, B_i)`` (SI) and the tuple
    ``STATES`` of state names.
    """

    STATES: tuple = ()

    @abstractmethod
    def _pencil(self):
        """``(M, K0, K1, K2, B_i)`` of the model (SI)."""

    def _reduced(self):
        """``(M^-1 K0, M^-1 K1, M^-1 K2, M^-1 B_i)``, cached."""
        cache = getattr(self, "_reduced_cache", None)
        if cache is None:
            M, K0, K1, K2, B = self._pencil()
            cache = tuple(np.linalg.solve(M, X) for X in (K0, K1, K2, B))
            object.__setattr__(self, "_reduced_cache", cache)
        return cache

    # -- matrices -----------------------------------------------------------------------
    def mass_matrix(self) -> np.ndarray:
        """``[M]`` (slide 36)."""
        return self._pencil()[0].copy()

    def stiffness_matrix(self, speed) -> np.ndarray:
        """``[A_i]`` at ``speed`` [m/s] (slide 36: ``[M] x' = [A_i] x + [B_i] delta``)."""
        U = scalar_speed(speed)
        _, K0, K1, K2, _ = self._pencil()
        return K0 / U + K1 * U + K2

    def input_matrix(self) -> np.ndarray:
        """``[B_i]`` of the front steer angle [rad] (one column)."""
        return self._pencil()[4].copy()

    def system_matrix(self, speed) -> np.ndarray:
        """``A = M^-1 A_i`` (slide 37)."""
        U = scalar_speed(speed)
        P0, P1, P2, _ = self._reduced()
        return P0 / U + P1 * U + P2

    def state_input_matrix(self) -> np.ndarray:
        """``B = M^-1 B_i`` (slide 37)."""
        return self._reduced()[3].copy()

    # -- eigenvalues ----------------------------------------------------------------------
    def eigenvalues(self, speed) -> np.ndarray:
        """Eigenvalues [1/s] of ``A`` (complex, sorted by real part): shape ``(n,)`` for one
        speed, ``speed.shape + (n,)`` for an array (compiled sweep, see the module)."""
        U = speed_array(speed)
        P0, P1, P2, _ = self._reduced()
        if U.ndim == 0:
            return sort_eigenvalues(np.linalg.eigvals(P0 / float(U) + P1 * float(U) + P2))
        lam = eigenvalue_sweep(P0, P1, P2, U.ravel())
        return lam.reshape(U.shape + (lam.shape[-1],))

    def damping_ratios(self, speed) -> np.ndarray:
        """Damping ratio of each eigenvalue ``-Re(lambda)/|lambda|`` [-] (same shape)."""
        lam = self.eigenvalues(speed)
        mag = np.abs(lam)
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(mag > 0.0, -lam.real / np.where(mag > 0.0, mag, 1.0), 1.0)

    def natural_frequencies(self, speed) -> np.ndarray:
        """Undamped natural frequency ``|lambda|`` of each eigenvalue [rad/s]."""
        return np.abs(self.eigenvalues(speed))

    def worst_mode_damping(self, speed):
        """Smallest damping ratio of all modes [-] (vectorised over speed).

        The yaw damping of the combination: the PBS yaw damping coefficient is measured on the
        decay of the rearmost unit's oscillation, which is its least damped mode's. A real
        eigenvalue counts with ``zeta = 1`` when negative and ``-1`` when positive (a
        nonoscillatory instability), so any unstable mode gives a negative value.
        """
        out = self.damping_ratios(speed).min(axis=-1)
        return float(out) if np.ndim(out) == 0 else out

    def is_stable(self, speed):
        """All eigenvalues in the open left half plane (vectorised)."""
        res = self.eigenvalues(speed).real.max(axis=-1) < 0.0
        return bool(res) if np.ndim(res) == 0 else res

    # -- characteristic polynomial and Routh-Hurwitz ----------------------------------------
    def characteristic_polynomial(self, speed) -> np.ndarray:
        """``[1, a_{n-1}, ..., a_0]`` of ``det(s I - A)`` (slide 39, ``charpoly``; vectorised)."""
        U = speed_array(speed)
        P0, P1, P2, _ = self._reduced()
        Ua = U[..., None, None]
        return fm.characteristic_polynomial(P0 / Ua + P1 * Ua + P2)

    def routh_hurwitz(self, speed) -> dict:
        """Routh array, Hurwitz determinants and the verdict at one speed (slides 40-42).

        Returns a dict: ``coefficients`` (highest power first), ``routh`` (rows),
        ``first_column``, ``sign_changes`` (roots in the right half plane), ``hurwitz``
        (``H_1 .. H_n``), ``stable`` and ``verdict``: ``"stable"``, ``"nonoscillatory
        instability (a0 < 0)"`` or ``"oscillatory instability (H_{n-1} < 0)"``.
        """
        U = scalar_speed(speed)
        p = self.characteristic_polynomial(U)
        rows = fm.routh_array(p)
        first = [r[0] for r in rows]
        changes = int(sum(1 for x, y in zip(first[:-1], first[1:]) if x * y < 0))
        H = fm.hurwitz_determinants(p)
        stable = bool(np.all(p > 0) and np.all(H > 0))
        n = p.size - 1
        if stable:
            verdict = "stable"
        elif p[-1] <= 0:
            verdict = "nonoscillatory instability (a0 < 0)"
        else:
            verdict = f"oscillatory instability (H_{n - 1} < 0)"
        return {"speed": U, "coefficients": p.tolist(), "routh": rows, "first_column": first,
                "sign_changes": changes, "hurwitz": H.tolist(), "stable": stable,
                "verdict": verdict}

    def instability_speed(self, speeds=None, *, xtol: float = 1e-4):
        """First speed at which the model loses stability and the kind of the instability.

        Parameters
        ----------
        speeds : array_like, optional
            Increasing speeds [m/s] that bracket the search (default 2000 speeds from
            0.5 to 100 m/s). Only the bracket comes from this grid: the speed itself is found by
            bisection on the largest real part of the eigenvalues.
        xtol : float
            Width of the final bisection bracket [m/s] (1e-4; the issue asks for 0.01).

        Returns
        -------
        (speed, kind) : (float, str) or (None, None)
            The smallest unstable speed [m/s] (upper end of the final bracket) and
            ``"nonoscillatory"`` (a real eigenvalue through zero, ``a0`` changes sign) or
            ``"oscillatory"`` (a complex pair through the imaginary axis); ``(None, None)``
            when stable over the whole range. At the first speed of the grid unstable already,
            that speed and its kind are returned.
        """
        if speeds is None:
            grid = np.linspace(DEFAULT_MIN_SPEED, DEFAULT_MAX_SPEED, 2000)
        else:
            grid = np.asarray(speed_array(speeds, "speeds"), dtype=float).ravel()
            if grid.size < 2 or np.any(np.diff(grid) <= 0):
                raise ParameterError("speeds", speeds, "must be >= 2 increasing speeds [m/s]")
        if not (xtol > 0):
            raise ParameterError("xtol", xtol, "must be > 0 [m/s]")
        g = self.eigenvalues(grid).real.max(axis=-1)
        bad = np.nonzero(g > 0.0)[0]
        if bad.size == 0:
            return None, None
        k = int(bad[0])
        if k == 0:
            return float(grid[0]), self._instability_kind(grid[0])
        lo, hi = float(grid[k - 1]), float(grid[k])
        P0, P1, P2, _ = self._reduced()

        def top(U):
            return np.linalg.eigvals(P0 / U + P1 * U + P2).real.max()

        while hi - lo > xtol:
            mid = 0.5 * (lo + hi)
            if top(mid) > 0.0:
                hi = mid
            else:
                lo = mid
        return hi, self._instability_kind(hi)

    def _instability_kind(self, U) -> str:
        lam = np.linalg.eigvals(self.system_matrix(U))
        z = lam[np.argmax(lam.real)]
        return "oscillatory" if abs(z.imag) > 1e-9 * max(abs(z), 1e-300) else "nonoscillatory"
