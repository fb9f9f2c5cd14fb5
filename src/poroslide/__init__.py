"""poroslide: friction of poroelastic contacts with thin hydrogel films.

A replication of Delavoipière et al., "Friction of poroelastic contacts with
thin hydrogel films", Langmuir 34 (2018) 9617–9626, doi:10.1021/acs.langmuir.8b01466,
as specified in MODEL.md.
"""

from .contact import ContactResult, ContactSolverError, contact_at_peclet, contact_at_velocity

__version__ = "0.1.0"

__all__ = ["ContactResult", "ContactSolverError", "contact_at_peclet", "contact_at_velocity"]
