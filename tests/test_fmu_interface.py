"""Model description and interface of every built FMU (fmpy reads and validates them).

Checks: fmpy.validation finds no problem; every Real has a unit defined in
UnitDefinitions with a BaseUnit; Real parameters have min/max; every variable
has an explicit variability; the contract names of INTERFACES.md exist; and the
declared output dependencies are the true ones: perturbing each input (without
a doStep) changes exactly the outputs that declare it. That also proves that
feedthrough outputs follow the inputs set just before getReal (no step delay).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import pytest

from wmr_fmi_tools.host import FMU_NAMES, Instance, ensure_built
from wmr_fmi_tools.references import CONTROLLER_INPUTS, SCENARIOS

ROOT = Path(__file__).resolve().parents[1]

pytestmark = pytest.mark.fmu

CONTRACT = {
    "Trajectory": ["shape", "speed", "radius", "x0", "y0", "psi0", "heading", "x_ref", "y_ref",
                   "psi_ref", "vx_ref", "vy_ref", "psi_dot_ref", "ax_ref", "ay_ref",
                   "psi_ddot_ref"],
    "OmniPlatform": ["M_p", "I_p", "I_w", "r", "L[1]", "L[3]", "a[2]", "h_com", "x0", "y0",
                     "psi0", "vx0", "vy0", "psi_dot0", "omega0[1]", "tau[1]", "tau[3]",
                     "F_t[2]", "g_plane.x", "g_plane.y", "F_dist.x", "F_dist.y", "M_dist.z",
                     "x", "y", "psi", "vx", "vy", "psi_dot", "ax", "ay", "psi_ddot",
                     "omega[3]", "v_roll[2]", "v_slide[1]", "f_r.x", "f_r.z", "n_r.z"],
    "WheelTraction": ["r", "model", "mu_peak", "slip_peak", "omega", "v_roll", "N", "F_t",
                      "slip", "mu"],
    "TerrainContact": ["slope", "slope_dir", "M_total", "h_com", "L[1]", "a[3]", "g", "x", "y",
                       "psi", "ax", "ay", "N[1]", "N[3]", "contact[2].z", "com.x", "com.z",
                       "g_plane.x", "g_plane.y", "g_normal"],
    "StabilityMonitor": ["mass", "contact[1].x", "contact[3].z", "com.y", "f_r.z", "n_r.x",
                         "theta[1]", "theta[3]", "xi", "critical_axis", "tipover"],
}
FACE = ["x_ref", "psi_ddot_ref", "x", "psi_dot", "tau[1]", "tau[2]", "tau[3]"]
for _c in ("PIDController", "ComputedTorqueController", "LQRController"):
    CONTRACT[_c] = [*FACE, "Kp", "Kv", "Ki", "tau_max"]
CONTRACT["LtiPdController"] = [*FACE, "tau_max"]


@pytest.fixture(scope="module")
def fmu_dir() -> Path:
    return ensure_built()


def _md_root(path: Path) -> ET.Element:
    with zipfile.ZipFile(path) as zf:
        return ET.fromstring(zf.read("modelDescription.xml"))


@pytest.mark.parametrize("name", FMU_NAMES)
def test_validates_and_has_units_ranges_variability(fmu_dir, name):
    from fmpy.validation import validate_fmu

    path = fmu_dir / f"{name}.fmu"
    assert validate_fmu(str(path)) == []
    root = _md_root(path)
    units = {u.get("name"): u for u in root.iter("Unit")}
    assert all(u.find("BaseUnit") is not None for u in units.values())
    n_real = 0
    for sv in root.iter("ScalarVariable"):
        typ = sv[0]
        assert sv.get("variability") in {"fixed", "tunable", "continuous", "discrete"}, sv.attrib
        if typ.tag == "Real":
            n_real += 1
            assert typ.get("unit") in units, sv.get("name")
            if sv.get("causality") == "parameter":
                lo, hi = float(typ.get("min")), float(typ.get("max"))
                assert lo <= float(typ.get("start")) <= hi, sv.get("name")
    assert n_real > 0
    names = {sv.get("name") for sv in root.iter("ScalarVariable")}
    assert set(CONTRACT[name]) <= names, set(CONTRACT[name]) - names
    # every output is an initial unknown; the capability flags are set
    outputs = [u.get("index") for u in root.find("ModelStructure/Outputs")]
    initial = [u.get("index") for u in root.find("ModelStructure/InitialUnknowns")]
    assert outputs == initial
    cs = root.find("CoSimulation")
    assert cs.get("canGetAndSetFMUstate") == "true"
    assert cs.get("canSerializeFMUstate") == "true"
    assert cs.get("canInterpolateInputs") == "false"  # PITFALL 10


#: generic operating points (no structural zeros) for the dependency test
OPERATING = {
    "WheelTraction": ({"model": 0}, {"omega": 9.0, "v_roll": 0.8, "N": 120.0, "v_lat": 0.05}),
    "TerrainContact": (SCENARIOS["TerrainContact"].params,
                       {"x": 0.3, "y": -0.2, "psi": 0.4, "ax": 0.5, "ay": -0.3}),
    "OmniPlatform": (SCENARIOS["OmniPlatform"].params,
                     SCENARIOS["OmniPlatform"].inputs(0.37)),
    "PIDController": ({"Ki": 2.0}, CONTROLLER_INPUTS(0.3)),
    "ComputedTorqueController": ({}, CONTROLLER_INPUTS(0.3)),
    "LQRController": ({}, CONTROLLER_INPUTS(0.3)),
    "LtiPdController": ({}, CONTROLLER_INPUTS(0.3)),
    "StabilityMonitor": ({}, {**SCENARIOS["StabilityMonitor"].inputs(0.3), "n_r.x": 3.0,
                              "n_r.y": -2.0, "contact[2].z": 0.01, "contact[1].y": 0.02,
                              "contact[2].x": -0.24, "contact[3].y": -0.42,
                              "contact[1].z": -0.015}),
    "Trajectory": ({"shape": 2}, {}),
}


@pytest.mark.parametrize("name", FMU_NAMES)
def test_declared_dependencies_are_the_true_ones(fmu_dir, name):
    params, inputs = OPERATING[name]
    inst = Instance(fmu_dir / f"{name}.fmu", "dep", params)
    try:
        if name in ("PIDController", "LQRController", "OmniPlatform", "LtiPdController"):
            inst.set(**inputs)
            assert inst.step(0.05, 3) == 0  # move off the initial state (integrals, motion)
        inst.set(**inputs)
        real_out = [o for o in inst.outputs if inst.vars[o].type == "Real"]
        base = inst.getv(real_out)
        found = {o: set() for o in real_out}
        for u in inst.inputs:
            value = float(inputs.get(u, inst.vars[u].start or 0.0))
            du = 1e-3 * (1.0 + abs(value))
            inst.set(**{u: value + du})
            pert = inst.getv(real_out)
            inst.set(**{u: value})
            for o, y0, y1 in zip(real_out, base, pert, strict=True):
                if abs(y1 - y0) > 1e-9 * (1.0 + abs(y0)):
                    found[o].add(u)
        assert all(math.isfinite(v) for v in base)
        declared = {u.variable.name: {d.name for d in u.dependencies} for u in inst.md.outputs}
        for o in real_out:
            if name == "StabilityMonitor":
                # theta[i] also depends on the third contact, and xi on the contacts off
                # the critical axis, but only through the orientation test and the min
                # (discrete switches a small perturbation does not show): declared anyway
                assert found[o] <= declared[o]
                assert all(d.startswith("contact[") for d in declared[o] - found[o]), o
                assert len(declared[o] - found[o]) == 3, o
                continue
            assert found[o] == declared[o], (o, found[o] ^ declared[o])
        # the state outputs (no dependencies) exist where the contract has them
        if name == "OmniPlatform":
            assert declared["x"] == set() and declared["omega[1]"] == set()
            assert "F_t[1]" in declared["ax"]
    finally:
        inst.close()
