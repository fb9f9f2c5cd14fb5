"""The public entry points of the library carry the documentation a reader needs.

The examples themselves run as doctests in the default run (pyproject.toml: ``--doctest-modules``
over src/poroslide, ``--doctest-glob='*.md'`` over README.md and docs/, with NUMBER so that a
printed float is compared to the digits it shows). Here numpydoc's own validator checks that the
entry points a reader starts from have Parameters, Returns, See Also and Examples sections; the
Sphinx build (``python -m sphinx -W -b html docs docs/_build/html``) validates every object of the
API reference for the rest.
"""

import pytest

#: The entry points a reader starts from.
ENTRY_POINTS = [
    "poroslide.material.Material",
    "poroslide.indentation.static_scales",
    "poroslide.indentation.material_constants",
    "poroslide.indentation.depth_fraction",
    "poroslide.indentation.contact_radius",
    "poroslide.sliding.peclet",
    "poroslide.sliding.friction_ratio_circular",
    "poroslide.friction.friction_ratio",
    "poroslide.friction.friction_ratio_at_peclet",
    "poroslide.incompressible.bound_ratio",
    "poroslide.incompressible.finite_ratio",
    "poroslide.branch_interp.branch",
    "poroslide.contact.unit.solve_unit",
    "poroslide.scenes.render",
    "poroslide.scenes.measure",
    "poroslide.synthetic.indentation_dataset",
    "poroslide.synthetic.friction_dataset",
    "poroslide.pipeline.workflow.io.read_indentation",
    "poroslide.pipeline.workflow.io.read_friction",
    "poroslide.api.predict_indentation",
    "poroslide.api.predict_sliding",
    "poroslide.api.fit_indentation",
    "poroslide.api.fit_sliding",
    "poroslide.api.Table",
    "poroslide.results.describe",
    "poroslide.results.from_least_squares",
    "poroslide.contact.contact_at_peclet",
    "poroslide.contact.contact_at_velocity",
    "poroslide.contact.contact_at_zeta",
    "poroslide.contact.trace_branch",
    "poroslide.fitting.fit_load",
    "poroslide.fitting.fit_joint",
    "poroslide.sliding_fit.fit_sliding",
    "poroslide.sliding_fit.fit_sliding_joint",
    "poroslide.cli.main",
]
#: numpydoc's codes: every parameter documented (PR01) and none that is not in the signature
#: (PR02), a Returns section (RT01), See Also (SA01), Examples (EX01).
NEEDED = {"PR01", "PR02", "RT01", "SA01", "EX01"}


@pytest.mark.parametrize("name", ENTRY_POINTS)
def test_entry_point_is_documented(name):
    from numpydoc.validate import validate

    errors = {code: msg for code, msg in validate(name)["errors"] if code in NEEDED}
    assert not errors, f"{name}: " + "; ".join(f"{c} {m}" for c, m in sorted(errors.items()))
