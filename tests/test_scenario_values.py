"""A value is written once: per scenario file, and per system (system parameters).

- No scenario TOML names the same physical value twice: two keys of ``[parameters]``
  (or ``[sweep] parameters``) with the same variable name (``terrain`` and
  ``TorusContact1.terrain``, ``OmniPlatform.h_com`` and ``TerrainContact.h_com``) are
  the same value written twice; a planted duplicate shows that the check fails.
- Every scenario's keys apply to its system as written (a key naming a variable bound
  to a system parameter is refused, so the file cannot bypass the one value).
- ``terrain`` (and a shape parameter) set once reaches every uneven-terrain FMU of
  both robot systems, in our master and in libcosim: WMR3NoSlip's contact points lie on
  the library's terrain (``wmr_models.terrain.load_terrain`` with the same values; the
  independent reference) to 1e-9 m; in wmr3_compliant the TorusContacts' contact points
  lie on it too, and their gaps at t = 0 are the springs' static deflections, loads that
  add up to the weight (WMR3Platform placed the robot at rest on its springs on the same
  terrain: on the plane the gaps would be off by the terrain height, 0.04-0.2 m here).
  libcosim's samples lie on the library's terrain in the same way, and equal ours
  (libcosim's exchange, ``exchange="direct"``) to 1e-9 m: every sample of the no-slip
  system, the initial ones of the compliant system (two initialization passes, as in
  tests/test_cosim_compliant.py, which compares its dynamics; TorusContact's outputs
  feed through and libcosim reports them about one exchange later, measured: its
  sample k is within 3e-9 m of our sample k - 1).
"""

from __future__ import annotations

import importlib.util
import math
import tomllib
from pathlib import Path

import numpy as np
import pytest
from system_param_tools import run_tool

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = sorted((ROOT / "scenarios").glob("*.toml"))


def written_twice(doc: dict) -> dict[str, list[str]]:
    """The variable names a scenario document writes more than once: {name: [keys]}."""
    keys = list(doc.get("parameters", {})) + list(doc.get("sweep", {}).get("parameters", []))
    by_var: dict[str, list[str]] = {}
    for k in keys:
        by_var.setdefault(k.split(".", 1)[-1], []).append(k)
    return {v: ks for v, ks in by_var.items() if len(ks) > 1}


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_no_scenario_writes_a_value_twice(path):
    assert written_twice(tomllib.loads(path.read_text())) == {}


def test_a_planted_duplicate_is_found():
    text = (ROOT / "scenarios" / "wmr3_compliant_incline.toml").read_text()
    planted = text.replace('terrain = "incline"\n',
                           'terrain = "incline"\n"TorusContact1.terrain" = "incline"\n')
    assert planted != text
    assert written_twice(tomllib.loads(planted)) == {
        "terrain": ["terrain", "TorusContact1.terrain"]}
    omni = (ROOT / "scenarios" / "omni3_curve_stability.toml").read_text()
    planted = omni.replace("h_com = 0.5\n", 'h_com = 0.5\n"TerrainContact.h_com" = 0.5\n')
    assert "h_com" in written_twice(tomllib.loads(planted))


@pytest.mark.fmu
@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_scenario_keys_apply_to_their_system(path):
    from cosim.scenario import apply_overrides, load_scenario
    from cosim.ssp import read_ssp

    sc = load_scenario(path)
    system = read_ssp(sc.ssp)
    apply_overrides(system, sc.parameters, {})
    for name in sc.sweep.get("parameters", []):
        apply_overrides(system, {name: sc.sweep["values"][0]}, {})
    for key in sc.parameters:  # a bare key is a system parameter of this system
        assert "." in key or key in system.parameter_names(), key


# ------------------------------------------------------------- terrain set once
HILL1 = 0.25  # not the default 0.2: the shape parameter must travel too
SET = {"terrain": "two-hills", "terrain_hill1": HILL1}
START = {"x_c0": 0.5, "y_c0": 2.5, "gamma0": math.pi / 2}  # on the hill's flank
CASES = {
    "wmr3_compliant": ("WMR3Platform", 5e-5, 4,
                       [f"TorusContact{i}.{v}" for i in (1, 2, 3) for v in ("p.x", "p.y", "p.z",
                                                                            "gap")]),
    "wmr3_noslip": ("WMR3NoSlip", 0.02, 2,
                    [f"WMR3NoSlip.contact[{i}].{c}" for i in (1, 2, 3) for c in "xyz"]),
}
_LC = importlib.util.find_spec("libcosimpy") is not None


def _written(name: str, tmp_path: Path) -> Path:
    from cosim.scenario import apply_overrides
    from cosim.ssp import read_ssp, write_ssp

    body, h, n, _ = CASES[name]
    system = read_ssp(ROOT / "build" / "systems" / f"{name}.ssp")
    system.experiment.step_size, system.experiment.stop_time = h, n * h  # libcosim's run
    apply_overrides(system, {**SET, **{f"{body}.{k}": v for k, v in START.items()}}, {})
    return write_ssp(system, tmp_path / f"{name}.ssp")


def _contacts(d: dict, name: str, k: int) -> list[tuple[float, float, float]]:
    if name == "wmr3_compliant":
        return [tuple(d[f"TorusContact{i}.p.{c}"][k] for c in "xyz") for i in (1, 2, 3)]
    return [tuple(d[f"WMR3NoSlip.contact[{i}].{c}"][k] for c in "xyz") for i in (1, 2, 3)]


def _check_on_terrain(d: dict, name: str) -> None:
    from wmr_models.terrain import load_terrain

    terrain = load_terrain("two-hills", {"terrain_hill1": HILL1})
    default = load_terrain("two-hills", {})
    for k in range(len(d[CASES[name][3][0]])):
        for x, y, z in _contacts(d, name, k):
            assert abs(z - terrain.height(x, y)) < 1e-9, (name, k, x, y, z)
    heights = [terrain.height(x, y) for x, y, _ in _contacts(d, name, 0)]
    assert max(heights) > 0.04  # not the plane
    assert max(abs(h - default.height(x, y)) for h, (x, y, _) in
               zip(heights, _contacts(d, name, 0), strict=True)) > 1e-3  # hill1 = 0.25 arrived
    if name == "wmr3_compliant":
        # WMR3Platform starts at rest on its contact springs on *its* terrain; on the same
        # terrain as the TorusContacts, each gap is the static deflection of a spring that
        # carries about a third of the weight: N_i = -k_n gap_i (gap rate 0) and the loads
        # add up to m g within 3 % (the hill tilts the normals by a few degrees). A platform
        # on another terrain (hill1 moves the heights by > 1 mm) misses this by > 100 N.
        from wmr_apps.systems.wmr3_parts import ROBOT_MASS
        from wmr_models.compliant_contact import ContactLaw
        from wmr_models.constants import G_EARTH

        k_n = ContactLaw().k_n
        loads = [-k_n * d[f"TorusContact{i}.gap"][0] for i in (1, 2, 3)]
        assert all(0 < n_i < ROBOT_MASS * G_EARTH for n_i in loads), loads
        assert abs(sum(loads) - ROBOT_MASS * G_EARTH) < 0.03 * ROBOT_MASS * G_EARTH, loads


@pytest.mark.fmu
@pytest.mark.parametrize("name", sorted(CASES))
def test_terrain_set_once_reaches_every_fmu_in_our_master(name, tmp_path):
    _, h, n, signals = CASES[name]
    got = run_tool("ours", _written(name, tmp_path), n * h, h, signals, init_passes=2)
    assert got["ok"], got["error"]
    _check_on_terrain(got, name)


@pytest.mark.fmu
@pytest.mark.skipif(not _LC, reason="libcosimpy not installed")
@pytest.mark.parametrize("name", sorted(CASES))
def test_terrain_set_once_reaches_every_fmu_in_libcosim(name, tmp_path):
    _, h, n, signals = CASES[name]
    ssp = _written(name, tmp_path)
    lc = run_tool("libcosim", ssp, n * h, h, signals)
    assert lc["ok"], lc["error"]
    _check_on_terrain(lc, name)
    compliant = name == "wmr3_compliant"
    ours = run_tool("ours", ssp, n * h, h, signals, init_passes=2 if compliant else 1)
    m = 1 if compliant else len(lc[signals[0]])  # module docstring: the initial values
    assert len(lc[signals[0]]) >= n
    for s in signals:
        np.testing.assert_allclose(lc[s][:m], ours[s][:m], rtol=0, atol=1e-9, err_msg=s)


@pytest.mark.fmu
def test_built_files_carry_the_bindings_in_both_forms():
    """omni3_flat.ssp (for libcosim / Ecos): bindings in the annotation; omni3_flat_io.ssp
    (system connectors, for fmu-manipulation-toolbox): SSP 1.0 connections. Both are
    schema-valid and read back to the same system parameters."""
    import zipfile

    from cosim.ssp import read_ssp, validate_ssd

    forms = {}
    for name in ("omni3_flat", "omni3_flat_io"):
        p = ROOT / "build" / "systems" / f"{name}.ssp"
        assert validate_ssd(p) == []
        ssd = zipfile.ZipFile(p).read("SystemStructure.ssd").decode()
        forms[name] = ('<ssd:Connection startConnector="M_p" endElement="TerrainContact" '
                       'endConnector="M_total" />' in ssd,
                       '<cosim:Bind parameter="M_p" element="TerrainContact" '
                       'connector="M_total" />' in ssd)
        s = read_ssp(p)
        forms[name] += (s.parameter_values["M_p"], tuple(s.bound_to("M_p")))
    assert forms["omni3_flat"][:2] == (False, True)
    assert forms["omni3_flat_io"][:2] == (True, False)
    from wmr_models.omni import LECTURE_ROBOT

    assert forms["omni3_flat"][2:] == forms["omni3_flat_io"][2:] == (
        LECTURE_ROBOT.inertia.M_p,
        ("OmniPlatform.M_p", "TerrainContact.M_total", "StabilityMonitor.mass"))
