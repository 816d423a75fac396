"""Index layout of the full vehicle's flat state, input, auxiliary and output arrays.

Corners are ordered front-left, front-right, rear-left, rear-right (``fl fr rl rr``); per-corner
blocks hold four consecutive values ``a[BLOCK + i]``. The parameters are not indexed: they are
the named fields of a record (:mod:`vehdyn.full_vehicle.packing`).
"""

from __future__ import annotations

CORNERS = ("fl", "fr", "rl", "rr")

# ---------------------------------------------------------------- state vector ---------
S_X = 0  # earth-fixed X of the CG [m]
S_Y = 1  # earth-fixed Y of the CG [m]
S_PSI = 2  # yaw angle [rad]
S_Z = 3  # heave of the roll-axis point under the sprung CG from static equilibrium [m]
S_PHI = 4  # roll angle of the sprung mass [rad] (ISO: left side up positive)
S_THETA = 5  # pitch angle of the sprung mass [rad] (ISO: nose down positive)
S_U = 6  # longitudinal velocity (vehicle frame) [m/s]
S_V = 7  # lateral velocity (vehicle frame) [m/s]
S_W = 8  # heave velocity [m/s]
S_P = 9  # roll rate [rad/s]
S_Q = 10  # pitch rate [rad/s]
S_R = 11  # yaw rate [rad/s]
S_ZU = 12  # 4 unsprung vertical displacements from static [m]
S_ZUD = 16  # 4 unsprung vertical velocities [m/s]
S_OMEGA = 20  # 4 wheel spin rates [rad/s]
S_KAPPA = 24  # 4 transient longitudinal slips [-]
S_TANA = 28  # 4 transient lateral slips tan(alpha) [-]
S_PI = 32  # integral of the speed error of the speed-holding driver [m]
N_STATE = 33

# The parameters are named fields of one record: see vehdyn.full_vehicle.packing.

# ---------------------------------------------------------------- inputs ---------------
I_DELTA = 0  # mean front road-wheel angle [rad]
I_DRIVE = 1  # scripted total drive torque [N m]
I_BRAKE = 2  # scripted total brake torque [N m]
I_DELTA_L = 3  # front-left, front-right and rear road-wheel angles [rad]
I_DELTA_R = 4
I_DELTA_REAR = 5
I_COS_L = 6  # cos and sin of the three angles: (cos, sin) pairs for left, right, rear
I_SIN_L = 7
I_V_TARGET = 12  # target speed of the speed driver [m/s]
I_A_TARGET = 13  # the target's acceleration over the step [m/s^2] (feed-forward)
N_INPUT = 14

# ---------------------------------------------------------------- auxiliary outputs ----
A_AX = 0
A_AY = 1
A_AZ = 2
A_BETA = 3
A_SPEED = 4
A_WIND_SPEED = 5
A_WIND_BETA = 6
A_WIND_FY = 7
A_WIND_N = 8
A_WIND_FX = 9
A_WIND_FZ = 10
A_DRIVE = 11
A_BRAKE = 12
A_SUSP_ROLL = 13
A_DELTA_L = 14
A_DELTA_R = 15
A_DELTA_REAR = 16
AC_FZ = 17  # 4 tire loads
AC_FX = 21  # 4 longitudinal forces, wheel frame
AC_FY = 25  # 4 lateral forces, wheel frame
AC_MZ = 29  # 4 aligning moments
AC_ALPHA = 33  # 4 slip angles
AC_KAPPA = 37  # 4 longitudinal slips
AC_MU = 41  # 4 adhesion factors
AC_GAP = 45  # 4 tire-road gaps (>0 lifted)
AC_ZROAD = 49  # 4 road heights
AC_GAMMA = 53  # 4 inclination (camber) angles, ISO-W [rad]
AC_FSUSP = 57  # 4 suspension forces at the wheels (spring + damper, up on the body) [N]
A_AERO_MX = 61  # aerodynamic roll moment about the roll axis [N m]
A_AERO_MY = 62  # aerodynamic pitch moment about the sprung CG [N m]
N_AUX = 63

# ---------------------------------------------------------------- output row -----------
O_T = 0
O_STATE = 1
O_AUX = O_STATE + N_STATE
O_SW = O_AUX + N_AUX
O_AFS = O_SW + 1
O_DELTA = O_SW + 2
N_OUT_COLS = O_SW + 3

# ---------------------------------------------------------------- status codes ---------
STATUS_OK = 0
STATUS_WHEEL_LIFT = 1
STATUS_ROLLOVER = 2
STATUS_SPIN_OUT = 3
STATUS_NAN = 4
STATUS_DIVERGENCE = 5
STATUS_ROAD_END = 6
STATUS_NAMES = {
    STATUS_WHEEL_LIFT: "wheel_lift",
    STATUS_ROLLOVER: "rollover",
    STATUS_SPIN_OUT: "spin_out",
    STATUS_NAN: "nan",
    STATUS_DIVERGENCE: "divergence",
    STATUS_ROAD_END: "road_end",
}

METHOD_RK4 = 0
METHOD_SIE = 1
