"""Three-wheeled robot with torus wheels on uneven terrain (lecture 3): the package.

The robot of Chakraborty & Ghosal (2004/2005) as the lecture describes it: a
rigid triangular platform on three torus wheels (r1 = 0.05 m, r2 = 0.25 m).
Rear wheels 1 (right) and 2 (left): actuated rotation theta_i and passive
lateral tilt delta_i; front wheel 3: actuated steering phi_3 and free rolling
theta_3. Rear axle 1 m, front wheel centre 1 m ahead of the axle middle,
platform centre at the centroid of the three wheel centres C1, C2, C3.

Coordinates (27, the lecture's count)
-------------------------------------
``x = (x_c, y_c, z_c, gamma, beta, alpha, theta_1, theta_2, theta_3,
delta_1, delta_2, phi_3, q_1, q_2, q_3)`` with q_i = (u_wi, v_wi, u_gi, v_gi,
psi_i) the Montana contact coordinates of wheel i (:mod:`wmr_models.contact`,
surface 1 = the wheel's :class:`~wmr_models.surfaces.Torus`, surface 2 = the
ground). (gamma, beta, alpha) are ZYX Euler angles of the platform,
R_p = Rz(gamma) Ry(beta) Rx(alpha). The first 12 are the "body" coordinates;
their rates s = x'[0:12] are the body rates.

Frame chain of each wheel (modelling choices the notes leave open)
------------------------------------------------------------------
* Platform frame {p}: origin at the centroid, x_p forward (towards the front
  wheel), y_p left, z_p up. Wheel centres in {p}: C1 = (-1/3, -1/2, 0),
  C2 = (-1/3, +1/2, 0), C3 = (2/3, 0, 0) m (wheel 1 on the right, as the
  lecture's initial contact points u_g1 = 4.089 > u_g2 = 3.1 with the robot
  heading +y imply).
* The tilt and steering axes pass through the wheel centres, so the centres
  are platform points and the lecture's holonomic constraints
  |C_i - C_j| = l_ij hold for a rigid platform (no link offsets; the "links"
  and actuator bodies of the lecture's energy are not modelled).
* Wheel frame {w} (the torus' own frame, axle = x_w): upright and unsteered,
  x_w = -y_p, y_w = x_p, z_w = z_p, i.e. R0 = Rz(-pi/2). Then with the robot
  heading +y of {0} the contact is at (u_w, v_w, psi) = (pi/2, 3 pi/2, +-pi),
  the lecture's initial values, and theta_i' < 0 drives the robot forward
  (theta' = -1 rad/s gives 0.3 m/s), as the lecture's inputs imply.
* Rear wheel i: R_wi = R_p Rx(delta_i) R0 Rx(theta_i): tilt about the
  platform's forward axis x_p through C_i, then spin about the tilted axle.
  Front wheel: R_w3 = R_p Rz(phi_3) R0 Rx(theta_3): steering about z_p
  through C3, then free spin.

Constraints
-----------
* Holonomic (18): for each wheel the pose from the chain (platform + joints)
  equals the pose from its contact coordinates,
  ``relative_pose(torus, ground, q_i)`` (3 position + 3 orientation
  equations). They imply the lecture's three distance constraints, which
  :func:`distance_residuals` evaluates from the contact coordinates alone.
* No slip (9): the velocity of each wheel's material point at its contact
  P_i is zero, v_Ci + omega_wi x (P_i - C_i) = 0 (v_x = v_y = 0 and the
  contact condition v_z = 0). Linear in s: A(x) s = 0, A is 9 x 12.

Kinematics (index reduction)
----------------------------
The holonomic constraints are used differentiated: at each instant the no-slip
system A s = 0 is solved for the 9 unknown body rates (direct: given
theta_1', theta_2', phi_3'; inverse: given x_c', y_c', gamma'), and the
contact-coordinate rates follow from Montana's pure-rolling equations with
each wheel's angular velocity (:func:`wmr_models.contact.rolling_rates`).
That is an ODE in all 27 coordinates; it is integrated with ``solve_ivp``
(DOP853, rtol 1e-10 by default). Optionally (``project=True``) the state is
projected back onto the holonomic constraints at every output time
(minimum-norm Gauss-Newton on the 18 residuals, keeping the three driven
coordinates fixed); without it the drift is the integrator's error only
(typically < 1e-9 m over 20 s, measured in the tests).

Slip check (independent of the solve): the chain pose of each wheel is
differentiated numerically along x' (4th-order central difference,
:func:`wmr_models.contact.pose_rate`) and the velocity of its material point
at the contact point f_g(u_gi, v_gi) is reported.

Inverse kinematics (given x_c', y_c', gamma'): the steering axis passes
through the front wheel's centre, so the 3 x 3 map from the actuator rates to
the planar twist is nearly singular in phi_3' and its exact inverse is
unstable where the steering's zero dynamics is (its time constant changes sign
along a path); the requested twist fixes the steering *angle*. We use a
zero-slip, index-reduced formulation with a Baumgarte law on the twist error
and a feed-forward of the steering's direct effect (:func:`inverse_state_rate`);
from a consistent start the twist is then tracked to about 4e-7 (m/s, rad/s)
(the plain Baumgarte law on the steering consistency alone: 1.4e-4) while the
no-slip and holonomic constraints hold exactly.

Initial conditions (:func:`consistent_state`): x_c, y_c, gamma (and the joint
angles, default 0) are chosen; z_c, beta, alpha and the 15 contact coordinates
follow from the 18 holonomic equations (``scipy.optimize.least_squares``).

Modules (each imports only from those above it)
-----------------------------------------------
* :mod:`~wmr_models.wmr3.geometry`: state layout (:data:`IX`), geometry, chain
  and contact poses;
* :mod:`~wmr_models.wmr3.constraints`: holonomic and no-slip constraints, the
  rates they give, consistent states;
* :mod:`~wmr_models.wmr3.kinematics`: kinematics runs, direct kinematics;
* :mod:`~wmr_models.wmr3.inverse`: inverse kinematics;
* :mod:`~wmr_models.wmr3.dynamics`: the no-slip dynamics (mass model, rates,
  contact loads, energy);
* :mod:`~wmr_models.wmr3.outputs`: every output at one instant;
* :mod:`~wmr_models.wmr3.dynamics_run`: dynamics runs with tip-over stability;
* :mod:`~wmr_models.wmr3.stepping`: the model stepped in time (FMUs).

The names most callers need are re-exported here.
"""

from wmr_models.constants import G_EARTH
from wmr_models.wmr3.constraints import (
    body_rates,
    consistent_state,
    distance_residuals,
    holonomic_residuals,
    project_state,
    slip_velocities,
    state_rate,
)
from wmr_models.wmr3.dynamics import WMR3Inertia, dynamics_rhs
from wmr_models.wmr3.dynamics_run import MEASURED_RTF, DynamicsRun, simulate_dynamics
from wmr_models.wmr3.geometry import (
    ACTUATED,
    IX,
    N_STATE,
    PLANAR,
    ContactGeometry,
    WheelGeometry,
    WMR3Geometry,
    chain_wheel_pose,
    contact_points,
    platform_rotation,
    wheel_contact_geometry,
)
from wmr_models.wmr3.inverse import (
    InverseRates,
    consistent_inverse_state,
    inverse_state_rate,
    simulate_inverse_kinematics,
)
from wmr_models.wmr3.kinematics import KinematicsRun, simulate_direct_kinematics

__all__ = [
    "ACTUATED",
    "G_EARTH",
    "IX",
    "MEASURED_RTF",
    "N_STATE",
    "PLANAR",
    "ContactGeometry",
    "DynamicsRun",
    "InverseRates",
    "KinematicsRun",
    "WMR3Geometry",
    "WMR3Inertia",
    "WheelGeometry",
    "body_rates",
    "chain_wheel_pose",
    "consistent_inverse_state",
    "consistent_state",
    "contact_points",
    "distance_residuals",
    "dynamics_rhs",
    "holonomic_residuals",
    "inverse_state_rate",
    "platform_rotation",
    "project_state",
    "simulate_direct_kinematics",
    "simulate_dynamics",
    "simulate_inverse_kinematics",
    "slip_velocities",
    "state_rate",
    "wheel_contact_geometry",
]
