"""poroslide: friction of poroelastic contacts with thin hydrogel films.

A replication of Delavoipière et al., "Friction of poroelastic contacts with
thin hydrogel films", Langmuir 34 (2018) 9617–9626, doi:10.1021/acs.langmuir.8b01466,
as specified in MODEL.md.
"""

__version__ = "0.1.0"

__all__ = ["ContactResult", "ContactSolverError", "contact_at_peclet", "contact_at_velocity"]


def __getattr__(name):
    # The solver's names load on first use (PEP 562): importing a light module such as
    # poroslide.paper, or the workflow's configuration checks, does not pay for scipy.
    if name in __all__:
        from . import contact

        return getattr(contact, name)
    raise AttributeError(f"module 'poroslide' has no attribute {name!r}")
