# The pipeline configuration (config/config.yaml, config/ci.yaml): docs/pipeline.md.
# The Snakefile validates `config` against this file (snakemake.utils.validate, which fills
# the defaults); `bridgevib validate config/config.yaml` uses the same file.
# Edit here, then `make schemas` (docs/schemas/pipeline.schema.json).
$schema: "https://json-schema.org/draft/2020-12/schema"
title: bridgevib pipeline configuration
description: "bridgevib pipeline configuration: the Yang benchmark, field datasets, paper cases, ensembles, the patch-contact map and the vehicle cards"
type: object
properties:
  yang_benchmark:
    description: "Yang & Yau benchmark figure (results/benchmark): patch lengths, time step, modes"
    type: object
    properties:
      patch_lengths: {type: array, items: {type: number, minimum: 0}, default: [0.0, 0.116, 0.232], description: "tyre patch lengths (m); 0 = point contact"}
      dt: {type: number, exclusiveMinimum: 0, default: 0.00025, description: "time step (s)"}
      modes: {type: integer, minimum: 1, default: 10, description: "bridge modes retained (-)"}
    additionalProperties: false
    default: {}
  field:
    description: field datasets (docs/field-datasets.md); every folder of root with a dataset.yaml is a site
    type: object
    default: {}
    additionalProperties: false
    properties:
      root: {type: string, default: data/field, description: folder holding one sub-folder per site}
      sites:
        description: null = every discovered site; or the sites to run
        type: [array, "null"]
        items: {type: string}
        default: null
      dt: {type: number, exclusiveMinimum: 0, default: 0.001, description: "time step of the test-run simulations (s)"}
      modes: {type: integer, minimum: 1, default: 30, description: bridge modes retained (with static correction)}
      use_updated_parameters: {type: boolean, default: true, description: "simulate with updating summary.json best_parameters when the site supports updating"}
      updating:
        description: "model updating (GA) of the sites that support it"
        type: object
        default: {}
        additionalProperties: false
        properties:
          quick: {type: boolean, default: false, description: "small GA (bridgevib.updating.quick_options) for smoke runs"}
          seed: {type: [integer, "null"], default: null, description: "GA seed; null = the dataset's updating.ga.seed"}
          threads: {type: integer, minimum: 1, default: 2, description: GA worker processes}
  paper:
    description: paper cases (Figs. 5-7, 11-14, sensitivity, Table 3, claims); docs/paper-cases.md
    type: object
    default: {}
    additionalProperties: false
    properties:
      readings:
        description: "NOTES item 4 readings of the vehicle: A = the benchmark unit is the tyre, B = massless tyre in series"
        type: array
        items: {type: string, enum: [A, B]}
        minItems: 1
        uniqueItems: true
        default: [A, B]
      yang:
        description: "Section 3 example: Yang & Yau beam + sprung mass"
        type: object
        default: {}
        additionalProperties: false
        properties:
          speed_kmh: {type: number, exclusiveMinimum: 0, default: 100.0, description: "vehicle speed (km/h)"}
          dt: {type: number, exclusiveMinimum: 0, default: 0.00025, description: "time step (s)"}
          modes: {type: integer, minimum: 1, default: 10, description: "bridge modes retained (-)"}
          elements: {type: integer, minimum: 2, default: 20, description: "beam elements (-)"}
          patch_width: {type: number, minimum: 0, default: 0.235, description: "tyre patch width (m); the paper's patch is 116 mm x 235 mm"}
      roughness:
        description: "road roughness of the paper cases (Eq. 37)"
        type: object
        default: {}
        additionalProperties: false
        properties:
          standard: {type: string, enum: [paper, iso8608], default: paper, description: "roughness classification: paper (n0 = 1/(2 pi) cycle/m) or iso8608 (n0 = 0.1 cycle/m)"}
          levels:
            description: "roughness classes of the standard, or smooth (no roughness)"
            type: array
            items: {type: string}
            minItems: 1
            uniqueItems: true
            default: [smooth, good, average, poor]
          n1: {type: number, exclusiveMinimum: 0, default: 0.011, description: "lower cut-off (cycle/m)"}
          n2: {type: number, exclusiveMinimum: 0, default: 2.83, description: "upper cut-off (cycle/m), above n1"}
          terms: {type: integer, minimum: 1, default: 2000, description: "cosine terms of Eq. 37 (-)"}
          first_seed: {type: integer, minimum: 0, default: 1, description: "first realisation's seed (-); the figures show this one"}
          n_seeds: {type: integer, minimum: 1, default: 20, description: "realisations per rough case (-)"}
      fig5:
        description: "Fig. 5: patch vs point contact"
        type: object
        default: {}
        additionalProperties: false
        properties:
          patch_lengths: {type: array, items: {type: number, minimum: 0}, minItems: 1, default: [0.0, 0.116, 0.232], description: "tyre patch lengths (m); 0 = point contact (also run as a zero-length patch)"}
      tyre_sweep:
        description: "Figs. 6-7: tyre stiffness and damping sweeps, patch contact"
        type: object
        default: {}
        additionalProperties: false
        properties:
          patch_length: {type: number, exclusiveMinimum: 0, default: 0.116, description: "tyre patch length (m)"}
          stiffness_factors: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 2, default: [0.2, 1.0, 2.0], description: "factors on the tyre stiffness (-)"}
          damping_factors: {type: array, items: {type: number, minimum: 0}, minItems: 2, default: [0.2, 1.0, 2.0], description: "factors on the tyre damping (-)"}
      sensitivity:
        description: "patch-vs-point difference vs the roughness cut-off n2"
        type: object
        default: {}
        additionalProperties: false
        properties:
          n2: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1, default: [1.0, 2.83, 5.0, 10.0], description: "upper cut-offs (cycle/m)"}
          patch_length: {type: number, exclusiveMinimum: 0, default: 0.232, description: "tyre patch length (m)"}
      luping_road:
        description: "Fig. 11 road when the Luping dataset.yaml has no road: key"
        type: object
        default: {}
        additionalProperties: false
        properties:
          standard: {type: string, enum: [paper, iso8608], default: paper, description: "roughness classification: paper or iso8608"}
          class: {type: string, default: good, description: "roughness class of the standard"}
          seed: {type: integer, minimum: 0, default: 11, description: "random seed (-)"}
          n1: {type: number, exclusiveMinimum: 0, description: "lower cut-off (cycle/m); default the road module's"}
          n2: {type: number, exclusiveMinimum: 0, description: "upper cut-off (cycle/m); default the road module's"}
          terms: {type: integer, minimum: 1, description: "cosine terms (-); default the road module's"}
          x_range: {type: array, items: {type: number}, minItems: 2, maxItems: 2, default: [-20.0, 300.0], description: "[start, end] of the plotted road (m)"}
          dx: {type: number, exclusiveMinimum: 0, default: 0.05, description: "plotting step (m)"}
      field:
        description: "Figs. 12-14 from the field datasets' test runs"
        type: object
        default: {}
        additionalProperties: false
        properties:
          site: {type: string, default: luping, description: "field site (folder name under field.root)"}
          sensor: {type: string, default: span4_mid_girder3, description: "sensor (output) plotted"}
          contacts: {type: array, items: {type: string, enum: [point, patch, radial]}, minItems: 1, default: [point, patch], description: "contact models compared"}
          fig12: {type: array, items: {type: string}, default: [speed_20, speed_40, speed_60, speed_80], description: "test runs of Fig. 12"}
          fig13: {type: array, items: {type: string}, default: [two_trucks_same_lane, two_trucks_two_lanes], description: "test runs of Fig. 13"}
          fig14: {type: array, items: {type: string}, default: [bump_I, bump_II], description: "test runs of Fig. 14"}
      claims:
        description: "verdict thresholds of the claims table (results/claims.md)"
        type: object
        default: {}
        additionalProperties: false
        properties:
          round_off: {type: number, exclusiveMinimum: 0, default: 1.0e-9, description: "claim 1: max |w(l=0) - w_point| / max |w_point| (-)"}
          nearly_same_percent: {type: number, exclusiveMinimum: 0, default: 1.0, description: "claim 2: |patch/point - 1| on the smooth road (%)"}
          observable_percent: {type: number, minimum: 0, default: 1.0, description: "claim 3: mean reduction at the roughest level at least this (%)"}
          seed_fraction: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.95, description: "claims 3-5: share of realisations in which the direction must hold (-)"}
          magnitude_tolerance_pp: {type: number, minimum: 0, default: 1.0, description: "claims 4-5: paper number within the 5-95 % band +- this (percentage points)"}
          frequency_error_percent: {type: number, exclusiveMinimum: 0, default: 2.75, description: "claim 6: frequency error bound (%)"}
  ensembles:
    description: roughness ensembles (issue 5); docs/ensembles.md, docs/cluster.md
    type: object
    default: {}
    additionalProperties: false
    properties:
      realisations: {type: integer, minimum: 1, default: 200, description: "seeds per case (the same for every case: paired)"}
      chunk: {type: integer, minimum: 1, default: 200, description: "realisations per ensemble_chunk job (of every case of its batch; the numbers do not depend on it) (-)"}
      first_seed: {type: integer, minimum: 0, default: 0, description: "first seed of every case's realisations (-)"}
      yang:
        description: "Section 3 example ensembles (beam, speed, dt, modes and roughness band: paper:)"
        type: object
        default: {}
        additionalProperties: false
        properties:
          enabled: {type: boolean, default: true, description: "run these ensembles"}
          readings:
            description: "NOTES item 4 readings (A, B)"
            type: array
            items: {type: string, enum: [A, B]}
            uniqueItems: true
            default: [A, B]
          contacts:
            description: "contact models (point, patch)"
            type: array
            items: {type: string, enum: [point, patch]}
            uniqueItems: true
            minItems: 1
            default: [point, patch]
          patch_length: {type: number, exclusiveMinimum: 0, default: 0.116, description: "tyre patch length (m); width: paper.yang.patch_width"}
          roughness:
            description: "roughness classes of paper.roughness.standard"
            type: array
            items: {type: string}
            uniqueItems: true
            default: [good, average, poor]
          tyre_sweeps: {type: boolean, default: true, description: "Figs. 6-7 ensembles: the factors and patch of paper.tyre_sweep"}
          unilateral: {type: boolean, default: false, description: "tyres may leave the road (not the paper's model); the batched kernel follows each realisation off the road and back"}
          cases_per_job: {type: [integer, "null"], minimum: 1, default: null, description: "Yang cases (with the tyre sweeps) per ensemble_chunk job (-); null = all in one job"}
      luping:
        description: "Luping grillage ensembles (nominal parameters): the paper's 7-DOF truck on the centre line and each design code's own vehicle in the code's lane placement (docs/ensembles.md)"
        type: object
        default: {}
        additionalProperties: false
        properties:
          enabled: {type: boolean, default: true, description: "run these ensembles"}
          dataset: {type: string, default: data/field/luping, description: "field-dataset folder of the Luping bridge"}
          speeds_kmh:
            description: "truck speeds (km/h)"
            type: array
            items: {type: number, exclusiveMinimum: 0}
            uniqueItems: true
            default: [20, 40, 60, 80]
          contacts:
            description: "contact models of the paper's truck (point, patch: the truck's 350 mm x 250 mm); the default of vehicles[].contacts for truck_7dof"
            type: array
            items: {type: string, enum: [point, patch]}
            uniqueItems: true
            minItems: 1
            default: [point, patch]
          vehicles:
            description: "the vehicles of the ensembles, each at every speed and roughness class; case names luping_<speed>kmh_<contact>_<class> (truck_7dof), luping_<vehicle>_<speed>kmh_<contact>_<class> (the others)"
            type: array
            minItems: 1
            default:
              - {vehicle: truck_7dof, placement: centre}
              - {vehicle: hs20_44, placement: aashto_lrfd}
              - {vehicle: jtg_550kn, placement: jtg_d60}
            items:
              type: object
              additionalProperties: false
              required: [vehicle]
              properties:
                vehicle: {enum: [truck_7dof, hs20_44, jtg_550kn, jtg_550kn_air], description: "vehicle: the paper's truck (dataset parameters) or a preset (bridgevib/vehicle_presets); each at most once"}
                placement:
                  description: "lateral placement: centre (one vehicle on the bridge axis, judged by both codes), aashto_lrfd / jtg_d60 (that code's design lanes, placed critically for the output sensor's static deflection, judged by that code; bridgevib.design_lanes), or a list of lane offsets y (m, + left; vehicles abreast, judged by both codes)"
                  default: centre
                  anyOf:
                    - {enum: [centre, aashto_lrfd, jtg_d60]}
                    - {type: array, minItems: 1, items: {type: number}}
                lift_off:
                  type: boolean
                  description: "whether the vehicle's tyres may leave the road (unilateral contact, followed off and back by the batched kernel); default true for the presets, false for truck_7dof (the paper's bonded tyre)"
                dt:
                  type: number
                  exclusiveMinimum: 0
                  maximum: 0.01
                  description: "time step of this vehicle's cases (s); default ensembles.luping.dt"
                lanes:
                  description: "loaded lanes of a code placement: a number (1 = one vehicle in the code's critical single-lane position), or critical (the number of lanes with the largest multiple-presence / lane factor x static peak; the vehicles abreast read the same two wheel-track profiles)"
                  default: 1
                  anyOf:
                    - {type: integer, minimum: 1}
                    - {const: critical}
                contacts:
                  description: "contact models; null = ensembles.luping.contacts for truck_7dof, [patch] (each tyre's own patch) for the others"
                  type: [array, "null"]
                  items: {type: string, enum: [point, patch]}
                  uniqueItems: true
                  minItems: 1
                  default: null
          carriageway_width: {type: [number, "null"], exclusiveMinimum: 0, default: null, description: "carriageway width between kerbs / barriers (m), centred on the bridge axis; null = bridge.yaml nonstructural.surfacing.width, else the deck width"}
          jtg_d60_traffic: {enum: [one_way, two_way], default: one_way, description: "traffic of the carriageway for the JTG D60 design lanes (Table 4.3.1-4)"}
          roughness:
            description: "roughness classes of the dataset road's standard"
            type: array
            items: {type: string}
            uniqueItems: true
            default: [good, average, poor]
          dt: {type: number, exclusiveMinimum: 0, default: 0.001, description: "time step (s)"}
          modes: {type: integer, minimum: 1, default: 30, description: "bridge modes retained (-)"}
          terms: {type: [integer, "null"], minimum: 1, default: null, description: "cosine terms (-); null = the dataset road's"}
          sensor: {type: [string, "null"], default: null, description: "output of the statistics; null = the dataset's first sensor"}
          fundamental_frequency_hz: {type: [number, "null"], exclusiveMinimum: 0, default: null, description: "fundamental frequency for the JTG D60 factor (Hz); null = the model's first vertical-bending mode"}
          cases_per_job: {type: [integer, "null"], minimum: 1, default: 6, description: "Luping cases per ensemble_chunk job, in config order (-); 6 = one speed, null = all in one job"}
  paper_readings:
    description: "the paper's Section 3 cases under alternative readings (issue 10 item 3; docs/paper-readings.md); built by snakemake patch_map"
    type: object
    default: {}
    additionalProperties: false
    properties:
      realisations: {type: integer, minimum: 1, default: 50, description: "road realisations per rough level (-)"}
      first_seed: {type: integer, minimum: 0, default: 0, description: "first road seed (-)"}
      levels:
        description: "road levels (smooth and classes of paper.roughness.standard; must hold smooth and poor); null = paper.roughness.levels"
        type: [array, "null"]
        items: {type: string}
        uniqueItems: true
        default: null
      tolerances:
        description: "matches_paper tolerances (bridgevib.readings.TOLERANCES); null = the defaults"
        type: [object, "null"]
        additionalProperties: false
        default: null
        properties:
          fig5_smooth_pct: {type: number, minimum: 0, description: "smooth road: |patch - point| within this (%)"}
          fig5_observable_pct: {type: number, minimum: 0, description: "Poor road: patch below point by at least this (%)"}
          smooth_pp: {type: number, minimum: 0, description: "Figs. 6-7 smooth road: within this many points of the paper"}
          band_pp: {type: number, minimum: 0, description: "Figs. 6-7 Poor road: the 5-95 % band widened by this many points"}
  patch_map:
    description: "when does tyre patch contact matter (issue 10): the significance map; docs/patch-contact.md"
    type: object
    default: {}
    additionalProperties: false
    properties:
      in_default_target: {type: boolean, default: false, description: "build the map with the default target (config/ci.yaml: true)"}
      realisations: {type: integer, minimum: 2, default: 128, description: "paired realisations per cell (-); fewer than 50 is flagged"}
      first_seed: {type: integer, minimum: 0, default: 0, description: "first road seed (-)"}
      approach: {type: number, minimum: 0, default: 10.0, description: "road before the deck, where the vehicle starts (m)"}
      terms: {type: integer, minimum: 1, default: 2000, description: "cosine terms of the roughness (-)"}
      patch_lengths:
        description: "patch lengths compared with point contact (m)"
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0}
        default: [0.05, 0.1, 0.2, 0.35, 0.6]
      solver:
        description: "time step and modes per bridge"
        type: object
        default: {}
        additionalProperties: false
        properties:
          yang: {$ref: "#/$defs/patch_map_solver", default: {dt: 0.001, modes: 5}, description: "the Yang beam"}
          span40: {$ref: "#/$defs/patch_map_solver", default: {dt: 0.001, modes: 6}, description: "the 40 m simple span"}
          luping: {$ref: "#/$defs/patch_map_solver", default: {dt: 0.002, modes: 20}, description: "the Luping grillage"}
      base:
        description: "the base cell every one-factor sweep starts from"
        type: object
        additionalProperties: false
        default: {vehicle: quarter_car, bridge: span40, class: C, n2: 10, speed_kmh: 60}
        required: [vehicle, bridge, class, n2, speed_kmh]
        properties:
          vehicle: {$ref: "#/$defs/patch_map_vehicle"}
          bridge: {enum: [yang, span40], description: "bridge: the Yang 25 m beam or a 40 m simple span"}
          class: {enum: [A, B, C, D, E, F, G, H], description: "ISO 8608 roughness class"}
          n2: {type: number, exclusiveMinimum: 0, description: "short-wavelength cut-off n2 (cycle/m)"}
          speed_kmh: {type: number, exclusiveMinimum: 0, description: "vehicle speed (km/h)"}
      bump:
        description: "the plank of the bump sweeps"
        type: object
        additionalProperties: false
        default: {height: 0.02, length: 0.3}
        properties:
          height: {type: number, exclusiveMinimum: 0, default: 0.02, description: "plank height (m)"}
          length: {type: number, exclusiveMinimum: 0, default: 0.3, description: "plank length (m)"}
      sweeps:
        description: "one factor at a time around the base cell"
        type: object
        default: {}
        additionalProperties: false
        properties:
          speeds_kmh: {type: array, items: {type: number, exclusiveMinimum: 0}, default: [], description: "speeds (km/h)"}
          classes: {type: array, items: {enum: [A, B, C, D, E, F, G, H]}, default: [], description: "ISO 8608 classes"}
          n2: {type: array, items: {type: number, exclusiveMinimum: 0}, default: [], description: "short-wavelength cut-offs (cycle/m)"}
          vehicles: {type: array, items: {$ref: "#/$defs/patch_map_vehicle"}, default: [], description: "vehicle models"}
          bridges: {type: array, items: {enum: [yang, span40]}, default: [], description: "bridges"}
          bump_heights: {type: array, items: {type: number, exclusiveMinimum: 0}, default: [], description: "plank heights (m)"}
          bump_lengths: {type: array, items: {type: number, exclusiveMinimum: 0}, default: [], description: "plank lengths (m)"}
          step_heights: {type: array, items: {type: number, exclusiveMinimum: 0}, default: [], description: "step (faulting) heights (m)"}
          gap_widths: {type: array, items: {type: number, exclusiveMinimum: 0}, default: [], description: "expansion-joint gap widths (m)"}
      interactions:
        description: "pairs of factors swept together: {factor: [values], factor: [values]}"
        type: array
        default: []
        items:
          type: object
          minProperties: 2
          maxProperties: 2
          propertyNames: {enum: [speed_kmh, vehicle, bridge, class, n2, bump_length, bump_height, step_height, gap_width]}
          additionalProperties: {type: array, minItems: 1}
      luping:
        description: "cells on the Luping grillage (7-DOF truck unless vehicle is given)"
        type: array
        default: []
        items:
          type: object
          additionalProperties: false
          required: [class, n2, speed_kmh]
          properties:
            vehicle: {$ref: "#/$defs/patch_map_vehicle"}
            class: {enum: [A, B, C, D, E, F, G, H], description: "ISO 8608 roughness class"}
            n2: {type: number, exclusiveMinimum: 0, description: "short-wavelength cut-off n2 (cycle/m)"}
            speed_kmh: {type: number, exclusiveMinimum: 0, description: "vehicle speed (km/h)"}
  vehicle_cards:
    description: "vehicle cards (issue 16 item 3; docs/vehicles.md \"Vehicle card\"): every preset alone on rigid ground (modes, the 96/53/EC free transient, rigid-road ensembles) beside measured bands; results/vehicles/<name>/card.{png,pdf,md,csv}"
    type: object
    default: {}
    additionalProperties: false
    properties:
      in_default_target: {type: boolean, default: true, description: "build the cards with the default target (and show them in the report)"}
      presets:
        description: "preset names (src/bridgevib/vehicle_presets/<name>.yaml); null = every preset file present"
        type: [array, "null"]
        items: {type: string}
        uniqueItems: true
        default: null
      classes:
        description: "ISO 8608 roughness classes of the ensembles"
        type: array
        items: {enum: [A, B, C, D, E, F, G, H]}
        minItems: 1
        uniqueItems: true
        default: [A, B, C, D]
      speeds_kmh:
        description: "speeds of the ensembles (km/h)"
        type: array
        items: {type: number, exclusiveMinimum: 0}
        minItems: 1
        default: [20.0, 40.0, 60.0, 80.0, 100.0, 120.0]
      realisations: {type: integer, minimum: 2, default: 32, description: "road realisations per class and speed (-), the same roads at every class and speed"}
      first_seed: {type: integer, minimum: 0, default: 0, description: "first road seed (-)"}
      terms: {type: integer, minimum: 1, default: 4000, description: "cosine terms of the roughness (-)"}
      n1: {type: number, exclusiveMinimum: 0, default: 0.011, description: "lowest spatial frequency of the roughness (cycle/m)"}
      n2: {type: number, exclusiveMinimum: 0, default: 2.83, description: "highest spatial frequency of the roughness (cycle/m)"}
      dt: {type: number, exclusiveMinimum: 0, default: 0.0025, description: "time step of the ensembles (s)"}
      duration: {type: number, exclusiveMinimum: 0, default: 8.0, description: "statistics window of every road after the run-in (s)"}
      run_in: {type: [number, "null"], minimum: 0, default: null, description: "road before the statistics start (s); null = 1 s with a stationary start, else twice the slowest mode's time constant, at most run_in_max"}
      run_in_max: {type: number, minimum: 0, default: 5.0, description: "the longest automatic run-in (s)"}
      stationary_start: {type: boolean, default: true, description: "start every road in the linear vehicle's stationary response to it (false: at rest, in static equilibrium)"}
      contact: {enum: [patch, point], default: patch, description: "tyre contact (unilateral): patch = every tyre its own patch from the axle table"}
      bootstrap: {type: integer, minimum: 100, default: 2000, description: "bootstrap resamples of the confidence intervals (-)"}
      level: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.95, description: "confidence level (-)"}
      transient:
        description: "the free transient of 96/53/EC Annex II: driven off a step at low speed"
        type: object
        default: {}
        additionalProperties: false
        properties:
          step_height: {type: number, exclusiveMinimum: 0, default: 0.08, description: "step height (m)"}
          speed_kmh: {type: number, exclusiveMinimum: 0, default: 5.0, description: "speed (km/h)"}
          dt: {type: number, exclusiveMinimum: 0, default: 0.001, description: "time step (s)"}
          duration: {type: number, exclusiveMinimum: 0, default: 6.0, description: "longest record after the drive axle has left the step (s)"}
additionalProperties: false
$defs:
  patch_map_vehicle:
    description: "vehicle model of the map (bridgevib.patch_map.VEHICLES): sprung_mass (Yang's, 2.65 Hz), quarter_car (real unsprung mass), truck_7dof (the paper's Table 3), hs20_44 (AASHTO HS20-44 tractor-semitrailer, 3 axles) or jtg_550kn (JTG D60 550 kN vehicle, 5 axles); a multi-axle preset keeps its tyres' patch widths, every patch takes the cell's length"
    enum: [sprung_mass, quarter_car, truck_7dof, hs20_44, jtg_550kn]
  patch_map_solver:
    type: object
    additionalProperties: false
    required: [dt, modes]
    properties:
      dt: {type: number, exclusiveMinimum: 0, description: "time step (s)"}
      modes: {type: integer, minimum: 1, description: "bridge modes retained (-)"}
