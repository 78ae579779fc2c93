$schema: "https://json-schema.org/draft/2020-12/schema"
description: >-
  cvbvs pipeline configuration: the one gate (cvbvs.pipeline.config.check_config), checked
  with jsonschema before any job starts, its defaults applied.  Only what needs the model
  (profiles and their options, derived positions, step stability, names of `only`) is then
  checked in code (cvbvs.pipeline.studies).  Keys are listed in the order error messages
  name them.
type: object
additionalProperties: false
required: [studies]
properties:
  kernel:
    description: how per-value jobs get the compiled kernel
    type: string
    enum: [aot, jit]
    default: aot
  workers:
    description: >-
      where a job's command runs: warm (worker processes that imported the package once,
      cvbvs/pipeline/workers.py) or process (a Python process per job, as a shell rule
      would: the baseline of benchmarks/pipeline.py --workers; the same files)
    type: string
    enum: [warm, process]
    default: warm
  job_selection:
    description: >-
      how Snakemake picks the next jobs each round: priority (one sort of the ready jobs,
      cvbvs/pipeline/scheduling.py; the same choice as Snakemake's greedy scheduler) or
      snakemake (its own selection, whose cost grows with the ready jobs: the baseline of
      benchmarks/pipeline.py --selection; the same files)
    type: string
    enum: [priority, snakemake]
    default: priority
  only:
    description: >-
      run only these studies (names of entries of `studies`); every study is still validated
    type: array
    minItems: 1
    items: {type: string}
  settings:
    description: run settings of every point (cvbvs.solve.simulate.RunSettings)
    $ref: "#/$defs/settings"
    default: {}
  studies:
    type: object
    minProperties: 1
    additionalProperties: {$ref: "#/$defs/study"}
  basins:
    description: >-
      basin-of-attraction slices at chosen points (cvbvs.pipeline.basins): a grid of starts
      over two state coordinates, the rest at the static equilibrium
    type: array
    default: []
    items:
      type: object
      additionalProperties: false
      required: [study, value]
      properties:
        study: {type: string, description: a study with `starts` (its settings and starts)}
        value: {type: number, description: the value of the study's parameter}
        omega: {type: number, exclusiveMinimum: 0, description: "default: the study's first"}
        axes:
          description: two state coordinates, a dof (y1, y2, yb1 ..) or its velocity (dy2 ..)
          type: array
          minItems: 2
          maxItems: 2
          items: {type: string}
          default: [y2, dy2]
        grid: {type: integer, minimum: 2, maximum: 200, default: 30, description: starts per axis}
        span:
          type: number
          exclusiveMinimum: 0
          default: 3.0
          description: half-width of each axis in linearised response amplitudes
        periods:
          type: integer
          minimum: 10
          default: 600
          description: the budget of forcing periods of one start (it stops earlier on a known attractor)
  continuation:
    description: >-
      continuation of periodic orbits (cvbvs.pipeline.orbits, the core cvbvs.continuation):
      name -> one continuation run, a NetCDF per branch and a table of its bifurcation points
    type: object
    default: {}
    additionalProperties: {$ref: "#/$defs/orbits"}
$defs:
  grid:
    oneOf:
      - type: object
        additionalProperties: false
        required: [values]
        properties:
          values: {type: array, minItems: 1, items: {type: number},
                   description: strictly increasing}
      - type: object
        additionalProperties: false
        required: [step, first, last]
        properties:
          step: {type: number, exclusiveMinimum: 0}
          first: {type: integer}
          last: {type: integer}
      - type: object
        additionalProperties: false
        required: [from, to, num]
        properties:
          from: {type: number}
          to: {type: number}
          num: {type: integer, minimum: 2}
          spacing: {type: string, enum: [linear, log]}
  settings:
    type: object
    additionalProperties: false
    properties:
      transient_periods: {type: integer, minimum: 0}
      sampled_periods: {type: integer, minimum: 1}
      steps_per_period: {type: integer, minimum: 16}
      dense_per_period: {type: integer, minimum: 1}
      dense_periods: {type: [integer, "null"], minimum: 0}
      method: {type: string, enum: [etdrk4, rk4]}
      initial: {type: string, enum: [static, zero, given]}
      initial_state: {type: array, minItems: 1, items: {type: number},
                      description: the start state z0 when initial is given}
      poincare_phase: {type: number, minimum: 0, exclusiveMaximum: 1}
      bound: {type: number, exclusiveMinimum: 0}
      lyapunov: {type: boolean}
      lyapunov_rtol: {type: number, minimum: 0}
      lyapunov_atol: {type: number, minimum: 0}
      lyapunov_max_periods: {type: [integer, "null"], minimum: 1}
      stop: {type: string, enum: [fixed, settled],
             description: "fixed: transient + sampled periods; settled: stop on an attracting cycle"}
      settle_rtol: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      settle_min_periods: {type: integer, minimum: 0}
      shooting: {type: boolean,
                 description: "settled only: jump to a stable periodic orbit by Newton on the period-k map (cvbvs.solve.shooting)"}
  study:
    type: object
    additionalProperties: false
    required: [profile, parameter, grid]
    # an omega sweep's values are its omegas: it has no `omegas` (cvbvs.pipeline.studies)
    if: {properties: {parameter: {const: omega}}, required: [parameter]}
    else: {required: [omegas]}
    properties:
      batch: {type: integer, minimum: 1, default: 1, description: values per job}
      continuation: {type: string, enum: [up, down, both]}
      description: {type: string, default: ""}
      fixed:
        type: object
        additionalProperties: false
        properties: &parameters
          kbN: {type: number, minimum: 0}
          kbL: {type: number, minimum: 0}
          mu: {type: number, exclusiveMinimum: 0}
          fp: {type: number, minimum: 0}
          f0: {type: number, minimum: 0}
          b: {type: number, minimum: 0, maximum: 1}
          x0: {type: number, minimum: 0, maximum: 1}
          dx: {type: number, minimum: -1, maximum: 1}
          n_modes: {type: integer, minimum: 1, maximum: 32,
                    description: "at most cvbvs.pipeline.studies.MAX_MODES"}
      grid: {$ref: "#/$defs/grid"}
      map: {type: boolean, default: false, description: draw a regime map over omegas x values}
      omegas:
        oneOf:
          - {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}}
          - {$ref: "#/$defs/grid"}
      options:
        description: options over the profile's (see `cvbvs profile fields`)
        type: object
        additionalProperties: {type: string}
      parameter: {type: string, enum: [kbN, kbL, mu, fp, f0, b, x0, dx, n_modes, omega]}
      profile: {type: string, description: built-in profile name or YAML path}
      settings: {$ref: "#/$defs/settings"}
      starts:
        description: >-
          several starts per value, every distinct attractor recorded (cvbvs.pipeline.multistart)
        type: object
        additionalProperties: false
        properties:
          random: {type: integer, minimum: 0, maximum: 64, default: 4,
                   description: seeded random starts around the static equilibrium}
          seed: {type: integer, minimum: 0, default: 1}
          continuation: {type: boolean, default: true,
                         description: "in a continuation sweep, also the state it arrived with"}
          robustness:
            type: boolean
            default: false
            description: rerun every start at twice the steps per period; a label is robust when both reach the same attractor
  orbits:
    type: object
    additionalProperties: false
    required: [profile, parameter, start, stop]
    properties:
      description: {type: string, default: ""}
      profile: {type: string, description: built-in profile name or YAML path}
      options:
        description: options over the profile's (see `cvbvs profile fields`)
        type: object
        additionalProperties: {type: string}
      fixed:
        description: the other parameters (omega too, unless it is the continued one)
        type: object
        additionalProperties: false
        properties:
          <<: *parameters
          omega: {type: number, exclusiveMinimum: 0}
      parameter:
        description: the continued parameter (omega gives a frequency-response curve)
        type: string
        enum: [kbN, kbL, mu, fp, f0, b, x0, dx, omega]
      start: {type: number, description: the parameter value the continuation starts from}
      stop: {type: number, description: the parameter value it continues towards}
      periods: {type: integer, minimum: 1, maximum: 12, default: 1,
                description: "k: orbits of period k forcing periods"}
      sweep:
        type: string
        description: >-
          a study of the same parameter (its -up and -down sweeps with `continuation: both`)
          whose brute-force diagram the figure overlays
      seeds:
        type: string
        enum: [sweep]
        description: >-
          sweep - start the branches from the attractors of the brute-force study `sweep`
          (one seed per run of equal period-k labels, cvbvs.continuation.seeds) instead of
          from rest at `start`
      settings:
        description: fields of cvbvs.continuation.ContinuationSettings
        type: object
        additionalProperties: false
        properties:
          ds: {type: number, exclusiveMinimum: 0, description: first step (scaled arclength)}
          ds_min: {type: number, exclusiveMinimum: 0}
          ds_max: {type: number, exclusiveMinimum: 0}
          max_points: {type: integer, minimum: 2}
          newton_tol: {type: number, exclusiveMinimum: 0}
          max_newton: {type: integer, minimum: 1}
          grow_below: {type: integer, minimum: 1}
          shrink_above: {type: integer, minimum: 1}
          max_turn_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 180}
          steps_per_period: {type: integer, minimum: 16}
          method: {type: string, enum: [etdrk4, rk4]}
          poincare_phase: {type: number, minimum: 0, exclusiveMaximum: 1}
          bound: {type: number, exclusiveMinimum: 0}
          location_tol: {type: number, exclusiveMinimum: 0}
          fd_step: {type: number, exclusiveMinimum: 0}
          state_scale: {type: [number, "null"], exclusiveMinimum: 0}
          transient_periods: {type: integer, minimum: 0}
          dense_per_period: {type: integer, minimum: 1}
          amplitude_of:
            type: array
            minItems: 1
            items: {type: string}
            description: "coordinates whose half peak-to-peak is the amplitude (y1, y2, midspan, yb1 ..)"
          switch_offset: {type: number, exclusiveMinimum: 0}
          switch_depth:
            type: integer
            minimum: 0
            maximum: 4
            description: period doublings (and, for seeded branches, branch points) to follow onto the branch born there (0 - none)
          max_unstable:
            type: integer
            minimum: 0
            description: stop a branch after this many consecutive unstable orbits (0 - never)
