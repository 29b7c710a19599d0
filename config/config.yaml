# yaml-language-server: $schema=../docs/schemas/pipeline.schema.json
# Pipeline configuration (validated against src/bridgevib/inputs/schemas/pipeline.schema.yaml;
# `bridgevib validate config/config.yaml` checks it without running the pipeline).
yang_benchmark:
  patch_lengths: [0.0, 0.116, 0.232]   # m; 0 = point contact
  dt: 0.00025                          # s
  modes: 10

# Field datasets (docs/field-datasets.md): sites are discovered in root; each gets what its
# dataset.yaml supports (OMA, model updating, test-run simulations, measured-vs-simulated).
field:
  root: data/field
  sites: null                 # null = every folder with a dataset.yaml; or a list of site names
  dt: 0.001                   # s, test-run simulations (Newmark average acceleration)
  modes: 30                   # bridge modes retained (plus static correction of the outputs)
  use_updated_parameters: true  # simulate with updating/summary.json best_parameters when available
  updating:
    quick: false              # true = small GA (smoke runs, config/ci.yaml)
    seed: null                # null = the dataset's updating.ga.seed (else 0)
    threads: 2                # GA worker processes

# Paper cases (issue 4; docs/paper-cases.md). Every default is also filled by the schema.
paper:
  readings: [A, B]          # NOTES item 4: A = benchmark unit is the tyre; B = massless tyre in series
  yang:                     # Section 3 example: Yang & Yau beam + sprung mass
    speed_kmh: 100.0
    dt: 0.00025             # s
    modes: 10
    elements: 20
    patch_width: 0.235      # m (paper: 116 mm x 235 mm)
  roughness:
    standard: paper         # NOTES item 5: n0 = 1/(2 pi) cycle/m, classes good/average/poor
    levels: [smooth, good, average, poor]   # smooth = no roughness
    n1: 0.011               # cycle/m (not in the paper; road-module default)
    n2: 2.83                # cycle/m (not in the paper; road-module default; see sensitivity)
    terms: 2000             # cosine terms of Eq. 37 (not in the paper)
    first_seed: 1           # the figures show this realisation
    n_seeds: 20             # realisations per rough case (claims 2-5 count only across them)
  fig5:
    patch_lengths: [0.0, 0.116, 0.232]   # m; 0 = point contact (also run as a zero-length patch)
  tyre_sweep:               # Figs. 6-7, patch contact
    patch_length: 0.116     # m, the paper's patch
    stiffness_factors: [0.2, 1.0, 2.0]
    damping_factors: [0.2, 1.0, 2.0]
  sensitivity:              # patch-vs-point difference vs the roughness cut-off n2
    n2: [1.0, 2.83, 5.0, 10.0]   # cycle/m
    patch_length: 0.232     # m
  luping_road:              # Fig. 11 when data/field/luping/dataset.yaml has no road: key
    standard: paper
    class: good
    seed: 11
    x_range: [-20.0, 300.0] # m (deck 0-280 m)
    dx: 0.05                # m
  field:                    # Figs. 12-14 read the field engineer's run tables
    site: luping
    sensor: span4_mid_girder3
    contacts: [point, patch]
    fig12: [speed_20, speed_40, speed_60, speed_80]
    fig13: [two_trucks_same_lane, two_trucks_two_lanes]
    fig14: [bump_I, bump_II]
  claims:                   # verdict thresholds, printed in results/claims.md
    round_off: 1.0e-9              # claim 1: max |w(l=0) - w_point| / max |w_point|
    nearly_same_percent: 1.0       # claim 2: |patch/point - 1| on the smooth road
    observable_percent: 1.0        # claim 3: mean reduction at the roughest level at least this
    seed_fraction: 0.95            # claims 3-5: direction must hold in this share of realisations
    magnitude_tolerance_pp: 1.0    # claims 4-5: paper number within the 5-95 % band +- this (points)
    frequency_error_percent: 2.75  # claim 6: "within about 2.5 %"

# Roughness ensembles (issue 5; docs/ensembles.md, docs/cluster.md): many road realisations
# per case, in chunks of seeds (one job: one chunk of every case of a batch), merged per case,
# compared patch vs point with the same seeds and against JTG D60 / AASHTO. Every default is
# also filled by the schema.
# 1000 realisations: snakemake --cores all --config 'ensembles={"realisations": 1000}'
ensembles:
  realisations: 200         # seeds first_seed .. first_seed + realisations - 1, the same for every case
  chunk: 200                # realisations per ensemble_chunk job (of each case of its batch; all 200 in one: the numbers do not depend on it)
  first_seed: 0
  yang:                     # Section 3 example; beam, speed, dt, modes, roughness band: config paper:
    enabled: true
    readings: [A, B]        # NOTES item 4
    contacts: [point, patch]
    patch_length: 0.116     # m (width: paper.yang.patch_width)
    roughness: [good, average, poor]   # paper classification (paper.roughness.standard)
    tyre_sweeps: true       # Figs. 6-7 as ensembles (factors and patch: paper.tyre_sweep)
    unilateral: false       # true: tyres may lift off (not the paper's bonded tyre; batched, each realisation followed off and back)
    cases_per_job: null     # cases per ensemble_chunk job (null = all 36 Yang cases in one job per chunk)
  luping:                   # Luping grillage (nominal parameters): the paper's truck and each code's own vehicle
    enabled: true           # ~12 s per 100 realisations at 20 km/h (dt 0.001, 30 modes), less when faster
    dataset: data/field/luping
    speeds_kmh: [20, 40, 60, 80]
    contacts: [point, patch]   # the paper's truck; patch: its 350 mm x 250 mm (Table 3)
    vehicles:               # every vehicle at every speed and class (docs/ensembles.md "Design codes with their own vehicles")
      - {vehicle: truck_7dof, placement: centre}          # the paper's truck on the centre line, judged by both codes
      - {vehicle: hs20_44, placement: aashto_lrfd, lanes: 1, contacts: [patch], dt: 0.004}   # AASHTO's truck, its critical single lane; its tyres may leave the road (lift_off: true, the presets' default)
      - {vehicle: jtg_550kn, placement: jtg_d60, lanes: 1, contacts: [patch], dt: 0.004}     # JTG D60's 550 kN vehicle, likewise (jtg_550kn_air: the same on air-suspended tandems, not run by default)
      # dt 4 ms for the presets (leaf-spring friction: every realisation nonlinear, ~3x the cost per step of
      # the truck's shared levels): against 1 ms the impact factor moved by at most 3.7e-3 and its mean by at
      # most 6e-4, the lift-off shares not at all (12 cases x 24 realisations, docs/ensembles.md)
      # lanes: critical = the code's governing multi-lane case (3 vehicles abreast here; ~3.5x the CPU)
    carriageway_width: null   # m; null = bridge.yaml nonstructural.surfacing.width (11.5 m)
    jtg_d60_traffic: one_way  # JTG D60 Table 4.3.1-4 column (assumed: one carriageway of a divided highway)
    roughness: [good, average, poor]
    dt: 0.002               # s (the 30 modes reach 9.7 Hz: 52 steps per period; against 1 ms the impact factor moved by at most 6.5e-4 and the DLC by 1e-4 on 24 realisations, docs/ensembles.md)
    modes: 30
    terms: null             # null = the dataset's road (2000 cosine terms)
    fundamental_frequency_hz: null   # null = the model's first vertical-bending mode (JTG D60 mu)
    cases_per_job: 6        # cases per ensemble_chunk job, in config order (6 = one truck speed, two speeds of a code vehicle; the grillage is built once per job)

# When does tyre patch contact matter? (issue 10; docs/patch-contact.md): paired point/patch
# ensembles over a one-factor-at-a-time grid around a base cell, plus interaction slices and
# a few Luping cells. Built by `snakemake patch_map` / `make patch-map`; not part of the
# default target unless in_default_target (config/ci.yaml runs its small version by default).
patch_map:
  in_default_target: false
  realisations: 128         # paired realisations per cell (seeds first_seed ..; < 50 is flagged)
  first_seed: 0
  approach: 10.0            # m of road before the deck (vehicle start)
  terms: 2000               # cosine terms of the roughness
  patch_lengths: [0.05, 0.1, 0.2, 0.35, 0.6]   # m; point contact (0) is every cell's reference
  solver:                   # per bridge: time step (s) and modes (highest ~100 Hz for the beams)
    yang: {dt: 0.001, modes: 5}
    span40: {dt: 0.001, modes: 6}
    luping: {dt: 0.002, modes: 20}
  base: {vehicle: quarter_car, bridge: span40, class: C, n2: 10, speed_kmh: 60}
  bump: {height: 0.02, length: 0.3}   # m: the plank of the bump sweeps
  sweeps:                   # one factor at a time around the base
    speeds_kmh: [10, 30, 90, 120]
    classes: [A, B, D, E]
    n2: [2.83, 30]
    vehicles: [sprung_mass, truck_7dof, hs20_44, jtg_550kn]
    bridges: [yang]
    bump_heights: [0.005, 0.02, 0.05]
    bump_lengths: [0.1, 1.0]
    step_heights: [0.005, 0.015, 0.03]
    gap_widths: [0.02, 0.05, 0.08]
  interactions:             # two factors together (each pair of values), the rest at the base
    - {speed_kmh: [10, 120], vehicle: [sprung_mass, truck_7dof, hs20_44, jtg_550kn]}
    - {speed_kmh: [10, 120], n2: [2.83, 30]}
    - {speed_kmh: [10, 120], bump_length: [0.1, 1.0]}
    - {vehicle: [sprung_mass, truck_7dof, hs20_44, jtg_550kn], bridge: [yang]}
    - {vehicle: [hs20_44, jtg_550kn], n2: [2.83, 30]}            # the multi-axle presets' tyres
    - {vehicle: [hs20_44, jtg_550kn], bump_length: [0.1, 1.0]}   # against the road's shortest wave;
    - {vehicle: [hs20_44, jtg_550kn], class: [A, B]}             # smoother roads and smaller features
    - {vehicle: [hs20_44, jtg_550kn], bump_height: [0.005]}      # (chosen when the former presets'
    - {vehicle: [hs20_44, jtg_550kn], step_height: [0.005, 0.015]}   # bonded tyres went into tension
    - {vehicle: [hs20_44, jtg_550kn], gap_width: [0.05]}         # on class C; every tyre now unilateral)
  luping:                   # Luping grillage (expensive: a few cells; the 7-DOF truck unless vehicle is given)
    - {class: C, n2: 10, speed_kmh: 60}
    - {class: E, n2: 10, speed_kmh: 60}
    - {class: C, n2: 30, speed_kmh: 20}
    - {vehicle: hs20_44, class: C, n2: 10, speed_kmh: 60}
    - {vehicle: jtg_550kn, class: C, n2: 10, speed_kmh: 60}   # its tyre patches differ in width

# Vehicle cards (issue 16 item 3; docs/vehicles.md "Vehicle card"): every preset alone on rigid
# ground — modes, the free transient of EU Directive 96/53/EC Annex II, rigid-road ensembles —
# beside the measured bands (src/bridgevib/vehicle_bands.yaml): results/vehicles/<name>/card.*.
# `snakemake vehicle_cards` builds them alone. Every default is also filled by the schema.
vehicle_cards:
  in_default_target: true
  presets: null             # null = every src/bridgevib/vehicle_presets/*.yaml (a new preset file gets its card)
  classes: [A, B, C, D]     # ISO 8608
  speeds_kmh: [20, 40, 60, 80, 100, 120]
  realisations: 32          # per class and speed: the same roads (seeds first_seed ..) at every class and speed
  first_seed: 0
  terms: 4000               # cosine terms of the roughness over n1 .. n2 (2000 leave lightly damped body modes unresolved at 120 km/h)
  n1: 0.011                 # cycle/m
  n2: 2.83                  # cycle/m
  dt: 0.0025                # s
  duration: 8.0             # s of statistics per road, after the run-in
  run_in: null              # s; null = 1 s with a stationary start, else twice the slowest mode's time constant, at most run_in_max
  run_in_max: 5.0           # s
  stationary_start: true    # every road starts in the linear vehicle's stationary response to it (false: at rest)
  contact: patch            # unilateral; every tyre its own patch from the axle table
  bootstrap: 2000           # resamples of the 95 % confidence intervals
  level: 0.95
  transient:                # 96/53/EC Annex II: driven off a step at low speed, the drive axle's sprung mass read
    step_height: 0.08       # m
    speed_kmh: 5.0
    dt: 0.001               # s
    duration: 6.0           # s, at most, after the drive axle has left the step
