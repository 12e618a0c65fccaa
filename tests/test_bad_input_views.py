"""``--animate`` / ``--rerun`` paths of ``wmr-cosim`` and ``wmr-cases``: inside ``--out``.

Refusals come before the run (exit 2, one ``error:`` line naming the option,
nothing outside the output folder: ``badinput_fixtures.harness``, whose
snapshot catches a file written to ``out/..``). A view in a folder of ``--out``
that does not exist yet is written there (the folder is made before the run,
not found missing after it). ``--rerun`` without rerun-sdk is refused up front
by both CLIs.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest
from badinput_fixtures.harness import Box, check_cli, scenario_text, write_fault_ssp

from wmr_apps.cases.cli import main as cases_main
from wmr_apps.cosim_cli import main as cosim_main

#: the fault FMU's outputs x, y, z stand for a robot's contact points and CoM
ANIMATION = '[animation]\ncontacts = ["A", "B", "B"]\ncom = "B"\n'


@pytest.fixture()
def toml(box: Box) -> Path:
    ssp = write_fault_ssp(box.inp / "faulty.ssp")
    p = box.inp / "views.toml"
    p.write_text(scenario_text(ssp, "", ANIMATION))
    return p


def _cosim(box: Box, capsys, toml: Path, *opts, rc: int = 2, culprits=()):  # noqa: ANN001, ANN002, ANN202
    res = check_cli(box, capsys, cosim_main, ["run", toml, "--out", box.out, "--no-progress",
                                              *opts], rc, *culprits)
    if rc == 2:
        assert not (box.out / "results.csv").exists()  # refused before the run
    return res


@pytest.mark.parametrize("opts, culprits", [
    (["--animate", "../X.gif"], ["--animate", "'../X.gif'", "climbs out"]),
    (["--rerun", "../X.rrd"], ["--rerun", "'../X.rrd'", "climbs out"]),
    (["--animate", "sub/../../X.gif"], ["--animate", "climbs out"]),
    (["--rerun", "{root}/X.rrd"], ["--rerun", "inside the output folder"]),
], ids=["animate-dotdot", "rerun-dotdot", "animate-inner-dotdot", "rerun-absolute-outside"])
def test_cosim_view_outside_out_is_refused(box: Box, capsys, toml, opts, culprits):
    _cosim(box, capsys, toml, *[o.format(root=box.root) for o in opts], culprits=culprits)


def test_cosim_view_through_a_link_out_is_refused(box: Box, capsys, toml):
    box.out.mkdir()
    (box.root / "elsewhere").mkdir()
    (box.out / "link").symlink_to(box.root / "elsewhere")
    _cosim(box, capsys, toml, "--animate", "link/X.gif", culprits=["--animate", "leads outside"])


def test_cosim_view_in_a_new_subfolder_is_written(box: Box, capsys, toml):
    res = _cosim(box, capsys, toml, "--animate", "views/new/a.gif", rc=0)
    assert (box.out / "views" / "new" / "a.gif").stat().st_size > 0
    assert res.summary["animation"].endswith("a.gif")


def test_cosim_rerun_without_rerun_sdk_is_refused_up_front(box: Box, capsys, toml,
                                                           monkeypatch):
    monkeypatch.setitem(sys.modules, "rerun", None)  # import rerun raises ImportError
    _cosim(box, capsys, toml, "--rerun", "r.rrd", culprits=["--rerun needs rerun-sdk"])


@pytest.mark.parametrize("opts, culprits", [
    (["--animate", "../X.gif"], ["--animate", "inside the output folder"]),
    (["--rerun", "../X.rrd"], ["--rerun", "inside the output folder"]),
    (["--animate", "{root}/X.gif"], ["--animate", "inside the output folder"]),
], ids=["animate-dotdot", "rerun-dotdot", "animate-absolute-outside"])
def test_cases_view_outside_out_is_refused(box: Box, capsys, opts, culprits):
    res = check_cli(box, capsys, cases_main, [
        "run", "omni-line-pid", "--out", box.out, "--set", "t_end=0.1",
        *[o.format(root=box.root) for o in opts]], 2, *culprits)
    assert res.summary is None  # before the run
