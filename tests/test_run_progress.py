"""`bridgevib run` on long runs: the progress callback of the solver and the CLI's lines."""
import io

import numpy as np

from bridgevib.bridge import BeamBridge
from bridgevib.cli import _Progress, main
from bridgevib.contact import ContactModel
from bridgevib.solver import SolverSettings, simulate
from bridgevib.vehicle import quarter_car


def test_simulate_reports_the_steps_done_in_order_up_to_all():
    seen = []
    beam = BeamBridge([20.0], E=3.5e10, I=0.5, mass_per_length=8000.0, elements_per_span=6)
    res = simulate(beam, [quarter_car(4000, 400, 2e5, 8000, 1.6e6, 300, speed=20.0)], ContactModel(),
                   settings=SolverSettings(dt=0.001, modes=4, chunk=64), progress=lambda d, n: seen.append((d, n)))
    done = [d for d, _ in seen]
    assert {n for _, n in seen} == {res.t.size} and done[-1] == res.t.size
    assert done == sorted(done) and len(done) == -(-res.t.size // 64)  # one call per chunk of 64 steps


def test_progress_lines_appear_after_the_delay_and_estimate_the_time_left():
    clock = iter([1.0, 3.0, 3.5, 6.0, 6.5])
    out = io.StringIO()
    p = _Progress(stream=out, every=2.0, after=2.0)
    p.clock = lambda: next(clock)
    p.t0 = p.last = 0.0
    p(10, 100)   # t = 1.0: before `after`
    p(30, 100)   # t = 3.0: printed, 3 s for 30 steps: 7 s left
    p(35, 100)   # t = 3.5: less than `every` since the last line
    p(60, 100)   # t = 6.0: printed, 4 s left
    assert out.getvalue().splitlines() == ["  step 30 of 100 (30 %), 3 s elapsed, about 7 s left",
                                           "  step 60 of 100 (60 %), 6 s elapsed, about 4 s left"]
    assert p.elapsed() == 6.5


def test_run_prints_the_elapsed_time(tmp_path, capsys):
    case = tmp_path / "c.yaml"
    case.write_text("bridge: {type: beam, spans: [20.0], E: 3.5e10, I: 0.5, mass_per_length: 8000.0, modes: 4}\n"
                    "vehicles: [{type: moving_force, force: 1.0e5, speed: 20.0}]\nsolver: {dt: 0.002}\n")
    assert main(["run", str(case), "--out", str(tmp_path / "out")]) == 0
    err = capsys.readouterr().err
    n = np.loadtxt(tmp_path / "out" / "response.csv", delimiter=",", skiprows=1).shape[0]
    assert f"solved {n} time steps in " in err
