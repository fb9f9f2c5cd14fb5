"""Independent oracles for testing poroslide.

`poroslide_oracle.fem_contact` solves the unit contact problem with scikit-fem
P2 elements. It shares no code with `poroslide` (it imports none of it), so
agreement with the lightning solver is a real check. Used by the tests and by
`benchmarks/bench_fem.py`; needs scikit-fem (the `test` extra).
"""
