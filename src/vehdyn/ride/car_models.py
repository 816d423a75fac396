"""Whole-car ride models: bounce-pitch, half car, bounce-roll and the 7-dof full car.

ME 513 CH 7 Ride Comfort Part 1 ("Bounce and Pitch", "Body Bounce and Roll") and the thesis's
7-dof full car (Table 2.1). The quarter-car family is in :mod:`vehdyn.ride.models`.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import ParameterError, check_finite
from . import formulas as fm
from .base import LinearRideModel
from .models import _CORNERS, _pos, _vehicle

__all__ = ["BouncePitch", "HalfCar", "BounceRoll", "FullCar7"]


class BouncePitch(LinearRideModel):
    """Body bounce and pitch (2 dof half car without unsprung masses), slides "Body Bounce &
    Pitch". Mass m and pitch inertia Ip on the front (ksf, cf, a ahead of the CG) and rear
    (ksr, cr, b behind) suspensions; road inputs ``front`` and ``rear``, the rear delayed by
    the wheelbase (``input_x = (0, L)``).

    Coordinates ``(bounce, pitch)`` with pitch positive nose down (ISO 8855): a body point x
    ahead of the CG moves ``z - x theta``.

    Parameters
    ----------
    mass, pitch_inertia : float
        Body mass [kg] and pitch inertia about the CG [kg m^2], > 0.
    a, b : float
        CG to front and rear axle [m], > 0.
    ksf, ksr : float
        Front and rear axle stiffnesses [N/m] (both sides; ride rates), > 0.
    cf, cr : float
        Front and rear axle damping [N s/m], >= 0.
    """

    name = "bounce pitch"

    def __init__(self, mass: float, pitch_inertia: float, a: float, b: float, ksf: float,
                 ksr: float, cf: float = 0.0, cr: float = 0.0) -> None:
        self.mass, self.pitch_inertia = _pos("mass", mass), _pos("pitch_inertia", pitch_inertia)
        self.a, self.b = _pos("a", a), _pos("b", b)
        self.ksf, self.ksr = _pos("ksf", ksf), _pos("ksr", ksr)
        self.cf, self.cr = _pos("cf", cf, True), _pos("cr", cr, True)
        self.params = {"mass": self.mass, "pitch_inertia": self.pitch_inertia, "a": self.a,
                       "b": self.b, "ksf": self.ksf, "ksr": self.ksr, "cf": self.cf,
                       "cr": self.cr}
        df, dr = [1.0, -self.a], [1.0, self.b]
        self._setup(["bounce", "pitch"], ["m", "rad"], ["front", "rear"],
                    np.diag([self.mass, self.pitch_inertia]),
                    springs=[(self.ksf, df, [1, 0]), (self.ksr, dr, [0, 1])],
                    dampers=[(self.cf, df, [1, 0]), (self.cr, dr, [0, 1])],
                    input_x=[0.0, self.wheelbase])
        self._output("sprung_acceleration", "m/s^2", a=[1.0, 0.0])
        self._output("front_acceleration", "m/s^2", a=df)
        self._output("rear_acceleration", "m/s^2", a=dr)
        self._output("suspension_travel_front", "m", q=df, u=[-1, 0])
        self._output("suspension_travel_rear", "m", q=dr, u=[0, -1])

    @property
    def wheelbase(self) -> float:
        """``L = a + b`` [m]."""
        return self.a + self.b

    @classmethod
    def from_vehicle(cls, car, *, ride_rate: bool = True) -> BouncePitch:
        """The sprung mass of a Vehicle on its axles: per-axle stiffness is twice the corner's
        ride rate ``ks kt/(ks + kt)`` (suspension and tire in series; ``ride_rate=False``: the
        wheel rate alone), dampers twice the corner damping; the sprung-mass CG and pitch
        inertia."""
        a_s, b_s, _ = _vehicle(car).sprung_cg()

        def rate(ax):
            kt = 0.5 * ax.tires_per_axle * ax.tire.vertical_stiffness
            ks = ax.wheel_rate
            return 2 * (ks * kt / (ks + kt) if ride_rate else ks)

        return cls(car.sprung_mass, car.pitch_inertia, a_s, b_s, rate(car.front),
                   rate(car.rear), 2 * car.front.wheel_damping, 2 * car.rear.wheel_damping)

    def stiffness_terms(self) -> tuple[float, float, float]:
        """The slides' ``(k1, k2, k3)`` = ``(ksf + ksr, a^2 ksf + b^2 ksr, a ksf - b ksr)``."""
        return fm.bounce_pitch_stiffness_terms(self.a, self.b, self.ksf, self.ksr)

    def mode_ratios(self) -> np.ndarray:
        """Modal amplitude ratios ``Z/theta`` [m/rad] of the two modes (ascending frequency),
        ISO pitch (nose down positive): ``k3 / (k1 - m w^2)``.

        The slides (pitch nose up) print 2.601 and 0.565 m/rad for their example, with the
        first (bouncy) mode's Y and theta of opposite signs; here that mode is +2.601 and the
        pitchy one -0.565. ``abs()`` of these equals the slides' values.

        Computed from the mode shapes (the first row of ``(K - w^2 M) v = 0`` is
        ``(k1 - m w^2) Z - k3 theta = 0``), so that equal frequencies (``k^2 = ab`` with
        ``a ksf = b ksr``: every motion is a mode) give the pure bounce (node at infinity) and
        the pure pitch (node at the CG) rather than two nodes at infinity.
        """
        v = self.mode_shapes()  # columns (Z, theta), largest entry 1
        z, th = v[0], v[1]
        scale = np.maximum(np.abs(z), np.abs(th) * self.wheelbase)
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.where(np.abs(th) * self.wheelbase > 1e-12 * scale, z / th, np.inf)

    def oscillation_centres(self) -> np.ndarray:
        """Nodes of the two modes as distances ahead of the CG [m] (negative: behind).

        A body point x ahead of the CG moves ``Z - x theta``, so the node is at ``x = Z/theta``
        (the mode ratio). Uncoupled modes (``a ksf = b ksr``) give a node at the CG (pitch)
        and one at infinity (bounce).
        """
        return self.mode_ratios()

    def mode_characters(self) -> tuple[str, str]:
        """'pitchy' for a mode whose node lies within the wheelbase, 'bouncy' outside it
        (slides, "Body Bounce & Pitch - Oscillation Centers")."""
        out = []
        for x in self.oscillation_centres():
            out.append("pitchy" if -self.b <= x <= self.a else "bouncy")
        return tuple(out)

    def pure_frequencies(self) -> np.ndarray:
        """Uncoupled bounce and pitch frequencies ``sqrt((ksf+ksr)/m)`` and
        ``sqrt((a^2 ksf + b^2 ksr)/Ip)`` [Hz]."""
        return np.array([fm.hz(fm.pure_bounce_frequency(self.mass, self.ksf, self.ksr)),
                         fm.hz(fm.pure_pitch_frequency(self.pitch_inertia, self.a, self.b,
                                                       self.ksf, self.ksr))])

    def front_rear_frequencies(self) -> np.ndarray:
        """Front and rear suspension frequencies with the mass split ``mf = m b/L``, ``mr = m
        a/L`` (slides, "Uncoupled Front & Rear Suspension Frequencies") [Hz]."""
        mf = self.mass * self.b / self.wheelbase
        mr = self.mass * self.a / self.wheelbase
        return np.array([fm.hz(math.sqrt(self.ksf / mf)), fm.hz(math.sqrt(self.ksr / mr))])

    def dynamic_index(self) -> float:
        """``k^2/(ab)`` (typically 0.9; < 1: pitch frequency above bounce)."""
        return fm.dynamic_index(self.mass, self.pitch_inertia, self.a, self.b)

    def coupling(self) -> float:
        """``a ksf - b ksr`` [N] (the slides' k3): zero means uncoupled bounce and pitch."""
        return self.a * self.ksf - self.b * self.ksr

    def verdict(self) -> dict:
        """Summary: frequencies, dynamic index, which is higher, mode characters (a node at
        infinity, pure bounce, is None)."""
        fn = self.natural_frequencies()
        pure = self.pure_frequencies()
        return {"natural_frequencies_hz": fn.tolist(), "pure_bounce_hz": float(pure[0]),
                "pure_pitch_hz": float(pure[1]), "dynamic_index": self.dynamic_index(),
                "pitch_above_bounce": bool(pure[1] > pure[0]),
                "oscillation_centres_m": [float(x) if np.isfinite(x) else None
                                          for x in self.oscillation_centres()],
                "mode_characters": list(self.mode_characters())}


class HalfCar(LinearRideModel):
    """Bounce and pitch with unsprung masses (4 dof), slides "Body Bounce & Pitch with Unsprung
    Masses": coordinates ``(bounce, pitch, unsprung_front, unsprung_rear)``, road inputs
    ``front`` and ``rear`` (the rear delayed by the wheelbase). Stiffnesses and dampers are per
    axle (both sides together). ISO pitch (nose down positive).

    Parameters
    ----------
    sprung_mass, pitch_inertia : float
        [kg], [kg m^2] about the sprung-mass CG.
    a, b : float
        CG to front / rear axle [m].
    ksf, ksr, cf, cr : float
        Axle suspension stiffnesses [N/m] and damping [N s/m].
    muf, mur : float
        Axle unsprung masses [kg].
    ktf, ktr, ctf, ctr : float
        Axle tire stiffnesses [N/m] and damping [N s/m].
    """

    name = "half car"

    def __init__(self, sprung_mass, pitch_inertia, a, b, ksf, ksr, cf, cr, muf, mur, ktf, ktr,
                 ctf=0.0, ctr=0.0) -> None:
        self.sprung_mass = _pos("sprung_mass", sprung_mass)
        self.pitch_inertia = _pos("pitch_inertia", pitch_inertia)
        self.a, self.b = _pos("a", a), _pos("b", b)
        self.ksf, self.ksr, self.cf, self.cr = (_pos("ksf", ksf), _pos("ksr", ksr),
                                                _pos("cf", cf, True), _pos("cr", cr, True))
        self.muf, self.mur = _pos("muf", muf), _pos("mur", mur)
        self.ktf, self.ktr = _pos("ktf", ktf), _pos("ktr", ktr)
        self.ctf, self.ctr = _pos("ctf", ctf, True), _pos("ctr", ctr, True)
        self.params = {k: getattr(self, k) for k in
                       ("sprung_mass", "pitch_inertia", "a", "b", "ksf", "ksr", "cf", "cr",
                        "muf", "mur", "ktf", "ktr", "ctf", "ctr")}
        sf, sr = [1, -self.a, -1, 0], [1, self.b, 0, -1]
        tf, tr = [0, 0, 1, 0], [0, 0, 0, 1]
        self._setup(["bounce", "pitch", "unsprung_front", "unsprung_rear"],
                    ["m", "rad", "m", "m"], ["front", "rear"],
                    np.diag([self.sprung_mass, self.pitch_inertia, self.muf, self.mur]),
                    springs=[(self.ksf, sf, None), (self.ksr, sr, None),
                             (self.ktf, tf, [1, 0]), (self.ktr, tr, [0, 1])],
                    dampers=[(self.cf, sf, None), (self.cr, sr, None),
                             (self.ctf, tf, [1, 0]), (self.ctr, tr, [0, 1])],
                    input_x=[0.0, self.a + self.b])
        self._output("sprung_acceleration", "m/s^2", a=[1, 0, 0, 0])
        self._output("suspension_travel_front", "m", q=sf)
        self._output("suspension_travel_rear", "m", q=sr)
        self._output("tire_deflection_front", "m", q=tf, u=[-1, 0])
        self._output("tire_deflection_rear", "m", q=tr, u=[0, -1])
        self._output("dynamic_tire_force_front", "N", q=-self.ktf * np.array(tf),
                     v=-self.ctf * np.array(tf), u=[self.ktf, 0], du=[self.ctf, 0])
        self._output("dynamic_tire_force_rear", "N", q=-self.ktr * np.array(tr),
                     v=-self.ctr * np.array(tr), u=[0, self.ktr], du=[0, self.ctr])

    @classmethod
    def from_vehicle(cls, car, *, tire_damping: bool = True) -> HalfCar:
        """The half car of a Vehicle: axle rates are twice the corner rates."""
        a_s, b_s, _ = _vehicle(car).sprung_cg()
        f, r = car.front, car.rear
        return cls(car.sprung_mass, car.pitch_inertia, a_s, b_s, 2 * f.wheel_rate,
                   2 * r.wheel_rate, 2 * f.wheel_damping, 2 * r.wheel_damping, f.unsprung_mass,
                   r.unsprung_mass, f.tires_per_axle * f.tire.vertical_stiffness,
                   r.tires_per_axle * r.tire.vertical_stiffness,
                   f.tires_per_axle * f.tire.vertical_damping if tire_damping else 0.0,
                   r.tires_per_axle * r.tire.vertical_damping if tire_damping else 0.0)


class BounceRoll(LinearRideModel):
    """Body bounce and roll (2 dof), slides "Body Bounce and Roll": the half-car model with the
    track t in place of the wheelbase. Mass m, roll inertia Ir, left and right suspensions
    (kl, cl at y = +t/2; kr, cr at y = -t/2) and an optional anti-roll stiffness k_arb
    [N m/rad] between the body and the road. Roll positive with the left side up (ISO).
    Inputs ``left`` and ``right``. With kl = kr (and cl = cr) bounce and roll are uncoupled.
    """

    name = "bounce roll"

    def __init__(self, mass, roll_inertia, track, kl, kr, cl=0.0, cr=0.0, k_arb=0.0) -> None:
        self.mass, self.roll_inertia = _pos("mass", mass), _pos("roll_inertia", roll_inertia)
        self.track = _pos("track", track)
        self.kl, self.kr = _pos("kl", kl), _pos("kr", kr)
        self.cl, self.cr = _pos("cl", cl, True), _pos("cr", cr, True)
        self.k_arb = _pos("k_arb", k_arb, True)
        self.params = {k: getattr(self, k) for k in
                       ("mass", "roll_inertia", "track", "kl", "kr", "cl", "cr", "k_arb")}
        h = 0.5 * self.track
        dl, dr = [1.0, h], [1.0, -h]
        self._setup(["bounce", "roll"], ["m", "rad"], ["left", "right"],
                    np.diag([self.mass, self.roll_inertia]),
                    springs=[(self.kl, dl, [1, 0]), (self.kr, dr, [0, 1]),
                             (self.k_arb, [0.0, 1.0], [1 / self.track, -1 / self.track])],
                    dampers=[(self.cl, dl, [1, 0]), (self.cr, dr, [0, 1])],
                    input_y=[h, -h], input_track=[0, 1])
        self._output("sprung_acceleration", "m/s^2", a=[1.0, 0.0])
        self._output("suspension_travel_left", "m", q=dl, u=[-1, 0])
        self._output("suspension_travel_right", "m", q=dr, u=[0, -1])

    def pure_frequencies(self) -> np.ndarray:
        """Uncoupled bounce ``sqrt((kl+kr)/m)`` and roll ``sqrt(((kl+kr) t^2/4 + k_arb)/Ir)``
        frequencies [Hz]."""
        kroll = (self.kl + self.kr) * self.track**2 / 4 + self.k_arb
        return np.array([fm.hz(math.sqrt((self.kl + self.kr) / self.mass)),
                         fm.hz(math.sqrt(kroll / self.roll_inertia))])


class FullCar7(LinearRideModel):
    """Full-car ride model (7 dof): body bounce, pitch and roll and four unsprung masses.

    The body (sprung mass ms, roll inertia Ixx, pitch inertia Iyy about its CG) sits on two
    axles at x = +a (front) / -b (rear), each with a spring and a damper per side at
    y = +/- s/2 (s the spring track of the axle) and an anti-roll bar (roll stiffness
    [N m/rad] on the body's roll relative to the axle's, ``phi - (z_l - z_r)/t``). Each
    unsprung mass stands on its tire (kt, ct) at y = +/- track/2. How a spring acts depends on
    the axle's suspension (as in :class:`vehdyn.params.Axle`): ``"independent"``: through the
    motion ratio ``s/t`` on the travel of its wheel (wheel rate ``ks (s/t)^2``);
    ``"beam"``: between the body at ``y = +/- s/2`` and a rigid axle whose two ends are the
    unsprung masses (the axle's deflection at the spring interpolated between its wheels).
    With the springs at the wheels (s = t) both are the classical corner model. Inputs
    ``fl, fr, rl, rr``: left tracks (fl, rl) and right tracks (fr, rr), the rear delayed by the
    wheelbase. Coordinates ``(bounce, pitch, roll, unsprung_fl, unsprung_fr, unsprung_rl,
    unsprung_rr)``: ISO 8855 (pitch nose down, roll left side up positive). Thesis (Table 2.1,
    "Fixed Parameters of Full Car Model") and Mitra et al. (2008).

    Parameters
    ----------
    sprung_mass, roll_inertia, pitch_inertia : float
        [kg], [kg m^2], [kg m^2] (about the sprung-mass CG), > 0.
    a, b : float
        CG to front / rear axle [m], > 0.
    track_front, track_rear : float
        Wheel (tire) tracks [m], > 0.
    ksf, ksr, csf, csr : float
        Spring rates [N/m] > 0 and damper rates [N s/m] >= 0 of each side, where they act
        (at the spring track; wheel rates when the spring track is the track).
    muf, mur : float
        Per-corner unsprung masses [kg].
    ktf, ktr, ctf, ctr : float
        Per-corner tire stiffness [N/m] and damping [N s/m].
    arb_front, arb_rear : float
        Anti-roll bar roll stiffnesses [N m/rad], >= 0.
    spring_track_front, spring_track_rear : float, optional
        Lateral spacing of the springs [m] (default: the wheel tracks).
    suspension_front, suspension_rear : str
        ``"independent"`` (default) or ``"beam"``.

    Notes
    -----
    ``suspension_travel_<corner>`` is the wheel's travel relative to the body at the wheel
    (body height over the wheel minus the wheel's), whatever the suspension.
    """

    name = "full car 7 dof"

    def __init__(self, sprung_mass, roll_inertia, pitch_inertia, a, b, track_front, track_rear,
                 ksf, ksr, csf, csr, muf, mur, ktf, ktr, ctf=0.0, ctr=0.0, arb_front=0.0,
                 arb_rear=0.0, spring_track_front=None, spring_track_rear=None,
                 suspension_front="independent", suspension_rear="independent") -> None:
        g = {}
        for k, v in (("sprung_mass", sprung_mass), ("roll_inertia", roll_inertia),
                     ("pitch_inertia", pitch_inertia), ("a", a), ("b", b),
                     ("track_front", track_front), ("track_rear", track_rear), ("ksf", ksf),
                     ("ksr", ksr), ("muf", muf), ("mur", mur), ("ktf", ktf), ("ktr", ktr)):
            g[k] = _pos(k, v)
        for k, v in (("csf", csf), ("csr", csr), ("ctf", ctf), ("ctr", ctr),
                     ("arb_front", arb_front), ("arb_rear", arb_rear)):
            g[k] = _pos(k, v, True)
        g["spring_track_front"] = (g["track_front"] if spring_track_front is None
                                   else _pos("spring_track_front", spring_track_front))
        g["spring_track_rear"] = (g["track_rear"] if spring_track_rear is None
                                  else _pos("spring_track_rear", spring_track_rear))
        for k, v, t in (("spring_track_front", g["spring_track_front"], g["track_front"]),
                        ("spring_track_rear", g["spring_track_rear"], g["track_rear"])):
            if v > t + 1e-12:
                raise ParameterError(k, v, f"must be <= the wheel track ({t:g} m)")
        for k, v in (("suspension_front", suspension_front),
                     ("suspension_rear", suspension_rear)):
            if v not in ("independent", "beam"):
                raise ParameterError(k, v, "must be 'independent' or 'beam'")
            g[k] = v
        self.params = g
        for k, v in g.items():
            setattr(self, k, v)
        n = 7
        springs, dampers = [], []
        travel = {}
        geo = {"fl": (g["a"], 1.0, 3, "front"), "fr": (g["a"], -1.0, 4, "front"),
               "rl": (-g["b"], 1.0, 5, "rear"), "rr": (-g["b"], -1.0, 6, "rear")}
        for i, (c, (x, side, j, ax)) in enumerate(geo.items()):
            t = g[f"track_{ax}"]
            s_ = g[f"spring_track_{ax}"]
            j_other = j + 1 if side > 0 else j - 1
            # wheel travel (jounce is its negative): body over the wheel minus the wheel
            tr = np.zeros(n)
            tr[0], tr[1], tr[2], tr[j] = 1.0, -x, side * 0.5 * t, -1.0
            travel[c] = tr
            if g[f"suspension_{ax}"] == "beam":
                # spring between the body at y = side s/2 and the rigid axle there
                d = np.zeros(n)
                d[0], d[1], d[2] = 1.0, -x, side * 0.5 * s_
                d[j] -= 0.5 + 0.5 * s_ / t
                d[j_other] -= 0.5 - 0.5 * s_ / t
            else:
                d = (s_ / t) * tr  # spring deflection = motion ratio x wheel travel
            ks = g["ksf"] if ax == "front" else g["ksr"]
            cs = g["csf"] if ax == "front" else g["csr"]
            kt = g["ktf"] if ax == "front" else g["ktr"]
            ct = g["ctf"] if ax == "front" else g["ctr"]
            springs.append((ks, d, None))
            dampers.append((cs, d, None))
            tvec = np.zeros(n)
            tvec[j] = 1.0
            gin = np.zeros(4)
            gin[i] = 1.0
            springs.append((kt, tvec, gin))
            dampers.append((ct, tvec, gin))
        for ax, jl in (("front", 3), ("rear", 5)):
            rel = np.zeros(n)  # body roll relative to the axle's: phi - (z_l - z_r)/t
            rel[2] = 1.0
            rel[jl] -= 1.0 / g[f"track_{ax}"]
            rel[jl + 1] += 1.0 / g[f"track_{ax}"]
            springs.append((g[f"arb_{ax}"], rel, None))
        susp = travel
        mass = np.diag([g["sprung_mass"], g["pitch_inertia"], g["roll_inertia"], g["muf"],
                        g["muf"], g["mur"], g["mur"]])
        L = g["a"] + g["b"]
        self._setup(["bounce", "pitch", "roll"] + [f"unsprung_{c}" for c in _CORNERS],
                    ["m", "rad", "rad", "m", "m", "m", "m"], list(_CORNERS), mass, springs,
                    dampers, input_x=[0, 0, L, L],
                    input_y=[0.5 * g["track_front"], -0.5 * g["track_front"],
                             0.5 * g["track_rear"], -0.5 * g["track_rear"]],
                    input_track=[0, 1, 0, 1])
        self._output("sprung_acceleration", "m/s^2", a=np.eye(n)[0])
        for i, c in enumerate(_CORNERS):
            j = 3 + i
            kt = g["ktf"] if c[0] == "f" else g["ktr"]
            ct = g["ctf"] if c[0] == "f" else g["ctr"]
            e = np.eye(n)[j]
            ui = np.eye(4)[i]
            self._output(f"suspension_travel_{c}", "m", q=susp[c])
            self._output(f"tire_deflection_{c}", "m", q=e, u=-ui)
            self._output(f"dynamic_tire_force_{c}", "N", q=-kt * e, v=-ct * e, u=kt * ui,
                         du=ct * ui)

    def add_point_output(self, name: str, x: float, y: float) -> None:
        """Add ``<name>_acceleration`` and ``<name>`` outputs: the vertical motion of the body
        point x ahead of and y left of the CG (e.g. the driver's seat)."""
        if not isinstance(name, str) or not name:
            raise ParameterError("name", name, "must be a non-empty string")
        row = np.zeros(7)
        row[0], row[1], row[2] = 1.0, -check_finite("x", x), check_finite("y", y)
        self._output(name, "m", q=row)
        self._output(f"{name}_acceleration", "m/s^2", a=row)

    @classmethod
    def from_vehicle(cls, car, *, tire_damping: bool = True) -> FullCar7:
        """The 7-dof model of a :class:`vehdyn.params.Vehicle` (sprung-mass CG, roll and pitch
        inertias, spring and damper rates at their spring tracks, suspension kinds, anti-roll
        bars, per-tire vertical stiffness; dual tires add in parallel)."""
        a_s, b_s, _ = _vehicle(car).sprung_cg()
        f, r = car.front, car.rear
        sf, sr = 0.5 * f.tires_per_axle, 0.5 * r.tires_per_axle
        return cls(car.sprung_mass, car.roll_inertia, car.pitch_inertia, a_s, b_s, f.track,
                   r.track, f.spring_stiffness, r.spring_stiffness, f.damping, r.damping,
                   f.corner_unsprung_mass, r.corner_unsprung_mass,
                   sf * f.tire.vertical_stiffness, sr * r.tire.vertical_stiffness,
                   sf * f.tire.vertical_damping if tire_damping else 0.0,
                   sr * r.tire.vertical_damping if tire_damping else 0.0,
                   f.antiroll_stiffness, r.antiroll_stiffness, f.effective_spring_track,
                   r.effective_spring_track, f.suspension, r.suspension)

    def approximate_frequencies(self) -> dict:
        """Uncoupled estimates [Hz]: body bounce, pitch and roll on the ride rates (suspension
        and tire in series, ``kr = ks kt/(ks + kt)``, anti-roll bars added in roll with their
        series tire compliance neglected) and front/rear wheel hop ``sqrt((ks + kt)/m)``
        (slides' approximate frequencies applied corner by corner)."""
        g = self.params
        krf = g["ksf"] * g["ktf"] / (g["ksf"] + g["ktf"])
        krr = g["ksr"] * g["ktr"] / (g["ksr"] + g["ktr"])
        bounce = math.sqrt(2 * (krf + krr) / g["sprung_mass"])
        pitch = math.sqrt(2 * (krf * g["a"] ** 2 + krr * g["b"] ** 2) / g["pitch_inertia"])
        kroll = (krf * g["spring_track_front"] ** 2 + krr * g["spring_track_rear"] ** 2) / 2 + \
            g["arb_front"] + g["arb_rear"]
        roll = math.sqrt(kroll / g["roll_inertia"])
        return {"bounce": fm.hz(bounce), "pitch": fm.hz(pitch), "roll": fm.hz(roll),
                "wheel_hop_front": fm.hz(fm.wheel_hop_frequency(g["ksf"], g["ktf"], g["muf"])),
                "wheel_hop_rear": fm.hz(fm.wheel_hop_frequency(g["ksr"], g["ktr"], g["mur"]))}

    def modes(self) -> list[dict]:
        """Each undamped mode: frequency [Hz], dominant coordinate and its shape."""
        fn = self.natural_frequencies()
        shapes = self.mode_shapes()
        dom = self.dominant_coordinates()
        return [{"frequency_hz": float(fn[i]), "dominant": dom[i],
                 "shape": dict(zip(self.dofs, shapes[:, i].tolist(), strict=True))}
                for i in range(fn.size)]
