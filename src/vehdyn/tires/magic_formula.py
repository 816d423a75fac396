"""Magic Formula 5.2 and 6.1 tire models read from MF-Tyre property files (``.tir``).

:class:`MagicFormula` evaluates the steady-state Magic Formula of Pacejka & Besselink:
pure and combined slip forces Fx, Fy, the aligning moment Mz, the overturning moment Mx and the
rolling-resistance moment My, with load, camber, speed and (MF 6.1) inflation-pressure effects,
all the scaling factors (``LFZO``, ``LMUX``, ``LMUY``, ``LKY``, ...), the file's valid ranges and
the low-speed treatment below ``VXLOW``. Effective rolling radius, loaded radius, vertical
stiffness and contact-patch size come from the file's vertical and contact-patch parameters.

Axes and inputs follow ISO-W (TYDEX W), as MF-Tyre does: ``alpha = atan(Vy/|Vx|)`` (a
free-rolling tire at positive alpha gives negative Fy), ``kappa = (Omega Re - Vx)/|Vx|``, the
inclination ``gamma`` positive when the top of the wheel leans to the wheel's left
(+y), ``Vx`` the signed forward speed of the contact centre. Inside the formulas the slip angle
enters as ``alpha* = tan(alpha) sgn(Vx)`` and the camber as ``gamma* = sin(gamma)`` (Pacejka
2012, eqs. 4.E3-4.E4); ``use_alpha_star=False`` uses alpha and gamma themselves (MFeval's
useMode 1x1 with tens digit 1).

Equations: Pacejka, *Tire and Vehicle Dynamics*, 3rd ed. (2012), sec. 4.3.2, eqs. 4.E1-4.E78
(MF 6.1), and Besselink, Schmeitz & Pacejka, "An improved Magic Formula/Swift tyre model that
can handle inflation pressure changes", Vehicle System Dynamics 48 (2010) suppl. 1, appendix
(eqs. A48 My, A54-A56 combined Mz, A58 Bt, A60 Dt; eq. 49 of the preprint for Mx with QSX12-14);
MF 5.2: the MF-Tyre 5.2 equation manual (SHy with PHY3, SVy camber term, Mz with ``Fy - SVyk``,
My proportional to Fz). Turn slip and the transient (relaxation) behaviour are left out:
turn slip phi = 0, all zeta factors 1.

The default options correspond to MFeval's useMode 121 (alpha*, limits checked; 221 gives the
same values inside the valid ranges); ``use_alpha_star=False`` to useMode 111/211. ``TYRESIDE``
is read and kept, but the file is evaluated as written (no left/right mirroring), as MFeval
does.

Where this implementation differs from MFeval (M. Furlan Tassara's MATLAB evaluator, compared
numerically in the tests with useMode 121):

* ``Dr`` (residual torque peak, 4.E47) uses ``cos(alpha)`` as the book does; MFeval writes
  ``cos(alpha*)`` (Mz differs by < 0.01 N m on the shared MF 6.1 file). As in MFeval, the
  pneumatic trail is multiplied by ``LFZO`` once more, which the published equations do not
  show but TNO's own solver does (MFeval's finding); with ``LFZO = 1`` it changes nothing.
* For a wheel rolling backwards MFeval reverses Fx0 (TNO's kappa sign at negative speed). With
  the kappa of vehdyn (``(Omega Re - Vx)/|Vx|``) the force already opposes the slip velocity, so
  no reversal is applied. Fy is reversed with ``alpha*`` as in MFeval.
* My changes sign with the wheel's rotation through ``sin(pi/2 clip(Omega Re/VXLOW, -1, 1))``,
  a smooth version of MFeval's empirical interpolation near ``kappa = -1``; both give the
  nominal My (A48) once ``|Omega Re| >= VXLOW``.
* The limits and low-speed treatment follow MFeval's useMode 1xx: inputs are saturated to the
  file's ranges; below ``VXLOW`` the slips are reduced linearly and the shifts (SHx, SVx, SHy,
  SVy, SVyk), the trail and the residual torque by ``0.5 (1 - cos(pi |Vx|/VXLOW))``. The curvature
  factors Ex, Ey, Et, Exa, Eyk are always limited to <= 1 (the book's constraint).
* The MF 5.2 camber scaling factors ``LGAX``, ``LGAY``, ``LGAZ`` are applied (MFeval ignores them;
  they are 1 in most files).

Evaluation paths. :meth:`MagicFormula.forces` evaluates batches by default with
:func:`mf_forces_array_fast`: the same equations in one compiled loop whose transcendentals
(atan, sin, cos, tan, exp, log/pow) are polynomial approximations fitted for this module
(:func:`fast_atan`, :func:`fast_sin`, ...; within a few ulp of libm), written with selects
instead of branches so that LLVM vectorises the loop over the points (AVX2/AVX-512). It agrees
with the exact path to ~1e-11 N (relative ~1e-13 away from zero crossings) and runs ~7x faster
per core. ``method="numba"`` (:func:`mf_forces_array`) and the per-wheel :func:`mf_kernel` of
the full-vehicle model call libm; ``method="numpy"`` runs the same functions on arrays.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Mapping
from pathlib import Path

import numba
import numpy as np
from numba import njit, prange, types
from numba.extending import overload, register_jitable

from .._polymath import (
    _FM,
    fast_atan,
    fast_cos,
    fast_exp,
    fast_log,
    fast_sin,
    fast_sincos,
    fast_tan,
)
from ..errors import ParameterError
from .base import TireForces, TireModel
from .tir import MF52_FITTYPS, MF61_FITTYPS, TirFile, read_tir, tir_from_mapping

__all__ = [
    "MagicFormula",
    "fast_atan",
    "fast_sin",
    "fast_cos",
    "fast_tan",
    "fast_exp",
    "fast_log",
    "MF_KERNEL_CODE",
    "mf_kernel",
    "mf_full_kernel",
    "mf_forces_array",
    "mf_forces_array_fast",
    "magic_formula_forces",
    "pure_longitudinal_force",
    "pure_lateral_force",
    "combined_weighting_gxa",
    "combined_weighting_gyk",
    "kappa_induced_side_force",
    "cornering_stiffness_kya",
    "longitudinal_slip_stiffness_kxk",
    "aligning_moment",
    "overturning_moment",
    "rolling_resistance_moment",
    "example_tir_path",
]

MF_KERNEL_CODE = 5
"""Model code of the Magic Formula in :func:`vehdyn.tires.kernels.tire_forces_kernel`."""

_EPS = 1e-6  # singularity guard of Pacejka (2012), eq. 4.E6a ("epsilon")
_PI = math.pi

_PACKED_NAMES = (
    "VERSION", "LIMITS", "LOWSPEED", "STAR", "LONGVL", "VXLOW", "UNLOADED_RADIUS", "NOMPRES",
    "INFLPRES", "FNOMIN", "PRESMIN", "PRESMAX", "FZMIN", "FZMAX", "KPUMIN", "KPUMAX", "ALPMIN",
    "ALPMAX", "CAMMIN", "CAMMAX", "LFZO", "LCX", "LMUX", "LEX", "LKX", "LHX", "LVX", "LGAX", "LCY",
    "LMUY", "LEY", "LKY", "LHY", "LVY", "LGAY", "LTR", "LRES", "LGAZ", "LXAL", "LYKA", "LVYKA",
    "LS", "LKYC", "LKZC", "LVMX", "LMX", "LMY", "PCX1", "PDX1", "PDX2", "PDX3", "PEX1", "PEX2",
    "PEX3", "PEX4", "PKX1", "PKX2", "PKX3", "PHX1", "PHX2", "PVX1", "PVX2", "PPX1", "PPX2", "PPX3",
    "PPX4", "RBX1", "RBX2", "RBX3", "RCX1", "REX1", "REX2", "RHX1", "QSX1", "QSX2", "QSX3", "QSX4",
    "QSX5", "QSX6", "QSX7", "QSX8", "QSX9", "QSX10", "QSX11", "QSX12", "QSX13", "QSX14", "PPMX1",
    "PCY1", "PDY1", "PDY2", "PDY3", "PEY1", "PEY2", "PEY3", "PEY4", "PEY5", "PKY1", "PKY2", "PKY3",
    "PKY4", "PKY5", "PKY6", "PKY7", "PHY1", "PHY2", "PHY3", "PVY1", "PVY2", "PVY3", "PVY4", "PPY1",
    "PPY2", "PPY3", "PPY4", "PPY5", "RBY1", "RBY2", "RBY3", "RBY4", "RCY1", "REY1", "REY2", "RHY1",
    "RHY2", "RVY1", "RVY2", "RVY3", "RVY4", "RVY5", "RVY6", "QSY1", "QSY2", "QSY3", "QSY4", "QSY5",
    "QSY6", "QSY7", "QSY8", "QBZ1", "QBZ2", "QBZ3", "QBZ4", "QBZ5", "QBZ9", "QBZ10", "QCZ1",
    "QDZ1", "QDZ2", "QDZ3", "QDZ4", "QDZ6", "QDZ7", "QDZ8", "QDZ9", "QDZ10", "QDZ11", "QEZ1",
    "QEZ2", "QEZ3", "QEZ4", "QEZ5", "QHZ1", "QHZ2", "QHZ3", "QHZ4", "PPZ1", "PPZ2", "SSZ1", "SSZ2",
    "SSZ3", "SSZ4",
)
(
    _VERSION, _LIMITS, _LOWSPEED, _STAR, _LONGVL, _VXLOW, _UNLOADED_RADIUS, _NOMPRES, _INFLPRES,
    _FNOMIN, _PRESMIN, _PRESMAX, _FZMIN, _FZMAX, _KPUMIN, _KPUMAX, _ALPMIN, _ALPMAX, _CAMMIN,
    _CAMMAX, _LFZO, _LCX, _LMUX, _LEX, _LKX, _LHX, _LVX, _LGAX, _LCY, _LMUY, _LEY, _LKY, _LHY,
    _LVY, _LGAY, _LTR, _LRES, _LGAZ, _LXAL, _LYKA, _LVYKA, _LS, _LKYC, _LKZC, _LVMX, _LMX, _LMY,
    _PCX1, _PDX1, _PDX2, _PDX3, _PEX1, _PEX2, _PEX3, _PEX4, _PKX1, _PKX2, _PKX3, _PHX1, _PHX2,
    _PVX1, _PVX2, _PPX1, _PPX2, _PPX3, _PPX4, _RBX1, _RBX2, _RBX3, _RCX1, _REX1, _REX2, _RHX1,
    _QSX1, _QSX2, _QSX3, _QSX4, _QSX5, _QSX6, _QSX7, _QSX8, _QSX9, _QSX10, _QSX11, _QSX12, _QSX13,
    _QSX14, _PPMX1, _PCY1, _PDY1, _PDY2, _PDY3, _PEY1, _PEY2, _PEY3, _PEY4, _PEY5, _PKY1, _PKY2,
    _PKY3, _PKY4, _PKY5, _PKY6, _PKY7, _PHY1, _PHY2, _PHY3, _PVY1, _PVY2, _PVY3, _PVY4, _PPY1,
    _PPY2, _PPY3, _PPY4, _PPY5, _RBY1, _RBY2, _RBY3, _RBY4, _RCY1, _REY1, _REY2, _RHY1, _RHY2,
    _RVY1, _RVY2, _RVY3, _RVY4, _RVY5, _RVY6, _QSY1, _QSY2, _QSY3, _QSY4, _QSY5, _QSY6, _QSY7,
    _QSY8, _QBZ1, _QBZ2, _QBZ3, _QBZ4, _QBZ5, _QBZ9, _QBZ10, _QCZ1, _QDZ1, _QDZ2, _QDZ3, _QDZ4,
    _QDZ6, _QDZ7, _QDZ8, _QDZ9, _QDZ10, _QDZ11, _QEZ1, _QEZ2, _QEZ3, _QEZ4, _QEZ5, _QHZ1, _QHZ2,
    _QHZ3, _QHZ4, _PPZ1, _PPZ2, _SSZ1, _SSZ2, _SSZ3, _SSZ4,
) = range(len(_PACKED_NAMES))
_N_PACKED = len(_PACKED_NAMES)


# ---------------------------------------------------------------------------------------------
# Small pure functions (run as numpy on arrays from Python, inlined on scalars in numba kernels)
# ---------------------------------------------------------------------------------------------
@register_jitable
def _sgn1(x):
    """Sign with sgn(0) = +1 (the singularity guard of Pacejka 2012, p. 177)."""
    return np.copysign(1.0, x)


def _all_zero(x):
    """True if every element of ``x`` is 0 (Python: arrays or scalars; numba: scalars)."""
    return not np.any(x)


@overload(_all_zero)
def _all_zero_scalar(x):
    if isinstance(x, types.Number):
        return lambda x: x == 0.0
    return None


@register_jitable
def _magic(b, c, d, e, x):
    """The Magic Formula ``D sin(C atan(Bx - E (Bx - atan Bx)))`` (Pacejka 2012, eq. 4.49)."""
    bx = b * x
    return d * np.sin(c * np.arctan(bx - e * (bx - np.arctan(bx))))


@register_jitable
def longitudinal_slip_stiffness_kxk(p, fz, dfz, dpi):
    """Longitudinal slip stiffness ``Kxk = dFx0/dkappa`` at zero slip [N] (Pacejka 2012, 4.E15).

    ``Kxk = Fz (pKx1 + pKx2 dfz) exp(pKx3 dfz) (1 + ppx1 dpi + ppx2 dpi^2) lambda_Kxk``.
    """
    return (fz * (p[_PKX1] + p[_PKX2] * dfz) * np.exp(p[_PKX3] * dfz)
            * (1.0 + p[_PPX1] * dpi + p[_PPX2] * dpi * dpi) * p[_LKX])


@register_jitable
def cornering_stiffness_kya(p, fz, dpi, gs):
    """Cornering stiffness ``Kya = dFy0/dalpha*`` at zero slip [N/rad] (Pacejka 2012, 4.E25).

    ``Kya = pKy1 Fz0' (1 + ppy1 dpi)(1 - pKy3 |gamma*|) sin(pKy4 atan((Fz/Fz0') /
    ((pKy2 + pKy5 gamma*^2)(1 + ppy2 dpi)))) lambda_Kya``; negative in ISO-W for a normal tire
    (``Fy = Kya alpha`` near zero), so the positive cornering stiffness of vehdyn is ``-Kya``.
    """
    fz0p = p[_FNOMIN] * p[_LFZO]
    return (p[_PKY1] * fz0p * (1.0 + p[_PPY1] * dpi) * (1.0 - p[_PKY3] * np.abs(gs))
            * np.sin(p[_PKY4] * np.arctan((fz / fz0p)
                                           / ((p[_PKY2] + p[_PKY5] * gs * gs)
                                              * (1.0 + p[_PPY2] * dpi)))) * p[_LKY])


@register_jitable
def pure_longitudinal_force(p, fz, kappa, dfz, dpi, gx, lmux, vx, rs):
    """Pure longitudinal slip force Fx0 [N] (Pacejka 2012, eqs. 4.E9-4.E18).

    Parameters: packed parameters ``p``, load ``fz`` [N], slip ``kappa`` [-], normalised load
    and pressure increments ``dfz``, ``dpi`` [-], camber ``gx`` (gamma times LGAX; 4.E13 takes
    the inclination itself, not gamma*) [rad], the
    friction scaling ``lmux`` (LMUX times the road's adhesion scale), the speed ``vx`` [m/s]
    and the low-speed reduction ``rs`` of the shifts (1 above VXLOW).

    Returns ``(Fx0, mux, Kxk, SHx, SVx)``.
    """
    cx = p[_PCX1] * p[_LCX]
    mux = ((p[_PDX1] + p[_PDX2] * dfz) * (1.0 + p[_PPX3] * dpi + p[_PPX4] * dpi * dpi)
           * (1.0 - p[_PDX3] * gx * gx) * lmux)
    dx = mux * fz
    kxk = longitudinal_slip_stiffness_kxk(p, fz, dfz, dpi)
    bx = kxk / (cx * dx + _EPS * _sgn1(dx))
    shx = (p[_PHX1] + p[_PHX2] * dfz) * p[_LHX] * rs
    svx = fz * (p[_PVX1] + p[_PVX2] * dfz) * p[_LVX] * lmux * rs
    kx = kappa + shx
    ex = np.minimum((p[_PEX1] + p[_PEX2] * dfz + p[_PEX3] * dfz * dfz)
                    * (1.0 - p[_PEX4] * np.sign(kx)) * p[_LEX], 1.0)
    fx0 = _magic(bx, cx, dx, ex, kx) + svx
    return fx0, mux, kxk, shx, svx


@register_jitable
def pure_lateral_force(p, fz, alpha_s, dfz, dpi, gy, lmuy, vx, rs):
    """Pure side-slip force Fy0 [N] (Pacejka 2012, eqs. 4.E19-4.E30; MF 5.2 shift with PHY3).

    ``alpha_s`` is alpha* [-], ``gy`` the camber gamma* (times LGAY) [rad], ``lmuy`` the
    friction scaling; other arguments as :func:`pure_longitudinal_force`.

    Returns ``(Fy0, muy, Kya, By, Cy, SHy, SVy)``.
    """
    kya = cornering_stiffness_kya(p, fz, dpi, gy)
    svyg = fz * (p[_PVY3] + p[_PVY4] * dfz) * gy * p[_LKYC] * lmuy
    if p[_VERSION] > 0.5:  # MF 5.2
        shy = (p[_PHY1] + p[_PHY2] * dfz) * p[_LHY] + p[_PHY3] * gy * p[_LKYC]
    else:  # MF 6.1: camber thrust through Kyg0 (4.E27, 4.E30)
        kyg0 = fz * (p[_PKY6] + p[_PKY7] * dfz) * (1.0 + p[_PPY5] * dpi) * p[_LKYC]
        shy = ((p[_PHY1] + p[_PHY2] * dfz) * p[_LHY]
               + (kyg0 * gy - svyg) / (kya + _EPS * _sgn1(kya)))
    shy = shy * rs
    svy = (fz * (p[_PVY1] + p[_PVY2] * dfz) * p[_LVY] * lmuy + svyg) * rs
    ay = alpha_s + shy
    cy = p[_PCY1] * p[_LCY]
    muy = ((p[_PDY1] + p[_PDY2] * dfz) * (1.0 + p[_PPY3] * dpi + p[_PPY4] * dpi * dpi)
           * (1.0 - p[_PDY3] * gy * gy) * lmuy)
    dy = muy * fz
    ey = np.minimum((p[_PEY1] + p[_PEY2] * dfz)
                    * (1.0 + p[_PEY5] * gy * gy - (p[_PEY3] + p[_PEY4] * gy) * _sgn1(ay))
                    * p[_LEY], 1.0)
    by = kya / (cy * dy + _EPS * _sgn1(dy))
    fy0 = _magic(by, cy, dy, ey, ay) + svy
    return fy0, muy, kya, by, cy, shy, svy


@register_jitable
def combined_weighting_gxa(p, kappa, alpha_s, dfz, gx):
    """Weighting function Gxa of Fx for combined slip [-] (Pacejka 2012, eqs. 4.E51-4.E57).

    Equals 1 at ``alpha* = 0``.
    """
    cxa = p[_RCX1]
    exa = np.minimum(p[_REX1] + p[_REX2] * dfz, 1.0)
    shxa = p[_RHX1]
    # cos(atan(x)) = 1/sqrt(1 + x^2)
    bxa = (p[_RBX1] + p[_RBX3] * gx * gx) / np.sqrt(1.0 + (p[_RBX2] * kappa) ** 2) * p[_LXAL]
    gxa0 = np.cos(cxa * np.arctan(bxa * shxa - exa * (bxa * shxa - np.arctan(bxa * shxa))))
    a_s = alpha_s + shxa
    return np.cos(cxa * np.arctan(bxa * a_s - exa * (bxa * a_s - np.arctan(bxa * a_s)))) / gxa0


@register_jitable
def combined_weighting_gyk(p, kappa, alpha_s, dfz, gy):
    """Weighting function Gyk of Fy for combined slip [-] (Pacejka 2012, eqs. 4.E59-4.E65).

    Equals 1 at ``kappa = 0``.
    """
    cyk = p[_RCY1]
    eyk = np.minimum(p[_REY1] + p[_REY2] * dfz, 1.0)
    shyk = p[_RHY1] + p[_RHY2] * dfz
    byk = ((p[_RBY1] + p[_RBY4] * gy * gy) / np.sqrt(1.0 + (p[_RBY2] * (alpha_s - p[_RBY3])) ** 2)
           * p[_LYKA])
    gyk0 = np.cos(cyk * np.arctan(byk * shyk - eyk * (byk * shyk - np.arctan(byk * shyk))))
    ks = kappa + shyk
    return np.cos(cyk * np.arctan(byk * ks - eyk * (byk * ks - np.arctan(byk * ks)))) / gyk0


@register_jitable
def kappa_induced_side_force(p, fz, muy, kappa, alpha_s, dfz, gy, rs):
    """Kappa-induced 'ply-steer' side force SVyk [N] (Pacejka 2012, eqs. 4.E66-4.E67)."""
    dvyk = (muy * fz * (p[_RVY1] + p[_RVY2] * dfz + p[_RVY3] * gy)
            / np.sqrt(1.0 + (p[_RVY4] * alpha_s) ** 2))
    return dvyk * np.sin(p[_RVY5] * np.arctan(p[_RVY6] * kappa)) * p[_LVYKA] * rs


@register_jitable
def aligning_moment(p, fz, fz_m, kappa, ta, alpha_s, gamma, gz, dfz, dpi, vx, lmuy, rs,
                    kxk, kya, by, cy, shy, svy, fx, fy, fy0_g0, gyk, svyk):
    """Aligning moment Mz for combined slip [N m] (Pacejka 2012, 4.E31-4.E47, 4.E71-4.E75;
    Besselink et al. 2010, A54-A56, A58, A60).

    ``Mz = -t Fy' + Mzr + s Fx`` with the pneumatic trail ``t`` and residual torque ``Mzr`` at
    the equivalent slips ``alpha_eq = atan(sqrt(tan^2 alpha + (Kxk/Kya)^2 kappa^2)) sgn(alpha)``.
    MF 6.1 takes ``Fy' = Gyk Fy0(gamma = 0)``, MF 5.2 ``Fy' = Fy - SVyk``. ``fz_m`` is the load
    of the trail and residual-torque peaks (raised to FZMIN when the limits apply).
    """
    r0 = p[_UNLOADED_RADIUS]
    fz0 = p[_FNOMIN]
    fz0p = fz0 * p[_LFZO]
    sht = p[_QHZ1] + p[_QHZ2] * dfz + (p[_QHZ3] + p[_QHZ4] * dfz) * gz
    lmuy_d = np.maximum(lmuy, 1e-12)  # no friction (mu_scale 0) leaves Fy = 0 and t finite
    kya_p = kya + _EPS * _sgn1(kya)
    alpha_r = alpha_s + shy + svy / kya_p
    alpha_t = alpha_s + sht
    dt = ((p[_QDZ1] + p[_QDZ2] * dfz) * (1.0 - p[_PPZ1] * dpi)
          * (1.0 + p[_QDZ3] * gamma + p[_QDZ4] * gamma * gamma) * fz_m * (r0 / fz0p) * p[_LTR])
    bt = ((p[_QBZ1] + p[_QBZ2] * dfz + p[_QBZ3] * dfz * dfz)
          * (1.0 + p[_QBZ4] * gamma + p[_QBZ5] * np.abs(gamma)) * p[_LKY] / lmuy_d)
    ct = p[_QCZ1]
    et = np.minimum((p[_QEZ1] + p[_QEZ2] * dfz + p[_QEZ3] * dfz * dfz)
                    * (1.0 + (p[_QEZ4] + p[_QEZ5] * gz) * (2.0 / _PI)
                       * np.arctan(bt * ct * alpha_t)), 1.0)
    dr = (fz_m * r0 * ((p[_QDZ6] + p[_QDZ7] * dfz) * p[_LRES]
                       + ((p[_QDZ8] + p[_QDZ9] * dfz) * (1.0 + p[_PPZ2] * dpi)
                          + (p[_QDZ10] + p[_QDZ11] * dfz) * np.abs(gz)) * gz * p[_LKZC])
          * lmuy * np.sign(vx) / np.sqrt(1.0 + ta * ta))  # cos(alpha), |alpha| < pi/2
    br = p[_QBZ9] * p[_LKY] / lmuy_d + p[_QBZ10] * by * cy
    # cos(alpha'), alpha' the angle of the contact-centre velocity (4.E6, 4.E6a)
    cos_ap = vx / (np.sqrt(vx * vx * (1.0 + ta * ta)) + _EPS)
    kk = (kxk / kya_p) * kappa
    kk2 = kk * kk
    tr = np.tan(alpha_r)
    tt = np.tan(alpha_t)
    alpha_r_eq = np.arctan(np.sqrt(tr * tr + kk2)) * np.sign(alpha_r)
    alpha_t_eq = np.arctan(np.sqrt(tt * tt + kk2)) * np.sign(alpha_t)
    s = r0 * (p[_SSZ1] + p[_SSZ2] * (fy / fz0) + (p[_SSZ3] + p[_SSZ4] * dfz) * gamma) * p[_LS]
    mzr = dr / np.sqrt(1.0 + (br * alpha_r_eq) ** 2) * rs  # Cr = 1 without turn slip
    t = dt * np.cos(ct * np.arctan(bt * alpha_t_eq - et * (bt * alpha_t_eq
                                                           - np.arctan(bt * alpha_t_eq))))
    # the trail carries LFZO once more: TNO's solver does so (found by MFeval's author when
    # matching it); with LFZO = 1 nothing changes
    t = t * cos_ap * rs * p[_LFZO]
    if p[_VERSION] > 0.5:
        fy_p = fy - svyk
    else:
        fy_p = gyk * fy0_g0
    return -t * fy_p + mzr + s * fx


@register_jitable
def overturning_moment(p, fz, fy, gamma, dpi):
    """Overturning moment Mx [N m] (Besselink et al. 2010, eq. A47 with the QSX12-QSX14 terms
    of the preprint's eq. 49; reduces to the MF 5.2 form ``R0 Fz (qsx1 - qsx2 gamma +
    qsx3 Fy/Fz0)`` when QSX4-QSX14 are zero).
    """
    r0 = p[_UNLOADED_RADIUS]
    fz0 = p[_FNOMIN]
    fzn = fz / fz0
    fyn = fy / fz0
    return (r0 * fz * p[_LMX]
            * (p[_QSX1] * p[_LVMX] - p[_QSX2] * gamma * (1.0 + p[_PPMX1] * dpi)
               - p[_QSX12] * gamma * np.abs(gamma) + p[_QSX3] * fyn
               + p[_QSX4] * np.cos(p[_QSX5] * np.arctan((p[_QSX6] * fzn) ** 2))
               * np.sin(p[_QSX7] * gamma + p[_QSX8] * np.arctan(p[_QSX9] * fyn))
               + p[_QSX10] * np.arctan(p[_QSX11] * fzn) * gamma)
            + r0 * fy * p[_LMX] * (p[_QSX13] + p[_QSX14] * np.abs(gamma)))


@register_jitable
def rolling_resistance_moment(p, fz, fx, vx, kappa, gamma, pressure):
    """Rolling-resistance moment My [N m], negative for a wheel rolling forwards.

    MF 6.1: ``My = -R0 Fz0 lambda_My (qsy1 + qsy2 Fx/Fz0 + qsy3 |Vx/V0| + qsy4 (Vx/V0)^4 +
    (qsy5 + qsy6 Fz/Fz0) gamma^2) (Fz/Fz0)^qsy7 (p/p0)^qsy8`` (Besselink et al. 2010, A48);
    MF 5.2: ``My = -R0 Fz lambda_My (qsy1 + qsy2 Fx/Fz0 + qsy3 |Vx/V0| + qsy4 (Vx/V0)^4)``.
    The sign follows the wheel's rotation, smoothly through zero within ``|Omega Re| < VXLOW``.
    """
    r0 = p[_UNLOADED_RADIUS]
    fz0 = p[_FNOMIN]
    vr = vx / p[_LONGVL]
    base = (p[_QSY1] + p[_QSY2] * (fx / fz0) + p[_QSY3] * np.abs(vr) + p[_QSY4] * vr ** 4)
    if p[_VERSION] > 0.5:
        my = -r0 * fz * p[_LMY] * base
    else:
        my = (-r0 * fz0 * p[_LMY]
              * (base + (p[_QSY5] + p[_QSY6] * (fz / fz0)) * gamma * gamma)
              * (fz / fz0) ** p[_QSY7] * (pressure / p[_NOMPRES]) ** p[_QSY8])
    w = (vx + kappa * np.abs(vx)) / p[_VXLOW]  # Omega Re / VXLOW
    return my * np.sin(0.5 * _PI * np.minimum(np.maximum(w, -1.0), 1.0))


@register_jitable
def magic_formula_forces(p, fz, alpha, kappa, gamma, vx, pressure, mu_scale):
    """All five steady-state channels of the Magic Formula for combined slip.

    Works on scalars (inside numba kernels) and on numpy arrays of one shape (from Python).
    ``fz`` [N], ``alpha`` [rad], ``kappa`` [-], ``gamma`` [rad], ``vx`` [m/s], ``pressure``
    [Pa], ``mu_scale`` [-] (road adhesion relative to the file's surface: multiplies LMUX and
    LMUY). Returns ``(Fx, Fy, Mz, Mx, My)`` in ISO-W [N, N m]; zero where ``fz <= 0``.
    The valid ranges and the low-speed treatment apply as the packed flags say.
    """
    on = (fz > 0.0) * 1.0
    # keep every intermediate finite for any finite input
    fz = np.minimum(np.maximum(fz, 0.0), 50.0 * p[_FNOMIN])
    vx = np.minimum(np.maximum(vx, -1e4), 1e4)
    gamma = np.minimum(np.maximum(gamma, -0.5 * _PI), 0.5 * _PI)
    kappa = np.minimum(np.maximum(kappa, -1e6), 1e6)
    alpha = np.minimum(np.maximum(alpha, -1.5), 1.5)  # |alpha| < 86 deg keeps tan finite
    kappa_wheel = kappa  # the wheel's own slip, before any reduction (sets the sign of My)
    vxlow = p[_VXLOW]
    rs = 1.0
    if p[_LOWSPEED] > 0.5:
        rl = np.minimum(np.abs(vx) / vxlow, 1.0)
        rs = 0.5 * (1.0 - np.cos(_PI * rl))
        kappa = kappa * rl
        ra = np.minimum((np.abs(vx) + np.abs(np.tan(alpha) * vx)) / vxlow, 1.0)
        alpha = alpha * ra
    fz_m = fz
    fz_u = fz  # My takes the load before the FZMAX saturation (as MFeval does)
    if p[_LIMITS] > 0.5:
        alpha = np.minimum(np.maximum(alpha, p[_ALPMIN]), p[_ALPMAX])
        gamma = np.minimum(np.maximum(gamma, p[_CAMMIN]), p[_CAMMAX])
        kappa = np.minimum(np.maximum(kappa, p[_KPUMIN]), p[_KPUMAX])
        fz = np.minimum(fz, p[_FZMAX])
        pressure = np.minimum(np.maximum(pressure, p[_PRESMIN]), p[_PRESMAX])
        fz_m = np.maximum(fz, p[_FZMIN])
    fz0p = p[_FNOMIN] * p[_LFZO]
    dfz = (fz - fz0p) / fz0p
    dpi = (pressure - p[_NOMPRES]) / p[_NOMPRES]
    sv = np.sign(vx)
    ta = np.tan(alpha)
    if p[_STAR] > 0.5:
        alpha_s = ta * sv
        gs = np.sin(gamma)
    else:
        alpha_s = alpha + 0.0 * sv
        gs = gamma
    gx = gs * p[_LGAX]
    gy = gs * p[_LGAY]
    gz = gs * p[_LGAZ]
    lmux = p[_LMUX] * mu_scale
    lmuy = p[_LMUY] * mu_scale

    fx0, mux, kxk, shx, svx = pure_longitudinal_force(p, fz, kappa, dfz, dpi, gamma * p[_LGAX],
                                                      lmux, vx, rs)
    fy0, muy, kya, by, cy, shy, svy = pure_lateral_force(p, fz, alpha_s, dfz, dpi, gy, lmuy,
                                                         vx, rs)
    if p[_STAR] > 0.5:
        fy0 = fy0 * _sgn1(vx)
    gxa = combined_weighting_gxa(p, kappa, alpha_s, dfz, gx)
    gyk = combined_weighting_gyk(p, kappa, alpha_s, dfz, gy)
    svyk = kappa_induced_side_force(p, fz, muy, kappa, alpha_s, dfz, gy, rs)
    fx = gxa * fx0
    fy = gyk * fy0 + svyk
    fy0_g0 = fy0
    if p[_VERSION] < 0.5 and not _all_zero(gy):  # Fy0 at zero camber (for Mz), unless it is
        fy0_g0 = pure_lateral_force(p, fz, alpha_s, dfz, dpi, 0.0 * gy, lmuy, vx, rs)[0]
        if p[_STAR] > 0.5:
            fy0_g0 = fy0_g0 * _sgn1(vx)
    mz = aligning_moment(p, fz, fz_m, kappa, ta, alpha_s, gamma, gz, dfz, dpi, vx, lmuy, rs,
                         kxk, kya, by, cy, shy, svy, fx, fy, fy0_g0, gyk, svyk)
    fzmin = np.maximum(p[_FZMIN], 1e-9)
    low = np.minimum(fz / fzmin, 1.0)
    mx = overturning_moment(p, fz * low * low, fy, gamma, dpi)
    my = rolling_resistance_moment(p, fz_u * np.minimum(fz_u / fzmin, 1.0), fx, vx, kappa_wheel,
                                   gamma, pressure)
    return fx * on, fy * on, mz * on, mx * on, my * on


# ---------------------------------------------------------------------------------------------
# Compiled kernels
# ---------------------------------------------------------------------------------------------
@njit(cache=True, error_model="numpy")
def mf_full_kernel(p, fz, alpha, kappa, gamma, vx, pressure, mu_scale):
    """Scalar Magic Formula: ``(Fx, Fy, Mz, Mx, My)``; see :func:`magic_formula_forces`."""
    return magic_formula_forces(p, fz, alpha, kappa, gamma, vx, pressure, mu_scale)


@njit(cache=True, error_model="numpy")
def mf_kernel(p, fz, alpha, kappa, gamma, vx, mu_scale):
    """Scalar kernel for the full-vehicle model: ``(Fx, Fy, Mz)`` [N, N, N m].

    ``p`` is the packed array of :meth:`MagicFormula.kernel`; the pressure is the file's
    INFLPRES; ``mu_scale`` multiplies LMUX and LMUY. Zero forces for ``fz <= 0``; finite for
    any finite input.
    """
    fx, fy, mz, mx, my = magic_formula_forces(p, fz, alpha, kappa, gamma, vx, p[_INFLPRES],
                                              mu_scale)
    return fx, fy, mz


@njit(cache=True, parallel=True, error_model="numpy")
def _mf_loop_parallel(p, fz, alpha, kappa, gamma, vx, pressure, mu_scale, out):
    for i in prange(fz.shape[0]):
        r = magic_formula_forces(p, fz[i], alpha[i], kappa[i], gamma[i], vx[i], pressure[i],
                                 mu_scale[i])
        for j in range(5):
            out[j, i] = r[j]


@njit(cache=True, error_model="numpy")
def _mf_loop_serial(p, fz, alpha, kappa, gamma, vx, pressure, mu_scale, out):
    for i in range(fz.shape[0]):
        r = magic_formula_forces(p, fz[i], alpha[i], kappa[i], gamma[i], vx[i], pressure[i],
                                 mu_scale[i])
        for j in range(5):
            out[j, i] = r[j]


def mf_forces_array(p, fz, alpha, kappa, gamma, vx, pressure, mu_scale, *, parallel=True):
    """Evaluate the Magic Formula over 1-d float64 arrays of equal length with numba.

    Returns a ``(5, n)`` array of Fx, Fy, Mz, Mx, My. ``parallel`` uses every core (prange).
    """
    out = np.empty((5, fz.shape[0]))
    loop = _mf_loop_parallel if parallel else _mf_loop_serial
    loop(p, fz, alpha, kappa, gamma, vx, pressure, mu_scale, out)
    return out


# ---------------------------------------------------------------------------------------------
# Fast batch path: polynomial transcendentals that LLVM vectorises (SIMD over points)
# ---------------------------------------------------------------------------------------------
# numba's libm calls (atan, sin, cos, tan, exp, pow) stop LLVM from vectorising a loop; the
# loop below uses the arithmetic-only functions of vehdyn._polymath instead.


@njit(forceinline=True, fastmath=_FM, error_model="numpy")
def _fast_pow(a, b):
    """a**b for a >= 0 as exp(b log a) (0 gives exp(b log 1e-300), below 1e-300 N for b > 0)."""
    return fast_exp(b * fast_log(max(a, 1e-300)))


@njit(forceinline=True, fastmath=_FM, error_model="numpy")
def _sign0(x):
    """np.sign on a scalar (0 at 0) as a select."""
    return 1.0 if x > 0.0 else (-1.0 if x < 0.0 else 0.0)


@njit(forceinline=True, fastmath=_FM, error_model="numpy")
def _fast_magic(b, c, d, e, x):
    """``D sin(C atan(Bx - E (Bx - atan Bx)))`` with the fast functions (eq. 4.49)."""
    bx = b * x
    return d * fast_sin(c * fast_atan(bx - e * (bx - fast_atan(bx))))


@njit(forceinline=True, fastmath=_FM, error_model="numpy")
def _fast_cos_magic(b, c, e, x):
    """``cos(C atan(Bx - E (Bx - atan Bx)))``, the combined-slip weight shape (4.E51, 4.E59)."""
    bx = b * x
    return fast_cos(c * fast_atan(bx - e * (bx - fast_atan(bx))))


@njit(cache=True, parallel=True, fastmath=_FM, error_model="numpy")
def _mf_fast_loop(p, fz_a, alpha_a, kappa_a, gamma_a, vx_a, pres_a, mu_a,
                  o_fx, o_fy, o_mz, o_mx, o_my):
    """The equations of :func:`magic_formula_forces` over 1-d arrays of equal length with the
    fast transcendentals; every branch on a point's value is a select (SIMD-friendly).

    A ``prange`` loop: numba compiles its body with non-aliasing array arguments, which lets
    LLVM vectorise it without run-time overlap checks (too many for 12 arrays otherwise);
    with one numba thread it runs on the calling thread."""
    v52 = p[_VERSION] > 0.5
    star = p[_STAR] > 0.5
    lowspeed = p[_LOWSPEED] > 0.5
    lim = p[_LIMITS] > 0.5
    inf = np.inf
    alpmin = p[_ALPMIN] if lim else -inf
    alpmax = p[_ALPMAX] if lim else inf
    cammin = p[_CAMMIN] if lim else -inf
    cammax = p[_CAMMAX] if lim else inf
    kpumin = p[_KPUMIN] if lim else -inf
    kpumax = p[_KPUMAX] if lim else inf
    fzmax = p[_FZMAX] if lim else inf
    presmin = p[_PRESMIN] if lim else -inf
    presmax = p[_PRESMAX] if lim else inf
    fzmin_m = p[_FZMIN] if lim else -inf
    inv_vxlow = 1.0 / p[_VXLOW]
    fz0 = p[_FNOMIN]
    fz0p = fz0 * p[_LFZO]
    r0 = p[_UNLOADED_RADIUS]
    fzmin = max(p[_FZMIN], 1e-9)
    cx = p[_PCX1] * p[_LCX]
    cy = p[_PCY1] * p[_LCY]
    ct = p[_QCZ1]
    for i in prange(fz_a.shape[0]):
        fz = fz_a[i]
        alpha = alpha_a[i]
        kappa = kappa_a[i]
        gamma = gamma_a[i]
        vx = vx_a[i]
        pres = pres_a[i]
        mu = mu_a[i]
        on = 1.0 if fz > 0.0 else 0.0
        fz = min(max(fz, 0.0), 50.0 * fz0)
        vx = min(max(vx, -1e4), 1e4)
        gamma = min(max(gamma, -0.5 * _PI), 0.5 * _PI)
        kappa = min(max(kappa, -1e6), 1e6)
        alpha = min(max(alpha, -1.5), 1.5)
        kappa_wheel = kappa
        avx = abs(vx)
        # low-speed reduction (selects on the loop-invariant flag)
        rl = min(avx * inv_vxlow, 1.0)
        rs_ls = 0.5 * (1.0 - fast_cos(_PI * rl))
        ra = min((avx + abs(fast_tan(alpha) * vx)) * inv_vxlow, 1.0)
        rs = rs_ls if lowspeed else 1.0
        kappa = kappa * rl if lowspeed else kappa
        alpha = alpha * ra if lowspeed else alpha
        fz_u = fz
        alpha = min(max(alpha, alpmin), alpmax)
        gamma = min(max(gamma, cammin), cammax)
        kappa = min(max(kappa, kpumin), kpumax)
        fz = min(fz, fzmax)
        pres = min(max(pres, presmin), presmax)
        fz_m = max(fz, fzmin_m)
        dfz = (fz - fz0p) / fz0p
        dpi = (pres - p[_NOMPRES]) / p[_NOMPRES]
        sv = _sign0(vx)
        sa, ca = fast_sincos(alpha)
        ta = sa / ca
        gs = fast_sin(gamma) if star else gamma
        alpha_s = ta * sv if star else alpha
        gy = gs * p[_LGAY]
        gz = gs * p[_LGAZ]
        gx = gs * p[_LGAX]
        lmux = p[_LMUX] * mu
        lmuy = p[_LMUY] * mu
        dpi2 = dpi * dpi
        dfz2 = dfz * dfz
        # pure longitudinal slip (4.E9-4.E18)
        gxl = gamma * p[_LGAX]
        mux = ((p[_PDX1] + p[_PDX2] * dfz) * (1.0 + p[_PPX3] * dpi + p[_PPX4] * dpi2)
               * (1.0 - p[_PDX3] * gxl * gxl) * lmux)
        dx = mux * fz
        kxk = (fz * (p[_PKX1] + p[_PKX2] * dfz) * fast_exp(p[_PKX3] * dfz)
               * (1.0 + p[_PPX1] * dpi + p[_PPX2] * dpi2) * p[_LKX])
        bx = kxk / (cx * dx + _EPS * math.copysign(1.0, dx))
        shx = (p[_PHX1] + p[_PHX2] * dfz) * p[_LHX] * rs
        svx = fz * (p[_PVX1] + p[_PVX2] * dfz) * p[_LVX] * lmux * rs
        kx = kappa + shx
        ex = min((p[_PEX1] + p[_PEX2] * dfz + p[_PEX3] * dfz2)
                 * (1.0 - p[_PEX4] * _sign0(kx)) * p[_LEX], 1.0)
        fx0 = _fast_magic(bx, cx, dx, ex, kx) + svx
        # pure side slip (4.E19-4.E30), at gamma* and (MF 6.1, for Mz) at zero camber
        fzn0p = fz / fz0p
        kya_c = p[_PKY1] * fz0p * (1.0 + p[_PPY1] * dpi) * p[_LKY]
        kpy2 = 1.0 + p[_PPY2] * dpi
        kya = (kya_c * (1.0 - p[_PKY3] * abs(gy))
               * fast_sin(p[_PKY4] * fast_atan(fzn0p / ((p[_PKY2] + p[_PKY5] * gy * gy)
                                                        * kpy2))))
        kya0 = kya_c * fast_sin(p[_PKY4] * fast_atan(fzn0p / (p[_PKY2] * kpy2)))
        svyg = fz * (p[_PVY3] + p[_PVY4] * dfz) * gy * p[_LKYC] * lmuy
        shy_base = (p[_PHY1] + p[_PHY2] * dfz) * p[_LHY]
        kyg0 = fz * (p[_PKY6] + p[_PKY7] * dfz) * (1.0 + p[_PPY5] * dpi) * p[_LKYC]
        shy61 = shy_base + (kyg0 * gy - svyg) / (kya + _EPS * math.copysign(1.0, kya))
        shy52 = shy_base + p[_PHY3] * gy * p[_LKYC]
        shy = (shy52 if v52 else shy61) * rs
        svy_base = fz * (p[_PVY1] + p[_PVY2] * dfz) * p[_LVY] * lmuy
        svy = (svy_base + svyg) * rs
        ay = alpha_s + shy
        muy_base = ((p[_PDY1] + p[_PDY2] * dfz) * (1.0 + p[_PPY3] * dpi + p[_PPY4] * dpi2)
                    * lmuy)
        muy = muy_base * (1.0 - p[_PDY3] * gy * gy)
        dy = muy * fz
        ey = min((p[_PEY1] + p[_PEY2] * dfz)
                 * (1.0 + p[_PEY5] * gy * gy - (p[_PEY3] + p[_PEY4] * gy)
                    * math.copysign(1.0, ay)) * p[_LEY], 1.0)
        by = kya / (cy * dy + _EPS * math.copysign(1.0, dy))
        fy0 = _fast_magic(by, cy, dy, ey, ay) + svy
        # zero camber (MF 6.1 Mz): shy = shy_base rs, svy = svy_base rs
        ay0 = alpha_s + shy_base * rs
        dy0 = muy_base * fz
        ey0 = min((p[_PEY1] + p[_PEY2] * dfz) * (1.0 - p[_PEY3] * math.copysign(1.0, ay0))
                  * p[_LEY], 1.0)
        by0 = kya0 / (cy * dy0 + _EPS * math.copysign(1.0, dy0))
        fy0_g0 = _fast_magic(by0, cy, dy0, ey0, ay0) + svy_base * rs
        sgv = math.copysign(1.0, vx)
        fy0 = fy0 * sgv if star else fy0
        fy0_g0 = fy0_g0 * sgv if star else fy0_g0
        fy0_g0 = fy0 if (v52 or gy == 0.0) else fy0_g0
        # combined slip (4.E51-4.E67)
        exa = min(p[_REX1] + p[_REX2] * dfz, 1.0)
        shxa = p[_RHX1]
        rbx = p[_RBX2] * kappa
        bxa = (p[_RBX1] + p[_RBX3] * gx * gx) / math.sqrt(1.0 + rbx * rbx) * p[_LXAL]
        gxa = (_fast_cos_magic(bxa, p[_RCX1], exa, alpha_s + shxa)
               / _fast_cos_magic(bxa, p[_RCX1], exa, shxa))
        eyk = min(p[_REY1] + p[_REY2] * dfz, 1.0)
        shyk = p[_RHY1] + p[_RHY2] * dfz
        rby = p[_RBY2] * (alpha_s - p[_RBY3])
        byk = ((p[_RBY1] + p[_RBY4] * gy * gy)
               / math.sqrt(1.0 + rby * rby) * p[_LYKA])
        gyk = (_fast_cos_magic(byk, p[_RCY1], eyk, kappa + shyk)
               / _fast_cos_magic(byk, p[_RCY1], eyk, shyk))
        dvyk = (muy * fz * (p[_RVY1] + p[_RVY2] * dfz + p[_RVY3] * gy)
                / math.sqrt(1.0 + (p[_RVY4] * alpha_s) * (p[_RVY4] * alpha_s)))
        svyk = dvyk * fast_sin(p[_RVY5] * fast_atan(p[_RVY6] * kappa)) * p[_LVYKA] * rs
        fx = gxa * fx0
        fy = gyk * fy0 + svyk
        # aligning moment (4.E31-4.E47, 4.E71-4.E75)
        sht = p[_QHZ1] + p[_QHZ2] * dfz + (p[_QHZ3] + p[_QHZ4] * dfz) * gz
        lmuy_d = max(lmuy, 1e-12)
        kya_p = kya + _EPS * math.copysign(1.0, kya)
        alpha_r = alpha_s + shy + svy / kya_p
        alpha_t = alpha_s + sht
        dt = ((p[_QDZ1] + p[_QDZ2] * dfz) * (1.0 - p[_PPZ1] * dpi)
              * (1.0 + p[_QDZ3] * gamma + p[_QDZ4] * gamma * gamma) * fz_m * (r0 / fz0p)
              * p[_LTR])
        bt = ((p[_QBZ1] + p[_QBZ2] * dfz + p[_QBZ3] * dfz2)
              * (1.0 + p[_QBZ4] * gamma + p[_QBZ5] * abs(gamma)) * p[_LKY] / lmuy_d)
        et = min((p[_QEZ1] + p[_QEZ2] * dfz + p[_QEZ3] * dfz2)
                 * (1.0 + (p[_QEZ4] + p[_QEZ5] * gz) * (2.0 / _PI)
                    * fast_atan(bt * ct * alpha_t)), 1.0)
        sec = math.sqrt(1.0 + ta * ta)  # 1/cos(alpha)
        dr = (fz_m * r0 * ((p[_QDZ6] + p[_QDZ7] * dfz) * p[_LRES]
                           + ((p[_QDZ8] + p[_QDZ9] * dfz) * (1.0 + p[_PPZ2] * dpi)
                              + (p[_QDZ10] + p[_QDZ11] * dfz) * abs(gz)) * gz * p[_LKZC])
              * lmuy * sv / sec)
        br = p[_QBZ9] * p[_LKY] / lmuy_d + p[_QBZ10] * by * cy
        cos_ap = vx / (avx * sec + _EPS)
        kk = (kxk / kya_p) * kappa
        kk2 = kk * kk
        tr = fast_tan(alpha_r)
        tt = fast_tan(alpha_t)
        alpha_r_eq = fast_atan(math.sqrt(tr * tr + kk2)) * _sign0(alpha_r)
        alpha_t_eq = fast_atan(math.sqrt(tt * tt + kk2)) * _sign0(alpha_t)
        s = (r0 * (p[_SSZ1] + p[_SSZ2] * (fy / fz0) + (p[_SSZ3] + p[_SSZ4] * dfz) * gamma)
             * p[_LS])
        mzr = dr / math.sqrt(1.0 + (br * alpha_r_eq) * (br * alpha_r_eq)) * rs
        t = dt * _fast_cos_magic(bt, ct, et, alpha_t_eq) * cos_ap * rs * p[_LFZO]
        fy_p = fy - svyk if v52 else gyk * fy0_g0
        mz = -t * fy_p + mzr + s * fx
        # overturning moment (Besselink et al. 2010, A47 / preprint eq. 49)
        low = min(fz / fzmin, 1.0)
        fzx = fz * low * low
        fzn = fzx / fz0
        fyn = fy / fz0
        mx = (r0 * fzx * p[_LMX]
              * (p[_QSX1] * p[_LVMX] - p[_QSX2] * gamma * (1.0 + p[_PPMX1] * dpi)
                 - p[_QSX12] * gamma * abs(gamma) + p[_QSX3] * fyn
                 + p[_QSX4] * fast_cos(p[_QSX5] * fast_atan((p[_QSX6] * fzn) * (p[_QSX6] * fzn)))
                 * fast_sin(p[_QSX7] * gamma + p[_QSX8] * fast_atan(p[_QSX9] * fyn))
                 + p[_QSX10] * fast_atan(p[_QSX11] * fzn) * gamma)
              + r0 * fy * p[_LMX] * (p[_QSX13] + p[_QSX14] * abs(gamma)))
        # rolling-resistance moment (A48)
        fzy = fz_u * min(fz_u / fzmin, 1.0)
        vr = vx / p[_LONGVL]
        vr2 = vr * vr
        base = p[_QSY1] + p[_QSY2] * (fx / fz0) + p[_QSY3] * abs(vr) + p[_QSY4] * vr2 * vr2
        my52 = -r0 * fzy * p[_LMY] * base
        my61 = (-r0 * fz0 * p[_LMY]
                * (base + (p[_QSY5] + p[_QSY6] * (fzy / fz0)) * gamma * gamma)
                * _fast_pow(fzy / fz0, p[_QSY7]) * _fast_pow(pres / p[_NOMPRES], p[_QSY8]))
        w = (vx + kappa_wheel * avx) * inv_vxlow
        my = (my52 if v52 else my61) * fast_sin(0.5 * _PI * min(max(w, -1.0), 1.0))
        o_fx[i] = fx * on
        o_fy[i] = fy * on
        o_mz[i] = mz * on
        o_mx[i] = mx * on
        o_my[i] = my * on


def mf_forces_array_fast(p, fz, alpha, kappa, gamma, vx, pressure, mu_scale, *, parallel=True):
    """As :func:`mf_forces_array`, with the vectorised polynomial transcendentals.

    Same equations and inputs; the results agree with the exact path to ~1e-13 relative
    (tests/test_mf_fast.py gives the measured bounds). Returns a ``(5, n)`` array.
    ``parallel=False`` runs on the calling thread (numba threads set to 1 for the call).
    """
    out = np.empty((5, fz.shape[0]))
    threads = numba.get_num_threads()
    if not parallel and threads > 1:
        numba.set_num_threads(1)
    try:
        _mf_fast_loop(p, fz, alpha, kappa, gamma, vx, pressure, mu_scale, out[0], out[1], out[2],
                      out[3], out[4])
    finally:
        if numba.get_num_threads() != threads:
            numba.set_num_threads(threads)
    return out


def example_tir_path() -> Path:
    """Path of the example property file shipped with vehdyn (a 205/55 R16 passenger tire)."""
    return Path(__file__).resolve().parent.parent / "data" / "vehdyn_205_55R16_mf61.tir"


# ---------------------------------------------------------------------------------------------
# The model class
# ---------------------------------------------------------------------------------------------
_LIMIT_MODES = ("clip", "raise", "off")


class MagicFormula(TireModel):
    """Magic Formula 6.1 (also 6.2 files) or 5.2 / PAC2002 tire from MF-Tyre parameters.

    Parameters
    ----------
    params : TirFile or mapping
        The property file as read by :func:`vehdyn.tires.tir.read_tir`, or a mapping of MF-Tyre
        keys to SI values (missing keys take the documented defaults).
    check_limits : {"clip", "raise", "off"}
        What to do with inputs outside the file's valid ranges (FZMAX, KPUMIN/KPUMAX,
        ALPMIN/ALPMAX, CAMMIN/CAMMAX, PRESMIN/PRESMAX): saturate them with a warning, raise
        :class:`vehdyn.ParameterError`, or evaluate the formulas as they are.
    low_speed : bool
        Apply the low-speed treatment below VXLOW (see the module docstring).
    use_alpha_star : bool
        Use ``alpha* = tan(alpha) sgn(Vx)`` and ``gamma* = sin(gamma)`` (default, Pacejka
        2012) or alpha and gamma themselves.

    Attributes
    ----------
    version : str
        ``"6.1"``, ``"6.2"`` (evaluated with the 6.1 force equations) or ``"5.2"``.
    tir : TirFile
        The parameters used, with ``tir.defaulted`` the keys that took their defaults.
    """

    name = "magic_formula"

    def __init__(self, params, *, check_limits: str = "clip", low_speed: bool = True,
                 use_alpha_star: bool = True) -> None:
        if isinstance(params, TirFile):
            tir = params
        elif isinstance(params, Mapping):
            tir = tir_from_mapping(params)
        else:
            raise ParameterError("params", type(params).__name__,
                                 "a TirFile or a mapping of MF-Tyre keys")
        if check_limits not in _LIMIT_MODES:
            raise ParameterError("check_limits", check_limits, "one of " + ", ".join(
                _LIMIT_MODES))
        self.tir = tir
        self.check_limits = check_limits
        self.low_speed = bool(low_speed)
        self.use_alpha_star = bool(use_alpha_star)
        fittyp = tir["FITTYP"]
        fmt = str(tir.get("PROPERTY_FILE_FORMAT", "")).upper()
        allowed = "61 or 62 (MF 6.1/6.2), or 5, 6 or 21 (MF 5.2 / PAC2002)"
        if not isinstance(fittyp, float) or fittyp != int(fittyp):
            raise ParameterError("FITTYP", fittyp, allowed, source=tir.source("FITTYP"))
        fittyp = int(fittyp)
        if fittyp in MF61_FITTYPS:
            self.version = "6.1" if fittyp == 61 else "6.2"
        elif fittyp in MF52_FITTYPS or "PAC2002" in fmt:
            self.version = "5.2"
        else:
            raise ParameterError("FITTYP", fittyp, allowed, source=tir.source("FITTYP"))
        self.fittyp = fittyp
        p = np.zeros(_N_PACKED)
        p[_VERSION] = 1.0 if self.version == "5.2" else 0.0
        p[_LIMITS] = 0.0 if check_limits == "off" else 1.0
        p[_LOWSPEED] = 1.0 if self.low_speed else 0.0
        p[_STAR] = 1.0 if self.use_alpha_star else 0.0
        for i in range(_STAR + 1, _N_PACKED):
            key = _PACKED_NAMES[i]
            value = tir.get(key)
            if not isinstance(value, float):
                raise ParameterError(key, value, "a number", source=tir.source(key))
            p[i] = value
        self._p = p

    # -- construction ---------------------------------------------------------------------
    @classmethod
    def from_tir(cls, path, **kwargs) -> MagicFormula:
        """Read a ``.tir`` property file (MF 6.1/6.2 or 5.2/PAC2002); see the class options."""
        return cls(read_tir(path), **kwargs)

    @classmethod
    def example(cls, **kwargs) -> MagicFormula:
        """The example MF 6.1 passenger tire (205/55 R16) shipped with vehdyn."""
        return cls.from_tir(example_tir_path(), **kwargs)

    @property
    def defaulted(self) -> tuple:
        """Keys the property file lacked, filled with the documented MF-Tyre defaults."""
        return self.tir.defaulted

    @property
    def path(self) -> str:
        return self.tir.path

    def __repr__(self) -> str:
        return f"MagicFormula(version={self.version!r}, file={self.tir.path!r})"

    def describe(self) -> str:
        return (f"Magic Formula {self.version} (FITTYP {self.fittyp}) from {self.tir.path}; "
                f"Fz0 = {self.tir['FNOMIN']:.0f} N, R0 = {self.tir['UNLOADED_RADIUS']:.4f} m")

    # -- inputs -----------------------------------------------------------------------------
    def _inputs(self, fz, alpha, kappa, gamma, speed, pressure, mu_scale):
        if speed is None:
            speed = self.tir["LONGVL"]
        if pressure is None:
            pressure = self.tir["INFLPRES"]
        names = ("fz", "alpha", "kappa", "gamma", "speed", "pressure", "mu_scale")
        raw = (fz, alpha, kappa, gamma, speed, pressure, mu_scale)
        arrs = []
        for n, v in zip(names, raw, strict=True):
            try:
                a = np.asarray(v, dtype=float)
            except (TypeError, ValueError):
                raise ParameterError(n, v, "a number or an array of numbers") from None
            if not np.all(np.isfinite(a)):
                raise ParameterError(n, v, "finite numbers")
            arrs.append(a)
        try:
            arrs = np.broadcast_arrays(*arrs)
        except ValueError:
            raise ParameterError("inputs", [a.shape for a in arrs],
                                 "shapes that broadcast together") from None
        if np.any(arrs[5] <= 0.0):
            raise ParameterError("pressure", float(arrs[5].min()), "> 0 Pa")
        if np.any(arrs[6] < 0.0):
            raise ParameterError("mu_scale", float(arrs[6].min()), ">= 0")
        self._apply_limits_policy(arrs)
        return arrs

    def _apply_limits_policy(self, arrs) -> None:
        if self.check_limits == "off":
            return
        t = self.tir
        checks = (("fz", 0, -np.inf, "FZMAX", "N"), ("alpha", 1, "ALPMIN", "ALPMAX", "rad"),
                  ("kappa", 2, "KPUMIN", "KPUMAX", "-"), ("gamma", 3, "CAMMIN", "CAMMAX", "rad"),
                  ("pressure", 5, "PRESMIN", "PRESMAX", "Pa"))
        out = []
        for name, i, lo_key, hi_key, unit in checks:
            lo = lo_key if isinstance(lo_key, float) else t[lo_key]
            hi = t[hi_key]
            a = arrs[i]
            bad = (a < lo) | (a > hi)
            if np.any(bad):
                worst = float(a[bad].flat[0])
                if self.check_limits == "raise":
                    rng = f"{lo_key}..{hi_key}" if isinstance(lo_key, str) else hi_key
                    raise ParameterError(name, worst, f"within [{lo:g}, {hi:g}] {unit} "
                                         f"(the file's valid range {rng})",
                                         source=t.source(hi_key))
                out.append(f"{name} (e.g. {worst:g} outside [{lo:g}, {hi:g}] {unit})")
        if out:
            warnings.warn(f"{t.path}: inputs outside the valid ranges were saturated: "
                          + "; ".join(out), UserWarning, stacklevel=4)

    # -- the model ---------------------------------------------------------------------------
    def forces(self, fz, alpha, kappa=0.0, gamma=0.0, speed=None, pressure=None, *,
               mu_scale=1.0, method: str = "fast") -> TireForces:
        """Steady-state forces and moments, broadcasting the inputs.

        Parameters
        ----------
        fz : array_like
            Vertical load [N]; loads <= 0 give zero forces (wheel off the ground).
        alpha, kappa, gamma : array_like
            Slip angle [rad] (ISO-W), longitudinal slip [-], inclination [rad].
        speed : array_like, optional
            Forward speed of the wheel centre Vx [m/s] (default: the file's LONGVL).
        pressure : array_like, optional
            Inflation pressure [Pa] (default: the file's INFLPRES; MF 6.1 only).
        mu_scale : array_like
            Road adhesion relative to the file's test surface (multiplies LMUX and LMUY).
        method : {"fast", "numba", "numpy"}
            ``"fast"`` (default): compiled SIMD loop over the points with polynomial
            transcendentals (:func:`mf_forces_array_fast`; within ~1e-11 of the exact path,
            several times faster); ``"numba"``: compiled loop calling libm
            (:func:`mf_forces_array`, the same arithmetic as :func:`mf_kernel`);
            ``"numpy"``: numpy arrays through the same equations. Both compiled paths use
            every core from 20 000 points on.

        Returns
        -------
        TireForces
            fx, fy [N], mz, mx, my [N m] in ISO-W, of the broadcast shape.
        """
        arrs = self._inputs(fz, alpha, kappa, gamma, speed, pressure, mu_scale)
        shape = arrs[0].shape
        if method in ("fast", "numba"):
            flat = [np.ascontiguousarray(a, dtype=np.float64).ravel() for a in arrs]
            # a broadcast view is read-only: numba wants writeable arrays (FutureWarning)
            flat = [a if a.flags.writeable else a.copy() for a in flat]
            evaluate = mf_forces_array_fast if method == "fast" else mf_forces_array
            out = evaluate(self._p, *flat, parallel=flat[0].size >= 20000)
            res = [out[j].reshape(shape) for j in range(5)]
        elif method == "numpy":
            with np.errstate(all="ignore"):
                res = magic_formula_forces(self._p, *arrs)
            res = [np.broadcast_to(np.asarray(r, dtype=float), shape).copy() for r in res]
        else:
            raise ParameterError("method", method, "'fast', 'numba' or 'numpy'")
        return TireForces(fx=res[0], fy=res[1], mz=res[2], mx=res[3], my=res[4])

    def kernel(self) -> tuple[int, np.ndarray]:
        """``(5, packed parameters)`` for :func:`mf_kernel` / ``tire_forces_kernel``."""
        return MF_KERNEL_CODE, self._p.copy()

    # -- parameter formulas ----------------------------------------------------------------
    def _dfz_dpi(self, fz, pressure):
        fz0p = self.tir["FNOMIN"] * self.tir["LFZO"]
        pres = self.tir["INFLPRES"] if pressure is None else pressure
        return (np.asarray(fz, float) - fz0p) / fz0p, (pres - self.tir["NOMPRES"]) / self.tir[
            "NOMPRES"]

    def kya(self, fz, gamma=0.0, pressure=None):
        """Kya of the file at load ``fz`` [N/rad], ISO-W sign (4.E25); ``-kya`` is the
        positive cornering stiffness."""
        dfz, dpi = self._dfz_dpi(fz, pressure)
        gs = np.sin(gamma) if self.use_alpha_star else gamma
        return cornering_stiffness_kya(self._p, np.asarray(fz, float), dpi,
                                       gs * self.tir["LGAY"])

    def kxk(self, fz, pressure=None):
        """Longitudinal slip stiffness Kxk at load ``fz`` [N per unit slip] (4.E15)."""
        dfz, dpi = self._dfz_dpi(fz, pressure)
        return longitudinal_slip_stiffness_kxk(self._p, np.asarray(fz, float), dfz, dpi)

    def cornering_stiffness(self, fz: float) -> float:
        """Cornering stiffness per tire [N/rad], positive: ``-Kya`` at zero camber."""
        return float(-self.kya(fz))

    def longitudinal_stiffness(self, fz: float) -> float:
        """Longitudinal slip stiffness per tire [N]: Kxk."""
        return float(self.kxk(fz))

    def friction_coefficients(self, fz, gamma=0.0, pressure=None, mu_scale=1.0):
        """Peak friction coefficients ``(mux, muy)`` at load ``fz`` (4.E13, 4.E23)."""
        dfz, dpi = self._dfz_dpi(fz, pressure)
        gs = np.sin(gamma) if self.use_alpha_star else gamma
        fz = np.asarray(fz, float)
        p = self._p
        mux = pure_longitudinal_force(p, fz, 0.0, dfz, dpi, np.asarray(gamma) * p[_LGAX],
                                      p[_LMUX] * mu_scale, 1.0, 1.0)[1]
        muy = pure_lateral_force(p, fz, 0.0, dfz, dpi, gs * p[_LGAY], p[_LMUY] * mu_scale,
                                 1.0, 1.0)[1]
        return mux, muy

    # -- vertical and contact-patch quantities ------------------------------------------------
    def _need(self, key):
        v = self.tir.get(key)
        if not isinstance(v, float):
            raise ParameterError(key, v, "a number in the property file (needed for the "
                                 "radii and the contact patch)", source=self.tir.source(key))
        return v

    def vertical_stiffness(self, pressure=None):
        """Vertical stiffness at the pressure [N/m]: ``Cz0 (1 + pfz1 dpi)`` (Besselink 2010)."""
        _, dpi = self._dfz_dpi(0.0, pressure)
        return self._need("VERTICAL_STIFFNESS") * (1.0 + self.tir["PFZ1"] * dpi)

    def effective_rolling_radius(self, fz, kappa=0.0, speed=None, pressure=None):
        """Effective rolling radius Re [m] and wheel spin Omega [rad/s].

        ``Re = R_Omega - (Fz0/Cz)(D_Reff atan(B_Reff Fz/Fz0) + F_Reff Fz/Fz0)`` with the
        centrifugal growth ``R_Omega = R0 (q_re0 + q_v1 (Omega R0/V0)^2)`` (Besselink et al.
        2010, eqs. 1 and 7); Omega follows from ``Omega Re = (1 + kappa) Vx`` by fixed-point
        iteration.
        """
        t = self.tir
        r0, fz0, v0 = t["UNLOADED_RADIUS"], t["FNOMIN"], t["LONGVL"]
        cz = self.vertical_stiffness(pressure)
        fz = np.asarray(fz, float)
        vx = np.asarray(t["LONGVL"] if speed is None else speed, float)
        defl = (fz0 / cz) * (t["DREFF"] * np.arctan(t["BREFF"] * fz / fz0)
                             + t["FREFF"] * fz / fz0)
        re = np.full(np.broadcast(fz, vx, np.asarray(kappa)).shape, 0.965 * r0)
        omega = np.zeros_like(re)
        for _ in range(50):
            omega = (1.0 + np.asarray(kappa, float)) * vx / re
            r_omega = r0 * (t["Q_RE0"] + t["Q_V1"] * (omega * r0 / v0) ** 2)
            new = r_omega - defl
            if np.all(np.abs(new - re) < 1e-12):
                re = new
                break
            re = new
        return re, omega

    def loaded_radius(self, fz, kappa=0.0, alpha=0.0, gamma=0.0, speed=None, pressure=None):
        """Loaded radius Rl [m], vertical deflection rho [m] and secant stiffness Fz/rho [N/m].

        ``Fz = (1 + q_v2 R0 |Omega|/V0 - (q_Fcx Fx/Fz0)^2 - (q_Fcy Fy/Fz0)^2)
        (q_Fz1 rho/R0 + q_Fz2 (rho/R0)^2)(1 + p_Fz1 dpi) Fz0`` solved for rho, with
        ``q_Fz1 = sqrt((Cz0 R0/Fz0)^2 - 4 q_Fz2)`` when the file does not give it (Besselink
        et al. 2010, eq. 4); ``Rl = R_Omega - rho``.
        """
        t = self.tir
        r0, fz0, v0 = t["UNLOADED_RADIUS"], t["FNOMIN"], t["LONGVL"]
        cz0 = self._need("VERTICAL_STIFFNESS")
        _, dpi = self._dfz_dpi(0.0, pressure)
        f = self.forces(fz, alpha, kappa, gamma, speed, pressure)
        re, omega = self.effective_rolling_radius(fz, kappa, speed, pressure)
        r_omega = r0 * (t["Q_RE0"] + t["Q_V1"] * (omega * r0 / v0) ** 2)
        q2 = t["Q_FZ2"]
        q1 = t.get("Q_FZ1")
        if not isinstance(q1, float) or q1 == 0.0:
            q1 = math.sqrt(max((cz0 * r0 / fz0) ** 2 - 4.0 * q2, 0.0))
        ext = ((1.0 + t["Q_V2"] * (r0 / v0) * np.abs(omega) - (t["Q_FCX"] * f.fx / fz0) ** 2
                - (t["Q_FCY"] * f.fy / fz0) ** 2) * (1.0 + t["PFZ1"] * dpi) * fz0)
        c = np.maximum(np.asarray(fz, float), 0.0) / ext
        if q2 > 0.0:
            x = (-q1 + np.sqrt(q1 * q1 + 4.0 * q2 * c)) / (2.0 * q2)
        else:
            x = c / q1
        rho = np.maximum(x * r0, 0.0)
        rl = np.maximum(r_omega - rho, 0.0)
        with np.errstate(divide="ignore", invalid="ignore"):
            cz = np.where(rho > 0.0, np.maximum(np.asarray(fz, float), 0.0) / np.where(
                rho > 0.0, rho, 1.0), cz0)
        return rl, rho, cz

    def contact_patch(self, fz, pressure=None):
        """Contact-patch half length a and half width b [m].

        MF 6.1: ``a = R0 (q_ra2 Fz/(Cz R0) + q_ra1 sqrt(Fz/(Cz R0)))``, ``b = w (q_rb2 Fz/(Cz R0)
        + q_rb1 (Fz/(Cz R0))^(1/3))`` (Besselink et al. 2010, eqs. 9-10). MF 5.2: ``a = R0
        (q_a2 Fz/Fz0 + q_a1 sqrt(Fz/Fz0))`` when Q_A1/Q_A2 are given, else the chord of the
        deflected circle ``sqrt(2 R0 rho)`` with ``rho = Fz/Cz``; ``b`` is half the width.
        """
        t = self.tir
        r0 = t["UNLOADED_RADIUS"]
        cz = self.vertical_stiffness(pressure)
        fz = np.maximum(np.asarray(fz, float), 0.0)
        width = self._need("WIDTH")
        if self.version == "5.2":
            if t["Q_A1"] != 0.0 or t["Q_A2"] != 0.0:
                fr = fz / t["FNOMIN"]
                a = r0 * (t["Q_A2"] * fr + t["Q_A1"] * np.sqrt(fr))
            else:
                a = np.sqrt(2.0 * r0 * fz / cz)
            b = np.full_like(fz, 0.5 * width)
            return a, b
        x = fz / (cz * r0)
        a = r0 * (self._need("Q_RA2") * x + self._need("Q_RA1") * np.sqrt(x))
        b = width * (self._need("Q_RB2") * x + self._need("Q_RB1") * np.cbrt(x))
        return a, b
