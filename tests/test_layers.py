"""The package's layering, checked on the source (docs/DEVELOPING.md, "Layers").

:data:`LAYERS` is the picture of DEVELOPING.md, top to bottom: each band holds one or more
layers side by side. A module may import its own layer and the layers of the bands below
its own, nothing else: not a layer above, not a layer beside it. Every import counts,
at any depth of a module (a function's import too), relative ones, and the modules that
``importlib.import_module`` or ``roadload.sim.perf.import_in_background`` are given by
name. Build tooling (:data:`TOOLING`) stands outside the layers: it may use them (not the
command line), and no layer imports it. A module that is in no layer fails the test, so
that a new package is drawn before it is used. ``test_the_picture_is_the_one_checked``
holds the picture in DEVELOPING.md to :data:`LAYERS`.

Besides: only the adapter talks to SUMO's API; the pure layers import no simulator
module (libsumo, traci, sumolib); the compare modules import each other without a circle.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
PACKAGE = REPO / "plugin"

#: The folders of the one namespace (pyproject.toml's package-dir).
ROOTS = {"plugin": "roadload", "elevation": "roadload.elevation",
         "sumo_scenarios": "roadload.scenarios"}

#: docs/DEVELOPING.md's picture, top band first: layer name -> its modules (a name and
#: everything under it; a module belongs to the longest that matches).
LAYERS = (
    {"cli": ("roadload.cli",)},
    {"compare": ("roadload.compare",)},
    {"study": ("roadload.study",)},
    {"sim": ("roadload.sim",)},
    {"adapter": ("roadload.sim.adapter", "roadload.sim._sumo_direct")},
    {"io": ("roadload.io",), "settings": ("roadload.settings",)},
    {"routing": ("roadload.routing",), "cycles": ("roadload.cycles",)},
    {"physics": ("roadload.physics",), "elevation": ("roadload.elevation",),
     "scenarios": ("roadload.scenarios",)},
    {"errors": ("roadload.errors", "=roadload")},  # "=": the package itself only (__version__)
)

#: Build tooling outside the layers: the ahead-of-time build (setup.py's), the scripts that
#: regenerate a shipped scenario's files (``roadload.scenarios.<name>.<script>``).
TOOLING = ("roadload._build", "roadload.scenarios.*.*")

PURE = ("routing", "cycles", "physics", "elevation", "scenarios", "errors")
SIMULATOR = ("libsumo", "traci", "sumolib")


# ----------------------------------------------------------------------- the checker


def module_name(path: Path, root: Path) -> str | None:
    """The dotted name of a source file under one of :data:`ROOTS` of ``root``."""
    for folder, package in ROOTS.items():
        try:
            rel = path.relative_to(root / folder)
        except ValueError:
            continue
        parts = list(rel.with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        return ".".join([package, *parts])
    return None


def source_modules(root: Path) -> dict[str, Path]:
    """Every module of the namespace in the tree at ``root``: name -> file."""
    found = {}
    for folder in ROOTS:
        for path in sorted((root / folder).rglob("*.py")):
            found[module_name(path, root)] = path
    return found


def _dynamic(node: ast.Call) -> list[str]:
    """The names given to ``import_module("roadload...")`` / ``import_in_background``."""
    func = node.func
    name = func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", "")
    if name not in ("import_module", "import_in_background"):
        return []
    out = []
    for arg in node.args:
        if isinstance(arg, ast.Constant) and isinstance(arg.value, str):
            out.append(arg.value)
        elif isinstance(arg, ast.JoinedStr) and arg.values and isinstance(arg.values[0], ast.Constant):
            out.append(str(arg.values[0].value).rstrip("."))  # f"roadload.physics.{x}"
    return out


def imports(path: Path, name: str, known) -> list[tuple[int, str]]:
    """(line, module) of every import in a file, at any depth; ``from P import m`` of a
    module ``m`` of the tree counts as ``P.m``."""
    is_package = path.name == "__init__.py"
    found = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            found += [(node.lineno, a.name) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                parts = name.split(".") if is_package else name.split(".")[:-1]
                parts = parts[:len(parts) - (node.level - 1)]
                base = ".".join(parts + ([node.module] if node.module else []))
            subs = [f"{base}.{a.name}" for a in node.names if f"{base}.{a.name}" in known]
            found += [(node.lineno, m) for m in subs] or [(node.lineno, base)]
        elif isinstance(node, ast.Call):
            found += [(node.lineno, m) for m in _dynamic(node)]
    return found


def _matches(module: str, pattern: str) -> int:
    """The length of ``pattern`` when ``module`` is it or under it, else 0."""
    if pattern.startswith("="):
        return len(pattern) if module == pattern[1:] else 0
    if "*" in pattern:
        regex = re.escape(pattern).replace(r"\*", r"[^.]+")
        return len(pattern) if re.fullmatch(regex + r"(\..+)?", module) else 0
    return len(pattern) if module == pattern or module.startswith(pattern + ".") else 0


def layer_of(module: str, layers=LAYERS, tooling=TOOLING):
    """(band, layer name) of a module (band 0 is the top), ("tooling", None), or None."""
    best, where = 0, None
    for band, group in enumerate(layers):
        for layer, patterns in group.items():
            for p in patterns:
                if _matches(module, p) > best:
                    best, where = _matches(module, p), (band, layer)
    for p in tooling:
        if _matches(module, p) > best:
            best, where = _matches(module, p), ("tooling", None)
    return where


def violations(root: Path, layers=LAYERS, tooling=TOOLING) -> list[str]:
    """Every import in the tree at ``root`` that the picture does not allow."""
    modules = source_modules(root)
    # the modules of the tree, and those the picture names (roadload.sim._sumo_direct, a
    # compiled module: `from roadload.sim import _sumo_direct` is an import of it)
    known = set(modules) | {p for g in layers for ps in g.values() for p in ps if p[0] != "="}
    out = []
    for name, path in modules.items():
        here = layer_of(name, layers, tooling)
        where = f"{path.relative_to(root)}"
        if here is None:
            out.append(f"{where}: {name} is in no layer of the picture")
            continue
        for line, target in imports(path, name, known):
            if not (target == "roadload" or target.startswith("roadload.")):
                continue
            there = layer_of(target, layers, tooling)
            if there is None:
                out.append(f"{where}:{line} imports {target}, which is in no layer")
            elif there == ("tooling", None):
                if here != ("tooling", None):
                    out.append(f"{where}:{line} imports the build tooling {target}")
            elif here == ("tooling", None):
                if there[0] == 0:
                    out.append(f"{where}:{line} (tooling) imports the command line: {target}")
            elif there[1] != here[1] and there[0] <= here[0]:
                side = "above" if there[0] < here[0] else "beside"
                out.append(f"{where}:{line} {here[1]} imports {target} ({there[1]}, {side} it)")
    return out


# ----------------------------------------------------------------------- the package


def test_every_import_follows_the_layers():
    assert violations(REPO) == []


def test_every_module_is_drawn():
    # layer_of would put an undrawn module nowhere; the check above reports it too, this
    # names the modules of today's tree
    modules = source_modules(REPO)
    assert "roadload.settings" in modules and "roadload.io.net" in modules
    assert [m for m in modules if layer_of(m) is None] == []


def _picture() -> list[dict[str, str]]:
    """The bands of DEVELOPING.md's picture: layer name -> the first module named on its line."""
    text = (REPO / "docs" / "DEVELOPING.md").read_text()
    block = text.split("## Layers", 1)[1].split("```", 2)[1]
    bands, band = [], {}
    for line in block.splitlines():
        if "outside the layers" in line:
            break
        m = re.match(r"^ (\w+) {2,}(roadload[\w.]*)", line)
        if m:
            band[m.group(1)] = m.group(2)
        elif re.match(r"^\s+\|(\s|$)", line) and band:
            bands.append(band)
            band = {}
    if band:
        bands.append(band)
    return bands


def test_the_picture_is_the_one_checked():
    drawn = _picture()
    assert [sorted(b) for b in drawn] == [sorted(g) for g in LAYERS]
    for band, group in zip(drawn, LAYERS):
        for layer, first in band.items():
            assert layer_of(first) is not None and layer_of(first)[1] == layer, (layer, first)


def test_only_the_adapter_touches_the_sumo_api():
    offenders = []
    for path in sorted(PACKAGE.rglob("*.py")):
        if path == PACKAGE / "sim" / "adapter.py":
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Attribute) and node.attr == "api":
                offenders.append(f"{path.relative_to(PACKAGE)}:{node.lineno}")
        name = module_name(path, REPO)
        for line, mod in imports(path, name, ()):
            if mod.split(".")[0] in ("libsumo", "traci"):
                offenders.append(f"{path.relative_to(PACKAGE)}:{line} imports SUMO")
    assert offenders == []


def test_the_pure_layers_import_no_simulator():
    offenders = []
    for name, path in source_modules(REPO).items():
        where = layer_of(name)
        if where is None or where[1] not in PURE:
            continue
        offenders += [f"{path.relative_to(REPO)}:{line} {mod}"
                      for line, mod in imports(path, name, ()) if mod.split(".")[0] in SIMULATOR]
    assert offenders == []


def test_the_compare_modules_import_each_other_without_a_circle():
    modules = source_modules(REPO)
    known = set(modules)
    graph = {}
    for name, path in modules.items():
        if name.startswith("roadload.compare."):
            graph[name] = {m for _, m in imports(path, name, known)
                           if m.startswith("roadload.compare.") and m != name}
    assert {f"roadload.compare.{m}" for m in ("od", "fleet", "engine", "statistics", "report")} <= set(graph)
    done, active = set(), []

    def visit(n):
        assert n not in active, " -> ".join(active + [n])
        if n in done:
            return
        active.append(n)
        for m in graph.get(n, ()):
            visit(m)
        active.pop()
        done.add(n)

    for n in graph:
        visit(n)


# ----------------------------------------------------------------------- the checker's own tests


def _tree(root: Path, files: dict[str, str]) -> Path:
    for rel, text in files.items():
        p = root / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text)
    return root


CLEAN = {
    "plugin/__init__.py": "__version__ = '0'\n",
    "plugin/errors.py": "",
    "plugin/physics/__init__.py": "",
    "plugin/physics/core.py": "from roadload.errors import UserError\n",
    "plugin/io/__init__.py": "",
    "plugin/io/net.py": "from roadload.physics import core\nfrom . import vtypes\n",
    "plugin/io/vtypes.py": "import numpy\n",
    "plugin/sim/__init__.py": "",
    "plugin/sim/adapter.py": "from roadload.io.net import x\nimport libsumo\n",
    "plugin/sim/runner.py": "from roadload.sim import adapter\nfrom roadload import scenarios\n",
    "plugin/cli/__init__.py": "",
    "plugin/cli/run.py": "from roadload.sim.runner import run\nfrom roadload.study import spec\n",
    "plugin/study/__init__.py": "",
    "plugin/study/spec.py": "def f():\n    from roadload.settings import settings_from_options\n",
    "plugin/settings.py": "from roadload.physics.core import x\n",
    "plugin/_build/__init__.py": "from roadload.physics import core\n",
    "elevation/__init__.py": "",
    "sumo_scenarios/__init__.py": "from roadload.errors import UserError\n",
    "sumo_scenarios/hill/build.py": "from roadload.io.vtypes import x\n",
}


def test_the_checker_passes_a_tree_that_follows_the_picture(tmp_path):
    assert violations(_tree(tmp_path, CLEAN)) == []


@pytest.mark.parametrize("file, source, expected", [
    # a layer below imports one above, at the top of the module
    ("plugin/io/figures.py", "from roadload.sim.runner import read_sumocfg\n",
     "io imports roadload.sim.runner (sim, above it)"),
    # ... or inside a function
    ("plugin/study/spec.py", "def f():\n    from roadload.cli.run import settings_from_options\n",
     "study imports roadload.cli.run (cli, above it)"),
    # ... with `import a.b`
    ("plugin/physics/core.py", "import roadload.io.net\n", "physics imports roadload.io.net (io, above it)"),
    # ... relatively: plugin/io/x.py's `from ..sim import runner`
    ("plugin/io/x.py", "from ..sim import runner\n", "io imports roadload.sim.runner (sim, above it)"),
    # ... `from roadload import sim` names the package sim
    ("plugin/io/x.py", "from roadload import sim\n", "io imports roadload.sim (sim, above it)"),
    # ... by name
    ("plugin/physics/x.py", "import importlib\nimportlib.import_module('roadload.sim.runner')\n",
     "physics imports roadload.sim.runner (sim, above it)"),
    ("plugin/physics/x.py", "import importlib\nimportlib.import_module(f'roadload.io.{n}')\n",
     "physics imports roadload.io (io, above it)"),
    # a layer imports one beside it in its band
    ("plugin/io/x.py", "from roadload.settings import settings_from_options\n",
     "io imports roadload.settings (settings, beside it)"),
    ("sumo_scenarios/__init__.py", "from roadload.physics import core\n",
     "scenarios imports roadload.physics.core (physics, beside it)"),
    # the adapter is below the rest of sim
    ("plugin/sim/adapter.py", "from roadload.sim.runner import run\n",
     "adapter imports roadload.sim.runner (sim, above it)"),
    # the package itself (__version__) imports nothing
    ("plugin/__init__.py", "from roadload.physics import core\n",
     "errors imports roadload.physics.core (physics, above it)"),
    # a layer imports the build tooling
    ("plugin/physics/aot.py", "from roadload._build import aot\n", "imports the build tooling roadload._build"),
    # the tooling imports the command line
    ("sumo_scenarios/hill/build.py", "from roadload.cli.main import main\n",
     "(tooling) imports the command line: roadload.cli.main"),
    # a module the picture does not draw
    ("plugin/newpkg/__init__.py", "", "roadload.newpkg is in no layer of the picture"),
    ("plugin/cli/run.py", "import roadload.newpkg\n", "imports roadload.newpkg, which is in no layer"),
])
def test_the_checker_finds_each_kind_of_violation(tmp_path, file, source, expected):
    root = _tree(tmp_path, {**CLEAN, file: source})
    found = violations(root)
    assert len(found) == 1 and expected in found[0], found
    assert found[0].startswith(file), found
