#!/usr/bin/env python
"""Time-step study of the code vehicles' Luping ensembles (lift-off and leaf-spring friction
on): HS20-44 and the JTG D60 550 kN vehicle in their code placements (config/config.yaml),
at 40 and 80 km/h on the three roughness classes, the same roads (seeds 0 .. N-1) at
dt = 1, 2 and 4 ms. Prints, per case, the mean impact factor at 1 ms, the largest and the
mean change of a realisation's impact factor at 2 and 4 ms against 1 ms, and the share of
realisations in which some tyre left the road at each step (a markdown table, the one of
docs/ensembles.md "Time step of the code vehicles").

Run from the repository root::

    python benchmarks/ensemble_dt_study.py [--realisations 24]
"""
from __future__ import annotations

import argparse
import copy
import time
from pathlib import Path

import numpy as np
import yaml

from bridgevib.ensemble import ensemble_cases, lift_off_share, run_batch

ROOT = Path(__file__).resolve().parents[1]
STEPS = (0.001, 0.002, 0.004)
SPEEDS = (40, 80)
VEHICLES = {"hs20_44": "HS20-44", "jtg_550kn": "JTG 550 kN"}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--realisations", type=int, default=24)
    a = p.parse_args(argv)
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    seeds = list(range(a.realisations))
    runs = {}
    for dt in STEPS:
        ens = copy.deepcopy(cfg["ensembles"])
        ens["yang"]["enabled"] = False
        lp = ens["luping"]
        lp["speeds_kmh"] = list(SPEEDS)
        lp["vehicles"] = [{**v, "dt": dt} for v in lp["vehicles"] if v["vehicle"] in VEHICLES]
        cases = ensemble_cases(ens, cfg["paper"])
        t = time.process_time()
        for veh in VEHICLES:
            for speed in SPEEDS:
                specs = {k: v["case"] for k, v in cases.items() if k.startswith(f"luping_{veh}_{speed}kmh")}
                for name, frame in run_batch(specs, seeds).items():
                    runs[(dt, name)] = frame
        print(f"dt = {dt * 1e3:g} ms: {time.process_time() - t:.1f} s CPU", flush=True)
    print(f"\n{len(seeds)} realisations per case (seeds 0-{len(seeds) - 1}); impact factor = DAF - 1\n")
    print("| case | impact factor mean, 1 ms | 2 ms − 1 ms: max abs, mean | 4 ms − 1 ms: max abs, mean | "
          "lift-off share 1 / 2 / 4 ms |")
    print("|---|---:|---:|---:|---:|")
    for veh, label in VEHICLES.items():
        for speed in SPEEDS:
            for road in cfg["ensembles"]["luping"]["roughness"]:
                name = f"luping_{veh}_{speed}kmh_patch_{road}"
                frames = {dt: runs[(dt, name)] for dt in STEPS}
                col = next(c for c in frames[STEPS[0]].columns if c.endswith("dynamic_amplification"))
                impact = {dt: f[col].to_numpy() - 1.0 for dt, f in frames.items()}
                lifted = {dt: lift_off_share(f)[0] for dt, f in frames.items()}
                d2, d4 = impact[0.002] - impact[0.001], impact[0.004] - impact[0.001]
                print(f"| {label}, {speed} km/h, {road} | {impact[0.001].mean():.4f} | "
                      f"{np.abs(d2).max():.1e}, {d2.mean():+.1e} | {np.abs(d4).max():.1e}, {d4.mean():+.1e} | "
                      + " / ".join(f"{lifted[dt]:.2f}" for dt in STEPS) + " |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
