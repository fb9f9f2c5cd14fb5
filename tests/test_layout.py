"""The layout the README describes: physics modules need only numpy and scipy; the pipeline is apart."""

import ast
import pkgutil
import subprocess
import sys
from pathlib import Path

import poroslide

SRC = Path(poroslide.__file__).parent
PHYSICS = sorted(
    m.name for m in pkgutil.walk_packages([str(SRC)], "poroslide.")
    if not m.name.startswith("poroslide.pipeline")
)

BLOCK = """
import importlib, importlib.abc, sys
class Block(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in {"pandas", "matplotlib"}:
            raise ImportError(f"{name} is blocked: the physics library must not need it")
sys.meta_path.insert(0, Block())
for name in sys.argv[1:]:
    importlib.import_module(name)
print(len(sys.argv) - 1)
"""


def test_physics_modules_import_without_pandas_and_matplotlib():
    assert "poroslide.contact.branch" in PHYSICS and "poroslide.synthetic" in PHYSICS
    out = subprocess.run([sys.executable, "-c", BLOCK, *PHYSICS], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert int(out.stdout) == len(PHYSICS)


def test_the_blocker_really_blocks():
    out = subprocess.run([sys.executable, "-c", BLOCK, "poroslide.pipeline.workflow.io"], capture_output=True, text=True)
    assert out.returncode != 0 and "blocked" in out.stderr


def _imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:  # relative: resolve against the module's package
                pkg = path.relative_to(SRC.parent).with_suffix("").parts[: -node.level]
                base = ".".join([*pkg, base]) if base else ".".join(pkg)
            names.add(base)
        elif isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
    return names


def test_no_physics_module_imports_the_pipeline():
    offenders = {}
    for path in SRC.rglob("*.py"):
        if "pipeline" in path.relative_to(SRC).parts:
            continue
        bad = {n for n in _imports(path) if n.startswith("poroslide.pipeline")}
        if bad:
            offenders[str(path.relative_to(SRC))] = bad
    assert not offenders


def test_the_oracle_shares_no_code_with_poroslide():
    import poroslide_oracle

    for path in Path(poroslide_oracle.__file__).parent.rglob("*.py"):
        assert not {n for n in _imports(path) if n.split(".")[0] == "poroslide"}, path
