"""The linear vertical-vibration model that every ride model assembles.

A model has n generalised coordinates q (vertical displacements [m] and rotations [rad] from
static equilibrium) and p road-displacement inputs u [m] under the tires, and obeys

    M q'' + C q' + K q = Fk u + Fc u'

(slides, CH 7 Part 1, "Quarter Car Model": ``[M]{y''} + [C]{y'} + [K]{y} = {f}``). The matrices
are assembled from springs and dampers, each with a deflection ``d = D q - G u``: a spring k
adds ``k D^T D`` to K and ``k D^T G`` to Fk (likewise dampers to C and Fc).

Outputs are linear in q, q', q'', u and u' (sprung-mass acceleration, suspension travel, tire
deflection, dynamic tire force...). From these the model gives

- undamped natural frequencies and mode shapes (``K v = w^2 M v``), damped modes from the
  state matrix;
- frequency response functions, vectorised over frequency: one batched solve of
  ``(K - w^2 M + i w C) X = Fk + i w Fc`` for all frequencies (numpy), per road displacement
  or per road velocity (divide by ``i w``);
- state spaces (python-control ``StateSpace`` with named states, inputs and outputs) for road
  velocity input (the slides' choice: the road velocity is the disturbance) and for road
  displacement input;
- response PSDs to random roads (one track, or two tracks with a coherence) and variances by
  frequency integration, by the closed-form integrals and by the Lyapunov equation;
- time simulation over any road profile (exact discretisation, compiled loop).

The velocity-input state is ``[e, q']`` with ``e = q - P u`` and ``P = K^-1 Fk`` (the
quasi-static position on the road): ``e' = q' - P u'``, ``M q'' = -K e - C q' + Fc u'``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
from numba import njit

from ..errors import ParameterError, check_finite, check_positive

__all__ = ["LinearRideModel", "OutputSpec", "lti_run"]

#: Largest number of time steps :meth:`LinearRideModel.simulate` accepts (memory bound).
MAX_STEPS = 5e7


def undamped_frequencies(k, m) -> np.ndarray:
    """Undamped natural frequencies [Hz], ascending, of ``M q'' + K q = 0``: the roots of
    ``det(K - w^2 M) = 0`` (symmetric K, positive definite M) as ``w / 2 pi``; round-off
    below zero of a rigid-body mode is cleared."""
    w2 = sla.eigh(k, m, eigvals_only=True)
    return np.sqrt(np.clip(w2, 0.0, None)) / (2 * math.pi)


def _frequency_grid(f) -> np.ndarray:
    """``f`` as a non-empty 1-D float array of finite frequencies >= 0 [Hz], or ParameterError
    naming the first offending value."""
    try:
        arr = np.atleast_1d(np.asarray(f, dtype=float))
    except (TypeError, ValueError):
        raise ParameterError("f", f, "must be a 1-D array of frequencies [Hz]") from None
    if arr.ndim != 1 or arr.size == 0:
        raise ParameterError("f", f"array of shape {arr.shape}",
                             "must be a non-empty 1-D array of frequencies [Hz]")
    bad = ~np.isfinite(arr) | (arr < 0)
    if np.any(bad):
        raise ParameterError("f", float(arr[bad][0]), "frequencies must be finite and >= 0 Hz")
    return arr


def _names(outputs) -> tuple[str, ...]:
    """Output names; a single string is one name (not its characters)."""
    return (outputs,) if isinstance(outputs, str) else tuple(outputs)


def _road_psd_values(road, n) -> np.ndarray:
    """Values of a spatial road PSD callable ``Gd(n)`` [m^3], checked finite and >= 0."""
    if not callable(road):
        raise ParameterError("road", type(road).__name__, "must be a spatial PSD callable Gd(n) "
                             "[m^3], e.g. vehdyn.road.iso8608_psd('C')")
    g = np.broadcast_to(np.asarray(road(n), dtype=float), np.shape(n))
    if not np.all(np.isfinite(g) & (g >= 0)):
        raise ParameterError("road", "PSD values negative or non-finite",
                             "a road PSD must return finite values >= 0")
    return g


def _check_damped(a, name: str) -> None:
    """ParameterError unless the state matrix is asymptotically stable (a white-noise input
    gives a finite variance only then; an undamped mode makes it infinite)."""
    ev = np.linalg.eigvals(a)
    if ev.size and np.max(ev.real) >= -1e-9 * max(1.0, float(np.max(np.abs(ev)))):
        raise ParameterError("damping", name, "every mode must be damped (a suspension or tire "
                             "damper > 0) for a finite variance under a random road")


@dataclass(frozen=True)
class OutputSpec:
    """An output ``y = q.x + v.x' + a.x'' + u.road + du.road'`` with its unit."""

    name: str
    unit: str
    q: np.ndarray
    v: np.ndarray
    a: np.ndarray
    u: np.ndarray
    du: np.ndarray


@njit(cache=True)
def lti_run(ad, bd, c, dv, ru, v, u, x0):
    """Discrete LTI recursion ``x[k+1] = Ad x[k] + Bd v[k]``, ``y[k] = C x[k] + Dv v[k] + Ru
    u[k]`` over flat float64 arrays (compiled; one call per simulation)."""
    nt = v.shape[0]
    nx = ad.shape[0]
    ny = c.shape[0]
    y = np.empty((nt, ny))
    x = x0.copy()
    xn = np.empty(nx)
    for k in range(nt):
        for i in range(ny):
            acc = 0.0
            for j in range(nx):
                acc += c[i, j] * x[j]
            for j in range(v.shape[1]):
                acc += dv[i, j] * v[k, j] + ru[i, j] * u[k, j]
            y[k, i] = acc
        for i in range(nx):
            acc = 0.0
            for j in range(nx):
                acc += ad[i, j] * x[j]
            for j in range(v.shape[1]):
                acc += bd[i, j] * v[k, j]
            xn[i] = acc
        x[:] = xn
        if not np.isfinite(x[0]):
            return y[: k + 1]
    return y


class LinearRideModel:
    """Base of the linear ride models (see the module docstring).

    Subclasses call :meth:`_setup` with the coordinate and input names, the mass matrix and the
    springs and dampers, then :meth:`_output` for each output.
    """

    name = "ride model"

    # -- assembly ------------------------------------------------------------------------
    def _setup(self, dofs, dof_units, inputs, mass, springs, dampers, *, input_x=None,
               input_y=None, input_track=None):
        self.dofs = tuple(dofs)
        self.dof_units = tuple(dof_units)
        self.inputs = tuple(inputs)
        n, p = len(self.dofs), len(self.inputs)
        self.M = np.asarray(mass, dtype=float).reshape(n, n)
        self.K = np.zeros((n, n))
        self.C = np.zeros((n, n))
        self.Fk = np.zeros((n, p))
        self.Fc = np.zeros((n, p))
        for k, d, g in springs:
            d = np.asarray(d, float).reshape(n)
            g = np.zeros(p) if g is None else np.asarray(g, float).reshape(p)
            self.K += k * np.outer(d, d)
            self.Fk += k * np.outer(d, g)
        for c, d, g in dampers:
            d = np.asarray(d, float).reshape(n)
            g = np.zeros(p) if g is None else np.asarray(g, float).reshape(p)
            self.C += c * np.outer(d, d)
            self.Fc += c * np.outer(d, g)
        self.input_x = np.zeros(p) if input_x is None else np.asarray(input_x, float)
        self.input_y = np.zeros(p) if input_y is None else np.asarray(input_y, float)
        self.input_track = (np.zeros(p, int) if input_track is None
                            else np.asarray(input_track, int))
        try:
            np.linalg.cholesky(self.M)
        except np.linalg.LinAlgError:
            raise ParameterError("mass matrix", self.M.tolist(), "must be positive definite") \
                from None
        if np.linalg.matrix_rank(self.K) < n:
            raise ParameterError("stiffness matrix", "singular",
                                 "every coordinate must be held by a spring (rigid-body mode)")
        self.P = np.linalg.solve(self.K, self.Fk)
        self._check_modes()
        self._outputs: dict[str, OutputSpec] = {}
        for i, (dof, unit) in enumerate(zip(self.dofs, self.dof_units, strict=True)):
            e = np.eye(n)[i]
            self._output(dof, unit, q=e)
            self._output(f"{dof}_velocity", f"{unit}/s", v=e)
            self._output(f"{dof}_acceleration", f"{unit}/s^2", a=e)

    def _check_modes(self) -> None:
        """ParameterError when the parameters span more decades than double precision holds
        (the modal problem overflows or loses every digit: NaN frequencies, no convergence)."""
        name = type(self).__name__
        try:
            with np.errstate(all="ignore"):
                w2 = sla.eigh(self.K, self.M, eigvals_only=True)
                s = np.linalg.eigvals(self._velocity_state()[0])
                ok = bool(np.all(np.isfinite(w2)) and np.all(np.isfinite(s))
                          and np.all(np.isfinite(self.P)) and np.all(np.isfinite(self.C)))
        except (np.linalg.LinAlgError, ValueError):
            ok = False
        if not ok:
            scale = [float(np.max(np.abs(x))) for x in (self.M, self.C, self.K)]
            raise ParameterError(f"{name} parameters", f"|M|, |C|, |K| up to {scale}",
                                 "must be of magnitudes whose modes double precision can "
                                 "compute (masses, damping and stiffness of a vehicle)")

    def _output(self, name, unit, *, q=None, v=None, a=None, u=None, du=None):
        n, p = len(self.dofs), len(self.inputs)

        def vec(x, m):
            return np.zeros(m) if x is None else np.asarray(x, float).reshape(m)

        self._outputs[name] = OutputSpec(name, unit, vec(q, n), vec(v, n), vec(a, n),
                                         vec(u, p), vec(du, p))

    # -- matrices and modes ----------------------------------------------------------------
    @property
    def output_names(self) -> tuple[str, ...]:
        """Names of every output the model defines."""
        return tuple(self._outputs)

    def output_unit(self, name: str) -> str:
        """SI unit of an output (``"m/s^2"``, ``"m"``, ``"N"``, ``"rad"`` ...)."""
        return self._spec(name).unit

    def _spec(self, name) -> OutputSpec:
        if name not in self._outputs:
            raise ParameterError("output", name, f"must be one of {self.output_names}")
        return self._outputs[name]

    def matrices(self):
        """``(M, C, K)`` mass, damping and stiffness matrices (copies)."""
        return self.M.copy(), self.C.copy(), self.K.copy()

    def input_matrices(self):
        """``(Fk, Fc)``: the road-displacement and road-velocity input matrices."""
        return self.Fk.copy(), self.Fc.copy()

    def natural_frequencies(self) -> np.ndarray:
        """Exact undamped natural frequencies [Hz], ascending (``det(K - w^2 M) = 0``)."""
        return undamped_frequencies(self.K, self.M)

    def mode_shapes(self) -> np.ndarray:
        """Undamped mode shapes as columns (ascending frequency), largest entry +1."""
        _, v = sla.eigh(self.K, self.M)
        idx = np.argmax(np.abs(v), axis=0)
        scale = v[idx, np.arange(v.shape[1])]
        return v / scale

    def damped_modes(self):
        """``(f_d, f_n, zeta)``: damped and undamped-equivalent frequencies [Hz] and damping
        ratios of the oscillatory modes from the state-matrix eigenvalues ``s``:
        ``f_n = |s|/2pi``, ``zeta = -Re(s)/|s|``, ``f_d = Im(s)/2pi``, sorted by f_n."""
        a = self._velocity_state()[0]
        s = np.linalg.eigvals(a)
        s = s[s.imag >= 0]
        s = s[np.argsort(np.abs(s))]
        wn = np.abs(s)
        zeta = -s.real / np.where(wn > 0, wn, 1.0)
        zeta[np.abs(zeta) < 1e-12] = 0.0  # round-off of undamped modes
        return s.imag / (2 * math.pi), wn / (2 * math.pi), zeta

    def damping_ratios(self) -> np.ndarray:
        """Modal damping ratios from the eigenvalues, in the order of the undamped natural
        frequencies (a model may override this with the slides' decoupled formulas)."""
        fn = self.natural_frequencies()
        _, fnd, zeta = self.damped_modes()
        out = np.empty(fn.size)
        for i, f in enumerate(fn):
            j = int(np.argmin(np.abs(fnd - f)))
            out[i] = zeta[j]
        return out

    def dominant_coordinates(self) -> tuple[str, ...]:
        """For each mode (ascending frequency), the coordinate with the most kinetic energy."""
        v = self.mode_shapes()
        ke = v * (self.M @ v)
        return tuple(self.dofs[int(i)] for i in np.argmax(ke, axis=0))

    def mode_labels(self, share: float = 0.2) -> tuple[str, ...]:
        """A readable name for each mode (ascending frequency) from its kinetic energy.

        Every coordinate holding at least ``share`` of the mode's kinetic energy is named, in
        decreasing order, joined by ``+`` when it moves in phase with the first and ``-`` when
        in anti-phase: a symmetric car's front wheel-hop pair reads
        ``unsprung_fl+unsprung_fr`` and ``unsprung_fl-unsprung_fr`` rather than the same
        dominant wheel twice.
        """
        if not 0.0 < share <= 1.0:
            raise ParameterError("share", share, "must lie in (0, 1]")
        v = self.mode_shapes()
        ke = v * (self.M @ v)
        labels = []
        for j in range(v.shape[1]):
            frac = ke[:, j] / ke[:, j].sum()
            order = [int(i) for i in np.argsort(-frac) if frac[i] >= share]
            lead = order[0]
            text = self.dofs[lead]
            for i in order[1:]:
                text += ("+" if v[i, j] * v[lead, j] > 0 else "-") + self.dofs[i]
            labels.append(text)
        return tuple(labels)

    # -- frequency response ----------------------------------------------------------------
    def _freq(self, f):
        return _frequency_grid(f)

    def displacement_frf(self, f, *, method: str = "modal") -> np.ndarray:
        """Coordinate responses per road displacement, shape (N, n, p).

        ``method="solve"``: one batched solve of ``(K - w^2 M + i w C) X = Fk + i w Fc`` over
        all frequencies; ``"modal"`` (default): the same from the eigen-decomposition of the
        state matrix, ``(sI - A)^-1 = V diag(1/(s - lambda)) V^-1``, a few array products for
        all frequencies (falls back to the solve for a defective state matrix).
        """
        f = self._freq(f)
        w = 2 * math.pi * f
        iw = 1j * w
        if method == "modal" and self._modal() is not None:
            n = len(self.dofs)
            sel = np.hstack([np.eye(n), np.zeros((n, n))])
            g = self._modal_product(iw, sel)  # e per road velocity, (N, n, p)
            return iw[:, None, None] * g + self.P[None]
        if method not in ("modal", "solve"):
            raise ParameterError("method", method, "must be 'modal' or 'solve'")
        z = (self.K[None] - (w**2)[:, None, None] * self.M[None]
             + iw[:, None, None] * self.C[None])
        rhs = self.Fk[None] + iw[:, None, None] * self.Fc[None]
        try:
            return np.linalg.solve(z, rhs)
        except np.linalg.LinAlgError:
            sign, _ = np.linalg.slogdet(z)
            bad = f[sign == 0]
            raise ParameterError("f", float(bad[0]) if bad.size else "grid",
                                 "lies on an undamped natural frequency: the FRF is infinite "
                                 "there (add damping or move the grid)") from None

    def _modal(self):
        """Cached ``(lambda, V, V^-1 B)`` of the velocity-input state matrix, or None when the
        eigenvector matrix is ill-conditioned (defective)."""
        cache = getattr(self, "_modal_cache", None)
        if cache is None:
            a, b, _ = self._velocity_state()
            lam, vec = np.linalg.eig(a)
            if np.linalg.cond(vec) > 1e8:
                cache = (False,)
            else:
                cache = (True, lam, vec, np.linalg.solve(vec, b))
            self._modal_cache = cache
        return cache[1:] if cache[0] else None

    def _modal_product(self, s, crow):
        """``crow (sI - A)^-1 B`` for all s, shape (N, rows, p)."""
        lam, vec, wb = self._modal()
        cv = crow @ vec  # (rows, 2n)
        d = s[:, None] - lam[None, :]
        on_pole = np.abs(d) <= 1e-12 * np.abs(lam)[None, :]
        if np.any(on_pole):
            bad = float(s[np.any(on_pole, axis=1)][0].imag / (2 * math.pi))
            raise ParameterError("f", bad, "lies on an undamped natural frequency: the FRF is "
                                 "infinite there (add damping or move the grid)")
        r = 1.0 / d  # (N, 2n)
        if cv.shape[0] > wb.shape[1]:  # contract over the smaller side first
            return cv[None, :, :] @ (r[:, :, None] * wb[None, :, :])
        return (cv[None, :, :] * r[:, None, :]) @ wb

    def frf(self, f, outputs=None, *, input: str = "velocity", speed: float | None = None,
            tracks: str = "separate", method: str = "modal"):
        """Frequency response functions of the outputs per road input.

        Parameters
        ----------
        f : array_like
            Frequencies [Hz] (> 0 for ``input="velocity"``).
        outputs : sequence of str, optional
            Output names (default: every output).
        input : {"velocity", "displacement"}
            Per road velocity [1/(m/s)] (the slides' transfer functions) or per road
            displacement [1/m].
        speed : float, optional
            Vehicle speed [m/s]. With a speed, the inputs of each wheel track are combined with
            their wheelbase delays ``exp(-i w x_i / V)`` into one input per track.
        tracks : {"separate", "same"}
            With a speed: keep the left and right tracks apart (last axis) or drive both with
            the same profile (one input).
        method : {"modal", "solve"}
            Eigen-decomposition of the state matrix (default, fastest) or a batched linear
            solve per frequency of the second-order equations (both vectorised).

        Returns
        -------
        dict of str to complex ndarray
            Shape (N,) for one input, (N, p) for several (p inputs or tracks).
        """
        f = self._freq(f)
        if input not in ("velocity", "displacement"):
            raise ParameterError("input", input, "must be 'velocity' or 'displacement'")
        if input == "velocity" and np.any(f == 0):
            raise ParameterError("f", 0.0, "must be > 0 for FRFs per road velocity")
        if tracks not in ("separate", "same"):
            raise ParameterError("tracks", tracks, "must be 'separate' or 'same'")
        names = self.output_names if outputs is None else _names(outputs)
        specs = [self._spec(nm) for nm in names]
        if method not in ("modal", "solve"):
            raise ParameterError("method", method, "must be 'modal' or 'solve'")
        w = 2 * math.pi * f
        iw = 1j * w
        if method == "modal" and self._modal() is not None:
            c, dv, ru = self._velocity_outputs(names)
            g = self._modal_product(iw, c)  # outputs per road velocity without feedthrough
            h = iw[:, None, None] * (g + dv[None]) + ru[None]  # per road displacement
        else:
            x = self.displacement_frf(f, method="solve")  # (N, n, p)
            cq = np.array([s.q for s in specs])
            cv = np.array([s.v for s in specs])
            ca = np.array([s.a for s in specs])
            du = np.array([s.u for s in specs])
            dv = np.array([s.du for s in specs])
            cmat = cq[None] + iw[:, None, None] * cv[None] - (w**2)[:, None, None] * ca[None]
            h = cmat @ x + du[None] + iw[:, None, None] * dv[None]  # (N, ny, p)
        if input == "velocity":
            h = h / iw[:, None, None]
        if speed is not None:
            v = check_positive("speed", speed)
            delay = np.exp(-iw[:, None] * self.input_x[None, :] / v)  # (N, p)
            hd = h * delay[:, None, :]
            if tracks == "same":
                h = hd.sum(axis=2, keepdims=True)
            elif tracks == "separate":
                nt = int(self.input_track.max()) + 1
                h = np.stack([hd[:, :, self.input_track == t].sum(axis=2) for t in range(nt)],
                             axis=2)
            else:
                raise ParameterError("tracks", tracks, "must be 'separate' or 'same'")
        out = {}
        for i, nm in enumerate(names):
            hi = h[:, i, :]
            out[nm] = hi[:, 0] if hi.shape[1] == 1 else hi
        return out

    # -- state space -----------------------------------------------------------------------
    def _velocity_state(self):
        n = len(self.dofs)
        minv = np.linalg.inv(self.M)
        a = np.block([[np.zeros((n, n)), np.eye(n)], [-minv @ self.K, -minv @ self.C]])
        b = np.vstack([-self.P, minv @ self.Fc])
        return a, b, minv

    def _velocity_outputs(self, names):
        n = len(self.dofs)
        _, _, minv = self._velocity_state()
        rows_c, rows_dv, rows_ru = [], [], []
        for nm in names:
            s = self._spec(nm)
            ce = s.q - s.a @ minv @ self.K
            cvv = s.v - s.a @ minv @ self.C
            rows_c.append(np.concatenate([ce, cvv]))
            dv = s.a @ minv @ self.Fc + s.du
            ru = s.q @ self.P + s.u
            # exact cancellations (e.g. q P + u = 0 for a deflection) leave round-off: clear it
            scale_dv = np.abs(s.a) @ np.abs(minv @ self.Fc) + np.abs(s.du)
            scale_ru = np.abs(s.q) @ np.abs(self.P) + np.abs(s.u)
            dv[np.abs(dv) <= 1e-10 * scale_dv] = 0.0
            ru[np.abs(ru) <= 1e-10 * scale_ru] = 0.0
            rows_dv.append(dv)
            rows_ru.append(ru)
        ny = len(names)
        p = len(self.inputs)
        return (np.array(rows_c).reshape(ny, 2 * n), np.array(rows_dv).reshape(ny, p),
                np.array(rows_ru).reshape(ny, p))

    def _state_names(self):
        return [f"{d}_dev" for d in self.dofs] + [f"{d}_rate" for d in self.dofs]

    def state_space(self, outputs=None, *, input: str = "velocity"):
        """python-control ``StateSpace`` of the model.

        ``input="velocity"``: inputs are the road velocities ``<input>_velocity`` [m/s]; the
        states are ``<dof>_dev`` (deviation from the quasi-static position ``P u``) and
        ``<dof>_rate`` (unless a model substitutes the slides' states). By default the outputs
        are those that do not depend on the absolute road displacement; requested outputs that
        do (absolute displacements, a tire deflection under road warp) add road-displacement
        states ``road_<input>`` (integrators).

        ``input="displacement"``: inputs ``<input>`` [m], states ``<dof>`` and ``<dof>_p`` with
        ``p = q' - M^-1 Fc u``; outputs with a road-velocity feedthrough (accelerations of a
        mass damped directly to the road, e.g. with tire damping) are not available in this
        form (left out by default, ParameterError when asked for).
        """
        import control

        n, p = len(self.dofs), len(self.inputs)
        if outputs is None and input == "velocity":
            _, _, ru_all = self._velocity_outputs(self.output_names)
            names = [nm for nm, row in zip(self.output_names, ru_all, strict=True)
                     if not np.any(row)]
        else:
            names = list(self.output_names if outputs is None else _names(outputs))
        if input == "velocity":
            a, b, _ = self._velocity_state()
            c, dv, ru = self._velocity_outputs(names)
            states = self._state_names()
            t = self._slides_transform()
            if t is not None:
                tm, states = t
                tinv = np.linalg.inv(tm)
                a, b, c = tm @ a @ tinv, tm @ b, c @ tinv
            if np.any(ru):
                a = np.block([[a, np.zeros((2 * n, p))], [np.zeros((p, 2 * n + p))]])
                b = np.vstack([b, np.eye(p)])
                c = np.hstack([c, ru])
                states = list(states) + [_road_label(i) for i in self.inputs]
            return control.ss(a, b, c, dv, states=list(states),
                              inputs=[f"{i}_velocity" for i in self.inputs], outputs=names,
                              name=self.name.replace(" ", "_"))
        if input != "displacement":
            raise ParameterError("input", input, "must be 'velocity' or 'displacement'")
        minv = np.linalg.inv(self.M)
        g = minv @ self.Fc
        a = np.block([[np.zeros((n, n)), np.eye(n)], [-minv @ self.K, -minv @ self.C]])
        b = np.vstack([g, minv @ (self.Fk - self.C @ g)])
        if outputs is None:  # by default only the outputs this form can express
            names = [nm for nm in names
                     if not np.any(np.abs(self._spec(nm).a @ g + self._spec(nm).du) > 1e-12)]
        rows_c, rows_d = [], []
        for nm in names:
            s = self._spec(nm)
            if np.any(np.abs(s.a @ g + s.du) > 1e-12):
                raise ParameterError("output", nm, "has a road-velocity feedthrough (tire "
                                     "damping); use input='velocity'")
            rows_c.append(np.concatenate([s.q - s.a @ minv @ self.K,
                                          s.v - s.a @ minv @ self.C]))
            rows_d.append(s.v @ g + s.a @ minv @ (self.Fk - self.C @ g) + s.u)
        return control.ss(a, b, np.array(rows_c).reshape(len(names), 2 * n),
                          np.array(rows_d).reshape(len(names), p),
                          states=list(self.dofs) + [f"{d}_p" for d in self.dofs],
                          inputs=list(self.inputs), outputs=names,
                          name=self.name.replace(" ", "_"))

    def _slides_transform(self):
        """``(T, names)`` mapping ``[e, q']`` to the slides' state choice, or None."""
        return None

    # -- random response -------------------------------------------------------------------
    def response_psd(self, f, road, speed: float, outputs=None, *, tracks="same"):
        """One-sided output PSDs on a random road (slides CH 7 Part 2b, "Response of Linear
        Systems to Stationary Random Inputs": ``S_y = |H|^2 S_x``).

        Parameters
        ----------
        f : array_like
            Frequencies [Hz], finite and >= 0.
        road : callable
            Spatial one-sided PSD ``Gd(n)`` [m^3] of the wavenumber n [cycles/m], e.g.
            ``vehdyn.road.iso8608_psd("C")``; the temporal input is ``G(f) = Gd(f/V)/V``.
        speed : float
            Vehicle speed V [m/s], > 0 (sets the wheelbase delays ``x_i / V``).
        outputs : sequence of str, optional
            Output names (default: every output).
        tracks : {"same", "independent"} or float or callable
            Left/right tracks identical, uncorrelated, or with a coherence ``gamma`` in [0, 1]
            (a constant or ``gamma(n)``): ``S = (|H_l|^2 + |H_r|^2 + 2 gamma Re(H_l H_r*)) G``.

        Returns
        -------
        (dict of str to ndarray, ndarray)
            Output PSDs [unit^2/Hz] and the input displacement PSD ``G(f)`` [m^2/Hz].
        """
        v = check_positive("speed", speed)
        f = self._freq(f)
        g_in = _road_psd_values(road, f / v) / v
        if isinstance(tracks, str) and tracks == "same":
            h = self.frf(f, outputs, input="displacement", speed=v, tracks="same")
            return {k: np.abs(x) ** 2 * g_in for k, x in h.items()}, g_in
        h = self.frf(f, outputs, input="displacement", speed=v, tracks="separate")
        if isinstance(tracks, str):
            if tracks != "independent":
                raise ParameterError("tracks", tracks,
                                     "must be 'same', 'independent' or a coherence")
            gam = np.zeros_like(f)
        elif callable(tracks):
            gam = np.broadcast_to(np.asarray(tracks(f / v), dtype=float), f.shape)
        else:
            gam = np.full_like(f, check_finite("tracks", tracks))
        if not np.all((gam >= 0.0) & (gam <= 1.0)):  # also catches NaN
            bad = gam[~((gam >= 0.0) & (gam <= 1.0))][0]
            raise ParameterError("tracks", float(bad), "a left/right coherence must lie in "
                                 "[0, 1]")
        out = {}
        for k, x in h.items():
            if x.ndim == 1:
                out[k] = np.abs(x) ** 2 * g_in
                continue
            s = np.sum(np.abs(x) ** 2, axis=1)
            if x.shape[1] == 2:
                s = s + 2 * gam * np.real(x[:, 0] * np.conj(x[:, 1]))
            out[k] = s * g_in
        return out, g_in

    def rms_response(self, road, speed: float, outputs=None, *, f=None, tracks="same"):
        """RMS of the outputs on a random road: the square root of the integral of
        :meth:`response_psd` over ``f``.

        Parameters
        ----------
        road, speed, outputs, tracks
            As :meth:`response_psd` (``road`` a PSD callable [m^3], ``speed`` [m/s]).
        f : array_like, optional
            Strictly increasing frequency grid [Hz] (default 0.05 to 100 Hz, 4000 log-spaced
            points).

        Returns
        -------
        dict of str to float
            RMS of each output in its unit (:meth:`output_unit`).
        """
        from .random import rms_from_psd

        f = np.geomspace(0.05, 100.0, 4000) if f is None else self._freq(f)
        psd, _ = self.response_psd(f, road, speed, outputs, tracks=tracks)
        return {k: float(rms_from_psd(f, s)) for k, s in psd.items()}

    def _single_input_check(self):
        if len(self.inputs) != 1:
            raise ParameterError(
                "model", self.name, "the covariance and closed-form methods take one road "
                "input; use the frequency method (response_psd) for several wheels with delays")

    def white_velocity_variance(self, output: str, velocity_psd: float, *,
                                method: str = "lyapunov") -> float:
        """Variance of an output when the road velocity is white noise (slides CH 7 Part 2,
        "Road Surface Velocity Input": an ISO 8608 road with w = 2).

        Parameters
        ----------
        output : str
            Output name; it must have no direct feedthrough of the road velocity and not
            depend on the absolute road height (else its variance is infinite).
        velocity_psd : float
            One-sided road-velocity PSD [(m/s)^2/Hz], e.g.
            :func:`vehdyn.road.iso8608_velocity_psd` ``= (2 pi n0)^2 Gd(n0) V``.
        method : {"lyapunov", "astrom", "newland", "frequency"}
            State covariance ``A P + P A^T + B q B^T = 0``; the closed-form integrals of the
            transfer function (Åström, Newland); or quadrature of the PSD from 1e-3 to 1e4 Hz.

        Returns
        -------
        float
            Variance [unit^2]. One-road-input models only; every mode must be damped.
        """
        from .random import state_space_white_noise_covariance, white_noise_mean_square

        self._single_input_check()
        q = check_positive("velocity_psd", velocity_psd) / 2.0  # two-sided per Hz
        a, b, _ = self._velocity_state()
        c, dv, ru = self._velocity_outputs([output])
        if dv[0, 0] != 0.0 or ru[0, 0] != 0.0:
            raise ParameterError("output", output, "has a direct feedthrough of the white road "
                                 "velocity (or depends on the road displacement): its variance"
                                 " is infinite")
        if method not in ("lyapunov", "astrom", "newland", "frequency"):
            raise ParameterError("method", method,
                                 "must be 'lyapunov', 'astrom', 'newland' or 'frequency'")
        _check_damped(a, self.name)
        if method == "lyapunov":
            p = state_space_white_noise_covariance(a, b, q)
            return float((c @ p @ c.T).item())
        if method in ("astrom", "newland"):
            num, den = _ss_to_tf(a, b, c)
            return white_noise_mean_square(num, den, q * 2, method=method, one_sided_hz=True)
        if method == "frequency":
            from .random import mean_square_from_psd

            f = np.geomspace(1e-3, 1e4, 40001)
            h = self.frf(f, [output], input="velocity")[output]
            return float(mean_square_from_psd(f, np.abs(h) ** 2 * velocity_psd))
        raise ParameterError("method", method,
                             "must be 'lyapunov', 'astrom', 'newland' or 'frequency'")

    def shaping_filter_variance(self, output: str, alpha: float, variance: float,
                                speed: float) -> float:
        """Variance of an output on the first-order shaping-filter road (slides, "First-order
        Shape Filter Road Input Model - time domain").

        The model is augmented with the filter ``u' = -alpha V u + w``,
        ``E[w(t) w(t + tau)] = 2 alpha V sigma^2 delta(tau)``, and the Lyapunov equation gives
        the stationary covariance.

        Parameters
        ----------
        output : str
            Output name (no direct road-velocity feedthrough).
        alpha : float
            Breakaway spatial frequency [rad/m], > 0.
        variance : float
            Road variance sigma^2 [m^2], > 0.
        speed : float
            Vehicle speed [m/s], > 0.

        Returns
        -------
        float
            Variance of the output [unit^2].
        """
        from .random import state_space_white_noise_covariance

        self._single_input_check()
        v = check_positive("speed", speed)
        al = check_positive("alpha", alpha) * v
        q = 2.0 * al * check_positive("variance", variance)
        a, b, _ = self._velocity_state()
        c, dv, ru = self._velocity_outputs([output])
        if dv[0, 0] != 0.0:
            raise ParameterError("output", output, "has a direct feedthrough of the road "
                                 "velocity, which is white noise in this model: infinite variance")
        _check_damped(a, self.name)
        nx = a.shape[0]
        aa = np.block([[np.array([[-al]]), np.zeros((1, nx))], [b * -al, a]])
        bb = np.vstack([[1.0], b])
        cc = np.hstack([ru, c])
        p = state_space_white_noise_covariance(aa, bb, q)
        return float((cc @ p @ cc.T).item())

    # -- time simulation -------------------------------------------------------------------
    def simulate(self, road, speed: float, *, t_end: float | None = None,
                 distance: float | None = None, dt: float = 1e-3, x_start: float | None = None,
                 outputs=None, y_offset: float = 0.0):
        """Drive over a road profile at constant speed (slides CH 7 Part 2, "Random Road
        Profile Input in Time Domain"; exact discretisation, one compiled loop).

        Each input i samples the road at ``X = x_front - input_x[i]``, ``Y = y_offset +
        input_y[i]``. The road between samples is linear (its velocity constant over each
        step), which the exact discretisation ``expm`` of the velocity-input state space
        integrates without further error. The model starts at rest on the road (quasi-static
        position).

        Parameters
        ----------
        road : vehdyn.road.RoadProfile
            Any profile with ``height(x, y)`` [m] and ``describe()``.
        speed : float
            Speed [m/s], > 0.
        t_end, distance : float
            Duration [s] or distance [m] (one of them); at most 5e7 steps.
        dt : float
            Time step [s], 0 < dt <= t_end.
        x_start : float, optional
            Front-axle X at t = 0 [m] (default: the profile's start plus the largest input
            offset, so that every wheel is on the road).
        outputs : sequence of str, optional
            Output names (default: every output).
        y_offset : float
            Lateral offset of the vehicle centre line [m] (ISO y left).

        Returns
        -------
        vehdyn.sim.result.SimResult
            Columns: the outputs, the road height under each input (``road`` or
            ``road_<input>``) [m] and the front-axle position ``x`` [m]; units in the metadata.

        Raises
        ------
        vehdyn.SimulationError
            ``"nan"`` with the time, when the state becomes non-finite.
        """
        from ..sim.result import SimResult

        v = check_positive("speed", speed)
        h = check_positive("dt", dt)
        if not (callable(getattr(road, "height", None)) and callable(getattr(road, "describe",
                                                                              None))):
            raise ParameterError("road", type(road).__name__, "must be a road profile with "
                                 "height(x, y) and describe() (see vehdyn.road)")
        if t_end is None:
            if distance is None:
                raise ParameterError("t_end", None, "give t_end [s] or distance [m]")
            t_end = check_positive("distance", distance) / v
        t_end = check_positive("t_end", t_end)
        if h > t_end:
            raise ParameterError("dt", dt, f"must be <= t_end ({t_end:g} s)")
        if t_end / h > MAX_STEPS:
            raise ParameterError("t_end", t_end, f"gives {t_end / h:.3g} steps of dt = {h:g} s;"
                                 f" at most {MAX_STEPS:.0e} (raise dt or split the run)")
        nt = int(math.floor(t_end / h + 1e-9)) + 1
        t = h * np.arange(nt)
        x0 = (_road_start(road) + float(self.input_x.max()) if x_start is None
              else check_finite("x_start", x_start))
        check_finite("y_offset", y_offset)
        xf = x0 + v * t
        p = len(self.inputs)
        u = np.empty((nt, p))
        for i in range(p):
            u[:, i] = road.height(xf - self.input_x[i], y_offset + self.input_y[i])
        vel = np.zeros((nt, p))
        vel[:-1] = np.diff(u, axis=0) / h
        vel[-1] = vel[-2] if nt > 1 else 0.0
        names = list(self.output_names if outputs is None else _names(outputs))
        a, b, _ = self._velocity_state()
        c, dv, ru = self._velocity_outputs(names)
        nx = a.shape[0]
        big = np.zeros((nx + p, nx + p))
        big[:nx, :nx] = a * h
        big[:nx, nx:] = b * h
        eb = sla.expm(big)
        ad = np.ascontiguousarray(eb[:nx, :nx])
        bd = np.ascontiguousarray(eb[:nx, nx:])
        y = lti_run(ad, bd, np.ascontiguousarray(c), np.ascontiguousarray(dv),
                    np.ascontiguousarray(ru), np.ascontiguousarray(vel), np.ascontiguousarray(u),
                    np.zeros(nx))
        if y.shape[0] < nt or not np.all(np.isfinite(y)):
            from ..errors import SimulationError

            k = min(y.shape[0], nt) - 1
            raise SimulationError("nan", float(t[k]), f"{self.name}: non-finite state (check the "
                                  "road heights and parameters)")
        data = {nm: y[:, i] for i, nm in enumerate(names)}
        units = {nm: self.output_unit(nm) for nm in names}
        for i, nm in enumerate(self.inputs):
            data[_road_label(nm)] = u[:, i]
            units[_road_label(nm)] = "m"
        data["x"] = xf
        units["x"] = "m"
        meta = {"model": self.name, "speed": v, "dt": h, "road": road.describe(),
                "parameters": self.describe()}
        return SimResult(t, data, units, meta)

    def describe(self) -> dict:
        """Model parameters as a dict (subclasses fill ``self.params``)."""
        return {"model": self.name, **getattr(self, "params", {})}


def _ss_to_tf(a, b, c):
    """SISO transfer function ``(num, den)`` (descending powers) of ``(A, B, C, 0)``."""
    from scipy.signal import ss2tf

    num, den = ss2tf(a, b, c, np.zeros((1, 1)))
    num = np.atleast_1d(np.squeeze(num))
    scale = max(np.abs(num).max(), 1e-300)
    nz = np.nonzero(np.abs(num) > 1e-10 * scale)[0]
    num = num[nz[0]:] if nz.size else np.zeros(1)
    return num, den


def _road_label(name: str) -> str:
    """Column / state name of a road input: ``road`` for the single input "road", else
    ``road_<input>``."""
    return "road" if name == "road" else f"road_{name}"


def _road_start(road) -> float:
    """First x of a gridded (random) profile, or of the latest-starting one in a composite."""
    from ..road.base import CompositeRoad
    from ..road.profiles import GriddedProfile

    if isinstance(road, GriddedProfile):
        return road.x0
    if isinstance(road, CompositeRoad):
        starts = [p.x0 for p in road.parts if isinstance(p, GriddedProfile)]
        return max(starts) if starts else 0.0
    return 0.0
