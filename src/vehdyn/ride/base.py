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

import numpy as np
import scipy.linalg as sla

from ..errors import ParameterError
from ._lti import (
    OutputSpec,
    lti_run,
    undamped_frequencies,
)
from .response import FrequencyResponse
from .timedomain import TimeResponse

__all__ = ["LinearRideModel", "OutputSpec", "lti_run"]


class LinearRideModel(FrequencyResponse, TimeResponse):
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
        if not all(np.all(np.isfinite(x)) for x in (self.M, self.K, self.C, self.Fk, self.Fc)):
            raise ParameterError(f"{type(self).__name__} parameters", "overflow",
                                 "must give finite mass, stiffness and damping matrices "
                                 "(a value near 1e308 overflows)")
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

    def describe(self) -> dict:
        """Model parameters as a dict (subclasses fill ``self.params``)."""
        return {"model": self.name, **getattr(self, "params", {})}
