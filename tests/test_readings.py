"""Alternative readings of the paper's Section 3 (bridgevib.readings, issue 10 item 3):
each knob against a closed form, and the baseline against the paper pipeline's route."""
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from bridgevib import experiments as ex
from bridgevib import readings as rd
from bridgevib.case import case_from_dict, run_case
from bridgevib.errors import ConfigError
from bridgevib.road import PowerLawPSD, build_road

ROOT = Path(__file__).resolve().parents[1]
from bridgevib.solver import CoupledSystem

pytestmark = pytest.mark.filterwarnings("ignore::RuntimeWarning")

GD, N0 = 256e-6, 1.0 / (2.0 * math.pi)  # the paper's Poor class


def _track(**kw):
    spec = {"standard": "paper", "class": "poor", "seed": 4, **kw}
    return build_road({"roughness": spec}, Path(".")).track("left")


@pytest.mark.parametrize("kw, factor, n0", [
    ({}, 1.0, N0),
    ({"psd_sides": "two"}, 2.0, N0),
    ({"amplitude": "sqrt_phi_dn"}, 0.5, N0),
    ({"psd_units": "rad"}, 2.0 * math.pi, N0),
    ({"n0": 0.1}, 1.0, 0.1),
    ({"psd_units": "rad", "psd_sides": "two"}, 4.0 * math.pi, N0),
])
def test_profile_variance_matches_each_psd_convention(kw, factor, n0):
    """The variance of the generated profile is ∫φ dn of the convention: for w = 2,
    φ(n0)·n0²·(1/n1 − 1/n2) times 1 (one-sided, cycle/m), 2 (two-sided), 1/2 (A = √(φΔn)),
    2π (rad/m), with n0 the reading's. Two routes: the spectral sum Σ A²/2, and the
    sample variance of one long realisation (band 0.5–5 cycle/m, 4 km)."""
    n1, n2 = 0.5, 5.0
    closed = factor * GD * n0 ** 2 * (1.0 / n1 - 1.0 / n2)
    prof = _track(n1=n1, n2=n2, terms=4000, **kw)
    assert prof.rms ** 2 == pytest.approx(closed, rel=1e-4)
    x = np.arange(0.0, 4000.0, 0.02)
    z = prof.elevation(x)
    assert np.var(z) == pytest.approx(closed, rel=0.03)
    # the reading of φ(n0) only scales the spectrum; the phases (seed) stay the same
    base = _track(n1=n1, n2=n2, terms=4000)
    np.testing.assert_array_equal(prof.phases, base.phases)


def test_rad_reading_is_the_angular_psd_converted():
    """φ read in rad/m: φ_Ω(Ω) = φ(n0)(Ω/Ω0)^−2 with Ω0 = 2π·n0 = 1 rad/m; over cycle/m
    the same variance is φ_n(n) = 2π·φ_Ω(2πn) — compare the amplitudes term by term."""
    prof = _track(psd_units="rad", terms=500)
    phi_omega = lambda om: GD * (om / 1.0) ** -2.0
    expected = np.sqrt(2.0 * 2.0 * math.pi * phi_omega(2.0 * math.pi * prof.n) * prof.dn)
    np.testing.assert_allclose(prof.amplitudes, expected, rtol=1e-12)


def test_default_road_is_unchanged_and_bad_options_are_config_errors():
    a, b = _track(), _track(n0=N0, psd_units="cycle", psd_sides="one", amplitude="eq37")
    np.testing.assert_array_equal(a.amplitudes, b.amplitudes)
    assert a.amplitudes == pytest.approx(np.sqrt(2 * PowerLawPSD(GD, N0)(a.n) * a.dn), rel=1e-15)
    with pytest.raises(ConfigError, match="psd_units"):
        _track(psd_units="hz")
    with pytest.raises(ConfigError, match="amplitude"):
        _track(amplitude="sqrt_2")


PAPER = {"readings": ["A", "B"], "yang": {"speed_kmh": 100.0, "dt": 0.001, "modes": 6, "elements": 10,
                                           "patch_width": 0.235},
         "roughness": {"standard": "paper", "levels": ["smooth", "poor"], "n1": 0.011, "n2": 2.83, "terms": 300,
                       "first_seed": 1, "n_seeds": 3},
         "fig5": {"patch_lengths": [0.0, 0.116, 0.232]},
         "tyre_sweep": {"patch_length": 0.116, "stiffness_factors": [0.2, 1.0, 2.0],
                        "damping_factors": [0.2, 1.0, 2.0]}}


@pytest.mark.parametrize("stiffness, vehicle", [("total", "A"), ("per_length", "A"), ("per_area", "A"),
                                                ("per_length", "B")])
def test_static_tyre_deflection_of_each_stiffness_reading(stiffness, vehicle):
    """At t = 0 the vehicle rests in static equilibrium at the support: the mass sits
    m·g/k_total below its unloaded position, with k_total = k (spread), k·l (per length)
    or k·l·b (per area); reading B adds the suspension's m·g/k_s in series."""
    name = {"total": "baseline", "per_length": "k_per_length", "per_area": "k_per_area"}[stiffness]
    L, b = 0.116, 0.235
    res = run_case(case_from_dict(rd.case_mapping(rd.reading(name), vehicle, "patch", "smooth", PAPER,
                                                  patch_length=L)))
    k = ex.YANG["stiffness"] if vehicle == "A" else ex.PAPER_TYRE["stiffness"]
    k_total = k * {"total": 1.0, "per_length": L, "per_area": L * b}[stiffness]
    w = ex.YANG["mass"] * 9.81
    expected = w / k_total + (w / ex.YANG["stiffness"] if vehicle == "B" else 0.0)
    assert res.vehicle_dofs[0, 0] == pytest.approx(expected, rel=1e-4)
    assert res.contact_force[0, 0] == pytest.approx(w, rel=1e-6)


def test_point_contact_keeps_the_total_stiffness_in_every_reading():
    for name in ("k_per_length", "k_per_area"):
        a = rd.case_mapping(rd.reading(name), "A", "point", "poor", PAPER, patch_length=0.0)
        b = rd.case_mapping(rd.reading("baseline"), "A", "point", "poor", PAPER, patch_length=0.0)
        assert a == b


def test_rough_approach_gives_the_same_input_at_the_deck_entry():
    """Road starting 25 m before the deck: the road is not re-anchored at the vehicle's
    start, so when the patch centre reaches the deck entry x = 0 its road input is the
    profile's patch mean there, the baseline's input at t = 0; before the entry the deck
    carries nothing."""
    L = 0.116
    approach = rd.case_mapping(rd.reading("approach_25m"), "A", "patch", "poor", PAPER, patch_length=L)
    base = rd.case_mapping(rd.reading("baseline"), "A", "patch", "poor", PAPER, patch_length=L)
    out = []
    for cfg in (approach, base):
        cfg["road"]["roughness"]["seed"] = 5
        case = case_from_dict(cfg)
        system = CoupledSystem(case.bridge, case.vehicles, case.contacts, case.outputs, case.settings)
        out.append((case, system, system.road_means(case.road)))
    (ca, sa, (ra, _)), (cb, sb, (rb, _)) = out
    i = int(np.argmin(np.abs(sa.xt[:, 0])))
    assert sa.xt[0, 0] == pytest.approx(-25.0, abs=1e-12)
    assert sa.xt[i, 0] == pytest.approx(0.0, abs=1e-9)
    exact, _ = cb.road.track("left").as_exact().patch_mean(np.array([sa.xt[i, 0]]), L)
    assert ra[i, 0] == pytest.approx(exact[0], abs=1e-7 * cb.road.track("left").rms)
    assert rb[0, 0] == pytest.approx(exact[0], abs=1e-7 * cb.road.track("left").rms)
    res = sa.integrate(*sa.road_means(ca.road))
    before = sa.xt[:, 0] < -L / 2
    assert np.all(res.deflection[before, 0] == 0.0)
    assert np.any(res.deflection[~before, 0] != 0.0)


def test_eq30_reading_sets_the_contact_option_only_on_patches():
    a = rd.case_mapping(rd.reading("eq30"), "B", "patch", "poor", PAPER)
    p = rd.case_mapping(rd.reading("eq30"), "B", "point", "poor", PAPER, patch_length=0.0)
    assert a["contact"]["eq30_constant_deflection"] is True and "eq30_constant_deflection" not in p["contact"]
    iso = rd.case_mapping(rd.reading("iso8608_classes"), "A", "patch", "poor", PAPER)
    assert (iso["road"]["roughness"]["standard"], iso["road"]["roughness"]["class"]) == ("iso8608", "D")


def test_baseline_row_equals_the_paper_pipeline():
    """The readings' baseline (batched ensembles, case mappings) gives the paper
    pipeline's numbers (experiments.run_yang_cases: tabulated roughness, the roads of
    each system batched) for the same seeds: Fig. 5, 6 and 7 percentages per realisation."""
    seeds = [1, 2, 3]
    mine = rd.run_reading("baseline", PAPER, seeds)
    run = lambda expand: ex.run_yang_cases([c for lv in ("smooth", "poor") for c in expand(lv)],
                                           **ex.yang_settings(PAPER))[1]
    diff = ex.patch_point_differences(run(lambda lv: ex.expand_fig5(PAPER, lv)))
    k = ex.tyre_changes(run(lambda lv: ex.expand_tyre(PAPER, "stiffness", lv)), "stiffness")
    c = ex.tyre_changes(run(lambda lv: ex.expand_tyre(PAPER, "damping", lv)), "damping")
    for r in mine.itertuples():
        seed = "—" if r.roughness == "smooth" else int(r.seed)
        sel = lambda df: (df["reading"] == r.vehicle) & (df["roughness"] == r.roughness) & (df["seed"] == seed)
        d = diff[sel(diff)].set_index("patch_length")["diff_percent"]
        assert r.fig5_diff_116_pct == pytest.approx(d.loc[0.116], abs=1e-4)
        assert r.fig5_diff_232_pct == pytest.approx(d.loc[0.232], abs=1e-4)
        assert r.fig6_change_pct == pytest.approx(float(k[sel(k)]["change_percent"].iloc[0]), abs=1e-4)
        assert r.fig7_change_pct == pytest.approx(float(c[sel(c)]["change_percent"].iloc[0]), abs=1e-4)
    assert len(mine) == 2 * (1 + len(seeds))


def _summary(fig5_poor, fig6_poor, fig7_poor, fig6_smooth=2.9, fig7_smooth=-3.11, band=0.5):
    rows = []
    for level, f5, f6, f7 in (("smooth", 0.1, fig6_smooth, fig7_smooth), ("good", -0.3, 3.0, -3.0),
                              ("poor", fig5_poor, fig6_poor, fig7_poor)):
        row = {"reading": "x", "vehicle": "A", "roughness": level, "n": 1 if level == "smooth" else 50}
        for q, v in (("fig5", f5), ("fig5_232", f5), ("fig6", f6), ("fig7", f7)):
            w = 0.0 if level == "smooth" else band
            row.update({f"{q}_mean": v, f"{q}_ci_low": v - w / 4, f"{q}_ci_high": v + w / 4, f"{q}_p05": v - w,
                        f"{q}_p95": v + w})
        rows.append(row)
    return pd.DataFrame(rows)


def test_matches_paper_uses_the_stated_tolerances():
    ok = rd.readings_table(_summary(-2.0, 12.67, -11.16)).iloc[0]
    assert ok["matches_paper"] and ok["distance_pp"] == pytest.approx(0.0)
    # Poor band [12.67 − 1.6 ± 0.5] misses 12.67 by 0.1 points beyond the 1-point widening
    miss = rd.readings_table(_summary(-2.0, 12.67 - 1.6, -11.16)).iloc[0]
    assert miss["fig5_match"] and not miss["fig6_match"] and not miss["matches_paper"]
    # smooth road off by 1.2 points (> smooth_pp = 1)
    assert not rd.readings_table(_summary(-2.0, 12.67, -11.16, fig7_smooth=-1.91)).iloc[0]["fig7_match"]
    # Fig. 5 not "observable" at Poor (−0.5 % > −1 %)
    assert not rd.readings_table(_summary(-0.5, 12.67, -11.16)).iloc[0]["fig5_match"]
    text = rd.verdict_text(rd.readings_table(_summary(-0.5, 12.67, -11.16)))
    assert "(all three within the tolerances): none." in text


def test_pipeline_settings_defaults_and_errors():
    cfg = {"paper": {"roughness": {"levels": ["smooth", "good", "poor"]}}}
    s = rd.pipeline_settings(cfg)
    assert s["levels"] == ["smooth", "good", "poor"] and s["tolerances"] == rd.TOLERANCES
    assert rd.pipeline_settings({**cfg, "paper_readings": {"realisations": 8}})["realisations"] == 8
    # the key itself is checked by the pipeline schema (one validation layer)
    from bridgevib import inputs
    from bridgevib.config import load_yaml

    base = load_yaml(ROOT / "config" / "config.yaml")
    with pytest.raises(ConfigError, match=r"paper_readings.levels: expected a list holding smooth and poor"):
        inputs.check({**base, "paper_readings": {"levels": ["smooth", "good"]}}, "pipeline", "config.yaml")
    with pytest.raises(ConfigError, match=r"paper_readings.seeds: expected one of the keys"):
        inputs.check({**base, "paper_readings": {"seeds": 3}}, "pipeline", "config.yaml")


def test_claims_context_cites_the_readings_without_changing_verdicts():
    from bridgevib import claims

    table = pd.DataFrame([{"claim": 4, "statement": "s", "paper": "p", "reading": "A", "reproduction": "r",
                           "verdict": claims.FAILS, "basis": "b"}])
    plain = claims.claims_markdown(table)
    readings = rd.readings_table(_summary(-0.5, 12.67, -11.16))
    with_readings = claims.claims_markdown(table, readings=readings)
    assert "Where the paper's numbers could come from" not in plain
    assert "Where the paper's numbers could come from" in with_readings
    assert "numbers (all three within the tolerances): none" in with_readings
    table_lines = [line for line in plain.splitlines() if line.startswith("| 4 ")]
    assert table_lines and all(line in with_readings.splitlines() for line in table_lines)
