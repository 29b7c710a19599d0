"""Paper cases (issue 4): Section 3 experiments, sweep expansion, claims builder, figures.

Every number is checked against an independent route: an identity of the contact model
(l_ty = 0 is a point), a limit (a rigid tyre in series is no tyre), a closed form (springs
in series), or tables built by hand with known answers."""
import copy
import warnings
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from snakemake.utils import validate

from bridgevib import claims, experiments as ex, plotting
from bridgevib.contact import ContactModel
from bridgevib.inputs import schema_path
from bridgevib.solver import SolverSettings, simulate
from bridgevib.vehicle import GRAVITY, TRUCK_TABLE3, quarter_car, sprung_mass

SCHEMA = schema_path("pipeline")
FAST = dict(dt=1e-3, modes=6, elements=10)


def default_paper(**overrides) -> dict:
    """The ``paper`` section with every default filled by the schema (as the Snakefile does)."""
    cfg = {"paper": copy.deepcopy(overrides)}
    validate(cfg, str(SCHEMA))
    return cfg["paper"]


# ------------------------------------------------------------------ physics checks
@pytest.mark.parametrize("reading", ["A", "B"])
def test_zero_length_patch_is_point_contact_to_round_off(reading):
    cases = [ex.YangCase(reading, "poor", 3, "point", 0.0), ex.YangCase(reading, "poor", 3, "patch", 0.0)]
    _, peaks = ex.run_yang_cases(cases, **FAST)
    assert peaks.loc[1, "history_diff_vs_point"] <= 1e-12
    assert peaks.loc[0, "peak_midspan"] == pytest.approx(peaks.loc[1, "peak_midspan"], rel=1e-12)


def test_smooth_road_patch_difference_small_and_vanishing_with_length():
    lengths = [0.232, 0.116, 0.03, 0.001]
    cases = [ex.YangCase("A", "smooth", None, "point", 0.0)]
    cases += [ex.YangCase("A", "smooth", None, "patch", length) for length in lengths]
    _, peaks = ex.run_yang_cases(cases, dt=2.5e-4, modes=10)
    diff = ex.patch_point_differences(peaks).set_index("patch_length")["diff_percent"].abs()
    assert diff[0.232] < 0.1  # percent, the Yang case on a smooth road
    assert list(diff[lengths]) == sorted(diff[lengths], reverse=True)  # shrinks with the patch
    assert diff[0.001] < 1e-3


BATCH_CASES = [ex.YangCase(r, lv, s, c, length, stiffness_factor=kf)
               for r in ("A", "B") for lv, seeds in (("smooth", [None]), ("good", [1, 2]), ("poor", [1, 2, 3]))
               for s in seeds for c, length, kf in (("point", 0.0, 1.0), ("patch", 0.0, 1.0), ("patch", 0.116, 1.0),
                                                     ("patch", 0.116, 2.0))]
BATCH_CASES += [ex.YangCase("B", "smooth", None, "point", 0.0, damping_factor=0.2)]  # a system with one road
BATCH_CASES += [ex.YangCase(r, "poor", 2, c, length, n2=5.0)  # a case's own n2 (the sensitivity panel)
                for r in ("A", "B") for c, length in (("point", 0.0), ("patch", 0.232))]


def test_batched_yang_cases_equal_the_step_loop_one_case_at_a_time():
    """run_yang_cases integrates the cases of one coupled system together (one road per
    column of the batched kernel, histories kept); the one-at-a-time step loop
    (``batched=False``) is the reference. Peaks, histories and the patch-vs-point
    differences agree to 1e-9 of their scale (peak deflections relative; contact forces
    relative to the static tyre load, as the minimum may be near zero; histories and
    the history difference relative to the largest deflection), times of peak exactly."""
    kw = dict(FAST, terms=300, history_seeds=(None, 1))
    hist, peaks = ex.run_yang_cases(BATCH_CASES, **kw)
    hist_ref, peaks_ref = ex.run_yang_cases(BATCH_CASES, **kw, batched=False)
    assert list(peaks.columns) == list(peaks_ref.columns) and list(hist.columns) == list(hist_ref.columns)
    meta = list(ex.YangCase.__dataclass_fields__)
    pd.testing.assert_frame_equal(peaks[meta], peaks_ref[meta])
    pd.testing.assert_frame_equal(hist[meta + ["t", "x_vehicle"]], hist_ref[meta + ["t", "x_vehicle"]])
    np.testing.assert_allclose(peaks.peak_midspan, peaks_ref.peak_midspan, rtol=1e-9)
    np.testing.assert_array_equal(peaks.time_of_peak, peaks_ref.time_of_peak)
    np.testing.assert_allclose(peaks.peak_static_midspan, peaks_ref.peak_static_midspan, rtol=1e-12)
    load = ex.YANG["mass"] * GRAVITY
    np.testing.assert_allclose(peaks.min_contact_force, peaks_ref.min_contact_force, rtol=0, atol=1e-9 * load)
    np.testing.assert_allclose(peaks.history_diff_vs_point, peaks_ref.history_diff_vs_point, rtol=0, atol=1e-9)
    np.testing.assert_allclose(hist.midspan, hist_ref.midspan, rtol=0, atol=1e-9 * np.abs(hist_ref.midspan).max())
    assert set(hist.seed.dropna()) == {1} and hist.roughness.nunique() == 3  # smooth, good and poor seed 1
    zero = (peaks.contact == "patch") & (peaks.patch_length == 0.0)
    assert zero.sum() == 12 and peaks.loc[zero, "history_diff_vs_point"].max() <= 1e-12  # claim 1
    patch = (peaks.contact == "patch") & (peaks.patch_length > 0) & (peaks.stiffness_factor == 1.0)
    assert peaks.loc[patch, "history_diff_vs_point"].min() > 1e-5  # ...while a real patch differs
    point = peaks[peaks.contact == "point"].groupby("reading").peak_midspan
    assert (point.nunique() == point.size()).all()  # every road (and damping) gives its own answer


def test_batched_yang_cases_give_each_case_its_own_road(monkeypatch):
    """The roads fed to the batched kernel are those of experiments.roughness_road with
    each case's level, seed, n1, n2 (its own n2 where set) and terms: the patch means of
    the very profile the step loop gets (bit for bit), whose phases are
    ``default_rng(seed).uniform(0, 2π, terms)`` and whose frequency band is the case's;
    the smooth road is a column of zeros. Every column is a different road."""
    from bridgevib.solver import CoupledSystem

    fed = []
    original = CoupledSystem.integrate_ensemble

    def spy(self, r_mean, r_slope, **kw):
        fed.append((self, r_mean.copy(), r_slope.copy()))
        return original(self, r_mean, r_slope, **kw)

    monkeypatch.setattr(CoupledSystem, "integrate_ensemble", spy)
    terms, n1 = 300, 0.02
    ex.run_yang_cases(BATCH_CASES, **FAST, terms=terms, n1=n1, n2=4.0)
    groups: dict = {}  # the cases of each coupled system, in the given order
    for case in BATCH_CASES:
        groups.setdefault(ex._yang_system_key(case), []).append(case)
    batched = [g for g in groups.values() if len({c.road_key() for c in g}) > 1]  # one-road systems: step loop
    assert len(fed) == len(batched) == 8
    for (system, r_mean, r_slope), group in zip(fed, batched):
        c0 = group[0]
        assert system.vehicles[0].name == f"vehicle_{c0.reading}"
        assert system.contacts[0] == ex.contact_model(c0.contact, c0.patch_length)
        tyre = ex.yang_vehicle(c0.reading, stiffness_factor=c0.stiffness_factor).tyres[0]
        assert system.tyres.k[0] == tyre.stiffness
        roads = list(dict.fromkeys(c.road_key() for c in group))
        assert r_mean.shape == (system.nt, 1, len(roads))
        for col, (level, seed, case_n2) in enumerate(roads):
            road = ex.roughness_road(level, seed, n1=n1, n2=case_n2 if case_n2 is not None else 4.0, terms=terms)
            if road is None:
                assert level == "smooth" and not r_mean[:, :, col].any() and not r_slope[:, :, col].any()
                continue
            prof = road.track("left")
            np.testing.assert_array_equal(prof.phases, np.random.default_rng(seed).uniform(0, 2 * np.pi, terms))
            assert (prof.terms, prof.n1, prof.n2) == (terms, n1, 5.0 if case_n2 == 5.0 else 4.0)
            mean, slope = system.road_means(road)
            np.testing.assert_array_equal(r_mean[:, :, col], mean)
            np.testing.assert_array_equal(r_slope[:, :, col], slope)
        assert len({r_mean[:, 0, k].tobytes() for k in range(r_mean.shape[2])}) == r_mean.shape[2]


def test_reading_B_with_rigid_tyre_is_reading_A():
    # a massless tyre of (practically) infinite stiffness in series is no tyre at all:
    # quarter car (5750 kg on 1595 kN/m + 1100 N·s/m over a rigid tyre) = sprung mass
    bridge = ex.yang_bridge(10)
    road = ex.roughness_road("poor", 5)
    v = ex.YANG["speed"]
    a = sprung_mass(5750.0, 1.595e6, 1100.0, speed=v)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        wa = simulate(bridge, [a], ContactModel("point"), road=road,
                      settings=SolverSettings(dt=1e-3, modes=6)).deflection[:, 0]
        err = []
        for k_tyre in (1e8, 1e10, 1e12):
            b = quarter_car(5750.0, 0.0, 1.595e6, 1100.0, k_tyre, 0.0, speed=v)
            wb = simulate(bridge, [b], ContactModel("point"), road=road,
                          settings=SolverSettings(dt=1e-3, modes=6)).deflection[:, 0]
            err.append(np.max(np.abs(wa - wb)) / np.max(wa))
    assert err[-1] < 1e-4 and err[0] > err[1] > err[2]  # converges to reading A as k_tyre → ∞
    # ...while the paper's 44 456 N/m tyre changes the answer (the limit is not trivial)
    soft = quarter_car(5750.0, 0.0, 1.595e6, 1100.0, 44456.0, 0.0, speed=v)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        rs = simulate(bridge, [soft], ContactModel("point"), road=road, settings=SolverSettings(dt=1e-3, modes=6))
    assert np.max(np.abs(rs.deflection[:, 0] - wa)) / np.max(wa) > 1e-2


def test_reading_B_static_deflection_is_springs_in_series():
    veh = ex.yang_vehicle("B")
    y, loads = veh.static_state()
    W = 5750.0 * GRAVITY
    assert y[0] == pytest.approx(W / 1.595e6 + W / 44456.0, rel=1e-12)
    assert loads[0] == pytest.approx(W, rel=1e-12)
    a = ex.yang_vehicle("A", stiffness_factor=2.0, damping_factor=0.2)
    assert a.tyres[0].stiffness == 2 * 1.595e6 and a.tyres[0].damping == pytest.approx(220.0)
    b = ex.yang_vehicle("B", stiffness_factor=0.2)
    assert b.tyres[0].stiffness == pytest.approx(0.2 * 44456.0) and b.K[0, 0] == 1.595e6
    with pytest.raises(ValueError, match="reading"):
        ex.yang_vehicle("C")


# ------------------------------------------------------------------ sweep expansion
def test_sweep_expansion_from_config():
    paper = default_paper()
    rough = ex.expand_fig5(paper, "poor")
    assert len(rough) == len(set(rough)) == 2 * 20 * 4  # readings × seeds × (point, l=0, 0.116, 0.232)
    assert {(c.contact, c.patch_length) for c in rough} == {("point", 0.0), ("patch", 0.0), ("patch", 0.116),
                                                          ("patch", 0.232)}
    assert {c.seed for c in rough} == set(range(1, 21))
    smooth = ex.expand_fig5(paper, "smooth")
    assert len(smooth) == 8 and {c.seed for c in smooth} == {None}
    tyre = ex.expand_tyre(paper, "damping", "good")
    assert {c.damping_factor for c in tyre} == {0.2, 1.0, 2.0} and {c.stiffness_factor for c in tyre} == {1.0}
    assert {(c.contact, c.patch_length) for c in tyre} == {("patch", 0.116)} and len(tyre) == 2 * 20 * 3
    sens = ex.expand_sensitivity(paper, 5.0)
    assert len(sens) == 2 * 3 * 20 * 2 and {c.n2 for c in sens} == {5.0}
    assert {c.roughness for c in sens} == {"good", "average", "poor"}
    # the lists in the config drive the sweeps
    small = default_paper(readings=["B"], roughness={"n_seeds": 3, "first_seed": 7, "levels": ["smooth", "poor"]},
                          fig5={"patch_lengths": [0.0, 0.2]}, tyre_sweep={"stiffness_factors": [0.5, 4.0]})
    assert len(ex.expand_fig5(small, "poor")) == 3 * 3
    assert {c.seed for c in ex.expand_fig5(small, "poor")} == {7, 8, 9}
    assert {c.stiffness_factor for c in ex.expand_tyre(small, "stiffness", "poor")} == {0.5, 4.0}
    assert len(ex.expand_sensitivity(small, 1.0)) == 1 * 1 * 3 * 2


def test_schema_rejects_bad_paper_config():
    with pytest.raises(Exception):
        default_paper(readings=["C"])
    with pytest.raises(Exception):
        default_paper(roughness={"n_seeds": 0})


# ------------------------------------------------------------------ derived tables
def test_differences_changes_and_spread_by_hand():
    peaks = pd.DataFrame([
        {"reading": "A", "roughness": "poor", "seed": 1, "n2": np.nan, "contact": "point", "patch_length": 0.0,
         "peak_midspan": 2.0},
        {"reading": "A", "roughness": "poor", "seed": 1, "n2": np.nan, "contact": "patch", "patch_length": 0.2,
         "peak_midspan": 1.9},
        {"reading": "A", "roughness": "poor", "seed": 2, "n2": np.nan, "contact": "point", "patch_length": 0.0,
         "peak_midspan": 4.0},
        {"reading": "A", "roughness": "poor", "seed": 2, "n2": np.nan, "contact": "patch", "patch_length": 0.2,
         "peak_midspan": 4.2},
    ])
    d = ex.patch_point_differences(peaks)
    assert d["diff_percent"].tolist() == pytest.approx([-5.0, 5.0])
    s = ex.spread(d, "diff_percent", ["reading"]).iloc[0]
    assert s["mean"] == pytest.approx(0.0) and s["std"] == pytest.approx(np.sqrt(50.0))
    assert s["frac_negative"] == 0.5 and s["p05"] == pytest.approx(-4.5)
    tyre = pd.DataFrame([{"reading": "B", "roughness": "smooth", "seed": None, "stiffness_factor": f,
                          "damping_factor": 1.0, "peak_midspan": p} for f, p in ((0.2, 1.0), (1.0, 1.05), (2.0, 1.1))])
    ch = ex.tyre_changes(tyre, "stiffness")
    assert ch["change_percent"].tolist() == pytest.approx([10.0])


def test_table3_matches_the_paper():
    t = ex.table3()
    paper = t.dropna(subset=["paper"])
    assert len(paper) == 20 and np.all(paper["relative_difference"] == 0.0)
    assert set(paper["parameter"]) == set(TRUCK_TABLE3)
    assert "| body_mass | m_t | kg | 28054 | 28054 |" in ex.table3_markdown(t)


# ------------------------------------------------------------------ claims builder
def synthetic_fig5(rng) -> pd.DataFrame:
    """Reading A built to satisfy claims 1-3, reading B built to fail them."""
    rows = []
    gaps = {"A": {"good": 0.02, "average": 0.04, "poor": 0.08}, "B": {"good": -0.01, "average": -0.01, "poor": -0.01}}
    for reading in ("A", "B"):
        for level in ("smooth", "good", "average", "poor"):
            seeds = [None] if level == "smooth" else list(range(1, 21))
            for seed in seeds:
                point = 2.0e-3 * (1 + 0.1 * rng.standard_normal())
                gap = 0.001 if level == "smooth" else gaps[reading][level] * (1 + 0.1 * rng.standard_normal())
                if reading == "B" and level == "smooth":
                    gap = -0.03  # 3 %: not "nearly the same"
                for contact, length, peak, hist in (("point", 0.0, point, 0.0), ("patch", 0.0, point,
                                                                                  0.0 if reading == "A" else 1e-6),
                                                    ("patch", 0.2, point * (1 - gap), 0.05)):
                    rows.append({"reading": reading, "roughness": level, "seed": seed, "n2": np.nan,
                                 "contact": contact, "patch_length": length, "peak_midspan": peak,
                                 "history_diff_vs_point": hist, "min_contact_force": 1.0})
    return pd.DataFrame(rows)


def synthetic_tyre(rng) -> pd.DataFrame:
    """Stiffness: reading A reproduces the paper (+2.9 % smooth, +12.67 % poor); damping:
    reading A lowers the deflection but far less than the paper says (must fail)."""
    rows = []
    target = {"stiffness": {"smooth": 2.9, "good": 6.0, "average": 9.0, "poor": 12.67},
              "damping": {"smooth": -0.5, "good": -0.6, "average": -0.8, "poor": -1.0}}
    for sweep in ("stiffness", "damping"):
        for level in ("smooth", "good", "average", "poor"):
            for seed in ([None] if level == "smooth" else range(1, 21)):
                base = 2e-3 * (1 + 0.1 * rng.standard_normal())
                change = target[sweep][level] * (1 + (0 if seed is None else 0.05 * rng.standard_normal()))
                for f, p in ((0.2, base), (1.0, base * (1 + change / 200)), (2.0, base * (1 + change / 100))):
                    rows.append({"sweep": sweep, "reading": "A", "roughness": level, "seed": seed, "n2": np.nan,
                                 "contact": "patch", "patch_length": 0.116,
                                 "stiffness_factor": f if sweep == "stiffness" else 1.0,
                                 "damping_factor": f if sweep == "damping" else 1.0, "peak_midspan": p,
                                 "min_contact_force": -1.0 if level == "poor" else 1.0})
    return pd.DataFrame(rows)


def verdicts(table):
    return {(r.claim, r.reading): r.verdict for r in table.itertuples()}


def test_claims_builder_verdicts_on_synthetic_tables():
    rng = np.random.default_rng(0)
    fig5, tyre = synthetic_fig5(rng), synthetic_tyre(rng)
    freqs = pd.DataFrame({"mode": [1, 2, 3], "measured_hz": [3.663, 4.689, 6.010],
                          "nominal_model_hz": [2.6, 3.1, 4.0], "reconstructed_hz": [3.70, 4.75, 6.10]})
    table = claims.build_claims(fig5, tyre, freqs, levels=["smooth", "good", "average", "poor"])
    v = verdicts(table)
    assert v[(1, "A")] == claims.HOLDS and v[(1, "B")] == claims.FAILS
    assert v[(2, "A")] == claims.HOLDS and v[(2, "B")] == claims.FAILS
    assert v[(3, "A")] == claims.HOLDS and v[(3, "B")] == claims.FAILS
    assert v[(4, "A")] == claims.HOLDS
    assert v[(5, "A")] == claims.FAILS  # direction right, magnitude ten times too small
    assert v[(6, "—")] == claims.HOLDS  # picks reconstructed_hz, not nominal_model_hz (−30 %)
    assert v[(7, "—")] == claims.UNCHECKABLE
    assert set(table["verdict"]) <= {claims.HOLDS, claims.FAILS, claims.UNCHECKABLE}
    # stricter thresholds turn a verdict round: the thresholds are used, not decoration
    strict = claims.build_claims(fig5, tyre, freqs, thresholds={"frequency_error_percent": 0.5,
                                                                "observable_percent": 20.0})
    assert verdicts(strict)[(6, "—")] == claims.FAILS and verdicts(strict)[(3, "A")] == claims.FAILS
    # without an updating table claim 6 cannot be checked
    assert verdicts(claims.build_claims(fig5, tyre, None))[(6, "—")] == claims.UNCHECKABLE
    md = claims.claims_markdown(table, comparison=claims.reading_comparison(tyre),
                                tension=claims.tension_summary(tyre))
    assert "## Verdict thresholds" in md and "`seed_fraction` = 0.95" in md
    assert md.count("\n| 4 |") == 1 and "reading A poor: 100% of" in md


def test_claims_on_the_real_section3_runs_are_reproducible_and_honest():
    """A small run of the real cases: claims 1 and 2 must hold (identities of the model)."""
    paper = default_paper(readings=["A", "B"], roughness={"n_seeds": 2, "levels": ["smooth", "poor"]},
                          fig5={"patch_lengths": [0.0, 0.232]})
    kw = {**ex.yang_settings(paper), **FAST}
    peaks = pd.concat([ex.run_yang_cases(ex.expand_fig5(paper, lv), **kw)[1] for lv in ("smooth", "poor")])
    v = verdicts(claims.build_claims(peaks, peaks.iloc[0:0]))
    assert v[(1, "A")] == v[(1, "B")] == claims.HOLDS
    assert v[(2, "A")] == v[(2, "B")] == claims.HOLDS
    assert v[(4, "A, B")] == claims.UNCHECKABLE  # no sweep table given


# ------------------------------------------------------------------ figures
def _labels(fig):
    return [(ax.get_xlabel(), ax.get_ylabel()) for ax in fig.axes if ax.get_visible()]


def test_fig05_figure_axes_and_styles(tmp_path):
    paper = default_paper(readings=["A"], roughness={"n_seeds": 1, "levels": ["smooth", "good"]},
                          fig5={"patch_lengths": [0.0, 0.116]})
    kw = {**ex.yang_settings(paper), **FAST}
    hist = pd.concat([ex.run_yang_cases(ex.expand_fig5(paper, lv), **kw)[0] for lv in ("smooth", "good")])
    fig = plotting.fig05_figure(hist)
    labels = _labels(fig)
    assert len(labels) == 2 and labels[0] == ("time t (s)", "mid-span deflection\n(mm, down +)")
    by_label = {ln.get_label(): ln for ln in fig.axes[0].get_lines()}
    assert set(by_label) == {"point contact (l$_{ty}$ = 0)", "patch l$_{ty}$ = 116 mm"}  # l = 0 patch not drawn
    lines = [by_label["point contact (l$_{ty}$ = 0)"], by_label["patch l$_{ty}$ = 116 mm"]]
    assert lines[0].get_color() == plotting.CONTACT_STYLE["point"]["color"]
    assert lines[0].get_linestyle() == "--" and lines[1].get_color() == plotting.CONTACT_STYLE["patch"]["color"]
    assert max(lines[0].get_ydata()) == pytest.approx(
        1e3 * hist[(hist.contact == "point") & (hist.roughness == "smooth")].midspan.max(), rel=1e-6)
    paths = plotting.save(fig, tmp_path / "fig05_test")
    assert [p.suffix for p in paths] == [".png", ".pdf"] and all(p.stat().st_size > 0 for p in paths)


def test_field_figure_reads_the_run_contract(tmp_path):
    # synthetic run tables in the field engineer's layout: runs/<run>/<contact>.csv, columns t + sensors (m)
    t = np.linspace(0, 10, 201)
    for run, amp in (("bump_I", 1e-3), ("bump_II", 2e-3)):
        for contact, scale in (("point", 1.1), ("patch", 1.0)):
            f = tmp_path / "runs" / run / f"{contact}.csv"
            f.parent.mkdir(parents=True, exist_ok=True)
            pd.DataFrame({"t": t, "span4_mid_girder3": scale * amp * np.sin(np.pi * t / 10)}).to_csv(f, index=False)
    runs = {run: {c: pd.read_csv(tmp_path / "runs" / run / f"{c}.csv") for c in ("point", "patch")}
            for run in ("bump_I", "bump_II")}
    fig = plotting.field_runs_figure(runs, "span4_mid_girder3", {"bump_I": "Bump-I"})
    assert _labels(fig) == [("time t (s)", "deflection (mm, down +)")] * 2
    assert "span 4 mid-span, girder 3" in fig.texts[0].get_text()  # the sensor location, in the suptitle
    ax = fig.axes[0]
    assert ax.get_title() == "Bump-I"
    point, patch = ax.get_lines()
    assert point.get_color() == plotting.CONTACT_STYLE["point"]["color"]
    assert patch.get_linestyle() == plotting.CONTACT_STYLE["patch"]["linestyle"]
    assert max(point.get_ydata()) == pytest.approx(1.1, rel=1e-3)  # mm
    with pytest.raises(KeyError, match="span4_mid_girder3"):
        plotting.field_runs_figure({"x": {"point": pd.DataFrame({"t": t, "other": t})}}, "span4_mid_girder3")


def test_summary_figures_axes(tmp_path):
    rng = np.random.default_rng(1)
    fig5 = synthetic_fig5(rng)
    d = ex.patch_point_differences(fig5)
    s2 = plotting.seed_spread_figure(d, ["good", "average", "poor"])
    assert _labels(s2)[0] == ("roughness class (paper classification)", "peak patch / peak point − 1 (%)")
    d1 = d[d.roughness != "smooth"].copy()
    d1 = pd.concat([d1.assign(n2=1.0), d1.assign(n2=5.0)])
    s1 = plotting.sensitivity_n2_figure(d1)
    assert _labels(s1)[0] == ("roughness cut-off n$_2$ (cycle/m)", "peak patch / peak point − 1 (%)")
    assert s1.axes[0].get_xscale() == "log"
    road = ex.roughness_road("good", 2)
    prof, psd = ex.road_profile_tables(road, (0.0, 60.0), 0.05)
    f11 = plotting.road_profiles_figure(prof, psd, n_max=4.0)
    assert _labels(f11) == [("position along the bridge x (m)", "road elevation r (mm, up +)"),
                            ("spatial frequency n (cycle/m)", "PSD φ(n) (m³/cycle)")]
    # the left and right tracks are different realisations with the class's variance
    left, right = (prof[prof.track == k].elevation.to_numpy() for k in ("left", "right"))
    assert not np.allclose(left, right)


def _ensemble_tables(rng, n=200):
    """Ensemble tables for reading A: patch vs point centred on zero (claim 3 must fail
    although the 20 synthetic paper seeds satisfy it), stiffness change +40 % at Poor
    (outside the paper's +12.67 %: claim 4 must fail)."""
    paired, tyre = [], []
    for level in ("good", "average", "poor"):
        paired.append(pd.DataFrame({"family": "yang", "group": "reading A", "roughness": level,
                                    "patch_length": 0.116, "seed": np.arange(n),
                                    "diff_percent": 0.5 * rng.standard_normal(n)}))
        tyre.append(pd.DataFrame({"reading": "A", "roughness": level, "seed": np.arange(n), "parameter": "stiffness",
                                  "factor_low": 0.2, "factor_high": 2.0, "peak_low": 1.0, "peak_high": 1.4,
                                  "change_percent": 40.0 + rng.standard_normal(n)}))
    return pd.concat(paired, ignore_index=True), pd.concat(tyre, ignore_index=True)


def test_claims_take_rough_road_verdicts_from_the_ensembles():
    rng = np.random.default_rng(0)
    fig5, tyre = synthetic_fig5(rng), synthetic_tyre(rng)
    paired, ens_tyre = _ensemble_tables(rng)
    levels = ["smooth", "good", "average", "poor"]
    before = verdicts(claims.build_claims(fig5, tyre, levels=levels))
    assert before[(3, "A")] == claims.HOLDS and before[(4, "A")] == claims.HOLDS
    table = claims.build_claims(fig5, tyre, levels=levels, ensemble_paired=paired, ensemble_tyre=ens_tyre)
    v = verdicts(table)
    assert v[(3, "A")] == claims.FAILS and v[(4, "A")] == claims.FAILS
    assert v[(3, "B")] == before[(3, "B")]  # no ensemble for reading B: the paper runs decide
    row = table[(table.claim == 3) & (table.reading == "A")].iloc[0]
    assert "good, average, poor: roughness ensembles, 200 realisations" in row["basis"]
    assert "Wilcoxon p" in row["reproduction"] and "95 % CI" in row["reproduction"]
    row4 = table[(table.claim == 4) & (table.reading == "A")].iloc[0]
    assert "smooth road: the deterministic paper run" in row4["basis"] and "paper +12.67 % at poor outside" \
        in row4["basis"]
    # an ensemble of the Poor road only: that level from the ensemble, the others from the paper runs
    part = claims.build_claims(fig5, tyre, levels=levels, ensemble_paired=paired[paired.roughness == "poor"])
    basis = part[(part.claim == 3) & (part.reading == "A")].iloc[0]["basis"]
    assert "poor: roughness ensembles" in basis and "good, average: the paper runs, 20 seeds" in basis
    with pytest.raises(ValueError, match="patch_length"):
        claims.build_claims(fig5, tyre, ensemble_paired=paired.drop(columns="patch_length"))
