"""poroslide: friction of poroelastic contacts with thin hydrogel films.

A replication of Delavoipière et al., "Friction of poroelastic contacts with
thin hydrogel films", Langmuir 34 (2018) 9617–9626, doi:10.1021/acs.langmuir.8b01466,
as specified on the documentation's model page (docs/model.md, cited as "MODEL §N").

The names here are the entry points for your own gel, in SI units (`poroslide.api`):

- `Material` (R, e0, Ẽ, κ), `predict_indentation`, `predict_sliding` → `Table`;
- `fit_indentation`, `fit_sliding` (arrays or a CSV file) → results with covariance;
- `contact_at_peclet`, `contact_at_velocity`: one contact of the branch, scaled;
- `measure`: contact radii from a contact image (`poroslide.scenes`);
- `read_indentation`, `read_friction`: the workflow's validated CSV readers (need pandas);
- `Result`, `STATUS`: the result vocabulary (status 0 = success for every result type).

Examples
--------
>>> import poroslide
>>> gel = poroslide.Material(R=10e-3, e0=5e-6, E_tilde=20e6, kappa=2e-17)
>>> t = poroslide.predict_sliding(gel, Fn=0.1, v_m_s=1e-3)
>>> round(float(t["Ft_over_Fn"][0]), 3)
0.162
"""

__version__ = "0.2.0"

_WHERE = {
    "Material": "material",
    "Table": "api",
    "predict_indentation": "api",
    "predict_sliding": "api",
    "fit_indentation": "api",
    "fit_sliding": "api",
    "Result": "results",
    "STATUS": "results",
    "ContactResult": "contact",
    "ContactSolverError": "contact",
    "contact_at_peclet": "contact",
    "contact_at_velocity": "contact",
    "measure": "scenes",
    "read_indentation": "pipeline.workflow.io",
    "read_friction": "pipeline.workflow.io",
}

__all__ = list(_WHERE)


def __getattr__(name):
    # Names load on first use (PEP 562): importing a light module such as poroslide.api or
    # poroslide.paper does not pay for the contact solver (~0.4 s) or pandas.
    if name in _WHERE:
        from importlib import import_module

        return getattr(import_module(f"{__name__}.{_WHERE[name]}"), name)
    raise AttributeError(f"module 'poroslide' has no attribute {name!r}")


def __dir__():
    return sorted(list(globals()) + __all__)
