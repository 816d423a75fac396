"""Frequency-domain and random responses of the linear ride models (a mixin of
:class:`vehdyn.ride.base.LinearRideModel`): FRFs, state spaces, response PSDs, rms values and the
closed-form variances to white and shaped road inputs."""

from __future__ import annotations

import math

import numpy as np

from ..errors import ParameterError, check_finite, check_positive
from ._lti import (
    _check_damped,
    _frequency_grid,
    _names,
    _road_label,
    _road_psd_values,
    _ss_to_tf,
)


class FrequencyResponse:
    """Frequency-domain methods of :class:`~vehdyn.ride.base.LinearRideModel`."""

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

