# The small run behind tests/test_html.py and tests/test_browser.py: every notebook and the report
# on few loads, velocities and replicates, with the quick benchmark set (see tests/conftest.py).
loads_mN: [50, 200, 600]
velocities_mm_s: [0.001, 0.01, 0.1, 1.0]
indentation: {t_min_s: 0.1, t_max_s: 3000.0, n_times: 20, noise_a_um: 0.5, loading_offset_s: 0.0, fit_offset: false}
model: {pe_max: 100.0, n_branch: 30, field_pe: [1.0, 30.0], field_grid: 41, rtol: 1.0e-10}
benchmarks: {enabled: true, quick: true}
replicates: {n: 6, noise_a_um: [0.5]}
sliding: {friction: none, noise_ab_um: [0.5]}
