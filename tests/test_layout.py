"""The layout the README describes: physics modules need only numpy and scipy; the pipeline is apart."""

import ast
import pkgutil
import subprocess
import sys
from pathlib import Path

import pytest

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
    out = subprocess.run([sys.executable, "-c", BLOCK,
                          "poroslide.pipeline.workflow.io"], capture_output=True, text=True)
    assert out.returncode != 0 and "blocked" in out.stderr


def _imports(path: Path, *, top_level: bool = False) -> set[str]:
    """The modules `path` imports; with `top_level`, only those imported when it is imported (not
    inside a function)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    names = set()
    nodes = ast.walk(tree)
    if top_level:
        skip = {id(n) for f in ast.walk(tree) if isinstance(f, (ast.FunctionDef, ast.AsyncFunctionDef))
                for n in ast.walk(f)}
        nodes = (n for n in ast.walk(tree) if id(n) not in skip)
    for node in nodes:
        if isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:  # relative: resolve against the module's package
                pkg = path.relative_to(SRC.parent).with_suffix("").parts[: -node.level]
                base = ".".join([*pkg, base]) if base else ".".join(pkg)
            names.add(base)
        elif isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
    return names


#: The user's doors to the library (the dimensional API and the command line) read CSV files through
#: the workflow's validated readers, inside the functions that take a file: importing them, or
#: using them on arrays, needs no pipeline and no pandas (test above).
DOORS = {"api.py", "cli.py"}


def test_no_physics_module_imports_the_pipeline():
    offenders = {}
    for path in SRC.rglob("*.py"):
        rel = path.relative_to(SRC)
        if "pipeline" in rel.parts:
            continue
        bad = {n for n in _imports(path, top_level=str(rel) in DOORS) if n.startswith("poroslide.pipeline")}
        if bad:
            offenders[str(rel)] = bad
    assert not offenders


def test_the_oracle_shares_no_code_with_poroslide():
    import poroslide_oracle

    for path in Path(poroslide_oracle.__file__).parent.rglob("*.py"):
        assert not {n for n in _imports(path) if n.split(".")[0] == "poroslide"}, path


ROOT = SRC.parents[1]
#: What the repository holds at its top level; anything else there is a stray file or folder.
TOP_LEVEL = {".ci", ".gitignore", "CHANGELOG.md", "CITATION.cff", "LICENSE", "README.md", "Snakefile",
             "benchmarks", "data_synthetic", "docs", "environment.txt", "notebooks", "pyproject.toml",
             "src", "tests", "workflow"}
#: Build and tool outputs that must never be committed.
IGNORED = ["docs/_build/html/index.html", "docs/jupyter_execute/t.ipynb", ".ruff_cache/x", ".mypy_cache/x",
           "results/x", "logs/x", "build/x", "src/poroslide.egg-info/PKG-INFO"]


def _git(*args):
    if not (ROOT / ".git").exists():
        pytest.skip("not a git checkout")
    return subprocess.run(["git", "-C", str(ROOT), *args], capture_output=True, text=True)


def test_the_top_level_holds_only_the_known_entries():
    listed = _git("ls-files", "--cached", "--others", "--exclude-standard")
    assert listed.returncode == 0, listed.stderr
    top = {line.split("/")[0] for line in listed.stdout.splitlines() if line}
    assert top <= TOP_LEVEL, sorted(top - TOP_LEVEL)


def test_build_and_tool_outputs_are_ignored():
    out = _git("check-ignore", "--no-index", *IGNORED)
    assert sorted(out.stdout.split()) == sorted(IGNORED), out.stdout


def test_the_fem_oracle_is_test_code_and_not_installed():
    import poroslide_oracle

    assert Path(poroslide_oracle.__file__).parent == ROOT / "tests" / "poroslide_oracle"
    assert not (SRC.parent / "poroslide_oracle").exists()
    assert (SRC / "py.typed").is_file()
