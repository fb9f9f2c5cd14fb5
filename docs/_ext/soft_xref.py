"""Single backticks in docstrings link to the object they name, when the API reference has it.

The docstrings name objects in single backticks (`static_scales`, `ContactResult.J_error`,
`indentation.static_scales`), as numpydoc recommends. This extension makes that the default
role: a name is looked up as a Python object, first as Sphinx's Python domain resolves it from
the current module and class, then as the one documented object whose full name ends with it.
What names no documented object (a file, a private helper, an expression) is shown as code,
without a warning; explicit roles (``:func:`…```) and See Also entries keep their warnings
under ``nitpicky``.
"""

from __future__ import annotations

import re

from docutils import nodes
from sphinx import addnodes
from sphinx.util.docutils import SphinxRole
from sphinx.util.nodes import make_refnode

_NAME = re.compile(r"~?[A-Za-z_][\w]*(?:\.[A-Za-z_][\w]*)*(?:\(\))?")


class SoftReference(SphinxRole):
    def run(self):
        text = self.text
        if not _NAME.fullmatch(text):
            return [nodes.literal(self.rawtext, text)], []
        target = text.lstrip("~").removesuffix("()")
        title = target.rsplit(".", 1)[-1] if text.startswith("~") else text.lstrip("~")
        node = addnodes.pending_xref(self.rawtext, refdomain="py", reftype="obj", reftarget=target,
                                     refexplicit=False, refwarn=False, refdoc=self.env.docname)
        node["poroslide_soft"] = True
        node["py:module"] = self.env.ref_context.get("py:module")
        node["py:class"] = self.env.ref_context.get("py:class")
        node += nodes.literal(self.rawtext, title, classes=["xref", "py", "py-obj"])
        return [node], []


def _missing(app, env, node, contnode):
    if not node.get("poroslide_soft"):
        return None
    target = node["reftarget"]
    objects = env.get_domain("py").objects
    matches = [name for name in objects if name.endswith("." + target)]
    if len(matches) == 1:
        entry = objects[matches[0]]
        return make_refnode(app.builder, node["refdoc"], entry.docname, entry.node_id, contnode, matches[0])
    return contnode  # names no documented object (or several): shown as code


def setup(app):
    app.add_role("poroslide-soft", SoftReference())
    app.connect("missing-reference", _missing)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
