"""Benchmark: the full patch-contact map (issue 10), `snakemake patch_map --cores 2` with
config/config.yaml, in a throw-away copy of the project (nothing cached), wall time
against the 15-minute budget.

    python benchmarks/bench_patch_map.py [--cores 2] [--write-doc]

The rule's own timing (results/patch_map/timing.csv: each cell's compute time) is read
from the run and summarised beside the wall time. With --write-doc the numbers are
written to docs/performance.md between the patch-map-benchmark markers. The machine may
be shared: the load average before and after the run is printed with the numbers, and a
yardstick is measured before and after it in this process (the engine benchmark's case (b),
CPU seconds: :func:`bench_vehicle_card.yardstick`), so the times compare across machines.
"""
from __future__ import annotations

import argparse
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_vehicle_card import yardstick  # noqa: E402

from bridgevib.io import replace_marked_section  # noqa: E402
from bridgevib.regression import copy_project  # noqa: E402

PROJECT = Path(__file__).resolve().parents[1]
BUDGET_SECONDS = 15 * 60


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cores", type=int, default=2)
    ap.add_argument("--write-doc", action="store_true")
    args = ap.parse_args(argv)
    stick0 = yardstick()
    with tempfile.TemporaryDirectory(prefix="bridgevib-patch-map-") as tmp:
        work = copy_project(PROJECT, Path(tmp) / "project")
        load0 = os.getloadavg()
        t0 = time.perf_counter()
        # the target first: --configfile takes every argument after it
        proc = subprocess.run([str(Path(sys.executable).with_name("snakemake")), "patch_map", "--cores",
                               str(args.cores), "--nolock"], cwd=work, capture_output=True, text=True,
                              env=dict(os.environ, PYTHONDONTWRITEBYTECODE="1"))
        wall = time.perf_counter() - t0
        load1 = os.getloadavg()
        if proc.returncode != 0:
            sys.stderr.write(proc.stdout[-4000:] + proc.stderr[-4000:])
            return 1
        timing = pd.read_csv(work / "results/patch_map/timing.csv")
        rows = len(pd.read_csv(work / "results/patch_map/map.csv"))
    stick1 = yardstick()
    by_bridge = timing.groupby("bridge")["seconds"].agg(["count", "sum"])
    vehicle = timing["cell"].str.split("__").str[0]
    by_vehicle = timing.groupby(vehicle)["seconds"].agg(["count", "sum"])
    lines = [
        "## Patch-contact map (issue 10)",
        "",
        f"`python benchmarks/bench_patch_map.py --write-doc` — `snakemake patch_map --cores {args.cores}` with "
        "config/config.yaml in a fresh copy of the project (nothing cached). "
        f"{platform.python_version()}, {os.cpu_count()} CPUs; load average {load0[0]:.1f} before, "
        f"{load1[0]:.1f} after (a shared machine: other work was running).",
        "",
        "| quantity | value | target |",
        "|---|---|---|",
        f"| wall time, whole map ({len(timing)} cells, {rows} rows) | {wall / 60:.1f} min | ≤ 15 min on 2 cores |",
        f"| compute time in the cells (sum over jobs) | {timing['seconds'].sum() / 60:.1f} min | |",
        *[f"| … of which {b} ({int(r['count'])} cells) | {r['sum']:.0f} s | |" for b, r in by_bridge.iterrows()],
        *[f"| … of which vehicle {v} ({int(r['count'])} cells) | {r['sum']:.0f} s | |"
          for v, r in by_vehicle.iterrows()],
        f"| slowest cell | {timing['seconds'].max():.0f} s ({timing.loc[timing['seconds'].idxmax(), 'cell']}) | |",
        f"| yardstick: the engine benchmark's case (b), CPU before / after the run | {stick0:.2f} s / {stick1:.2f} s | |",
        "",
        f"Within budget: {'yes' if wall <= BUDGET_SECONDS else 'NO'}.",
        "",
    ]
    text = "\n".join(lines)
    print(text)
    if args.write_doc:
        replace_marked_section(PROJECT / "docs" / "performance.md", "patch-map-benchmark", text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
