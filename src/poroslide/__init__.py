"""poroslide: friction of poroelastic contacts with thin hydrogel films.

A replication of Delavoipière et al., "Friction of poroelastic contacts with
thin hydrogel films" (Langmuir 2018), as specified in MODEL.md.
"""

from .contact import ContactResult, ContactSolverError, contact_at_peclet, contact_at_velocity

__version__ = "0.1.0"

__all__ = ["ContactResult", "ContactSolverError", "contact_at_peclet", "contact_at_velocity"]
