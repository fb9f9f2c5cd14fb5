$schema: "https://json-schema.org/draft/2020-12/schema"
description: >-
  poroslide workflow configuration. Types are strict: integer means a YAML integer (200, not 200.0),
  number a YAML float or integer (write 5.0e-6: YAML reads 5e-6 as text). An optional key's
  `default` is what its absence means: poroslide.pipeline.workflow.config.validate fills it in, so the
  workflow reads every key directly (workflow/config.yaml sets most of them anyway).
type: object
additionalProperties: false
required: [synthetic, seed, material, loads_mN, velocities_mm_s, indentation, friction, scenes, model, replicates,
           benchmarks]
definitions:
  positive: {type: number, exclusiveMinimum: 0}
  nonnegative: {type: number, minimum: 0}
  positive_or_null:
    oneOf: [{type: "null"}, {type: number, exclusiveMinimum: 0}]
  scene:
    type: object
    additionalProperties: false
    properties:
      load_mN: {$ref: "#/definitions/positive_or_null", default: null}
      v_mm_s: {$ref: "#/definitions/positive_or_null", default: null}
properties:
  synthetic: {type: boolean}
  check_plausibility:
    description: >-
      true: values that a hydrogel film would not give (data: Ft/Fn, a/R, friction radii against the plateau; fits: Ẽ, κ, δ∞/e0, a0/R; the friction
      data's ζ at the fitted Péclet numbers) stop the run with the likely unit mistake; false: they only warn
      (the range is intended)
    type: boolean
    default: true
  seed: {type: integer, minimum: 0}
  inputs:
    description: real-data mode only (synthetic false); beyond the schema, see poroslide.pipeline.workflow.config.validate
    type: object
    additionalProperties: false
    default: {}
    properties:
      indentation: {type: [string, "null"], default: null}
      friction: {type: [string, "null"], default: null}
  material:
    description: >-
      SI units; plausible magnitudes checked in poroslide.pipeline.workflow.config.PLAUSIBLE. With synthetic
      false, R_m and e0_m must come from the user's own config file, not these defaults.
    type: object
    additionalProperties: false
    required: [R_m, e0_m]
    properties:
      R_m: {$ref: "#/definitions/positive"}
      e0_m: {$ref: "#/definitions/positive"}
      E_tilde_Pa: {$ref: "#/definitions/positive"}
      kappa_m4_per_N_s: {$ref: "#/definitions/positive"}
  loads_mN:
    type: array
    minItems: 1
    uniqueItems: true
    items: {$ref: "#/definitions/positive"}
  cavitation_loads_mN:
    description: >-
      the loads of the cavitation scene of Fig. 3 (its largest); empty, the largest data load. workflow/config.yaml's
      value (the paper's) applies only to runs on its own loads: a run whose loads_mN the user sets, or a real-data
      run, takes empty unless the user's config sets this key
    type: array
    default: []
    uniqueItems: true
    items: {$ref: "#/definitions/positive"}
  velocities_mm_s:
    description: the synthetic friction velocities; the sliding fit needs at least 3 per load
    type: array
    minItems: 3
    uniqueItems: true
    items: {$ref: "#/definitions/positive"}
  indentation:
    type: object
    additionalProperties: false
    required: [t_min_s, t_max_s, n_times, noise_a_um, loading_offset_s, fit_offset]
    properties:
      t_min_s: {$ref: "#/definitions/positive"}
      t_max_s: {$ref: "#/definitions/positive"}
      n_times: {type: integer, minimum: 5}
      noise_a_um: {$ref: "#/definitions/nonnegative"}
      loading_offset_s: {type: number}
      fit_offset: {type: boolean}
  friction:
    type: object
    additionalProperties: false
    required: [noise_Ft_rel, radii, noise_ab_um, alpha0]
    properties:
      noise_Ft_rel: {$ref: "#/definitions/nonnegative"}
      radii: {enum: [scenes, noise]}
      noise_ab_um: {$ref: "#/definitions/nonnegative"}
      alpha0: {$ref: "#/definitions/nonnegative"}
      near_vc:
        description: synthetic only; n more velocities per load log-spaced over [v_c/span, v_c span] (n 0, none)
        type: object
        additionalProperties: false
        default: {n: 0, span: 3.0}
        required: [n, span]
        properties:
          n: {type: integer, minimum: 0}
          span: {type: number, exclusiveMinimum: 1}
  model:
    type: object
    additionalProperties: false
    required: [pe_max, n_branch, field_pe, field_grid, rtol]
    properties:
      pe_max: {type: number, exclusiveMinimum: 1}
      n_branch: {type: integer, minimum: 2}
      branch_jobs: {type: integer, minimum: 1, default: 1}
      field_pe:
        type: array
        minItems: 1
        items: {$ref: "#/definitions/positive"}
      field_grid: {type: integer, minimum: 11}
      rtol: {type: number, minimum: 1.0e-13, maximum: 1.0e-2}
  replicates:
    type: object
    additionalProperties: false
    required: [n, seeds_per_job, noise_a_um]
    properties:
      n: {type: integer, minimum: 2}
      seeds_per_job: {type: integer, minimum: 1}
      noise_a_um:
        type: array
        minItems: 1
        uniqueItems: true
        items: {$ref: "#/definitions/positive"}
  sliding:
    type: object
    additionalProperties: false
    default: {}
    properties:
      friction: {enum: [none, circular, extension], default: none}
      noise_ab_um:
        type: array
        default: [0.5, 2.0]
        minItems: 1
        uniqueItems: true
        items: {$ref: "#/definitions/positive"}
      images:
        type: object
        additionalProperties: false
        default: {}
        properties:
          n: {type: integer, minimum: 2, default: 40}
          cameras:
            type: array
            minItems: 1
            default: [{photons_full_scale: 2.0e+4, read_noise: 4.0}, {photons_full_scale: 2.0e+3, read_noise: 12.0}]
            items:
              type: object
              additionalProperties: false
              required: [photons_full_scale, read_noise]
              properties:
                photons_full_scale: {$ref: "#/definitions/positive"}
                read_noise: {$ref: "#/definitions/nonnegative"}
  scenes:
    type: object
    additionalProperties: false
    required: [pixel_um, cavitation_MPa, crescent_gap_nm]
    properties:
      pixel_um: {$ref: "#/definitions/positive"}
      cavitation_MPa: {$ref: "#/definitions/positive"}
      crescent_gap_nm: {$ref: "#/definitions/positive"}
      figures:
        description: the scenes of Figs. 3, 4 and the inset of 5; a null load or velocity is chosen from the data
        type: object
        additionalProperties: false
        default: {}
        properties:
          cavitation: {$ref: "#/definitions/scene", default: {}}
          contact_low: {$ref: "#/definitions/scene", default: {}}
          contact_high: {$ref: "#/definitions/scene", default: {}}
          shape_inset:
            type: object
            additionalProperties: false
            default: {}
            properties:
              load_mN: {$ref: "#/definitions/positive_or_null", default: null}
              v_mm_s: {$ref: "#/definitions/positive_or_null", default: null}
              v_over_vc: {$ref: "#/definitions/positive", default: 20.0}
  benchmarks:
    type: object
    additionalProperties: false
    required: [quick, full]
    properties:
      run:
        description: true, always; false, never; null (default), in synthetic mode only (real-data runs skip them)
        type: [boolean, "null"]
        default: null
      quick: {type: boolean}
      full: {type: boolean}
