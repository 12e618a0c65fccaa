"""Regenerate the plots of docs/figures.md (our cases beside the lecture's result figures).

Usage (from the repository root, with the project installed, e.g. ``make venv``)::

    .venv/bin/python docs/make_figures.py            # every case, about 5 min on 2 cores
    .venv/bin/python docs/make_figures.py --only wmr3-stability-incline

Each case runs once through ``wmr_apps.cases.cli.run_case`` (the same code as
``wmr-cases run``) into a temporary folder; the PNGs docs/figures.md shows are
copied to ``docs/img/`` under the lecture's figure numbers, and the summaries to
``docs/img/summaries.json`` (the numbers docs/figures.md quotes).
"""

from __future__ import annotations

import argparse
import json
import shutil
import tempfile
from pathlib import Path

from wmr_apps.cases.cli import run_case

IMG = Path(__file__).resolve().parent / "img"

#: case -> (parameter overrides, {plot the case writes: name under docs/img/})
PLAN: dict[str, tuple[dict[str, str], dict[str, str]]] = {
    "omni-line-pid": ({}, {"line_signals.png": "fig11_line_pid.png"}),
    "omni-mu-sweep": ({}, {"mu_sweep.png": "mu_sweep.png"}),
    "omni-mu-sweep-rest-start": ({}, {"mu_sweep.png": "fig12_mu_sweep_rest_start.png"}),
    "wmr3-direct-kinematics": (
        {},
        {
            "loci.png": "fig30_direct_loci.png",
            "tilts.png": "fig31_direct_tilts.png",
            "constraints.png": "fig32_direct_constraints.png",
            "slip.png": "fig33_direct_slip.png",
        },
    ),
    "wmr3-inverse-kinematics": (
        {},
        {
            "loci.png": "fig35_inverse_loci.png",
            "tilts.png": "fig36_inverse_tilts.png",
            "constraints.png": "fig37_inverse_constraints.png",
            "slip.png": "fig38_inverse_slip.png",
            "roundtrip.png": "inverse_roundtrip.png",
        },
    ),
    "wmr3-dynamics": (
        {},
        {
            "loci.png": "fig41_dynamics_loci.png",
            "tilts.png": "fig42_dynamics_tilts.png",
            "constraints.png": "fig43_dynamics_constraints.png",
            "slip.png": "fig44_dynamics_slip.png",
        },
    ),
    "wmr3-stability-plane": (
        {},
        {"loci.png": "fig47_plane_loci.png", "stability.png": "fig48_plane_stability.png"},
    ),
    "wmr3-stability-incline": (
        {},
        {
            "loci.png": "fig49_incline_loci.png",
            "stability.png": "fig50_incline_stability.png",
            "stability_split.png": "fig50_incline_weight_only.png",
        },
    ),
    "wmr3-stability-obstacle": (
        {},
        {"loci.png": "fig51_obstacle_loci.png", "stability.png": "fig52_obstacle_stability.png"},
    ),
    "wmr3-stability-uneven": (
        {},
        {"loci.png": "fig53_uneven_loci.png", "stability.png": "fig54_uneven_stability.png"},
    ),
}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", nargs="*", choices=sorted(PLAN), help="run only these cases")
    args = ap.parse_args(argv)
    IMG.mkdir(parents=True, exist_ok=True)
    summaries_file = IMG / "summaries.json"
    summaries = json.loads(summaries_file.read_text()) if summaries_file.exists() else {}
    failed = []
    for case in args.only or sorted(PLAN):
        overrides, plots = PLAN[case]
        with tempfile.TemporaryDirectory() as tmp:
            try:
                s = run_case(case, Path(tmp), overrides)
            except Exception as exc:  # keep the other cases' plots; report at the end
                print(f"{case}: failed: {type(exc).__name__}: {exc}", flush=True)
                failed.append(case)
                continue
            print(f"{case}: {s['status']} in {s.get('wall_time_s', 0):.0f} s", flush=True)
            for src, dst in plots.items():
                if (Path(tmp) / src).exists():
                    shutil.copyfile(Path(tmp) / src, IMG / dst)
        for key in ("plots", "wall_time_s", "wall_s", "real_time_factor"):  # not results
            s.pop(key, None)
        summaries[case] = s
    summaries_file.write_text(json.dumps(summaries, indent=1, sort_keys=True, default=str) + "\n")
    if failed:
        print(f"failed: {', '.join(failed)}")
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
