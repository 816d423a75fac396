"""The compiled 14-dof right-hand side against its readable reference, and the body equations
against Lagrange's equations derived once here with sympy.

- Every derivative of the compiled kernel equals :class:`vehdyn.full_vehicle.reference.
  ReferenceModel` at random states and inputs, on every shipped vehicle and on variants that
  exercise each branch (beam axles with inboard springs, camber gains and static camber, a
  sprung CG ahead of the total CG, a roll-yaw product of inertia, wind, a road profile, a
  friction patch, every tire model), within 1e-10 of each derivative's scale.
- The body mass matrix (``reference.body_mass_matrix``) is symmetric and positive definite on
  every preset and equals the mass matrix of Lagrange's equations in earth-fixed coordinates.
- The velocity terms ``c(nu, phi)`` equal the same Lagrangian derivation at random states.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp

import vehdyn as vd
from vehdyn.full_vehicle import Wind, initial_state
from vehdyn.full_vehicle import layout as L
from vehdyn.full_vehicle._tire_shim import pack_vehicle_tires
from vehdyn.full_vehicle.body import body_mass_matrix_entries, body_velocity_terms, mass_matrix
from vehdyn.full_vehicle.kernel import derivative
from vehdyn.full_vehicle.reference import Inputs, ReferenceModel, State, body_mass_matrix
from vehdyn.road.friction import FrictionMap, FrictionPatch
from vehdyn.tires.magic_formula import example_tir_path

PRESETS = vd.list_presets()


def _variants():
    """Vehicles that exercise every branch of the right-hand side."""
    out = [(n, vd.load_vehicle(n)) for n in PRESETS]
    car = vd.load_vehicle("thesis-sedan")
    beam = car.replace(
        roll_pitch_product=35.0,
        front=car.front.replace(suspension="beam", spring_track=1.1, static_camber=0.01),
        rear=car.rear.replace(camber_gain=-0.6, static_camber=-0.015, spring_track=1.3,
                              unsprung_mass=180.0),
        aero=car.aero.replace(pressure_centre_height=0.8, lift_coefficient=0.3),
    )
    out.append(("beam-front-inboard", beam))
    for model in ("linear", "mf87", "brush", "tir"):
        kw = {"model": model}
        if model == "tir":
            kw["tir_file"] = str(example_tir_path())
        out.append((f"{model}-tires", beam.with_tires(beam.front.tire.replace(**kw),
                                                      beam.rear.tire.replace(**kw))))
    return out


def _random_state(rng, P):
    s = initial_state(P, rng.uniform(2.0, 35.0))
    s[L.S_X], s[L.S_Y], s[L.S_PSI] = rng.uniform(0, 80), rng.uniform(-5, 5), rng.uniform(-3, 3)
    s[L.S_Z:L.S_THETA + 1] = rng.normal(0, [0.02, 0.05, 0.02])
    s[L.S_V] = rng.normal(0, 1.0)
    s[L.S_W:L.S_R + 1] = rng.normal(0, [0.2, 0.3, 0.2, 0.3])
    s[L.S_ZU:L.S_ZU + 4] = rng.normal(0, 0.01, 4)
    s[L.S_ZUD:L.S_ZUD + 4] = rng.normal(0, 0.2, 4)
    s[L.S_OMEGA:L.S_OMEGA + 4] *= 1 + rng.normal(0, 0.03, 4)
    s[L.S_KAPPA:L.S_KAPPA + 4] = rng.normal(0, 0.05, 4)
    s[L.S_TANA:L.S_TANA + 4] = rng.normal(0, 0.05, 4)
    s[L.S_PI] = rng.normal()
    return s


@pytest.mark.parametrize("name,car", _variants(), ids=[n for n, _ in _variants()])
def test_compiled_rhs_equals_the_reference_model(name, car):
    rng = np.random.default_rng(abs(hash(name)) % 2**32)
    x = np.arange(0.0, 200.0, 0.05)
    rows = np.vstack([0.02 * np.sin(0.3 * x), 0.015 * np.cos(0.21 * x)])
    fmap = FrictionMap(0.9, (FrictionPatch(0.4, 30.0, 60.0, -10.0, 0.0, 2.0),))
    kw = dict(wind=Wind(speed=4.0, gust_speed=12.0, x_start=20.0, x_end=70.0, x_ramp=5.0),
              speed_driver=True, grade=0.03, bank=-0.02)
    ref = ReferenceModel(car, friction=fmap, road=(rows, 0.0, 0.05), **kw)
    tc, tp = pack_vehicle_tires(car)
    dk, dr = [], []
    for _ in range(25):
        s = _random_state(rng, ref.P)
        inp = Inputs(rng.normal(0, 0.05), rng.uniform(0, 800), rng.uniform(0, 800),
                     rng.uniform(5, 30), rng.normal(0, 1))
        t = rng.uniform(0, 5)
        ds_k, _ = derivative(ref.P, tc, tp, rows, fmap.pack(), s, inp.delta, inp.drive_torque,
                             inp.brake_torque, inp.v_target, inp.a_target, t)
        ds_r, _ = ref.derivatives(t, State.from_vector(s), inp)
        dk.append(ds_k)
        dr.append(ds_r.to_vector())
    dk, dr = np.array(dk), np.array(dr)
    scale = np.max(np.abs(dr), axis=0) + 1e-12
    worst = np.max(np.abs(dk - dr) / scale)
    assert worst < 1e-10, (name, int(np.argmax(np.max(np.abs(dk - dr) / scale, axis=0))), worst)
    # every derivative took part (no state is trivially zero in both)
    assert np.count_nonzero(np.max(np.abs(dr), axis=0) > 0) >= L.N_STATE - 1


@pytest.mark.parametrize("name", PRESETS)
def test_body_mass_matrix_symmetric_positive_definite(name):
    M = body_mass_matrix(vd.load_vehicle(name))
    assert M.shape == (6, 6)
    np.testing.assert_array_equal(M, M.T)
    assert np.all(np.linalg.eigvalsh(M) > 0.0)
    for phi in (-0.2, 0.1, 0.3):  # and at any roll angle
        P = vd.full_vehicle.pack_parameters(vd.load_vehicle(name))
        Mp = mass_matrix(float(P["mass"]), float(P["sprung_mass"]), float(P["roll_arm"]),
                         float(P["sprung_cg_x"]), float(P["roll_inertia_axis"]),
                         float(P["pitch_inertia"]), float(P["yaw_inertia"]),
                         float(P["product_xz"]), phi)
        np.testing.assert_allclose(Mp, Mp.T, rtol=0, atol=0)
        assert np.all(np.linalg.eigvalsh(Mp) > 0.0)


# ---------------------------------------------------------------- Lagrange with sympy -------
def _lagrange_body():
    """Lagrange's equations of the body in earth-fixed coordinates ``(X, Y, psi, z, phi,
    theta)``, derived here independently of the model's Boltzmann-Hamel form.

    Bodies: the sprung mass (CG at ``x_r`` ahead of the chassis origin and ``h`` above the roll
    axis, rolling by ``phi`` about the roll axis and pitching by ``theta`` about its CG; its
    rotational energy ``(I_x phi'^2 + I_y theta'^2 + I_zs psi'^2 - 2 I_xz phi' psi')/2``) and
    point masses fixed in the chassis (the unsprung masses: total ``m - m_s``, first moment
    ``-m_s x_r`` so that the origin is the total CG at rest, yaw inertia ``I_u``). Returns the
    mass matrix and the velocity terms as functions of the body-frame velocities."""
    t = sp.symbols("t")
    X, Y, psi, z, phi, th = (sp.Function(n)(t) for n in ("X", "Y", "psi", "z", "phi", "th"))
    m, ms, h, xr, ixx, iyy, izs, ixz, iu = sp.symbols("m m_s h x_r I_xx I_yy I_zs I_xz I_u")
    c, s_ = sp.cos(psi), sp.sin(psi)
    # sprung CG in earth axes: chassis origin + R(psi) (x_r, -h sin(phi)); height z + h cos(phi)
    xc = X + c * xr - s_ * (-h * sp.sin(phi))
    yc = Y + s_ * xr + c * (-h * sp.sin(phi))
    zc = z + h * sp.cos(phi)
    d = sp.diff
    Ts = ms * (d(xc, t) ** 2 + d(yc, t) ** 2 + d(zc, t) ** 2) / 2 + (
        ixx * d(phi, t) ** 2 + iyy * d(th, t) ** 2 + izs * d(psi, t) ** 2
        - 2 * ixz * d(phi, t) * d(psi, t)) / 2
    # unsprung point masses: total mass m - m_s at the chassis, first moment -m_s x_r along x
    vx0, vy0 = d(X, t), d(Y, t)
    r = d(psi, t)
    Tu = (m - ms) * (vx0 ** 2 + vy0 ** 2) / 2 + iu * r ** 2 / 2 + (-ms * xr) * r * (
        -s_ * vx0 + c * vy0)
    T = Ts + Tu
    q = [X, Y, psi, z, phi, th]
    eqs = [d(d(T, d(qi, t)), t) - d(T, qi) for qi in q]
    return eqs, q, (m, ms, h, xr, ixx, iyy, izs, ixz, iu), t


def test_mass_matrix_and_velocity_terms_equal_lagrange_equations():
    eqs, q, syms, t = _lagrange_body()
    m, ms, h, xr, ixx, iyy, izs, ixz, iu = syms
    d = sp.diff
    qd = [d(qi, t) for qi in q]
    qdd = [d(qi, t, 2) for qi in q]
    # generalised forces in earth axes -> body axes at psi: Q_u = c Q_X + s Q_Y, ...
    rng = np.random.default_rng(7)
    car = vd.load_vehicle("armored-minibus")  # x_r != 0
    P = vd.full_vehicle.pack_parameters(car.replace(roll_pitch_product=60.0))
    vals = {m: float(P["mass"]), ms: float(P["sprung_mass"]), h: float(P["roll_arm"]),
            xr: float(P["sprung_cg_x"]), ixx: float(P["roll_inertia_axis"]) - float(
                P["sprung_mass"]) * float(P["roll_arm"]) ** 2,
            iyy: float(P["pitch_inertia"]), ixz: float(P["product_xz"])}
    # split the total yaw inertia: I_z = I_zs + m_s x_r^2 + I_u (value of I_zs immaterial)
    vals[izs] = 0.4 * float(P["yaw_inertia"])
    vals[iu] = float(P["yaw_inertia"]) - vals[izs] - vals[ms] * vals[xr] ** 2
    # the equations are linear in the accelerations: E = A(q, qd) qdd + b(q, qd)
    A = sp.Matrix([[sp.diff(e, a) for a in qdd] for e in eqs])
    b = sp.Matrix([e for e in eqs]).subs({a: 0 for a in qdd})
    names = sp.symbols("X Y psi z phi th")
    rates = sp.symbols("Xd Yd psid zd phid thd")
    sub = {}
    for qi, n, qdi, rd in zip(q, names, qd, rates, strict=True):
        sub[qdi] = rd
        sub[qi] = n
    A = A.subs(sub).subs(vals)
    b = b.subs(sub).subs(vals)
    fA = sp.lambdify([names, rates], A, "numpy")
    fb = sp.lambdify([names, rates], b, "numpy")
    for k in range(8):
        psi = rng.uniform(-3, 3)
        phi = 0.0 if k == 0 else rng.uniform(-0.3, 0.3)
        u, v, w, p, qq, r = rng.normal(0, [10, 1, 0.3, 0.5, 0.3, 0.4])
        u += 20.0
        c, s_ = math.cos(psi), math.sin(psi)
        pos = (1.0, 2.0, psi, 0.01, phi, 0.02)
        rt = (u * c - v * s_, u * s_ + v * c, r, w, p, qq)
        Aq = np.array(fA(pos, rt), dtype=float)
        bq = np.array(fb(pos, rt), dtype=float).ravel()
        # earth -> body: nu = (u, v, w, p, q, r), qd = G nu, qdd = G nu' + Gd nu;
        # equations in body axes: G^T (A qdd + b) = Q_body (virtual work)
        G = np.zeros((6, 6))
        G[0, 0], G[0, 1], G[1, 0], G[1, 1] = c, -s_, s_, c
        G[2, 5] = G[3, 2] = G[4, 3] = G[5, 4] = 1.0
        Gd = np.zeros((6, 6))
        Gd[0, 0], Gd[0, 1], Gd[1, 0], Gd[1, 1] = -s_ * r, -c * r, c * r, -s_ * r
        nu = np.array([u, v, w, p, qq, r])
        M_lag = G.T @ Aq @ G
        c_lag = G.T @ (Aq @ (Gd @ nu) + bq)
        e = body_mass_matrix_entries(vals[m], vals[ms], vals[h], vals[xr], float(
            P["roll_inertia_axis"]), vals[iyy], float(P["yaw_inertia"]), vals[ixz],
            math.sin(phi), math.cos(phi))
        M_model = mass_matrix(vals[m], vals[ms], vals[h], vals[xr], float(P["roll_inertia_axis"]),
                              vals[iyy], float(P["yaw_inertia"]), vals[ixz], phi)
        assert M_model[0, 5] == pytest.approx(e[1])
        np.testing.assert_allclose(M_model, M_lag, rtol=1e-12, atol=1e-9 * np.max(np.abs(M_lag)))
        c_model = np.array(body_velocity_terms(vals[m], vals[ms], vals[h], vals[xr], u, v, p, r,
                                               math.sin(phi), math.cos(phi)))
        np.testing.assert_allclose(c_model, c_lag, rtol=1e-10,
                                   atol=1e-10 * np.max(np.abs(c_lag)))
        if k == 0:  # the entry point at rest is this matrix
            np.testing.assert_allclose(body_mass_matrix(car.replace(roll_pitch_product=60.0)),
                                       M_lag, rtol=1e-12, atol=1e-9)
