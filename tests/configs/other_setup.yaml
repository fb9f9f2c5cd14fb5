# Another set-up than the paper's (tests/test_figures_follow_data.py): a smaller sphere, a thicker
# film, three other loads, a softer and more permeable gel, and velocities that keep every friction
# datum below Pe = 1 (v_c = 0.03-0.06 mm/s here). With synthetic: true it makes the dataset; the
# test then analyses that dataset in real-data mode (tests/configs/other_setup_real.yaml on top).
synthetic: true
seed: 7
material: {R_m: 10.0e-3, e0_m: 5.0e-6, E_tilde_Pa: 15.0e+6, kappa_m4_per_N_s: 1.0e-16}
loads_mN: [20, 80, 300]
cavitation_loads_mN: [400]
velocities_mm_s: [0.0005, 0.001, 0.002, 0.005, 0.01, 0.02]
indentation: {t_min_s: 0.02, t_max_s: 500.0, n_times: 25, noise_a_um: 0.5, loading_offset_s: 0.0, fit_offset: false}
friction: {noise_Ft_rel: 0.03, radii: scenes, noise_ab_um: 1.0, alpha0: 0.0, near_vc: {n: 0, span: 2.0}}  # no velocity near v_c: all Pe < 1
model: {pe_max: 100.0, n_branch: 8, field_pe: [1.0, 30.0], field_grid: 21, rtol: 1.0e-10}
benchmarks: {run: false, quick: true}
replicates: {n: 2, noise_a_um: [0.5]}
sliding: {images: {n: 2, cameras: [{photons_full_scale: 2.0e+4, read_noise: 4.0}]}}
