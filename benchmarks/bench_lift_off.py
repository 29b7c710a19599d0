"""Benchmark (issue 16 item 4): lift-off in the batched ensembles at ensemble speed.

    python benchmarks/bench_lift_off.py [--realisations 200] [--speed 40] [--repeat 2] [--write-doc]

200 realisations of the HS20-44 preset (leaf springs with interleaf friction) over the Luping
grillage, as the pipeline's code-comparison ensembles run it (``config/config.yaml``:
``ensembles.luping``, the AASHTO critical single lane, patch contact, 30 modes, the preset's
time step there (4 ms), the dataset's road spectrum), integrated by ``CoupledSystem.integrate_ensemble``:

* **bonded, linear** — the preset's linear counterpart (its leaf springs' envelopes and
  dampers, no friction) with bonded tyres: the batched kernel of a linear system;
* **bonded** — the preset itself with bonded tyres (friction: every realisation its own
  state in the nonlinear kernel; the "bonded batch" the bounds are measured against);
* **lift-off, ~10 %** — tyres that may leave the road, the roads scaled (amplitude × 1.9
  of the dataset's "average" class) so that about a tenth of the realisations lift off;
* **lift-off, all** — the same, amplitude × 3: every realisation lifts off.

Bounds: ≤ 2× the bonded batch's time at ~10 % lift-off, ≤ 5× when all lift off. CPU time
of this process (``time.process_time``: on a shared machine closer than the wall time to an
idle one's), the best of ``--repeat`` runs, beside a yardstick measured in the same process
(the engine benchmark's case (b), :func:`bench_vehicle_card.yardstick`). With
``--write-doc`` the table goes to docs/performance.md between the
``ensemble-lift-off-benchmark`` markers.
"""
from __future__ import annotations

import argparse
import copy
import datetime as _dt
import platform
import sys
import time
import warnings
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_vehicle_card import _commit, yardstick  # noqa: E402

from bridgevib.case import case_from_dict  # noqa: E402
from bridgevib.ensemble import _road_split, _split_road_means, ensemble_cases  # noqa: E402
from bridgevib.io import replace_marked_section  # noqa: E402
from bridgevib.solver import CoupledSystem  # noqa: E402

DOC = ROOT / "docs" / "performance.md"
SCALES = {"lift-off, ~10 %": 1.9, "lift-off, all": 3.0}


def _linear(desc: dict) -> dict:
    """The linear counterpart of an axle-table description: every leaf spring a linear
    spring of its envelope slope and damper (friction dropped)."""
    d = copy.deepcopy(desc)
    for holder in list(d["axles"]) + list(d.get("groups") or []):
        sp = holder.get("suspension")
        if sp is not None and sp.get("type") == "leaf":
            holder["suspension"] = {"type": "linear", "stiffness": sp["stiffness"], "damping": sp.get("damping", 0.0)}
    return d


def systems(speed: float):
    """The HS20-44 Luping case of the pipeline at ``speed`` km/h: ``{label: (system, case)}``."""
    from bridgevib.vehicles_axles import preset_description

    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    ens = copy.deepcopy(cfg["ensembles"])
    ens["yang"]["enabled"] = False
    ens["luping"]["speeds_kmh"] = [speed]
    ens["luping"]["roughness"] = ["average"]
    ens["luping"]["dataset"] = str(ROOT / ens["luping"]["dataset"])
    spec = next(s for s in ensemble_cases(ens, cfg["paper"]).values() if s.get("vehicle") == "hs20_44")
    out = {}
    for label in ("bonded, linear", "bonded", "lift-off"):
        d = copy.deepcopy(spec["case"])
        d["contact"]["unilateral"] = label == "lift-off"
        if label == "bonded, linear":
            veh = d["vehicles"][0]
            d["vehicles"][0] = {"type": "axles", **{k: veh[k] for k in ("name", "speed", "start", "lane_offset")},
                                **_linear(preset_description("hs20_44"))}
        case = case_from_dict(d)
        out[label] = (CoupledSystem(case.bridge, case.vehicles, case.contacts, case.outputs, case.settings), case)
    return out


def run(realisations: int, speed: float, repeat: int) -> dict:
    stick = yardstick()
    sy = systems(speed)
    seeds = list(range(realisations))
    system0, case0 = sy["bonded"]
    split = _road_split(system0, case0, 0)
    base, unit = _split_road_means(system0, split, seeds)
    s_avg = split[0]
    rows = []
    plan = [("bonded, linear", "bonded, linear", 1.0), ("bonded", "bonded", 1.0)] + \
           [(label, "lift-off", k) for label, k in SCALES.items()]
    for label, key, k in plan:
        system, _ = sy[key]
        rm = base[0][:, :, None] + k * s_avg * unit[0]
        rs = base[1][:, :, None] + k * s_avg * unit[1]
        system.integrate_ensemble(rm[:, :, :8], rs[:, :, :8])  # compile / warm
        cpu = []
        for _ in range(repeat):
            c0 = time.process_time()
            res = system.integrate_ensemble(rm, rs)
            cpu.append(time.process_time() - c0)
        share = float(res.lifted_off.any(axis=0).mean()) if res.lift_off_steps is not None else float(
            (res.min_contact_force < 0).any(axis=0).mean())
        rows.append({"label": label, "scale": k, "cpu": min(cpu), "runs": cpu, "share": share, "steps": system.nt,
                     "modelled": res.lift_off_steps is not None, "path": res.path})
        print(f"{label}: x{k} amplitude, {min(cpu):.2f} s CPU (runs {', '.join(f'{c:.2f}' for c in cpu)}), "
              f"{'lift-off' if res.lift_off_steps is not None else 'tension'} in {share:.1%}, {res.path}")
    return {"rows": rows, "yardstick": stick, "yardstick_after": yardstick(), "realisations": realisations,
            "speed": speed, "steps": system0.nt, "dt": case0.settings.dt, "repeat": repeat}


def render(r: dict) -> str:
    rows = {x["label"]: x for x in r["rows"]}
    ref = rows["bonded"]["cpu"]
    lines = ["## Lift-off in the batched ensembles (issue 16 item 4)", "",
             f"Measured by `python benchmarks/bench_lift_off.py --write-doc` on "
             f"{_dt.datetime.now(_dt.timezone.utc):%Y-%m-%d %H:%M} UTC, commit `{_commit()}`, {platform.machine()}, "
             f"Python {platform.python_version()}; CPU time of this process, the best of {r['repeat']} runs.", "",
             f"{r['realisations']} realisations of the HS20-44 preset (leaf springs with friction) over the Luping "
             f"grillage at {r['speed']:g} km/h, as the pipeline's code-comparison ensembles run it (AASHTO critical "
             f"lane, patch contact, 30 modes, dt {r['dt'] * 1e3:g} ms, {r['steps']} steps); roads of the dataset's spectrum, "
             "amplitudes scaled from its \"average\" class. Yardstick: the engine benchmark's case (b) took "
             f"{r['yardstick']:.2f} s CPU before and {r['yardstick_after']:.2f} s after, in the same process.", "",
             "| run | road amplitude | tyres | realisations off the road | CPU (s) | × bonded | × yardstick |",
             "|---|---:|---|---:|---:|---:|---:|"]
    for x in r["rows"]:
        tyres = "may lift off" if x["modelled"] else "bonded"
        off = f"{x['share']:.1%}" + ("" if x["modelled"] else " (in tension)")
        lines.append(f"| {x['label']} | × {x['scale']:g} | {tyres} | {off} | {x['cpu']:.2f} | "
                     f"{x['cpu'] / ref:.2f} | {x['cpu'] / r['yardstick']:.2f} |")
    t10, tall = rows["lift-off, ~10 %"], rows["lift-off, all"]
    lines += ["", f"Bounds: ≤ 2× the bonded batch at about 10 % lift-off: {t10['cpu'] / ref:.2f}× with "
              f"{t10['share']:.0%} off the road (**{'met' if t10['cpu'] <= 2 * ref else 'not met'}**); ≤ 5× when all "
              f"lift off: {tall['cpu'] / ref:.2f}× with {tall['share']:.0%} (**"
              f"{'met' if tall['cpu'] <= 5 * ref else 'not met'}**). Against the linear counterpart's bonded batch "
              f"(no friction, the batched kernel of a linear system): {t10['cpu'] / rows['bonded, linear']['cpu']:.2f}× "
              f"and {tall['cpu'] / rows['bonded, linear']['cpu']:.2f}×: the friction, which every realisation carries "
              "whether or not it lifts off, costs more than the lift-off.", "",
              "```sh", "python benchmarks/bench_lift_off.py --write-doc", "```"]
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--realisations", type=int, default=200)
    ap.add_argument("--speed", type=float, default=40.0, help="km/h")
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--write-doc", action="store_true")
    args = ap.parse_args(argv)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        r = run(args.realisations, args.speed, args.repeat)
    text = render(r)
    print(text)
    if args.write_doc:
        replace_marked_section(DOC, "ensemble-lift-off-benchmark", text)
        print(f"wrote {DOC}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
