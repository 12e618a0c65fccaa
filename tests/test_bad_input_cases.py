"""Bad parameters of the monolithic ``wmr-cases``: refused before anything runs.

Every case's parameters pass :func:`wmr_apps.cases.limits.check_params`
(physical ranges, finite numbers, known choices). Each bad ``--set`` must give
exit status 2 and one ``error:`` line naming the case or key and the range,
no traceback, nothing written (not even the output folder), no temp left
(``badinput_fixtures.harness``). The ranges themselves are physics, not
code output: masses, radii, time spans and step counts positive, friction
and gains non-negative, slip peak in (0, 1], B-spline degree 1..5.
"""

from __future__ import annotations

import pytest
from badinput_fixtures.harness import Box, check_cli, interrupt_once_started

from wmr_apps.cases import all_cases, coerce_params
from wmr_apps.cases.cli import main
from wmr_apps.cases.limits import RANGES

# (id, case, --set items, culprits)
CASES = [
    ("unknown-case", "nope", [], ["unknown case 'nope'"]),
    ("unknown-parameter", "wmr3-dynamics", ["nope=1"], ["no parameter 'nope'", "allowed"]),
    ("not-a-number", "wmr3-dynamics", ["t_end=abc"], ["t_end", "expected float"]),
    ("no-equals", "wmr3-dynamics", ["t_end"], ["--set", "key=value"]),
    ("negative-friction", "wmr3-dynamics", ["mu=-0.5"], ["wmr3-dynamics", "mu = -0.5", ">= 0"]),
    ("negative-time", "wmr3-stability-plane", ["t_end=-1"], ["t_end = -1.0", "> 0"]),
    ("one-output-point", "wmr3-direct-kinematics", ["n_out=1"], ["n_out = 1", ">= 2"]),
    ("nan", "torus-single-dynamics", ["mass=nan"], ["mass = nan", "not finite"]),
    ("inf", "omni-line-pid", ["tau_max=inf"], ["tau_max = inf", "not finite"]),
    ("zero-mass", "omni-circle-model-based", ["M_p=0"], ["M_p = 0.0", "> 0"]),
    ("slip-peak", "omni-circle-model-based", ["slip_peak=2"], ["slip_peak", "<= 1"]),
    ("controller", "omni-line-pid", ["controller=bogus"], ["controller = 'bogus'", "pid"]),
    ("mu-peaks-list", "omni-mu-sweep", ["mu_peaks=0.8,-1"], ["mu_peaks = -1.0", "> 0"]),
    ("spline-degree", "torus-single-dynamics", ["degree=7"], ["degree = 7", "<= 5"]),
    ("workers", "omni-mu-sweep", ["workers=0"], ["workers = 0", ">= 1"]),
    ("negative-seed", "wmr3-dynamics", ["seed=-3"], ["seed = -3", ">= 0"]),
    ("slope", "wmr3-stability-incline", ["slope_rad=2"], ["slope_rad = 2.0", "< 1.5708"]),
    ("tilt", "torus-single-dynamics", ["tilt0=-2"], ["tilt0 = -2.0"]),
]


@pytest.mark.parametrize("case, sets, culprits", [c[1:] for c in CASES],
                         ids=[c[0] for c in CASES])
def test_bad_case_parameter(box: Box, capsys, case, sets, culprits):
    argv = ["run", case, "--out", box.out] + [a for s in sets for a in ("--set", s)]
    check_cli(box, capsys, main, argv, 2, *culprits)
    assert not box.out.exists()  # refused before anything ran


def test_out_names_an_existing_file(box: Box, capsys):
    box.out.write_text("keep me\n")
    code = main(["run", "wmr3-dynamics", "--out", str(box.out)])
    err = capsys.readouterr().err
    assert code == 2 and "--out" in err and "not a folder" in err
    assert box.out.read_text() == "keep me\n"


def test_every_default_is_in_range():
    """The control: every case's own defaults pass the ranges (no range is too tight)."""
    for case in all_cases().values():
        coerce_params(case, {})


def test_ranges_name_real_parameters():
    """Every range names a parameter some case has (no dead entries)."""
    keys = {k for case in all_cases().values() for k in case.defaults}
    assert set(RANGES) <= keys, sorted(set(RANGES) - keys)


def test_failed_case_is_one_line_with_partial_summary(box: Box, capsys):
    """A case that fails while running (300 N m drive the robot off its terrain within
    2 s): exit 1, one error line naming the case and the error, the summary on disk with
    status "failed". (A missing terrain file is invalid input, refused before the run:
    tests/test_bad_input_terrain.py.)"""
    res = check_cli(box, capsys, main, ["run", "wmr3-tipover-point", "--out", box.out,
                                        "--set", "torque=300", "--set", "roughness=0.0",
                                        "--set", "t_end=2.0",
                                        "--set", "n_out=5"], 1,
                    "wmr3-tipover-point", "OutOfTerrainError")
    assert res.summary["status"] == "failed" and "OutOfTerrainError" in res.summary["error"]


def test_interrupted_case_says_so(box: Box):
    """SIGINT while a case integrates: exit 130, summary.json ``status: "interrupted"``."""
    import json

    # a 600 s straight line (about a minute of integration): the interrupt always comes
    # while it integrates; a wmr3 case at t_end=60 reached the terrain edge after ~2 s
    # and finished first on a loaded machine
    code, out, err = interrupt_once_started(
        box, ["wmr_apps.cases.cli", "run", "omni-line-pid", "--out", box.out,
              "--set", "t_end=600"], box.out, 0.5)  # box.out: run_case has started
    assert code == 130, err
    assert "Traceback" not in out + err and "interrupted" in err
    s = json.loads((box.out / "summary.json").read_text())
    assert s["status"] == "interrupted"
