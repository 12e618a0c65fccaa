"""`python -m cosim.report`: the human-readable table of a results folder."""

from __future__ import annotations

import json

from cosim.report import key_figures, main, report


def _write(folder, summary):
    folder.mkdir(parents=True)
    (folder / "summary.json").write_text(json.dumps(summary))


def test_table_lists_cases_and_cosims_with_key_figures(tmp_path, capsys):
    _write(tmp_path / "sweep", {"case": "omni-mu-sweep", "params": {"x": 1}, "status": "ok",
                                "mu_peak": [0.8, 0.4, 0.08], "wall_time_s": 2.0})
    _write(tmp_path / "co", {"scenario": "circle", "status": "failed", "error": "Platform: NaN\nx",
                             "metrics": {"err": {"value": 0.25, "unit": "m", "passed": False}}})
    (tmp_path / "co" / "robot.gif").write_bytes(b"")
    assert main([str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "sweep (omni-mu-sweep)  ok" in out
    assert "mu_peak = 0.8 ... 0.08 (3)" in out
    assert "co (circle)" in out and "failed: Platform: NaN" in out
    assert "err = 0.25 m (FAIL)" in out
    assert "files: robot.gif" in out
    assert "params" not in out and "{" not in out  # no raw JSON


def test_key_figures_skip_bookkeeping():
    figs = key_figures({"case": "c", "status": "ok", "params": {"a": 1}, "wall_time_s": 1.0,
                        "min_xi": 12.5, "critical_axis": 2, "tipover": True})
    assert figs == ["min_xi = 12.5", "critical_axis = 2"]


def test_empty_and_missing_folders(tmp_path, capsys):
    assert "no summary.json under" in report(tmp_path)
    assert main([str(tmp_path / "nope")]) == 2
    assert "is not a folder" in capsys.readouterr().err
