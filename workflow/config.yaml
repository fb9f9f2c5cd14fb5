# poroslide workflow configuration: the paper's experiment (SI units unless the key says otherwise).
# Validated against workflow/schemas/config.schema.yaml before any job runs; a key left out of your own
# config file takes the value set here (Snakemake merges it over this file), an optional key absent here
# too the schema's default.

synthetic: true            # false: analyse your own CSVs given under `inputs`
seed: 20180720             # one seed for all synthetic draws (same config -> byte-identical data)
check_plausibility: true   # false: values no hydrogel film gives (likely unit mistakes) only warn

inputs:                    # real-data mode only (synthetic: false); schemas in data_synthetic/README.md
  indentation: null
  friction: null

material:                  # R and e0 are always needed; E_tilde and kappa are the synthetic truth
  R_m: 25.9e-3             # sphere radius
  e0_m: 3.1e-6             # swollen film thickness
  E_tilde_Pa: 43.0e+6      # oedometric modulus
  kappa_m4_per_N_s: 5.5e-18  # permeability / viscosity

loads_mN: [50, 200, 600]   # friction and indentation loads
cavitation_loads_mN: [700, 1000]   # loads for the cavitation scene of Fig. 3 (its largest; empty: the largest data load).
                                   # Used only with the loads above: set your own loads_mN, or synthetic: false, and it is
                                   # empty unless your config sets it
velocities_mm_s: [0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0]

indentation:
  t_min_s: 0.1             # first image after loading (t << tau, tau ~ 10-40 s)
  t_max_s: 3000.0          # last image (t >> tau)
  n_times: 60              # log-spaced
  noise_a_um: 0.5          # Gaussian noise on the contact radius
  loading_offset_s: 0.0    # true offset between the clock and the loading instant
  fit_offset: false        # also fit a loading-time offset per load

friction:
  noise_Ft_rel: 0.03       # log-normal relative noise on Ft
  radii: scenes            # a, b measured on rendered contact images (scenes) or model + noise (noise)
  noise_ab_um: 1.0         # Gaussian noise on a and b when radii: noise
  alpha0: 0.0              # closure alpha(zeta) = alpha0 (1 - zeta); 0 is the default alpha = 0
  near_vc: {n: 3, span: 2.0}  # synthetic only: per load, n more velocities log-spaced over [v_c/span, v_c span] (v_c/2, v_c, 2 v_c: the peak, at ~1.7 v_c, between close points; n: 0 for none)

model:
  pe_max: 1000.0           # the computed branch spans Pe from 1 to pe_max
  n_branch: 200
  branch_jobs: 1           # jobs the branch's points are split over (each traces the branch, ~0.9 s, then its share)
  field_pe: [1.0, 30.0]    # Pe of the stress maps and profiles (paper Fig. 7, S3, S4)
  field_grid: 201          # points per side of the field maps
  rtol: 1.0e-10

replicates:               # calibration study of the fits (report): fresh data per seed
  n: 200
  seeds_per_job: 50        # seeds per job (one cluster job each): job start-up stays under ~10 % of its time
  noise_a_um: [0.5, 2.0]   # noise levels on the contact radius

sliding:                  # permeability from sliding: v_c per load, Ẽ and κ from the contact shape
  friction: none           # none (a, b only) | circular (+ paper's Ft/Fn at v <= v_c) | extension (+ this project's Pe > 1 friction)
  noise_ab_um: [0.5, 2.0]  # noise levels on a and b of the calibration replicates (replicates.n each)
  images:                  # the same calibration on radii measured on rendered contact images (scenes.pixel_um)
    n: 40                  # replicate datasets per camera (~2.6 CPU-s each)
    cameras:               # camera noise: photons at full scale (shot noise) and read noise (grey levels of 4095)
      - {photons_full_scale: 2.0e+4, read_noise: 4.0}    # the default camera of the synthetic data
      - {photons_full_scale: 2.0e+3, read_noise: 12.0}   # ten times fewer photons: a dim image

scenes:
  pixel_um: 2.0            # 600 x 600 px, 12 bit (paper's camera); field of view 1.2 mm
  cavitation_MPa: 6.0      # cavity where p < -cavitation_MPa (chosen so that 1 N cavitates at 0.05 mm/s, 600 mN never)
  crescent_gap_nm: 60.0    # water gap in the lost-contact crescent (the synthetic data's images and the scenes)
  figures:                 # the scenes of Figs. 3, 4 and the inset of 5; null: chosen from the data and fits
    cavitation: {load_mN: null, v_mm_s: null}    # fastest data velocity below -cavitation_MPa (else lowest p)
    contact_low: {load_mN: null, v_mm_s: null}   # largest data load, its slowest velocity
    contact_high: {load_mN: null, v_mm_s: null}  # largest data load, its fastest velocity
    shape_inset: {load_mN: null, v_mm_s: null, v_over_vc: 20.0}  # largest data load, velocity nearest v_over_vc v_c

benchmarks:
  run: null                # true: always; false: never; null: in synthetic mode only (real-data runs skip them)
  quick: false             # true: fewest cases (smoke test)
  full: false              # true: every case; false: the cases behind the report's statements (~20 s)
