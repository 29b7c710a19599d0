#!/usr/bin/env python
"""The codes' governing multi-lane case against the default single lane (docs/ensembles.md,
"Design codes with their own vehicles"): HS20-44 (AASHTO) and the JTG D60 550 kN vehicle in
their code placements (config/config.yaml ``ensembles.luping.vehicles``), ``lanes: critical``
(three vehicles abreast on the Luping deck) and ``lanes: 1``, at one speed on one roughness
class (default 40 km/h, poor), the same roads (seeds 0 .. N-1), lift-off and leaf-spring
friction on as in the default configuration. Prints a markdown table: the vehicles' centre
lines, the static peak of girder 3's span-4 mid-span deflection, the impact factor's mean
with its 95 % bootstrap CI, its 95 % percentile, the share of realisations exceeding the
code's value, the share in which a tyre left the road, and the CPU time of each case (after
a warm-up run that compiles the nonlinear kernel).

Run from the repository root::

    python benchmarks/three_lane_study.py [--realisations 200] [--speed 40] [--road poor]
"""
from __future__ import annotations

import argparse
import copy
import time
from pathlib import Path

import yaml

from bridgevib.case import case_from_dict
from bridgevib.ensemble import case_info, code_table, ensemble_cases, run_batch

ROOT = Path(__file__).resolve().parents[1]
#: vehicle: its label, the code_table column of its code's value, the value's name
VEHICLES = {"hs20_44": ("HS20-44", "aashto", "33 %"), "jtg_550kn": ("JTG 550 kN", "jtg_d60", "μ")}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--realisations", type=int, default=200)
    p.add_argument("--speed", type=float, default=40.0)
    p.add_argument("--road", default="poor")
    a = p.parse_args(argv)
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    seeds = list(range(a.realisations))
    rows = []
    for veh, (label, code_key, code_label) in VEHICLES.items():
        for lanes in ("critical", 1):
            ens = copy.deepcopy(cfg["ensembles"])
            ens["yang"]["enabled"] = False
            lp = ens["luping"]
            lp["speeds_kmh"], lp["roughness"] = [a.speed], [a.road]
            lp["vehicles"] = [{**v, "lanes": lanes} for v in lp["vehicles"] if v["vehicle"] == veh]
            cases = ensemble_cases(ens, cfg["paper"])
            (name, entry), = cases.items()
            if not rows:  # warm-up: the nonlinear kernel's compilation is not timed
                run_batch({name: entry["case"]}, seeds[:2])
            t = time.process_time()
            frame = run_batch({name: entry["case"]}, seeds)[name]
            cpu = time.process_time() - t
            case = case_from_dict(entry["case"])
            spec = {k: v for k, v in entry.items() if k != "case"}
            row = code_table({name: frame}, {name: spec}, {name: case_info(case)}).iloc[0]
            code = float(row[code_key])
            p_exceed = float(row["p_exceed_" + code_key])
            ys = ", ".join(f"{v.lane_offset:+.3f}" if abs(v.lane_offset) > 0 else "0" for v in case.vehicles)
            n = len(case.vehicles)
            rows.append(f"| {n} × {label} | {ys} | {abs(row['static_peak_m']) * 1e3:.3f} | {row['impact_mean']:.3f} "
                        f"[{row['impact_mean_lo']:.3f}, {row['impact_mean_hi']:.3f}] | {row['impact_p95']:.3f} | "
                        f"{p_exceed:.3f} ({code_label} = {code:.3g}) | {row['share_lift_off']:.3f} | {cpu:.1f} |")
            print(f"{name} lanes={lanes}: {cpu:.1f} s CPU", flush=True)
    print(f"\n{len(seeds)} realisations per case (seeds 0-{len(seeds) - 1}), {a.speed:g} km/h, {a.road} road; "
          "impact factor = DAF - 1\n")
    print("| vehicles | y (m) | static peak (mm) | impact factor, mean [95 % CI] | 95 % | P(exceed code) | "
          "lift-off | CPU (s) |")
    print("|---|---|---|---|---|---|---|---|")
    print("\n".join(rows))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
