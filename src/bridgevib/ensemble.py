"""Roughness ensembles: many road realisations of one case, advanced together, and the
statistics a claim about rough roads needs (the paper draws each from one realisation).

* :func:`ensemble_road_means` — patch means of every tyre for R roads ``(nt, J, R)``;
  spectral roughness is evaluated for all roads at once (:func:`road.ensemble_patch_means`),
  deterministic parts (bumps, steps) once.
* :func:`run_ensemble` — a case, a list of seeds: per-realisation peak deflection, dynamic
  amplification and minimum contact force, in chunks of seeds (memory stays bounded; only
  statistics are kept).
* :func:`describe` and :func:`paired_difference` — mean, standard deviation, 5/50/95 %
  percentiles with seeded BCa bootstrap confidence intervals (scipy.stats.bootstrap); the paired patch-minus-point
  difference with the same seeds and whether it differs from zero (Wilcoxon signed-rank).
* :func:`jtg_d60_impact_factor`, :data:`AASHTO_IMPACT` — design-code dynamic allowances.
"""
from __future__ import annotations

import copy
import functools
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np
import pandas as pd

from .blas import single_threaded
from .road import (Profile, SpectralProfile, SumProfile, _uniform_patch_means, build_road, roughness_phases,
                   spectral_patch_means)
from .contact import road_patch_means
from .solver import CoupledSystem

#: Smallest sample for which :func:`bootstrap_ci` uses BCa (smaller: percentile interval).
BCA_MIN_N = 10

#: AASHTO LRFD dynamic load allowance for truck loads (Table 3.6.2.1-1), IM = 33 %.
AASHTO_IMPACT = 0.33


def jtg_d60_impact_factor(f: float | np.ndarray) -> np.ndarray:
    """Impact factor μ of the Chinese code JTG D60 from the fundamental frequency f (Hz):
    0.05 for f < 1.5 Hz, 0.1767 ln f − 0.0157 for 1.5 ≤ f ≤ 14 Hz, 0.45 above 14 Hz."""
    f = np.asarray(f, dtype=float)
    return np.where(f < 1.5, 0.05, np.where(f > 14.0, 0.45, 0.1767 * np.log(np.clip(f, 1e-12, None)) - 0.0157))


def _split(profile: Profile) -> tuple[list[SpectralProfile], Profile]:
    comps = list(profile.components) if isinstance(profile, SumProfile) else [profile]
    spectral = [c for c in comps if isinstance(c, SpectralProfile)]
    rest = SumProfile([c for c in comps if not isinstance(c, SpectralProfile)])
    return spectral, rest


def _with_seed(road_cfg: dict, seed: int) -> dict:
    if not isinstance(road_cfg, dict) or not isinstance(road_cfg.get("roughness"), dict):
        raise ValueError("an ensemble needs a case whose road has random roughness (road.roughness with a seed)")
    cfg = copy.deepcopy(road_cfg)
    cfg["roughness"]["seed"] = int(seed)
    return cfg


def ensemble_road_means(system: CoupledSystem, road_cfg: dict, seeds: Sequence[int], base_dir,
                        file=None) -> tuple[np.ndarray, np.ndarray]:
    """``(⟨r⟩, ⟨dr/dx⟩)`` of every tyre for the case's road with each seed, ``(nt, J, R)``.

    The road is built (and validated) once; the random part of each track is then
    evaluated for all seeds together from their phases (:func:`road.roughness_phases`,
    the same as :func:`road.build_road` would draw), and the deterministic parts (bumps,
    steps) once. Where that does not apply (radial contact, whose road mean is a
    weighted quadrature) each seed's road is built and evaluated in turn."""
    seeds = [int(s) for s in seeds]
    R = len(seeds)
    first = build_road(_with_seed(road_cfg, seeds[0]), base_dir, file)
    tracks_mode = (first.config.get("roughness") or {}).get("tracks", "independent")
    r_mean = np.zeros((system.nt, system.J, R))
    r_slope = np.zeros((system.nt, system.J, R))
    roads = None
    for j in range(system.J):
        track, contact, x = system.tyres.track[j], system.tyres.contact[j], system.xt[:, j]
        spectral, rest = _split(first.track(track))
        if contact.exact_road_mean and len(spectral) == 1:
            sp = spectral[0]
            phases = roughness_phases(seeds, sp.terms, track, tracks_mode)
            r_mean[:, j], r_slope[:, j] = spectral_patch_means(sp.n, sp.amplitudes, phases, x, contact.length)
            m, s = road_patch_means(rest, x, contact)
            r_mean[:, j] += m[:, None]
            r_slope[:, j] += s[:, None]
        else:
            if roads is None:
                roads = [build_road(_with_seed(road_cfg, s), base_dir, file) for s in seeds]
            for r, road in enumerate(roads):
                r_mean[:, j, r], r_slope[:, j, r] = road_patch_means(road.track(track), x, contact)
    return r_mean, r_slope


def _scaled_spectrum(profile: SpectralProfile) -> tuple[float, np.ndarray] | None:
    """``(s, A_unit)`` with ``A_k = s·A_unit,k``: the amplitudes of the same spectrum
    shape at ``φ(n0) = 1`` m³/cycle and ``s = sqrt(φ(n0))``; None where the amplitudes are
    not proportional to that (checked, not assumed)."""
    from dataclasses import replace

    unit = SpectralProfile(replace(profile.psd, gd=1.0), phases=profile.phases, n1=profile.n1, n2=profile.n2,
                           terms=profile.terms, amplitude=profile.amplitude).amplitudes
    s = float(np.sqrt(profile.psd.gd))
    if not np.allclose(profile.amplitudes, s * unit, rtol=1e-12, atol=0.0):
        return None
    return s, unit


def _road_split(system: CoupledSystem, case, seed: int):
    """The case's road (with ``seed``) as ``s × (one unit spectrum per track) + (a
    deterministic rest)`` for every tyre: ``(s, tracks_mode, [(spectrum, A_unit, rest)])``,
    or None where that does not hold (radial contact, several or no spectral parts,
    tracks of different scales)."""
    base_dir = case.file.parent if case.file is not None else Path.cwd()
    road = build_road(_with_seed(case.raw.get("road"), seed), base_dir, case.file)
    tracks_mode = (road.config.get("roughness") or {}).get("tracks", "independent")
    parts, scales = [], set()
    for j in range(system.J):
        spectral, rest = _split(road.track(system.tyres.track[j]))
        scaled = _scaled_spectrum(spectral[0]) if len(spectral) == 1 else None
        if scaled is None or not system.tyres.contact[j].exact_road_mean:
            return None
        scales.add(scaled[0])
        parts.append((spectral[0], scaled[1], rest))
    if len(scales) != 1:
        return None
    return scales.pop(), tracks_mode, parts


def _same_unit_road(a, b) -> bool:
    """Whether two road splits share the unit roads (grid, amplitudes, tracks)."""
    return a[1] == b[1] and all(pa[0].terms == pb[0].terms and np.array_equal(pa[0].n, pb[0].n)
                                and np.array_equal(pa[1], pb[1]) for pa, pb in zip(a[2], b[2]))


def _uniform_grid(x: np.ndarray) -> tuple[float, float] | None:
    """``(x0, h)`` of uniformly spaced positions ``x0 + i·h`` (a tyre at constant speed;
    the test of :func:`road.spectral_patch_means`), else None."""
    if x.size < 3:
        return None
    h = (x[-1] - x[0]) / (x.size - 1)
    if not (h > 0 and np.allclose(np.diff(x), h, rtol=1e-9, atol=1e-12 * max(1.0, abs(x[-1])))):
        return None
    return float(x[0]), float(h)


#: tyres whose grids differ by k·h within this many steps share one evaluation
SHARED_GRID_TOL = 1e-6


def _shared_grids(system: CoupledSystem, parts) -> list[tuple[list[int], list[int]]]:
    """Tyres whose unit roads are one function of position sampled on one grid, shifted
    by whole steps: ``[(tyres, shifts)]``. A tyre at ``x0_j + i·h`` on the same track,
    spectrum and patch length as a tyre at ``x0 + i·h`` with ``(x0_j − x0)/h`` a whole
    number ``k_j`` sees at step ``i`` the road the other sees at step ``i + k_j``: the
    axles of one vehicle at constant speed whose spacings are whole steps (the JTG D60
    vehicle at every default speed), so one evaluation on the union of their grids serves
    all. Tyres without such partners form groups of one (shift 0)."""
    groups: list[tuple[list[int], list[int], tuple]] = []
    for j, (sp, amplitudes, _rest) in enumerate(parts):
        grid = _uniform_grid(system.xt[:, j])
        key = (system.tyres.track[j], system.tyres.contact[j].length)
        for g in groups:
            jr, x0, h = g[2][:3]
            sp_r, amp_r, _ = parts[jr]
            if grid is None or x0 is None or key != g[2][3:] or not np.isclose(grid[1], h, rtol=1e-12, atol=0.0):
                continue
            if sp.terms != sp_r.terms or not (np.array_equal(sp.n, sp_r.n) and np.array_equal(amplitudes, amp_r)):
                continue
            k = (grid[0] - x0) / h
            if abs(k - round(k)) <= SHARED_GRID_TOL:
                g[0].append(j)
                g[1].append(int(round(k)))
                break
        else:
            groups.append(([j], [0], (j, *(grid if grid is not None else (None, None)), *key)))
    return [(tyres, shifts) for tyres, shifts, _ in groups]


def _split_road_means(system: CoupledSystem, split, seeds: Sequence[int]):
    """``((⟨r⟩, ⟨dr/dx⟩) of the deterministic rest (nt, J), (the same) of the unit roughness
    with each seed (nt, J, R))`` of a road split by :func:`_road_split`. The unit means
    are views of ``(J, R, nt)`` arrays (each road's history contiguous, as the chirp-z
    transform gives it); tyres on one grid (:func:`_shared_grids`) share one evaluation."""
    _, tracks_mode, parts = split
    nt, J, R = system.nt, system.J, len(seeds)
    base = np.zeros((2, nt, J))
    unit = np.empty((2, J, R, nt))
    for tyres, shifts in _shared_grids(system, parts):
        j0 = tyres[int(np.argmin(shifts))]
        lo, hi = min(shifts), max(shifts)
        sp, amplitudes, _ = parts[j0]
        contact, x = system.tyres.contact[j0], system.xt[:, j0]
        phases = roughness_phases(seeds, sp.terms, system.tyres.track[j0], tracks_mode)
        grid = _uniform_grid(x)
        if grid is None:
            m, sl = spectral_patch_means(sp.n, amplitudes, phases, x, contact.length)
            unit[0, j0], unit[1, j0] = m.T, sl.T
        else:
            c = (amplitudes * np.sinc(sp.n * float(contact.length)))[:, None] * np.exp(1j * phases)
            m, sl = _uniform_patch_means(sp.n, c, grid[0], grid[1], nt + hi - lo, rows=True)
            for j, k in zip(tyres, shifts):
                unit[0, j], unit[1, j] = m[:, k - lo:k - lo + nt], sl[:, k - lo:k - lo + nt]
    for j, (_sp, _amplitudes, rest) in enumerate(parts):
        base[0, :, j], base[1, :, j] = road_patch_means(rest, system.xt[:, j], system.tyres.contact[j])
    return (base[0], base[1]), (unit[0].transpose(2, 0, 1), unit[1].transpose(2, 0, 1))


def _system_key(case) -> str:
    """Cases with the same key share one coupled system and one unit road: the case
    mapping (and file) without the roughness level (``road.roughness.class`` / ``gd``)."""
    import json

    raw = copy.deepcopy(case.raw)
    rough = (raw.get("road") or {}).get("roughness")
    if isinstance(rough, dict):
        rough.pop("class", None)
        rough.pop("gd", None)
    return json.dumps([str(case.file), raw], sort_keys=True, default=str)


def _ensemble_results(system: CoupledSystem, cases: Sequence, seeds: Sequence[int]) -> list:
    """One :class:`~bridgevib.solver.EnsembleResult` per case (cases of one system).

    A road of one spectrum (plus deterministic features) whose cases differ only in its
    level: the system is integrated once for the unit roughness and once for the rest
    (:meth:`CoupledSystem.integrate_ensemble_scaled`), each case's statistics are formed
    from the two with its scale (unilateral tyres: the realisations that lift off at a
    level, and every realisation of a vehicle with friction, are integrated again with
    that level's roads). Each case takes this route whatever other cases are given with
    it, so its numbers do not depend on the grouping. Otherwise each case is integrated
    with its own roads (:meth:`CoupledSystem.integrate_ensemble`)."""
    splits = [_road_split(system, c, seeds[0]) for c in cases]
    if any(s is None for s in splits) or not all(_same_unit_road(splits[0], s) for s in splits[1:]):
        splits = None
    if splits is None:
        return [system.integrate_ensemble(*ensemble_road_means(
            system, c.raw.get("road"), seeds, c.file.parent if c.file is not None else Path.cwd(), c.file))
            for c in cases]
    base, unit = _split_road_means(system, splits[0], seeds)
    return system.integrate_ensemble_scaled(*base, *unit, [s[0] for s in splits])


def _frame(seeds: Sequence[int], res) -> pd.DataFrame:
    frame = {"seed": list(seeds)}
    for o, name in enumerate(res.output_names):
        frame[f"{name}.peak_deflection"] = res.peak_deflection[o]
        frame[f"{name}.dynamic_amplification"] = res.dynamic_amplification[o]
        frame[f"{name}.time_of_peak"] = res.time_of_peak[o]
        frame[f"{name}.peak_acceleration"] = res.peak_acceleration[o]
    for j, name in enumerate(res.tyre_names):
        frame[f"{name}.min_contact_force"] = res.min_contact_force[j]
    if res.lift_off_steps is not None:  # unilateral tyres: the steps each spent off the road
        for j, name in enumerate(res.tyre_names):
            frame[f"{name}.lift_off_steps"] = res.lift_off_steps[j]
    return pd.DataFrame(frame)


def ensemble_groups(cases: dict) -> list[list[str]]:
    """The names of ``{name: Case}`` grouped by shared coupled system and unit road (cases
    that differ at most in the roughness level), in the given order."""
    groups: dict[str, list[str]] = {}
    for name, case in cases.items():
        groups.setdefault(_system_key(case), []).append(name)
    return list(groups.values())


@single_threaded
def run_ensembles(cases: dict, seeds: Sequence[int], *, chunk: int = 250,
                  progress: Callable[[int, int], None] | None = None) -> dict[str, pd.DataFrame]:
    """:func:`run_ensemble` of several cases ``{name: Case}`` with the same seeds. Cases
    that differ only in the roughness level (``road.roughness.class`` or ``gd``) of
    bonded tyres share one coupled system and one integration (see
    :func:`_ensemble_results`); the numbers are those each case gives alone.
    ``progress(done, total)`` counts realisations over all cases."""
    seeds = [int(s) for s in seeds]
    out: dict[str, list[pd.DataFrame]] = {name: [] for name in cases}
    done, total = 0, len(seeds) * len(cases)
    for names in ensemble_groups(cases):
        members = [cases[n] for n in names]
        c0 = members[0]
        system = CoupledSystem(c0.bridge, c0.vehicles, c0.contacts, c0.outputs, c0.settings)
        for k in range(0, len(seeds), chunk):
            part = seeds[k:k + chunk]
            for name, res in zip(names, _ensemble_results(system, members, part)):
                out[name].append(_frame(part, res))
            done += len(part) * len(names)
            if progress is not None:
                progress(done, total)
    return {name: pd.concat(out[name], ignore_index=True) for name in cases}


@single_threaded
def run_batch(specs: dict[str, dict], seeds: Sequence[int], *,
              log: Callable[[list[str], int, float], None] | None = None) -> dict[str, pd.DataFrame]:
    """The realisations of every case of a batch ``{name: case mapping}`` for ``seeds``, in
    one chunk: the work of one ``ensemble_chunk`` job of the pipeline. Cases with the same
    bridge mapping share one bridge object (built, and its modes computed, once; the
    numbers are the same as with a bridge of their own), and cases that differ only in the
    roughness level share one integration (:func:`run_ensembles`; the numbers are those of
    each case alone). ``log(names, realisations, seconds)`` after each shared integration."""
    import json
    import time
    from dataclasses import replace

    from .case import case_from_dict

    bridges, cases = {}, {}
    for name, spec in specs.items():
        case = case_from_dict(spec)
        key = json.dumps(spec["bridge"], sort_keys=True)
        cases[name] = replace(case, bridge=bridges.setdefault(key, case.bridge))
    seeds = [int(s) for s in seeds]
    out: dict[str, pd.DataFrame] = {}
    for names in ensemble_groups(cases):
        t0 = time.perf_counter()
        out.update(run_ensembles({n: cases[n] for n in names}, seeds, chunk=len(seeds)))
        if log is not None:
            log(names, len(seeds), time.perf_counter() - t0)
    return out


def run_ensemble(case, seeds: Sequence[int], *, chunk: int = 250,
                 progress: Callable[[int, int], None] | None = None) -> pd.DataFrame:
    """Per-realisation statistics of ``case`` (a :class:`bridgevib.case.Case` whose road
    has random roughness) for each seed: columns ``seed``, ``<output>.peak_deflection``
    (m), ``<output>.dynamic_amplification``, ``<output>.time_of_peak`` (s),
    ``<output>.peak_acceleration`` (m/s²), ``<tyre>.min_contact_force`` (N). Seeds are
    run ``chunk`` at a time; ``progress(done, total)`` is called after each chunk."""
    return run_ensembles({"case": case}, seeds, chunk=chunk, progress=progress)["case"]


def bootstrap_ci(values: np.ndarray, statistic: Callable[[np.ndarray], float], *, level: float = 0.95,
                 n_boot: int = 2000, seed: int = 0) -> tuple[float, float]:
    """Bootstrap confidence interval of ``statistic`` at ``level``: ``scipy.stats.bootstrap``
    with the bias-corrected and accelerated (BCa) method, ``n_boot`` resamples drawn by
    ``np.random.default_rng(seed)`` (seeded: repeatable).

    Samples of fewer than :data:`BCA_MIN_N` values get the percentile interval of the
    same resamples instead: with so few values many resamples are permutations of the
    sample, and BCa's bias correction counts the resamples whose statistic lies below the
    sample's, so round-off in those ties moves its bounds by whole percent (n = 3: a
    1e-12 perturbation moved a bound by more than 1e-6 in a quarter of the trials).

    Degenerate samples, where BCa is undefined: a sample of one value or of all-equal
    values gives the zero-width interval ``(v, v)`` (every resample is the sample);
    when BCa still comes out NaN (its bias correction or acceleration is 0/0, e.g. a
    quantile whose resamples and jackknife values are all tied), the percentile interval
    of the same resamples is returned. ``statistic`` may accept ``axis`` (then it is
    evaluated on all resamples at once)."""
    return bootstrap_cis(values, [statistic], level=level, n_boot=n_boot, seed=seed, vectorized=None)[0]


def bootstrap_cis(values: np.ndarray, statistics: Sequence[Callable], *, level: float = 0.95,
                  n_boot: int = 2000, seed: int = 0, vectorized: bool | None = True) -> list[tuple[float, float]]:
    """:func:`bootstrap_ci` of several statistics of one sample in one
    ``scipy.stats.bootstrap`` call (a statistic returning one value per statistic): the
    same resamples (one draw of ``np.random.default_rng(seed)``), jackknife and interval
    of each statistic as its own call gives, evaluated once for all. ``vectorized``: the
    statistics accept ``axis`` (None: let scipy tell from the signature, one statistic)."""
    if len(statistics) == 1:
        statistic = statistics[0]
    else:
        def statistic(a, axis=-1):
            return np.stack([np.asarray(fn(a, axis=axis), dtype=float) for fn in statistics])
    return _bootstrap_intervals(values, statistic, len(statistics), level=level, n_boot=n_boot, seed=seed,
                                vectorized=vectorized)


def _bootstrap_intervals(values, statistic: Callable, count: int, *, level: float, n_boot: int, seed: int,
                         vectorized: bool | None) -> list[tuple[float, float]]:
    """The intervals of :func:`bootstrap_cis` for a ``statistic`` giving ``count`` values
    (a scalar for ``count`` 1)."""
    import warnings

    from scipy.stats import bootstrap

    values = np.asarray(values, dtype=float).ravel()
    if values.size == 0:
        raise ValueError("bootstrap_ci needs at least one value")
    if values.size == 1 or np.all(values == values[0]):
        v = np.atleast_1d(np.asarray(statistic(values), dtype=float))
        return [(float(x), float(x)) for x in v]
    kw = dict(n_resamples=n_boot, confidence_level=level, rng=np.random.default_rng(seed))
    if vectorized is not None:
        kw["vectorized"] = vectorized
    if values.size < BCA_MIN_N:
        lo, hi = bootstrap((values,), statistic, method="percentile", **kw).confidence_interval
        return list(zip(np.atleast_1d(lo).astype(float).tolist(), np.atleast_1d(hi).astype(float).tolist()))
    with warnings.catch_warnings():  # a NaN BCa bound is handled below, not warned about
        warnings.simplefilter("ignore", RuntimeWarning)  # incl. scipy's DegenerateDataWarning
        res = bootstrap((values,), statistic, method="BCa", **kw)
    lo, hi = (np.atleast_1d(np.asarray(b, dtype=float)) for b in res.confidence_interval)
    bad = ~(np.isfinite(lo) & np.isfinite(hi))
    if bad.any():
        # BCa undefined for these statistics: percentile interval of the same resamples
        pct = bootstrap((values,), statistic, method="percentile", bootstrap_result=res,
                        **{**kw, "n_resamples": 0}).confidence_interval
        plo, phi = (np.atleast_1d(np.asarray(b, dtype=float)) for b in pct)
        lo, hi = np.where(bad, plo, lo), np.where(bad, phi, hi)
    assert lo.size == count
    return list(zip(lo.tolist(), hi.tolist()))


def _std(a, axis=-1):
    a = np.asarray(a)
    return np.std(a, ddof=1, axis=axis) if a.shape[axis] > 1 else np.zeros(np.delete(a.shape, axis))


def _quantile(q: float):
    def stat(a, axis=-1):
        return np.quantile(a, q, axis=axis)
    return stat


_DESCRIBE = ("mean", "std", "p05", "p50", "p95")


def _describe_statistic(a, axis=-1):
    """The statistics of :func:`describe` stacked: mean, standard deviation (ddof 1) and
    the 5/50/95 % quantiles (one ``np.quantile`` call: the same numbers as three)."""
    a = np.asarray(a, dtype=float)
    q = np.quantile(a, [0.05, 0.50, 0.95], axis=axis)
    return np.concatenate([np.mean(a, axis=axis)[None], np.asarray(_std(a, axis=axis), dtype=float)[None], q])


def describe(values, *, seed: int = 0, level: float = 0.95) -> dict:
    """Mean, standard deviation, 5/50/95 % percentiles of a sample, each with a bootstrap
    (BCa, :func:`bootstrap_ci`) confidence interval at ``level`` (one bootstrap for the
    five, the intervals each statistic's own bootstrap gives)."""
    v = np.asarray(values, dtype=float)
    out = {"n": int(v.size)}
    point = _describe_statistic(v.ravel())
    cis = _bootstrap_intervals(v, _describe_statistic, len(_DESCRIBE), level=level, n_boot=2000, seed=seed,
                               vectorized=True)
    for name, value, ci in zip(_DESCRIBE, point, cis):
        out[name] = float(value)
        out[f"{name}_ci"] = ci
    return out


def paired_difference(patch, point, *, seed: int = 0) -> dict:
    """Patch-minus-point differences realisation by realisation (same seeds): their
    description, the share of realisations where patch < point, and a two-sided
    Wilcoxon signed-rank test of a zero median difference."""
    from scipy.stats import wilcoxon

    d = np.asarray(patch, dtype=float) - np.asarray(point, dtype=float)
    out = describe(d, seed=seed)
    out["share_patch_below_point"] = float(np.mean(d < 0))
    if d.size >= 6 and np.any(d != 0):
        out["wilcoxon_p"] = float(wilcoxon(d).pvalue)
    else:
        out["wilcoxon_p"] = None
    return out


def exceedance(values, thresholds) -> np.ndarray:
    """Empirical probability that ``values`` exceed each threshold."""
    v = np.sort(np.asarray(values, dtype=float))
    t = np.asarray(thresholds, dtype=float)
    return 1.0 - np.searchsorted(v, t, side="right") / v.size


# --------------------------------------------------------------- resumable runs
def chunk_path(out_dir, first: int, last: int):
    """File of the realisations ``first .. last-1`` (seed indices) of a chunked run."""
    from pathlib import Path

    return Path(out_dir) / "chunks" / f"realisations_{first:06d}_{last:06d}.csv"


def run_chunked(case, seeds: Sequence[int], out_dir, *, chunk: int = 250, log=print) -> pd.DataFrame:
    """Run an ensemble chunk by chunk, each chunk written atomically to
    ``out_dir/chunks/``; chunks already on disk are not recomputed (an interrupted run
    resumes where it stopped, and a partial file can never look complete). Prints
    progress: realisations done, rate, time left. Returns all realisations."""
    import time

    from .io import write_csv

    seeds = [int(s) for s in seeds]
    total = len(seeds)
    frames, done, t0, computed = [], 0, time.perf_counter(), 0
    for k in range(0, total, chunk):
        path = chunk_path(out_dir, k, min(k + chunk, total))
        if path.is_file():
            frame = pd.read_csv(path)
            if list(frame["seed"]) != seeds[k:k + chunk]:
                raise ValueError(f"{path}: holds seeds {list(frame['seed'])[:3]}…, expected {seeds[k:k + 3]}… "
                                 "(the seed list changed: use another output folder)")
        else:
            frame = run_ensemble(case, seeds[k:k + chunk], chunk=chunk)
            write_csv(path, frame)
            computed += len(frame)
        frames.append(frame)
        done += len(frame)
        if computed:
            rate = computed / (time.perf_counter() - t0)
            log(f"{done}/{total} realisations ({computed} computed this run, {rate:.1f}/s, "
                f"about {(total - done) / rate:.0f} s left)")
        else:
            log(f"{done}/{total} realisations (found on disk: {path.parent})")
    return pd.concat(frames, ignore_index=True)


def summary_table(frame: pd.DataFrame, *, seed: int = 0) -> pd.DataFrame:
    """:func:`describe` of every statistic column of a realisations table."""
    rows = []
    for col in frame.columns:
        if col == "seed":
            continue
        d = describe(frame[col].to_numpy(), seed=seed)
        rows.append({"quantity": col, **{k: v for k, v in d.items() if not k.endswith("_ci")},
                     **{f"{k}_lo": v[0] for k, v in d.items() if k.endswith("_ci")},
                     **{f"{k}_hi": v[1] for k, v in d.items() if k.endswith("_ci")}})
    return pd.DataFrame(rows)


# ------------------------------------------------------- pipeline ensembles (issue 5)
# The Snakemake rules of workflow/rules/ensemble.smk call these: the case mappings of the
# configured ensembles, their seeds and chunks, exact CSV round trips of realisation
# tables, and the tables the comparison and figures read.

#: Yang reading A / B vehicles of NOTES item 4 as case-file mappings (the same as
#: :func:`bridgevib.experiments.yang_vehicle` with factors 1).
def _yang_vehicle_dict(reading: str, speed: float, stiffness_factor: float = 1.0,
                       damping_factor: float = 1.0) -> dict:
    from .experiments import PAPER_TYRE, YANG

    kf, cf = float(stiffness_factor), float(damping_factor)
    if reading == "A":
        return {"type": "sprung_mass", "name": "vehicle_A", "mass": YANG["mass"], "stiffness": YANG["stiffness"] * kf,
                "damping": PAPER_TYRE["damping"] * cf, "speed": speed, "start": 0.0}
    if reading == "B":
        return {"type": "quarter_car", "name": "vehicle_B", "sprung_mass": YANG["mass"], "unsprung_mass": 0.0,
                "suspension_stiffness": YANG["stiffness"], "suspension_damping": 0.0,
                "tyre_stiffness": PAPER_TYRE["stiffness"] * kf, "tyre_damping": PAPER_TYRE["damping"] * cf,
                "speed": speed, "start": 0.0}
    raise ValueError(f"vehicle reading must be 'A' or 'B' (NOTES item 4), got {reading!r}")


def yang_case_dict(reading: str, contact: str, roughness: str, paper_cfg, *, patch_length: float = 0.116,
                   stiffness_factor: float = 1.0, damping_factor: float = 1.0, unilateral: bool = False) -> dict:
    """Case mapping of the Section 3 example (Yang & Yau beam, reading A or B) with
    ``contact`` (``point`` / ``patch`` of ``patch_length``) on a road of ``roughness``
    class; beam, speed, dt, modes and the roughness band come from the config's ``paper``
    section, like the paper figures. The tyre unit of the reading is scaled by
    ``stiffness_factor`` / ``damping_factor`` (Figs. 6–7, as
    :func:`bridgevib.experiments.yang_vehicle`). ``unilateral``: the tyre may leave the
    road (the batched kernel follows each realisation off the road and back). The seed is set per realisation."""
    from .experiments import YANG

    y, r = paper_cfg["yang"], paper_cfg["roughness"]
    con = {"model": "point"} if contact == "point" else {"model": contact, "patch_length": float(patch_length),
                                                         "patch_width": float(y["patch_width"])}
    if unilateral:
        con["unilateral"] = True
    rough = {"standard": str(r["standard"]), "class": roughness, "seed": 0}
    for key in ("n1", "n2", "terms"):
        if r.get(key) is not None:
            rough[key] = r[key]
    return {
        "bridge": {"type": "beam", "spans": [YANG["L"]], "E": YANG["E"], "I": YANG["I"],
                   "mass_per_length": YANG["mass_per_length"], "elements_per_span": int(y["elements"]),
                   "damping_ratio": 0.0, "modes": int(y["modes"])},
        "vehicles": [_yang_vehicle_dict(reading, float(y["speed_kmh"]) / 3.6, stiffness_factor, damping_factor)],
        "contact": con,
        "road": {"roughness": rough},
        "solver": {"dt": float(y["dt"])},
        "outputs": {"midspan": YANG["L"] / 2},
    }


def luping_case_dict(site_dir, speed_kmh: float, contact: str, roughness: str, *, dt: float = 0.001,
                     modes: int = 30, terms: int | None = None, vehicle: str = "truck_7dof",
                     lane_offsets: Sequence[float] = (0.0,), lift_off: bool = False) -> dict:
    """Case mapping of the Luping grillage (``bridge: {type: grillage, dataset: site_dir}``,
    nominal parameters) under ``vehicle`` at ``speed_kmh``, with ``contact`` (``point`` /
    ``patch``: each tyre's own patch, the 7-DOF truck's 350 × 250 mm) and the dataset's
    road roughness with the class replaced by ``roughness``. ``vehicle``: the paper's
    ``truck_7dof`` (the dataset's parameters) or a preset (``hs20_44``, ``jtg_550kn``);
    one vehicle per entry of ``lane_offsets`` (m, +y left), abreast (fronts at the deck
    start). Outputs: the dataset's deflection sensors."""
    site_dir = Path(site_dir)
    doc, sensors = _site(site_dir)
    base = copy.deepcopy(((doc.get("road") or {}).get("roughness")) or {"standard": "paper"})
    base.update({"class": roughness, "seed": 0})
    if terms is not None:
        base["terms"] = int(terms)
    offsets = [float(y) for y in lane_offsets]
    if vehicle == "truck_7dof":
        truck = next((v for v in (doc.get("vehicles") or {}).values() if v.get("type") == "truck_7dof"), {})
        extra, stem = {k: float(x) for k, x in (truck.get("parameters") or {}).items()}, "truck"
    else:
        extra, stem = {}, vehicle
    vehicles = [{"type": vehicle, "name": stem if len(offsets) == 1 else f"{stem}_{k + 1}",
                 "speed": float(speed_kmh) / 3.6, "start": 0.0, "lane_offset": y, **extra}
                for k, y in enumerate(offsets)]
    return {
        "bridge": {"type": "grillage", "dataset": str(site_dir), "modes": int(modes)},
        "vehicles": vehicles,
        "contact": {"model": contact, **({"unilateral": True} if lift_off else {})},
        "road": {"roughness": base},
        "solver": {"dt": float(dt)},
        "outputs": {name: {"x": x, "y": y} for name, (x, y) in sensors.items()},
    }


def _site(site_dir: Path) -> tuple[dict, dict]:
    """``(dataset document, sensor positions)`` of a site, read once per process and
    state of its files (the Snakefile plans dozens of cases of one site)."""
    doc, sensors = _site_cached(str(site_dir), _stamp(site_dir))
    return copy.deepcopy(doc), dict(sensors)


def _stamp(site_dir: Path) -> tuple:
    """Modification times of a site's YAML files (a cache key that follows edits)."""
    return tuple((p.name, p.stat().st_mtime_ns) for p in sorted(Path(site_dir).glob("*.yaml")))


@functools.lru_cache(maxsize=16)
def _site_cached(site_dir: str, stamp) -> tuple[dict, dict]:
    from .field import load, sensor_positions

    doc = load(Path(site_dir))
    return doc, sensor_positions(site_dir, doc)


#: the lane placements of ``ensembles.luping.vehicles`` that are a design code's (and the
#: code judging such a case); ``centre`` and explicit offsets are judged by both codes
PLACEMENT_CODES = ("aashto_lrfd", "jtg_d60")


def carriageway_width(site_dir, given: float | None = None) -> float:
    """Carriageway width (m) of a grillage site: ``given``, else bridge.yaml
    ``nonstructural.surfacing.width`` (the surfaced width between the barriers), else
    the deck width. Centred on the bridge axis."""
    if given is not None:
        return float(given)
    from . import girders
    from .sites import site_description

    desc = site_description(site_dir)
    surf = (girders.unwrap(desc).get("nonstructural") or {}).get("surfacing") or {}
    if surf.get("width") is not None:
        return float(surf["width"])
    return 2.0 * girders.deck_half_width(desc)


@functools.lru_cache(maxsize=4)
def _cached_site_grillage(site_dir: str, stamp: tuple):
    from .sites import site_grillage

    return site_grillage(site_dir)


def code_placement(site_dir, vehicle: str, code: str, lanes, output: str, width: float | None = None,
                   traffic: str = "one_way"):
    """The lane placement (:class:`bridgevib.design_lanes.Placement`) of ``vehicle`` by
    ``code`` that is critical for the static deflection at the site's sensor ``output``
    (the nominal grillage); ``lanes``: ``"critical"`` or a number of loaded lanes.
    Cached per process and state of the site's files: the Snakefile plans with it (one
    grillage build per site)."""
    return _code_placement(str(site_dir), _stamp(Path(site_dir)), vehicle, code, lanes, output, width, traffic)


@functools.lru_cache(maxsize=64)
def _code_placement(site_dir: str, stamp: tuple, vehicle: str, code: str, lanes, output: str, width, traffic):
    from . import design_lanes
    from .vehicle import truck_7dof
    from .vehicles_axles import preset_vehicle

    doc, sensors = _site(Path(site_dir))
    if vehicle == "truck_7dof":  # with the dataset's parameters, as in the cases
        truck = next((v for v in (doc.get("vehicles") or {}).values() if v.get("type") == "truck_7dof"), {})
        veh = truck_7dof(**{k: float(x) for k, x in (truck.get("parameters") or {}).items()})
    else:
        veh = preset_vehicle(vehicle)
    return design_lanes.critical_placement(code, _cached_site_grillage(site_dir, stamp), veh, sensors[output],
                                           carriageway_width(site_dir, width), lanes=lanes, traffic=traffic)


def luping_vehicle_entries(lp: dict) -> list[dict]:
    """``ensembles.luping.vehicles`` with the defaults of each entry resolved: ``vehicle``,
    ``placement``, ``lanes``, ``contacts`` (null: ``ensembles.luping.contacts`` for the
    paper's truck, ``[patch]`` for the others), ``code`` (the code judging it: the
    placement's, or None = both codes), ``offsets`` / ``describe`` of the placement,
    ``lift_off`` and ``dt`` (the entry's, else ``ensembles.luping.dt``)."""
    site = str(lp["dataset"])
    entries = lp.get("vehicles") or [{"vehicle": "truck_7dof", "placement": "centre"}]
    out, seen = [], set()
    for i, e in enumerate(entries):
        name, placement = str(e["vehicle"]), e.get("placement", "centre")
        if name in seen:
            from .errors import ConfigError

            raise ConfigError(None, f"ensembles.luping.vehicles[{i}].vehicle", "each vehicle once", name)
        seen.add(name)
        contacts = e.get("contacts")
        if contacts is None:
            contacts = list(lp.get("contacts") or ["point", "patch"]) if name == "truck_7dof" else ["patch"]
        lanes = e.get("lanes", 1)
        if isinstance(placement, str) and placement in PLACEMENT_CODES:
            output = lp.get("sensor") or next(iter(_sensor_names(site)))
            try:
                p = code_placement(site, name, placement, lanes, output, lp.get("carriageway_width"),
                                   str(lp.get("jtg_d60_traffic", "one_way")))
            except ValueError as err:
                from .errors import ConfigError

                raise ConfigError(None, f"ensembles.luping.vehicles[{i}].lanes",
                                  f"loaded lanes the carriageway holds ({err})", lanes) from None
            offsets, describe, code = p.offsets, p.describe(), placement
        elif placement == "centre":
            offsets, describe, code = [0.0], "one vehicle on the centre line, y = 0 m", None
        else:
            offsets = [float(y) for y in placement]
            describe, code = "given lane offsets y = " + ", ".join(f"{y:+.3f}" for y in offsets) + " m", None
        # tyres may leave the road: the presets (real trucks' tyres lift off on rough roads), not
        # the paper's truck (its bonded tyre is the paper's model) unless asked
        lift_off = bool(e.get("lift_off", name != "truck_7dof"))
        out.append({"vehicle": name, "placement": placement, "lanes": lanes, "contacts": contacts, "code": code,
                    "offsets": offsets, "describe": describe, "lift_off": lift_off,
                    "dt": float(e.get("dt", lp["dt"]))})
    return out


def _sensor_names(site_dir) -> list[str]:
    return list(_site(Path(site_dir))[1])


def ensemble_cases(ens_cfg, paper_cfg) -> dict[str, dict]:
    """The configured ensemble cases, ``{name: spec}``; ``spec`` has ``family`` (``yang`` /
    ``luping``), ``group`` (``reading A`` / ``40 km/h``), ``roughness``, ``contact``,
    ``output`` (the output point of the statistics) and ``case`` (the case mapping);
    Luping cases also ``vehicle``, ``code`` (the design code judging the case: None =
    both) and ``placement`` (words) with ``lane_offsets``.
    Names: ``yang_A_patch_poor``, ``luping_40kmh_point_good`` (the paper's truck),
    ``luping_hs20_44_40kmh_patch_good`` (another vehicle)."""
    out = {}
    y = ens_cfg.get("yang") or {}
    if y.get("enabled", True):
        for reading in y.get("readings", ["A", "B"]):
            for rough in y.get("roughness", ["good", "average", "poor"]):
                for contact in y.get("contacts", ["point", "patch"]):
                    length = float(y.get("patch_length", 0.116)) if contact == "patch" else 0.0
                    out[f"yang_{reading}_{contact}_{rough}"] = {
                        "family": "yang", "group": f"reading {reading}", "roughness": rough, "contact": contact,
                        "output": "midspan", "reading": reading, "patch_length": length,
                        "case": yang_case_dict(reading, contact, rough, paper_cfg, patch_length=length,
                                               unilateral=bool(y.get("unilateral", False)))}
        if y.get("tyre_sweeps", True):
            out.update(_tyre_sweep_cases(y, paper_cfg, out))
    lp = ens_cfg.get("luping") or {}
    if lp.get("enabled", False):
        site = Path(lp["dataset"])
        measured = (_site(site)[0].get("measured") or {}).get("frequencies_hz") or [None]
        for entry in luping_vehicle_entries(lp):
            veh = entry["vehicle"]
            prefix = "luping_" if veh == "truck_7dof" else f"luping_{veh}_"
            for speed in lp["speeds_kmh"]:
                for rough in lp["roughness"]:
                    for contact in entry["contacts"]:
                        case = luping_case_dict(site, float(speed), contact, rough, dt=entry["dt"],
                                                modes=int(lp["modes"]), terms=lp.get("terms"), vehicle=veh,
                                                lane_offsets=entry["offsets"], lift_off=entry["lift_off"])
                        out[f"{prefix}{float(speed):g}kmh_{contact}_{rough}"] = {
                            "family": "luping", "group": f"{float(speed):g} km/h", "roughness": rough,
                            "contact": contact, "output": lp.get("sensor") or next(iter(case["outputs"])),
                            "measured_frequency_hz": measured[0], "vehicle": veh, "code": entry["code"],
                            "placement": entry["describe"], "lane_offsets": list(entry["offsets"]), "case": case}
    return out


def _tyre_sweep_cases(y: dict, paper_cfg, base: dict) -> dict[str, dict]:
    """Ensemble cases of the Fig. 6–7 tyre sweeps (family ``yang_tyre``): every reading
    and roughness class of ``y`` with the patch of ``paper.tyre_sweep`` and each factor of
    its ``stiffness_factors`` / ``damping_factors``. Factor 1 is the unscaled patch case:
    it is not run twice when ``base`` already holds it (same patch length)."""
    sweep = paper_cfg.get("tyre_sweep")
    if not sweep or not all(k in sweep for k in ("patch_length", "stiffness_factors", "damping_factors")):
        raise ValueError("ensembles.yang.tyre_sweeps is on but paper.tyre_sweep has no patch_length, "
                         f"stiffness_factors and damping_factors (found {sweep!r}); give them or set "
                         "ensembles.yang.tyre_sweeps: false")
    length = float(sweep["patch_length"])
    out = {}
    for reading in y.get("readings", ["A", "B"]):
        for rough in y.get("roughness", ["good", "average", "poor"]):
            for parameter, letter in (("stiffness", "k"), ("damping", "c")):
                for factor in sweep[f"{parameter}_factors"]:
                    factor = float(factor)
                    if factor == 1.0:
                        b = base.get(f"yang_{reading}_patch_{rough}")
                        if b is not None and b["patch_length"] == length:
                            continue
                        name = f"yang_{reading}_{rough}_tyre1"
                    else:
                        name = f"yang_{reading}_{rough}_{letter}{factor:g}"
                    kf, cf = (factor, 1.0) if parameter == "stiffness" else (1.0, factor)
                    out[name] = {"family": "yang_tyre", "group": f"reading {reading}", "roughness": rough,
                                 "contact": "patch", "output": "midspan", "reading": reading,
                                 "patch_length": length, "parameter": parameter if factor != 1.0 else "both",
                                 "factor": factor,
                                 "case": yang_case_dict(reading, "patch", rough, paper_cfg, patch_length=length,
                                                        stiffness_factor=kf, damping_factor=cf,
                                                        unilateral=bool(y.get("unilateral", False)))}
    return out


def tyre_sweep_members(specs: dict) -> dict[tuple[str, str, str], dict[float, str]]:
    """``{(reading, roughness, parameter): {factor: case name}}`` of the tyre-sweep
    ensembles in ``specs``; factor 1 is the ``yang_tyre`` case of factor 1 or else the
    ``yang`` patch case of the same reading, class and patch length."""
    out: dict = {}
    for name, s in specs.items():
        if s["family"] != "yang_tyre" or s["parameter"] == "both":
            continue
        out.setdefault((s["reading"], s["roughness"], s["parameter"]), {})[float(s["factor"])] = name
    for (reading, rough, parameter), members in out.items():
        length = next(specs[n]["patch_length"] for n in members.values())
        unit = [n for n, s in specs.items() if s.get("reading") == reading and s["roughness"] == rough
                and s["contact"] == "patch" and s.get("patch_length") == length
                and (s["family"] == "yang" or s.get("parameter") == "both")]
        if unit:
            members[1.0] = unit[-1]
        out[(reading, rough, parameter)] = dict(sorted(members.items()))
    return out


def tyre_sweep_tables(realisations: dict[str, pd.DataFrame], specs: dict, *, seed: int = 0
                      ) -> tuple[pd.DataFrame, pd.DataFrame, pd.DataFrame]:
    """Tyre-sweep ensembles (Figs. 6–7): ``(peaks, changes, summary)``.

    ``peaks``: one row per reading, class, parameter, factor and seed (``peak_m``,
    ``daf``). ``changes``: per seed ``change_percent = 100·(peak(max factor) /
    peak(min factor) − 1)`` with the same road (columns as
    :func:`bridgevib.experiments.tyre_changes`). ``summary``: :func:`describe` of the
    change with the share of realisations where it is positive and a Wilcoxon test of
    a zero median."""
    from scipy.stats import wilcoxon

    peaks, changes, summary = [], [], []
    for (reading, rough, parameter), members in tyre_sweep_members(specs).items():
        frames = {}
        for factor, name in members.items():
            f = realisations[name]
            out = specs[name]["output"]
            frames[factor] = f
            peaks.append(pd.DataFrame({"reading": reading, "roughness": rough, "parameter": parameter,
                                       "factor": factor, "seed": f["seed"], "peak_m": f[f"{out}.peak_deflection"],
                                       "daf": f[f"{out}.dynamic_amplification"]}))
        lo, hi = min(members), max(members)
        a, b = frames[lo], frames[hi]
        if list(a["seed"]) != list(b["seed"]):
            raise ValueError(f"{members[lo]} and {members[hi]} do not hold the same seeds: not paired")
        out = specs[members[lo]]["output"]
        pl, ph = a[f"{out}.peak_deflection"].to_numpy(), b[f"{out}.peak_deflection"].to_numpy()
        ch = pd.DataFrame({"reading": reading, "roughness": rough, "seed": a["seed"], "peak_low": pl,
                           "peak_high": ph, "parameter": parameter, "factor_low": lo, "factor_high": hi,
                           "change_percent": 100.0 * (ph / pl - 1.0)})
        changes.append(ch)
        c = ch["change_percent"].to_numpy()
        d = describe(c, seed=seed)
        summary.append({"reading": reading, "roughness": rough, "parameter": parameter, "factor_low": lo,
                        "factor_high": hi, "n": d["n"], "mean_change_percent": d["mean"],
                        "mean_lo": d["mean_ci"][0], "mean_hi": d["mean_ci"][1], "std": d["std"],
                        "p05": d["p05"], "p50": d["p50"], "p95": d["p95"], "share_positive": float(np.mean(c > 0)),
                        "wilcoxon_p": float(wilcoxon(c).pvalue) if c.size >= 6 and np.any(c != 0) else None})
    cat = lambda rows: pd.concat(rows, ignore_index=True) if rows else pd.DataFrame()
    return cat(peaks), cat(changes), pd.DataFrame(summary)


def ensemble_seeds(ens_cfg) -> list[int]:
    """``first_seed … first_seed + realisations − 1`` (the same for every case: paired)."""
    first = int(ens_cfg.get("first_seed", 0))
    return list(range(first, first + int(ens_cfg["realisations"])))


def ensemble_chunks(ens_cfg) -> list[tuple[int, int]]:
    """``(first, last)`` seeds (inclusive) of each chunk of ``ens_cfg['chunk']`` seeds."""
    seeds, size = ensemble_seeds(ens_cfg), int(ens_cfg["chunk"])
    return [(seeds[k], seeds[min(k + size, len(seeds)) - 1]) for k in range(0, len(seeds), size)]


def write_realisations(target, frame: pd.DataFrame) -> None:
    """Write a table atomically with every float's shortest exact representation, so that
    :func:`read_realisations` gives the same numbers bit for bit."""
    from .io import atomic_path

    with atomic_path(target) as tmp:
        frame.to_csv(tmp, index=False)


def read_realisations(path) -> pd.DataFrame:
    """Read a table written by :func:`write_realisations` (exact float round trip: the
    default parser of pandas ≥ 3; ``float_precision="round_trip"`` before)."""
    if int(pd.__version__.split(".")[0]) >= 3:
        return pd.read_csv(path)
    return pd.read_csv(path, float_precision="round_trip")


def merge_chunks(frames: Sequence[pd.DataFrame], seeds: Sequence[int]) -> pd.DataFrame:
    """Concatenate chunk tables in order; refuse if their seeds are not exactly ``seeds``."""
    merged = pd.concat(list(frames), ignore_index=True)
    got = [int(s) for s in merged["seed"]]
    if got != [int(s) for s in seeds]:
        raise ValueError(f"the chunks hold seeds {got[:3]}… ({len(got)}), expected {list(seeds)[:3]}… "
                         f"({len(seeds)}): stale or foreign chunk files")
    return merged


def case_info(case, measured_frequency_hz: float | None = None) -> dict:
    """Fundamental (vertical bending) frequency of a case's bridge (Hz) and the
    design-code impact factors belonging to it: JTG D60 μ(f₁) and AASHTO's 33 %. For a
    grillage the lowest mode classified ``vertical_bending`` among the lowest 30 is used
    (lateral, torsional and pier modes come first in the Luping model). That is the
    frequency a designer puts into JTG D60 (from the design model: here the simulated
    one). A dataset's measured fundamental frequency of the real bridge is kept beside
    it as a sensitivity: ``measured_frequency_hz``, ``jtg_d60_impact_measured``."""
    bridge = case.bridge
    if hasattr(bridge, "classify_modes"):  # grillage: the first *vertical bending* mode
        md = bridge.cached_modes(max(int(case.settings.modes or 10), 30))
        labels = bridge.classify_modes(md.shapes)
        vertical = [k for k, lab in enumerate(labels) if lab == "vertical_bending"]
        k = vertical[0] if vertical else 0
        f1, kind = float(md.frequencies[k]), labels[k]
    else:  # a beam: every mode is vertical bending
        f1, kind = float(bridge.cached_modes(case.settings.modes).frequencies[0]), "vertical_bending"
    out = {"fundamental_frequency_hz": f1, "mode_type": kind, "jtg_d60_impact": float(jtg_d60_impact_factor(f1)),
           "aashto_impact": AASHTO_IMPACT}
    if measured_frequency_hz is not None:
        out.update({"measured_frequency_hz": float(measured_frequency_hz),
                    "jtg_d60_impact_measured": float(jtg_d60_impact_factor(float(measured_frequency_hz)))})
    return out


def _pairs(specs: dict) -> list[tuple[tuple[str, str, str], str, str]]:
    """``((family, group, roughness), point_case, patch_case)`` for every point/patch pair
    (of the same vehicle, where the cases name one)."""
    index = {(s["family"], s["group"], s["roughness"], s.get("vehicle", ""), s["contact"]): name
             for name, s in specs.items()}
    out = []
    for (fam, grp, rough, veh, contact), name in index.items():
        if contact == "patch" and (fam, grp, rough, veh, "point") in index:
            out.append(((fam, grp, rough), index[(fam, grp, rough, veh, "point")], name))
    return out


def paired_tables(realisations: dict[str, pd.DataFrame], specs: dict, *, seed: int = 0
                  ) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Paired patch − point differences with the same seeds, per family × group ×
    roughness: ``(per_realisation, summary)``. Per realisation: the peak deflection
    difference (m), ``diff_percent = 100·(patch/point − 1)`` and the DAF difference.
    Summary: :func:`paired_difference` of each, plus the seeds' count."""
    rows, summary = [], []
    for (fam, grp, rough), point, patch in _pairs(specs):
        out = specs[point]["output"]
        a, b = realisations[point], realisations[patch]
        if list(a["seed"]) != list(b["seed"]):
            raise ValueError(f"{point} and {patch} do not hold the same seeds: not paired")
        wp, wq = a[f"{out}.peak_deflection"].to_numpy(), b[f"{out}.peak_deflection"].to_numpy()
        dp, dq = a[f"{out}.dynamic_amplification"].to_numpy(), b[f"{out}.dynamic_amplification"].to_numpy()
        frame = pd.DataFrame({"family": fam, "group": grp, "roughness": rough,
                              "vehicle": specs[patch].get("vehicle") or _paper_vehicle(specs[patch]),
                              "patch_length": float(specs[patch].get("patch_length", np.nan)), "seed": a["seed"],
                              "peak_point_m": wp, "peak_patch_m": wq, "diff_m": wq - wp,
                              "diff_percent": 100.0 * (wq / wp - 1.0), "daf_point": dp, "daf_patch": dq,
                              "diff_daf": dq - dp})
        rows.append(frame)
        for quantity, (x, y) in {"peak_deflection_m": (wq, wp), "daf": (dq, dp)}.items():
            d = paired_difference(x, y, seed=seed)
            pct = describe(frame["diff_percent"].to_numpy(), seed=seed) if quantity == "peak_deflection_m" else None
            row = {"family": fam, "group": grp, "roughness": rough, "vehicle": specs[patch].get("vehicle") or _paper_vehicle(specs[patch]),
                   "quantity": quantity, "n": d["n"],
                   "mean_diff": d["mean"], "mean_diff_lo": d["mean_ci"][0], "mean_diff_hi": d["mean_ci"][1],
                   "std_diff": d["std"], "p05_diff": d["p05"], "p50_diff": d["p50"], "p95_diff": d["p95"],
                   "share_patch_below_point": d["share_patch_below_point"], "wilcoxon_p": d["wilcoxon_p"]}
            if pct is not None:
                row.update({"mean_diff_percent": pct["mean"], "mean_diff_percent_lo": pct["mean_ci"][0],
                            "mean_diff_percent_hi": pct["mean_ci"][1], "p05_diff_percent": pct["p05"],
                            "p95_diff_percent": pct["p95"]})
            summary.append(row)
    per = pd.concat(rows, ignore_index=True) if rows else pd.DataFrame()
    return per, pd.DataFrame(summary)


def _paper_vehicle(spec: dict) -> str:
    """The vehicle of a case whose spec names none: the Yang reading's."""
    return f"yang_{spec['reading']}" if spec.get("reading") else "truck_7dof"


def figure_part(family: str, vehicle: str | None = None) -> str:
    """The Fig. E1 figure a case or table row belongs to: ``yang`` (both readings), else
    ``<family>_<vehicle>`` (one figure per Luping vehicle: its rows are its speeds)."""
    if family == "yang":
        return "yang"
    return f"{family}_{vehicle or 'truck_7dof'}"


def figure_parts(specs: dict) -> list[str]:
    """The Fig. E1 figures of the configured cases (``{name: spec}``), in config order."""
    return list(dict.fromkeys(figure_part(s["family"], s.get("vehicle")) for s in specs.values()))


def select_figure_part(frame: pd.DataFrame, part: str) -> pd.DataFrame:
    """The rows of an ensemble table (columns ``family``, ``vehicle``) that belong to ``part``."""
    vehicles = frame["vehicle"].fillna("").astype(str) if "vehicle" in frame else pd.Series("", index=frame.index)
    keep = [figure_part(f, v) == part for f, v in zip(frame["family"], vehicles)]
    return frame[np.asarray(keep, dtype=bool)]


def lift_off_share(frame: pd.DataFrame) -> tuple[float, bool]:
    """The share of an ensemble table's realisations (:func:`run_ensemble` columns) in which
    some tyre left the road, and whether the model followed it (``<tyre>.lift_off_steps``
    present: unilateral tyres); for bonded tyres the share in which some tyre's force went
    below zero (where a real tyre would have lifted off), with False."""
    off_cols = [c for c in frame.columns if c.endswith(".lift_off_steps")]
    if off_cols:
        return float(np.mean((frame[off_cols].to_numpy() > 0).any(axis=1))), True
    tyre_cols = [c for c in frame.columns if c.endswith(".min_contact_force")]
    return (float(np.mean((frame[tyre_cols].to_numpy() < 0).any(axis=1))) if tyre_cols else 0.0), False


def code_table(realisations: dict[str, pd.DataFrame], specs: dict, infos: dict[str, dict], *,
               seed: int = 0) -> pd.DataFrame:
    """Per case: the simulated impact factor ``DAF − 1`` (mean, 95 % percentile, bootstrap
    CI of the mean) beside JTG D60 μ(f₁) and AASHTO 33 %, and the probability that the
    simulation exceeds each code value; ``vehicle``, ``code`` (the code the case's
    vehicle and lane placement belong to: ``aashto_lrfd``, ``jtg_d60``, or ``both`` for the
    paper's vehicles, judged by both codes) and ``placement`` (words); where the case has a measured lowest frequency,
    JTG D60 from that too (``jtg_d60_measured_f``, a sensitivity, see :func:`case_info`);
    ``static_peak_m``: the peak static deflection (peak / DAF, the same for every
    realisation); ``share_lift_off``: the share of realisations in which some tyre left the
    road, with ``lift_off_modelled`` True where the case's tyres may leave the road (unilateral
    contact: the model follows them off and back), False for bonded tyres (the share is then
    that of realisations in which a bonded tyre's force went below zero: a real tyre would
    have lifted off, and the impact factors are the bonded model's)."""
    rows = []
    for name, spec in specs.items():
        frame, info = realisations[name], infos[name]
        lift_off, modelled = lift_off_share(frame)
        im = frame[f"{spec['output']}.dynamic_amplification"].to_numpy() - 1.0
        d = describe(im, seed=seed)
        jtg, aashto = info["jtg_d60_impact"], info["aashto_impact"]
        p_jtg, p_aashto = (float(v) for v in exceedance(im, [jtg, aashto]))
        static = float(np.median(frame[f"{spec['output']}.peak_deflection"].to_numpy() / (im + 1.0)))
        jtg_m = info.get("jtg_d60_impact_measured")
        measured = ({"measured_frequency_hz": info["measured_frequency_hz"], "jtg_d60_measured_f": jtg_m,
                     "p_exceed_jtg_d60_measured_f": float(exceedance(im, [jtg_m])[0])} if jtg_m is not None else
                    {"measured_frequency_hz": np.nan, "jtg_d60_measured_f": np.nan,
                     "p_exceed_jtg_d60_measured_f": np.nan})
        rows.append({"case": name, "family": spec["family"], "group": spec["group"],
                     "roughness": spec["roughness"], "contact": spec["contact"],
                     "vehicle": spec.get("vehicle") or _paper_vehicle(spec),
                     "code": spec.get("code") or "both",
                     "placement": spec.get("placement") or "one vehicle on the centre line", "n": d["n"],
                     "static_peak_m": static, "fundamental_frequency_hz": info["fundamental_frequency_hz"],
                     "impact_mean": d["mean"], "impact_mean_lo": d["mean_ci"][0], "impact_mean_hi": d["mean_ci"][1],
                     "impact_p95": d["p95"], "impact_max": float(im.max()),
                     "jtg_d60": jtg, "p_exceed_jtg_d60": p_jtg, "aashto": aashto, "p_exceed_aashto": p_aashto,
                     **measured, "share_lift_off": lift_off, "lift_off_modelled": modelled})
    return pd.DataFrame(rows)


#: words of the design codes and the vehicles in :func:`code_verdicts`
CODE_WORDS = {"aashto_lrfd": ("AASHTO LRFD", "aashto", "IM = 33 %"),
              "jtg_d60": ("JTG D60", "jtg_d60", "μ(f₁)")}
VEHICLE_WORDS = {"truck_7dof": "the paper's 7-DOF truck", "hs20_44": "the AASHTO HS20-44 truck",
                 "jtg_550kn": "the JTG D60 550 kN standard vehicle",
                 "jtg_550kn_air": "the JTG D60 550 kN vehicle on air-suspended tandems",
                 "yang_A": "the Yang & Yau vehicle (reading A)",
                 "yang_B": "the Yang & Yau vehicle (reading B)"}


def _lift_off_words(part: pd.DataFrame) -> str:
    """A sentence on the roads where tyres leave the road in some realisations (followed by
    the model: unilateral contact; or, for bonded tyres, where a tyre's force goes below
    zero), or nothing."""
    if "share_lift_off" not in part or not (part["share_lift_off"] > 0).any():
        return ""
    words = []
    for rough in dict.fromkeys(part["roughness"]):
        sh = part.loc[part["roughness"] == rough, "share_lift_off"]
        if (sh > 0).any():
            lo, hi = 100 * sh.min(), 100 * sh.max()
            words.append(f"{rough} road {lo:.0f} %" if f"{lo:.0f}" == f"{hi:.0f}" else f"{rough} road {lo:.0f}–{hi:.0f} %")
    if bool(part.get("lift_off_modelled", pd.Series([False])).all()):
        return (" A tyre leaves the road (the model follows it off and back) in a share of the realisations: "
                f"{', '.join(words)} (over the speeds).")
    return (" A tyre's contact force goes below zero (a real tyre would lift off; the model's tyres stay "
            f"bonded) in a share of the realisations: {', '.join(words)} (over the speeds).")


def code_verdicts(codes: pd.DataFrame) -> str:
    """Markdown paragraphs, per design code: with which vehicles (its own, placed as it
    prescribes, and the paper's, judged by both codes) and on which bridges, roads and
    speeds the simulated impact factor exceeds the code value, with the probability of
    exceedance over the realisations; from a :func:`code_table` frame."""
    out = []
    for code, (title, col, value) in CODE_WORDS.items():
        rows = codes[(codes["code"] == code) | (codes["code"] == "both")]
        if rows.empty:
            continue
        lines = [f"**{title}** ({value}):"]
        for (fam, veh, contact), part in rows.groupby(["family", "vehicle", "contact"], sort=False):
            bridge = "the Luping grillage" if fam == "luping" else "the Yang & Yau beam"
            own = "its own vehicle in the code's lane placement" if (part["code"] == code).all() \
                else "judged by both codes"
            code_vals = sorted({round(float(v), 4) for v in part[col]})
            head = (f"- {VEHICLE_WORDS.get(veh, veh)} on {bridge}, {contact} contact ({own}; code value "
                    f"{', '.join(f'{v:g}' for v in code_vals)}): ")
            hit = part[part[f"p_exceed_{col}"] > 0]
            if hit.empty:
                lo, hi = part["impact_mean"].min(), part["impact_mean"].max()
                mean = f"{lo:.3f}" if f"{lo:.3f}" == f"{hi:.3f}" else f"{lo:.3f}–{hi:.3f}"
                lines.append(head + f"no realisation exceeds the code value (largest impact factor "
                             f"{part['impact_max'].max():.3f}, mean {mean}).")
                continue
            words = []
            for rough in dict.fromkeys(part["roughness"]):  # in the configured order of the classes
                r = hit[hit["roughness"] == rough]
                if r.empty:
                    continue
                if fam == "luping":  # groups are speeds
                    words.append(f"{rough} road at " + ", ".join(f"{g} (P = {p:.2f})" for g, p in
                                                                 zip(r["group"], r[f"p_exceed_{col}"])))
                else:  # one group (the reading) per vehicle
                    words.append(f"{rough} road (P = {float(r[f'p_exceed_{col}'].max()):.2f})")
            never = [str(x) for x in dict.fromkeys(part["roughness"]) if x not in set(hit["roughness"])]
            tail = f"; never on the {' or '.join(never)} road" if never else ""
            lines.append(head + "exceeded on the " + "; ".join(words) + tail + "." + _lift_off_words(part))
        out.append("\n".join(lines))
    return "\n\n".join(out) + "\n"


def exceedance_table(realisations: dict[str, pd.DataFrame], specs: dict) -> pd.DataFrame:
    """Empirical exceedance curves (long form) of the peak deflection (m) and the DAF of
    every case: one row per realisation value, ``probability`` = share strictly above."""
    rows = []
    for name, spec in specs.items():
        frame = realisations[name]
        for quantity, col in (("peak_deflection_m", "peak_deflection"), ("daf", "dynamic_amplification")):
            v = np.sort(frame[f"{spec['output']}.{col}"].to_numpy())
            rows.append(pd.DataFrame({"case": name, "family": spec["family"], "group": spec["group"],
                                      "roughness": spec["roughness"], "contact": spec["contact"],
                                      "vehicle": spec.get("vehicle") or _paper_vehicle(spec),
                                      "quantity": quantity, "value": v, "probability": exceedance(v, v)}))
    return pd.concat(rows, ignore_index=True) if rows else pd.DataFrame()


def markdown_table(frame: pd.DataFrame, digits: int = 4) -> str:
    """A small Markdown rendering (no extra dependency)."""
    def fmt(v):
        if isinstance(v, (float, np.floating)):
            return "—" if not np.isfinite(v) else f"{v:.{digits}g}"
        return "—" if v is None else str(v)

    cols = list(frame.columns)
    lines = ["| " + " | ".join(cols) + " |", "|" + "|".join("---" for _ in cols) + "|"]
    lines += ["| " + " | ".join(fmt(v) for v in row) + " |" for row in frame.itertuples(index=False)]
    return "\n".join(lines) + "\n"
