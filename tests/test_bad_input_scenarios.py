"""Bad scenarios and command-line options of ``wmr-cosim``: refused before the run.

Every case runs ``wmr-cosim run`` in a sandbox (``badinput_fixtures.harness``)
and asserts exit status 2, one ``error:`` line naming the culprit (file, key,
option or value), no traceback, nothing written outside the output and temp
folders, no temporary folder left, and no results written (the run never
started). Cases that aim a written path outside the output folder (plot
``file``, scenario ``name`` used as a sweep folder) are caught by the
sandbox's snapshot if the refusal is missing.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from badinput_fixtures.build import fault_fmu
from badinput_fixtures.harness import Box, check_cli, scenario_text, write_fault_ssp

from cosim.cli import main

_METRIC = '[[metrics]]\nname = "m"\nkind = "max"\nexpr = "{}"\n'
_PLOT = '[[plots]]\nfile = "{}"\ny = ["B.y"]\n'

# (id, [scenario] lines, extra tables, culprits)
SCENARIOS = [
    ("unknown-table", "", "[foo]\nx = 1", ["bad.toml", "unknown table", "foo"]),
    ("unknown-key", "step = 0.1", "", ["bad.toml", "unknown [scenario] key", "step"]),
    ("stop-time-text", 'stop_time = "abc"', "", ["bad.toml", "stop_time", "'abc'"]),
    ("stop-time-inf", "stop_time = inf", "", ["bad.toml", "stop_time", "not finite"]),
    ("stop-time-nan", "stop_time = nan", "", ["bad.toml", "stop_time", "not finite"]),
    ("step-zero", "step_size = 0.0", "", ["bad.toml", "step_size", "> 0"]),
    ("step-negative", "step_size = -1e-3", "", ["bad.toml", "step_size", "> 0"]),
    ("start-after-stop", "start_time = 2.0\nstop_time = 1.0", "", ["bad.toml", "not after"]),
    ("record-every-zero", "record_every = 0", "", ["bad.toml", "record_every", ">= 1"]),
    ("record-every-float", "record_every = 1.5", "", ["bad.toml", "record_every", "integer"]),
    ("record-not-list", 'record = "A.y"', "", ["bad.toml", "record", "list"]),
    ("algorithm-unknown", 'algorithm = "bogus"', "", ["bad.toml", "'bogus'", "known"]),
    ("loop-unknown-option", "loop = {nope = 1}", "", ["bad.toml", "unknown loop option", "nope"]),
    ("loop-relaxation", "loop = {relaxation = 2.0}", "", ["bad.toml", "relaxation"]),
    ("loop-maxiter-text", 'loop = {maxiter = "x"}', "", ["bad.toml", "loop.maxiter"]),
    ("nonfinite-unknown", 'nonfinite = "ignore"', "", ["bad.toml", "nonfinite", "'ignore'"]),
    ("name-escapes", "", "", ["bad.toml", "name", "'../../evil'"]),
    ("parameter-list", "", '[parameters]\n"A.b" = [1, 2]', ["bad.toml", "A.b"]),
    ("parameter-no-dot", "", '[parameters]\n"Ab" = 1',
     ["Ab", "no system parameter", "INSTANCE.VARIABLE"]),
    ("parameter-unknown-instance", "", '[parameters]\n"C.b" = 1',
     ["C.b", "no instance named 'C'"]),
    ("parameter-unknown-variable", "", '[parameters]\n"A.nope" = 1',
     ["A.nope", "no such variable"]),
    ("parameter-wrong-type", "", '[parameters]\n"A.b" = "abc"', ["A.b", "does not fit", "Real"]),
    ("swap-missing", "", '[swap]\nA = "missing.fmu"', ["swap A", "missing.fmu"]),
    ("metric-unknown-column", "", _METRIC.format("A.nope"), ["metric 'm'", "A.nope",
                                                             "not recorded"]),
    ("metric-syntax", "", _METRIC.format("A.y +"), ["bad.toml", "metric 'm'", "not valid"]),
    ("metric-import", "", _METRIC.format("__import__('os')"), ["bad.toml", "only calls"]),
    ("metric-attribute", "", _METRIC.format("(1).real"), ["bad.toml", "Attribute"]),
    ("metric-lambda", "", _METRIC.format("(lambda: 1)()"), ["bad.toml", "only calls"]),
    ("metric-too-long", "", _METRIC.format("+".join(["A.y"] * 600)), ["bad.toml", "limit"]),
    ("metric-kind", "", '[[metrics]]\nname = "m"\nkind = "bogus"\nexpr = "A.y"',
     ["bad.toml", "kind 'bogus'"]),
    ("metric-no-expr", "", '[[metrics]]\nname = "m"\nkind = "max"', ["bad.toml", "'expr'"]),
    ("plot-dotdot", "", _PLOT.format("../evil.png"), ["bad.toml", "../evil.png", "climbs out"]),
    ("plot-dotdot-inner", "", _PLOT.format("sub/../../evil.png"), ["bad.toml", "climbs out"]),
    ("plot-suffix", "", _PLOT.format("evil.sh"), ["bad.toml", "evil.sh", ".png"]),
    ("plot-bad-y", "", '[[plots]]\nfile = "p.png"\ny = ["A.y ** "]', ["bad.toml", "plot 'p.png'"]),
    ("plot-labels", "", '[[plots]]\nfile = "p.png"\ny = ["A.y"]\nlabels = "a"',
     ["bad.toml", "labels"]),
    ("event-bad-expr", "", '[[events]]\nname = "e"\nwhen = "A.y >"', ["bad.toml", "event 'e'"]),
    ("event-unrecorded", "", '[[events]]\nname = "e"\nwhen = "A.nope > 0"',
     ["event 'e'", "A.nope"]),
    ("sweep-values", "", '[sweep]\nparameters = ["A.b"]\nvalues = 3', ["bad.toml", "[sweep]"]),
    ("sweep-parameters", "", '[sweep]\nparameters = ["Ab"]\nvalues = [1]',
     ["bad.toml", "[sweep] parameters"]),
]


@pytest.fixture(scope="module")
def base_ssp(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return write_fault_ssp(tmp_path_factory.mktemp("base") / "good.ssp")


def _run(box: Box, capsys, target: Path, *extra: str, rc: int = 2, culprits=()):  # noqa: ANN001, ANN202
    res = check_cli(box, capsys, main, ["run", target, "--out", box.out, "--no-progress",
                                        *extra], rc, *culprits)
    if rc == 2:
        assert not (box.out / "results.csv").is_file() or \
            len((box.out / "results.csv").read_text().splitlines()) <= 1
    return res


@pytest.mark.parametrize("scenario, tables, culprits", [c[1:] for c in SCENARIOS],
                         ids=[c[0] for c in SCENARIOS])
def test_bad_scenario(box: Box, base_ssp: Path, capsys, scenario, tables, culprits):
    p = box.inp / "bad.toml"
    name = "../../evil" if "'../../evil'" in culprits else "faulty"
    p.write_text(scenario_text(base_ssp, scenario, tables, name=name))
    _run(box, capsys, p, culprits=culprits)


@pytest.mark.parametrize("content, culprits", [
    ("[scenario\n", ["bad.toml", "not valid TOML"]),
    ('metrics = 1\n[scenario]\nssp = "x.ssp"\n', ["bad.toml", "metrics", "array of tables"]),
    ('[scenario]\nname = "x"\n', ["bad.toml", "needs 'ssp'"]),
    ('[scenario]\nssp = "nosuch.ssp"\n', ["nosuch.ssp", "does not exist"]),
    (b"\xff\xfe[scenario]", ["bad.toml", "UTF-8"]),
], ids=["toml-syntax", "metrics-not-tables", "no-ssp", "ssp-missing", "not-utf8"])
def test_bad_scenario_file(box: Box, capsys, content, culprits):
    p = box.inp / "bad.toml"
    (p.write_bytes if isinstance(content, bytes) else p.write_text)(content)
    _run(box, capsys, p, culprits=culprits)


def _out_is_file(box: Box) -> list[str]:
    box.out.parent.mkdir(parents=True, exist_ok=True)
    box.out.write_text("keep me\n")
    return []


# (id, options, culprits)
OPTIONS = [
    ("stop-time-inf", ["--stop-time", "inf"], ["--stop-time", "not finite"]),
    ("stop-time-nan", ["--stop-time", "nan"], ["--stop-time", "not finite"]),
    ("stop-time-text", ["--stop-time", "abc"], ["--stop-time", "'abc'"]),
    ("stop-time-zero", ["--stop-time", "0"], ["stop time", "not after"]),
    ("stop-time-not-multiple", ["--stop-time", "0.55"], ["whole multiple"]),
    ("step-zero", ["--step", "0"], ["--step", "> 0"]),
    ("step-negative", ["--step", "-0.1"], ["--step"]),
    ("set-no-equals", ["--set", "A.b"], ["--set", "NAME=VALUE"]),
    ("set-unknown-instance", ["--set", "C.b=1"], ["C.b", "no instance named 'C'"]),
    ("set-unknown-variable", ["--set", "A.nope=1"], ["A.nope", "no such variable"]),
    ("set-nan", ["--set", "A.b=nan"], ["A.b", "nan"]),
    ("set-wrong-type", ["--set", "A.b=abc"], ["A.b", "does not fit"]),
    ("set-output", ["--set", "A.y=1"], ["A.y", "cannot set"]),
    ("swap-missing", ["--swap", "A=missing.fmu"], ["swap A", "missing.fmu"]),
    ("swap-unknown-instance", ["--swap", f"C={fault_fmu()}"], ["swap C", "no instance"]),
    ("option-unknown", ["--option", "nope=1"], ["no option", "nope"]),
    ("option-bad-value", ["--option", "exchange=bogus"], ["exchange"]),
    ("algorithm-unknown", ["--algorithm", "bogus"], ["--algorithm", "bogus"]),
    ("nonfinite-unknown", ["--nonfinite", "bogus"], ["--nonfinite", "bogus"]),
]


@pytest.mark.parametrize("options, culprits", [c[1:] for c in OPTIONS],
                         ids=[c[0] for c in OPTIONS])
def test_bad_option(box: Box, base_ssp: Path, capsys, options, culprits):
    _run(box, capsys, base_ssp, *options, culprits=culprits)


def test_out_names_an_existing_file(box: Box, base_ssp: Path, capsys):
    box.out.write_text("keep me\n")
    before = box.out.read_text()
    code = main(["run", str(base_ssp), "--out", str(box.out), "--no-progress"])
    err = capsys.readouterr().err
    assert code == 2 and "--out" in err and "not a folder" in err and "Traceback" not in err
    assert box.out.read_text() == before


@pytest.mark.parametrize("make, culprits", [
    (lambda box: box.inp, ["no SystemStructure.ssd"]),
    (lambda box: (box.inp / "notes.txt", (box.inp / "notes.txt").write_text("hi"))[0],
     ["notes.txt", "not well-formed"]),
], ids=["folder-without-ssd", "text-file-as-ssd"])
def test_bad_target(box: Box, capsys, make, culprits):
    _run(box, capsys, make(box), culprits=culprits)


def test_huge_power_metric_is_bounded(box: Box, base_ssp: Path, capsys):
    """``9**9**9`` hung the old evaluator (Python big integers); float64 makes it inf at
    once. With a ``max`` the check fails: exit 1, one error line naming the metric."""
    p = box.inp / "pow.toml"
    p.write_text(scenario_text(base_ssp, "", _METRIC.format("9**9**9 + A.y") + "max = 1.0\n"))
    res = _run(box, capsys, p, rc=1, culprits=["check(s) failed", "m = inf"])
    assert res.summary["status"] == "ok" and res.summary["passed"] is False
