"""WMR3NoSlip.fmu's ``contact[i].x/.y/.z`` outputs against the library's contact points
(fast tier).

The FMU starts on the two-hills terrain (hill 1 at 0.25 m, not the default) on
the hill's flank and is driven for 2 steps of 20 ms with constant torques. The
reference is the library itself in this process: the initial state of
:func:`wmr_models.wmr3.stepping.initial_state` and two
:func:`~wmr_models.wmr3.stepping.advance` steps (the FMU's defaults are the
library's records: ``WMR3Geometry()``, ``WMR3Inertia()``), with the contact
points of :func:`wmr_models.wmr3.outputs.state_outputs`, wheel by wheel and
coordinate by coordinate. Tolerances: 1e-12 m at t = 0 (the same
computation), 1e-7 m after the steps (both integrate with DOP853 at rtol 1e-9;
the FMU passes the solver's proposed first step on, the reference does not, so
they agree to the solver's tolerance, about 1e-9 of the 0.01-m scale of the
motion, not bit for bit); a swapped wheel or coordinate is off by 0.5 m or more.
Independent of both: every contact point lies on the terrain, z = height(x, y)
to 1e-9 m.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from wmr_fmi_tools.host import Instance, ensure_built
from wmr_models.terrain import load_terrain
from wmr_models.wmr3.dynamics import WMR3Inertia
from wmr_models.wmr3.geometry import WMR3Geometry
from wmr_models.wmr3.outputs import state_outputs
from wmr_models.wmr3.stepping import advance, initial_state

pytestmark = pytest.mark.fmu

SHAPE = {"terrain_hill1": 0.25}
START = {"terrain": "two-hills", **SHAPE, "x_c0": 0.5, "y_c0": 2.5, "gamma0": math.pi / 2}
TAU = (1.5, 1.0, 0.2)
H, STEPS = 0.02, 2
NAMES = [f"contact[{i}].{c}" for i in (1, 2, 3) for c in "xyz"]


def test_contact_outputs_are_the_library_contact_points():
    inst = Instance(ensure_built() / "WMR3NoSlip.fmu", "contacts", start=START)
    try:
        got = [inst.getv(NAMES).reshape(3, 3)]
        inst.set(**{f"tau[{i + 1}]": t for i, t in enumerate(TAU)})
        for _ in range(STEPS):
            assert inst.step(H) == 0
            got.append(inst.getv(NAMES).reshape(3, 3))
    finally:
        inst.close()
    geom, inertia = WMR3Geometry(), WMR3Inertia()
    ground = load_terrain("two-hills", SHAPE)
    X = initial_state(geom, ground, START["x_c0"], START["y_c0"], START["gamma0"])
    want = [state_outputs(geom, ground, inertia, X).contacts]
    for k in range(STEPS):
        X, _ = advance(geom, ground, inertia, k * H, X, H, TAU)
        want.append(state_outputs(geom, ground, inertia, X).contacts)
    np.testing.assert_allclose(got[0], want[0], rtol=0, atol=1e-12)
    for k in range(1, STEPS + 1):
        np.testing.assert_allclose(got[k], want[k], rtol=0, atol=1e-7, err_msg=f"step {k}")
    assert np.max(np.abs(got[-1] - got[0])) > 1e-4  # the robot moved: the check can fail
    for P in got:
        for x, y, z in P:
            assert abs(z - ground.height(x, y)) < 1e-9
    assert max(ground.height(x, y) for x, y, _ in got[0]) > 0.04  # on the hill, not a plane
