"""The uneven-terrain FMUs TorqueProfile, WMR3NoSlip, WMR3Kinematics (fast tier).

Checks: fmpy validation with units/ranges; the contract names of INTERFACES.md;
declared feedthrough = the true dependencies (each input nudged, without a
doStep); get/set/serialize FMU state bit for bit; two instances in one process
independent; the library references (reference.csv, computed by a different
integration path: one solve_ivp over the whole interval instead of one per
step); a bad terrain file named in the error; a hand-written CSV terrain
through the FMU system; all three in libcosim, and the .ssp in libcosim vs our
Jacobi to 1e-9 m.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest
from wmr3_fmu_helpers import (
    ROOT,
    WMR3_FMUS,
    checked_description,
    ensure_wmr3_built,
    torque_inputs,
)

from wmr_fmi_tools.bundle import bundled_packages  # noqa: E402
from wmr_fmi_tools.host import Instance, read_csv  # noqa: E402
from wmr_fmi_tools.make_wmr3_references import REFERENCES  # noqa: E402

pytestmark = pytest.mark.fmu

CONTRACT = {
    "TorqueProfile": ["a[1]", "a[3]", "b[1]", "b[3]", "tau[1]", "tau[2]", "tau[3]"],
    "WMR3NoSlip": ["terrain", "k_s", "c_s", "mu", "x_c0", "y_c0", "gamma0", "tau[1]", "tau[3]",
                   "F_dist.x", "F_dist.z", "M_dist.x", "M_dist.z", "x_c", "y_c", "z_c", "gamma",
                   "beta", "alpha", "theta[1]", "theta[3]", "theta_dot[1]", "theta_dot[3]",
                   "delta[1]", "delta[2]", "phi_3", "contact[1].x", "contact[3].z", "com.x",
                   "com.z", "f_r.x", "f_r.z", "n_r.x", "n_r.z", "N[1]", "N[3]",
                   "traction_ratio[1]", "traction_ratio[3]", "valid", "holonomic_residual",
                   "terrain_slope", "terrain_bump_height", "terrain_hill2", "terrain_seed"],
    "WMR3Kinematics": ["terrain", "theta_dot[1]", "theta_dot[2]", "phi_3_dot", "x_c", "gamma",
                       "theta[1]", "delta[1]", "phi_3", "contact[2].y", "holonomic_residual"],
}
#: an operating point away from structural zeros: a bump, torques, a disturbance
NOSLIP_POINT = ({"terrain": "bump", "x_c0": 1.0 / 3.0, "terrain_bump_y": 0.9},
                {**torque_inputs((-4.0, -3.5, 0.3), (0.0, 0.0, 0.0), 0.0), "F_dist.x": 3.0,
                 "F_dist.y": -2.0, "F_dist.z": 1.0, "M_dist.x": 0.5, "M_dist.y": -0.4,
                 "M_dist.z": 0.3})
KIN_POINT = ({"terrain": "lecture", "x_c0": 3.6, "y_c0": 0.73},
             {"theta_dot[1]": -1.0, "theta_dot[2]": -0.9, "phi_3_dot": 0.05})


@pytest.fixture(scope="module")
def fmu_dir() -> Path:
    return ensure_wmr3_built()


@pytest.mark.parametrize("name", WMR3_FMUS)
def test_validates_with_units_and_contract_names(fmu_dir, name):
    root, units, files = checked_description(fmu_dir / f"{name}.fmu")
    if name != "TorqueProfile":  # the terrain FMUs carry the built-in terrains along
        (package,) = bundled_packages(files)  # under the build's own name (two builds apart)
        assert f"resources/{package}/wmr_models/terrain.py" in files
    names = set()
    for sv in root.iter("ScalarVariable"):
        names.add(sv.get("name"))
        typ = sv[0]
        if typ.tag == "Real":
            assert typ.get("unit") in units, sv.get("name")
            if sv.get("causality") == "parameter":
                assert float(typ.get("min")) <= float(typ.get("start")) <= float(typ.get("max"))
        if typ.tag == "String":
            assert sv.get("causality") == "parameter" and sv.get("variability") == "fixed"
    assert set(CONTRACT[name]) <= names, set(CONTRACT[name]) - names


def _dependencies(inst: Instance, inputs: dict) -> dict[str, set[str]]:
    """Which inputs each Real output responds to (nudge each input, no doStep)."""
    real_out = [o for o in inst.outputs if inst.vars[o].type == "Real"]
    inst.set(**inputs)
    base = inst.getv(real_out)
    assert np.all(np.isfinite(base))
    found = {o: set() for o in real_out}
    for u in inst.inputs:
        v = float(inputs.get(u, inst.vars[u].start or 0.0))
        inst.set(**{u: v + 1e-3 * (1.0 + abs(v))})
        pert = inst.getv(real_out)
        inst.set(**{u: v})
        for o, y0, y1 in zip(real_out, base, pert, strict=True):
            if abs(y1 - y0) > 1e-9 * (1.0 + abs(y0)):
                found[o].add(u)
    assert np.array_equal(inst.getv(real_out), base)  # restoring the inputs restores outputs
    return found


@pytest.mark.parametrize("name,point", [("WMR3NoSlip", NOSLIP_POINT),
                                        ("WMR3Kinematics", KIN_POINT)])
def test_declared_dependencies_are_the_true_ones(fmu_dir, name, point):
    params, inputs = point
    inst = Instance(fmu_dir / f"{name}.fmu", "dep", params)
    try:
        inst.set(**inputs)
        assert inst.step(0.05) == 0, inst.messages  # off the rest state
        found = _dependencies(inst, inputs)
        declared = {u.variable.name: {d.name for d in u.dependencies} for u in inst.md.outputs}
        # No output may respond to an input it does not declare (a missing declaration
        # breaks a master's exchange order). A declared one may not show at one point
        # (e.g. f_r.z barely responds to a moment about an axis of symmetry), so the
        # declared set must equal the union of what the outputs of that group show.
        for o, deps in found.items():
            assert deps <= declared[o], (o, deps - declared[o])
        groups: dict[frozenset, set] = {}
        for o, deps in found.items():
            groups.setdefault(frozenset(declared[o]), set()).update(deps)
        for decl, seen in groups.items():
            assert seen == set(decl), (sorted(decl), sorted(seen))
        if name == "WMR3NoSlip":  # tau_rate acts only inside a step
            assert not any("tau_rate[1]" in d for d in found.values())
            assert found["f_r.x"] >= {"tau[1]", "F_dist.x", "M_dist.z"}
    finally:
        inst.close()


def test_torque_profile_has_no_inputs_and_follows_time(fmu_dir):
    inst = Instance(fmu_dir / "TorqueProfile.fmu", "tp", {"a[1]": 1.0, "b[1]": -2.0})
    try:
        assert inst.inputs == []
        assert inst.step(0.25, 2) == 0
        assert inst.get1("tau[1]") == 1.0 - 2.0 * 0.5 and inst.get1("tau_rate[1]") == -2.0
    finally:
        inst.close()


def _outputs(inst: Instance) -> np.ndarray:
    return np.array([float(inst.get1(o)) for o in inst.outputs])


@pytest.mark.parametrize("name,point", [("WMR3NoSlip", NOSLIP_POINT),
                                        ("WMR3Kinematics", KIN_POINT)])
def test_rollback_is_bit_exact(fmu_dir, name, point):
    params, inputs = point
    h = 0.04
    a = Instance(fmu_dir / f"{name}.fmu", "a", params)
    b = Instance(fmu_dir / f"{name}.fmu", "b", params)
    try:
        a.set(**inputs)
        assert a.step(h, 2) == 0
        state = a.fmu.getFMUstate()
        t_saved = a.t
        blob = a.fmu.serializeFMUstate(state)
        assert a.step(h) == 0
        y1 = _outputs(a)
        assert a.step(h) == 0
        y_no_restore = _outputs(a)
        a.fmu.setFMUstate(state)
        a.t = t_saved
        assert a.step(h) == 0
        y2 = _outputs(a)
        assert np.array_equal(y1, y2), np.max(np.abs(y1 - y2))
        assert not np.array_equal(y1, y_no_restore)  # the restore is what makes them equal
        b.fmu.setFMUstate(b.fmu.deSerializeFMUstate(blob))
        b.t = t_saved
        b.set(**inputs)
        assert b.step(h) == 0
        assert np.array_equal(y1, _outputs(b))
    finally:
        a.close()
        b.close()


def test_two_instances_in_one_process_are_independent(fmu_dir):
    """Two WMR3NoSlip instances on different terrains stepped alternately give what each
    gives alone (no shared module state, PITFALL 5), to the bit."""
    p1, u1 = NOSLIP_POINT
    p2 = {"terrain": "incline", "terrain_slope": 0.1}
    u2 = torque_inputs((-2.4, -4.0, 0.0), (0.0, 0.0, -0.08), 0.0)
    h, n = 0.05, 3
    a = Instance(fmu_dir / "WMR3NoSlip.fmu", "a", p1)
    b = Instance(fmu_dir / "WMR3NoSlip.fmu", "b", p2)
    try:
        a.set(**u1)
        b.set(**u2)
        for _ in range(n):
            assert a.step(h) == 0 and b.step(h) == 0
        ya, yb = _outputs(a), _outputs(b)
    finally:
        a.close()
        b.close()
    for params, u, y in ((p1, u1, ya), (p2, u2, yb)):
        c = Instance(fmu_dir / "WMR3NoSlip.fmu", "c", params)
        try:
            c.set(**u)
            assert c.step(h, n) == 0
            assert np.array_equal(_outputs(c), y)
        finally:
            c.close()
    assert ya[0] != yb[0]


@pytest.mark.parametrize("name", WMR3_FMUS)
def test_matches_library_reference(fmu_dir, name):
    """reference.csv comes from the monolithic library path (make_wmr3_references.py).
    Tolerance 1e-7 (scaled by max(1, |ref|)): both integrations run at rtol 1e-9
    (kinematics 1e-10); restarting the solver at each step changes its error only at
    that level (measured 1e-9 m over these runs)."""
    r = REFERENCES[name]
    t_ref, names, ref = read_csv(ROOT / "fmus" / name / "reference.csv")
    inst = Instance(fmu_dir / f"{name}.fmu", "ref", r.params)
    rows = []
    try:
        for k in range(r.n + 1):
            t = k * r.h
            if name == "WMR3NoSlip":
                inst.set(**torque_inputs(r.a, r.b, t))
            elif name == "WMR3Kinematics":
                inst.set(**dict(zip(("theta_dot[1]", "theta_dot[2]", "phi_3_dot"), r.a,
                                    strict=True)))
            rows.append(inst.getv(list(names)))
            if k < r.n:
                assert inst.step(r.h) == 0, inst.messages
    finally:
        inst.close()
    got = np.array(rows)
    err = np.max(np.abs(got - ref) / np.maximum(np.abs(ref), 1.0))
    assert err <= (1e-12 if name == "TorqueProfile" else 1e-7), err


def test_bad_terrain_file_fails_initialization_naming_the_file(fmu_dir, tmp_path):
    from cosim import FMUError

    bad = tmp_path / "bad_grid.csv"
    bad.write_text("y\\x,0,1,2,3,4,5\n0,0,0,0,0,0,0\n1,0,0,0\n")
    inst = Instance(fmu_dir / "WMR3NoSlip.fmu", "bad", initialize=False)
    try:
        inst.slave.setup_experiment(0.0)
        inst.slave.enter_initialization(0.0)
        inst.set(terrain=str(bad))
        with pytest.raises(FMUError):
            inst.slave.exit_initialization(0.0)
        errors = [m for st, _, m in inst.messages if st >= 3]
        assert errors and str(bad) in errors[0] and "line 3" in errors[0], errors
    finally:
        inst.close()


def _ramp_csv(path: Path, slope: float) -> Path:
    xs = np.linspace(-3.0, 3.0, 7)
    ys = np.linspace(-2.0, 6.0, 9)
    lines = ["y\\x," + ",".join(f"{x:g}" for x in xs)]
    lines += [f"{y:g}," + ",".join(repr(float(slope * y)) for _ in xs) for y in ys]
    path.write_text("\n".join(lines) + "\n")
    return path


def test_hand_written_csv_runs_through_the_fmu_system(fmu_dir, tmp_path):
    """The wmr3_noslip system on a hand-written 9-line ramp CSV and on the built-in
    incline of the same slope: the degree-5 spline of linear data is that plane to
    rounding, so the trajectories agree to the integrators' reproducibility (1e-8 m)."""
    from cosim import simulate
    from wmr_apps.systems.wmr3_noslip import wmr3_noslip_system

    ramp = _ramp_csv(tmp_path / "ramp.csv", math.tan(0.1))
    res = {}
    for tag, ter in (("builtin", "incline"), ("file", str(ramp))):
        s = wmr3_noslip_system(fmu_dir)
        s.set_system_parameter("terrain", ter)  # the system parameter (WMR3NoSlip.terrain)
        for k, v in {"a[1]": -2.4, "a[2]": -4.0, "b[3]": -0.08}.items():
            s.set_parameter("TorqueProfile", k, v)
        s.experiment.stop_time, s.experiment.step_size = 0.4, 0.05
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            res[tag] = simulate(s, keep_in_memory=True).data
    for v in ("WMR3NoSlip.x_c", "WMR3NoSlip.y_c", "WMR3NoSlip.z_c"):
        np.testing.assert_allclose(res["file"][v], res["builtin"][v], rtol=0, atol=1e-8)
    assert res["file"]["WMR3NoSlip.y_c"][-1] > 0.01  # it moved


LIBCOSIM_CHILD = r"""
import json, sys, tempfile, zipfile
from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
log_output_level(CosimLogLevel.ERROR)
ssp, T, h = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
d = tempfile.mkdtemp()
zipfile.ZipFile(ssp).extractall(d)
ex = CosimExecution.from_ssp_file(d)
obs = CosimObserver.create_time_series()
ex.add_observer(obs)
idx = ex.slave_index_from_instance_name("WMR3NoSlip")
vrs = {v.name.decode(): v.reference for v in ex.slave_variables(idx)}
out = {}
for name in ("x_c", "y_c", "z_c"):
    obs.start_time_series(idx, vrs[name], CosimVariableType.REAL)
ex.simulate_until(int(round(T * 1e9)))
n = int(round(T / h)) + 1
for name in ("x_c", "y_c", "z_c"):
    t, _, vals = obs.time_series_real_samples(idx, vrs[name], 0, n)
    out[name] = list(vals)
    out["time"] = [x * 1e-9 for x in t]
print(json.dumps(out))
sys.stdout.flush()
__import__("os")._exit(0)
"""


def test_ssp_in_libcosim_equals_our_jacobi(fmu_dir, tmp_path):
    """The same .ssp (obstacle inputs, 10 steps of 20 ms) in libcosim and in our
    Jacobi: WMR3NoSlip's inputs come from TorqueProfile's time-only outputs, so both
    masters feed it the same values; the platform trajectory agrees to 1e-9 m (rounding
    of the ns time grid in libcosim is the only difference)."""
    pytest.importorskip("libcosimpy")
    from cosim import simulate
    from cosim.ssp import write_ssp
    from wmr_apps.systems.wmr3_noslip import wmr3_noslip_system

    s = wmr3_noslip_system(fmu_dir)
    s.set_system_parameter("terrain", "bump")  # the system parameter (WMR3NoSlip.terrain)
    s.set_parameter("WMR3NoSlip", "x_c0", 1.0 / 3.0)
    for k, v in {"a[1]": -4.0, "a[2]": -4.0, "b[3]": 0.0}.items():
        s.set_parameter("TorqueProfile", k, v)
    T, h = 0.2, 0.02
    s.experiment.stop_time, s.experiment.step_size = T, h
    ssp = write_ssp(s, tmp_path / "obstacle.ssp")
    proc = subprocess.run([sys.executable, "-c", LIBCOSIM_CHILD, str(ssp), str(T), str(h)],
                          capture_output=True, text=True, cwd=ROOT, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    lc = json.loads(proc.stdout.strip().splitlines()[-1])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ours = simulate(s, keep_in_memory=True).data
    m = len(lc["time"])
    assert m >= 10
    np.testing.assert_allclose(ours["time"][:m], lc["time"], atol=1e-9)
    for v in ("x_c", "y_c", "z_c"):
        np.testing.assert_allclose(ours[f"WMR3NoSlip.{v}"][:m], lc[v], rtol=0, atol=1e-9)
    assert lc["y_c"][-1] > 0.01


def test_contact_leaving_the_terrain_fails_the_step_naming_the_wheel(fmu_dir):
    """Driving towards the edge x = 4 m of the bump terrain's data: the step that
    starts with a contact within edge_margin (5 cm) of it fails (not a crash), and the
    log names the wheel and its position; the state before stays readable."""
    params = {"terrain": "bump", "x_c0": 3.0, "y_c0": 1.5, "gamma0": 0.0}
    inst = Instance(fmu_dir / "WMR3NoSlip.fmu", "edge", params)
    try:
        inst.set(**torque_inputs((-4.0, -4.0, 0.0), (0.0, 0.0, 0.0), 0.0))
        status, k = 0, 0
        while status <= 1 and k < 40:
            status = inst.step(0.05)
            k += 1
        assert status > 1, "the robot never reached the terrain's edge"
        text = " ".join(m for _, _, m in inst.messages)
        assert "contact of wheel 3" in text and "left the terrain" in text, text
        assert 3.9 < inst.get1("contact[3].x") < 4.0  # the front wheel, at the edge
    finally:
        inst.close()
