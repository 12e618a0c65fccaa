"""The two shipped studies (wmr_apps/cases/studies.py), on tiny designs.

Physics asserted where the design is cheap enough: on the same seeded
terrain shape and torque, the rougher terrain gives the smaller minimum
force-angle margin (the platform tilts more); the rest is plumbing (one row
per cell in design order, plots written, percentiles of the table's values).
"""

from __future__ import annotations

import numpy as np
import pytest

from wmr_apps.cases.cli import run_case
from wmr_sweep import monte_carlo, read_table


@pytest.mark.slow
def test_tipover_map_rough_terrain_lowers_the_margin(tmp_path):
    s = run_case("wmr3-tipover-map", tmp_path, {
        "roughnesses": "0.0,0.4", "torques": "5.0", "t_end": "1.2", "n_out": "13",
        "executor": "serial"})
    rows = read_table(tmp_path / s["table"])
    assert [(r["roughness"], r["torque"]) for r in rows] == [(0.0, 5.0), (0.4, 5.0)]
    assert all(r["status"] == "ok" for r in rows)
    flat, rough = rows
    assert not flat["tipped"] and flat["min_xi"] > 0
    assert rough["min_xi"] < flat["min_xi"]
    assert s["tipped_runs"] == sum(bool(r["tipped"]) for r in rows)
    assert (tmp_path / "tipover_map.png").stat().st_size > 10_000
    assert (tmp_path / rows[1]["results_path"] / "summary.json").exists()


def test_mu_montecarlo_percentiles_come_from_the_table(tmp_path):
    s = run_case("omni-mu-montecarlo", tmp_path, {
        "samples": "3", "seed": "5", "revolutions": "0.02", "executor": "serial"})
    rows = read_table(tmp_path / s["table"])
    design = monte_carlo({"mu_peak": {"uniform": [0.08, 0.8]},
                          "slip_peak": {"uniform": [0.05, 0.3]}}, 3, 5)
    assert [r["mu_peak"] for r in rows] == [d.params["mu_peak"] for d in design]
    err = [r["max_radial_error_m"] for r in rows]
    pct = s["max_radial_error_percentiles_m"]
    assert pct["p50"] == pytest.approx(float(np.median(err)), rel=1e-12)
    assert min(err) <= pct["p5"] <= pct["p50"] <= pct["p95"] <= max(err)
    assert (tmp_path / "mu_montecarlo.png").exists()


def test_study_rejects_a_scheduler_for_a_plain_case(tmp_path, capsys):
    from wmr_apps.cases.cli import main

    assert main(["run", "omni-line-pid", "--out", str(tmp_path), "--scheduler", "tcp://x:1"]) == 2
    assert "scheduler" in capsys.readouterr().err


@pytest.mark.slow
def test_compliant_tipover_map_beside_the_noslip_one(tmp_path):
    """2 x 2 grid, 1.2 s (53 s under load 17, so slow): both sweeps ran, one row per cell,
    the comparison figure written, and the disagreement list is exactly the cells where
    one model's table says tipped and the other's not. Physics: on the flat terrain
    (roughness 0) neither model tips nor lifts a wheel, and the compliant robot starts
    on its springs (min normal load above 30 N of 42.5 N)."""
    s = run_case("wmr3-tipover-map", tmp_path, {
        "roughnesses": "0.0,0.4", "torques": "2.0,5.0", "t_end": "1.2", "n_out": "13",
        "executor": "serial", "model": "compliant"})
    c_rows = read_table(tmp_path / s["table"])
    ns_rows = read_table(tmp_path / s["noslip_table"])
    cells = [(0.0, 2.0), (0.0, 5.0), (0.4, 2.0), (0.4, 5.0)]
    assert [(r["roughness"], r["torque"]) for r in c_rows] == cells
    assert [(r["roughness"], r["torque"]) for r in ns_rows] == cells
    assert all(r["status"] == "ok" for r in c_rows + ns_rows)
    assert all(r["model"] == "compliant" for r in c_rows)
    assert all(r["model"] == "noslip" for r in ns_rows)
    differ = [(n["roughness"], n["torque"]) for n, c in zip(ns_rows, c_rows, strict=True)
              if bool(n["tipped"]) != bool(c["tipped"])]
    assert [(d["roughness"], d["torque"]) for d in s["disagreements"]] == differ
    for r in c_rows[:2]:
        assert r["liftoff_time_s"] is None and not r["tipped"] and r["min_normal_load_N"] > 30
    assert not any(bool(r["tipped"]) for r in ns_rows[:2])
    assert (tmp_path / "tipover_map_compliant.png").stat().st_size > 10_000
    assert (tmp_path / "noslip" / "tipover_map.png").exists()
