"""The shape of posebridge's imports, read from the sources with ``ast`` (nothing is imported).

Every ``import`` statement counts, at module level and inside functions (a lazy import is an arrow
all the same); those under ``if TYPE_CHECKING:`` count for the layering, not for cycles (they never
run). Checked:

(a) layering: ``core`` imports nothing of posebridge's but ``core``; ``protocols`` only ``core`` and
    itself; (b) no ``importlib.import_module`` / ``__import__`` of our own modules (an arrow the
    reader cannot see); (c) no import cycles among posebridge's modules; (d) nothing in the product
    imports the benchmarks (``posebridge.bench``), but the command line's ``bench`` dispatch;
(e) process-wide environment variables are set only by the command line's start-up function.
"""
from __future__ import annotations

import ast
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
_SETUPTOOLS = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["tool"]["setuptools"]
#: The checkout's folders and the package each one is installed as (pyproject.toml's package-dir).
PACKAGE_DIRS = {folder: package for package, folder in _SETUPTOOLS["package-dir"].items()}

#: (d) The one module allowed to import the benchmarks, and only inside functions: `posebridge bench
#: NAME` runs them.
BENCH_DISPATCH = "posebridge.cli"
#: (e) Where process-wide environment variables may be set: (module, function). No module sets a
#: child's environment through ``os.environ`` (those pass ``env=`` to the child), so none is listed.
ENV_SETTERS = {("posebridge.cli", "_set_process_environment")}


@dataclass
class Import:
    """One arrow: ``module`` imports ``target`` (a posebridge module) at ``line``."""
    module: str
    target: str
    line: int
    lazy: bool            # inside a function
    type_checking: bool   # under ``if TYPE_CHECKING:``


@dataclass
class Module:
    name: str
    path: Path
    tree: ast.Module
    is_package: bool
    imports: list[Import] = field(default_factory=list)


def _rel(mod: Module) -> str:
    return mod.path.relative_to(ROOT).as_posix()


def _module_name(path: Path) -> tuple[str, bool]:
    rel = path.relative_to(ROOT)
    parts = [PACKAGE_DIRS[rel.parts[0]], *rel.parts[1:]]
    parts[-1] = parts[-1].removesuffix(".py")
    is_package = parts[-1] == "__init__"
    if is_package:
        parts.pop()
    return ".".join(parts), is_package


def _load() -> dict[str, Module]:
    mods = {}
    for top in PACKAGE_DIRS:
        for path in sorted((ROOT / top).rglob("*.py")):
            if "__pycache__" in path.parts:
                continue
            name, is_package = _module_name(path)
            mods[name] = Module(name, path, ast.parse(path.read_text(encoding="utf-8"), str(path)), is_package)
    return mods


MODULES = _load()


def _is_type_checking(test: ast.expr) -> bool:
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or \
        (isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING")


def _walk(node: ast.AST, lazy: bool = False, type_checking: bool = False, func: str | None = None):
    """Every node under ``node`` with whether it is in a function, under TYPE_CHECKING, and the
    outermost function it is in."""
    for child in ast.iter_child_nodes(node):
        c_lazy, c_tc, c_func = lazy, type_checking, func
        if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)):
            c_lazy = True
            c_func = func or getattr(child, "name", "<lambda>")
        yield child, c_lazy, c_tc, c_func
        if isinstance(child, ast.If) and _is_type_checking(child.test):
            for sub in child.body:
                yield sub, c_lazy, True, c_func
                yield from _walk(sub, c_lazy, True, c_func)
            for sub in child.orelse:
                yield sub, c_lazy, c_tc, c_func
                yield from _walk(sub, c_lazy, c_tc, c_func)
        else:
            yield from _walk(child, c_lazy, c_tc, c_func)


def _resolve(mod: Module, node: ast.ImportFrom) -> str:
    if not node.level:
        return node.module or ""
    base = mod.name.split(".")
    if not mod.is_package:
        base.pop()
    base = base[:len(base) - (node.level - 1)]
    return ".".join(base + ([node.module] if node.module else []))


def _targets(mod: Module, node: ast.Import | ast.ImportFrom) -> list[str]:
    """The posebridge modules an import statement names (``from pkg import sub`` names ``pkg.sub``
    when that is a module, else ``pkg``)."""
    if isinstance(node, ast.Import):
        names = [a.name for a in node.names]
    else:
        base = _resolve(mod, node)
        names = [f"{base}.{a.name}" if f"{base}.{a.name}" in MODULES else base for a in node.names]
    return sorted({n for n in names if n == "posebridge" or n.startswith("posebridge.")})


for _mod in MODULES.values():
    for _node, _lazy, _tc, _ in _walk(_mod.tree):
        if isinstance(_node, (ast.Import, ast.ImportFrom)):
            _mod.imports += [Import(_mod.name, t, _node.lineno, _lazy, _tc) for t in _targets(_mod, _node)]


def _where(imp: Import) -> str:
    return f"{_rel(MODULES[imp.module])}:{imp.line} imports {imp.target}"


def _layer(name: str) -> str:
    for layer in ("posebridge.core", "posebridge.protocols", "posebridge.bench"):
        if name == layer or name.startswith(layer + "."):
            return layer
    return "posebridge"


# ---------------------------------------------------------------------------------------------
# The reader itself: it must see what it claims to see.

def test_the_reader_sees_every_package_and_lazy_and_relative_imports():
    assert set(PACKAGE_DIRS) == {"bridge", "core", "protocols", "recordings"}
    assert {"posebridge.cli", "posebridge.core.solver", "posebridge.protocols.vrma",
            "posebridge.inference.graph"} <= set(MODULES)
    tree = ast.parse("import posebridge.core.quat\n"
                     "def f():\n    from . import quat\n    from ..protocols import vrma\n"
                     "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from posebridge import cli\n")
    mod = Module("posebridge.core.fake", ROOT / "core" / "fake.py", tree, False)
    got = {(t, lazy, tc) for n, lazy, tc, _ in _walk(tree) if isinstance(n, (ast.Import, ast.ImportFrom))
           for t in _targets(mod, n)}
    assert got == {("posebridge.core.quat", False, False), ("posebridge.core.quat", True, False),
                   ("posebridge.protocols.vrma", True, False), ("posebridge.cli", False, True)}


def test_the_cycle_finder_finds_a_cycle_through_a_lazy_import():
    graph = {"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}
    assert _cycles(graph) == [["a", "b", "c", "a"]]
    assert _cycles({"a": {"b"}, "b": set()}) == []


# ---------------------------------------------------------------------------------------------
# (a) layering

@pytest.mark.parametrize("layer, allowed", [("posebridge.core", {"posebridge.core"}),
                                            ("posebridge.protocols", {"posebridge.core", "posebridge.protocols"})])
def test_layering(layer, allowed):
    bad = [_where(i) for m in MODULES.values() if _layer(m.name) == layer for i in m.imports
           if _layer(i.target) not in allowed]
    assert not bad, f"{layer} may import only {sorted(allowed)}:\n" + "\n".join(bad)


# ---------------------------------------------------------------------------------------------
# (b) no dynamic imports of our own modules

def _dynamic_imports(mod: Module) -> list[str]:
    """Calls of ``importlib.import_module``/``import_module``/``__import__`` whose module is ours or
    not a literal (which could be anything, ours included)."""
    out = []
    for node, *_ in _walk(mod.tree):
        if not isinstance(node, ast.Call):
            continue
        f = node.func
        name = f.attr if isinstance(f, ast.Attribute) else f.id if isinstance(f, ast.Name) else None
        if name not in ("import_module", "__import__"):
            continue
        arg = node.args[0] if node.args else None
        literal = arg.value if isinstance(arg, ast.Constant) and isinstance(arg.value, str) else None
        if literal is None or literal == "posebridge" or literal.startswith(("posebridge.", ".")):
            out.append(f"{_rel(mod)}:{node.lineno} {ast.unparse(node)}")
    return out


def test_no_dynamic_imports_of_our_own_modules():
    bad = [line for m in MODULES.values() for line in _dynamic_imports(m)]
    assert not bad, "import our modules with import statements (lazy ones inside a function if need be):\n" \
        + "\n".join(bad)


def test_the_dynamic_import_finder_sees_one():
    tree = ast.parse("import importlib\ndef f(n):\n    importlib.import_module('posebridge.run')\n"
                     "    __import__(n)\n    importlib.import_module('cv2')\n")
    assert len(_dynamic_imports(Module("posebridge.fake", ROOT / "bridge" / "fake.py", tree, False))) == 2


# ---------------------------------------------------------------------------------------------
# (c) no import cycles, lazy imports included

def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """One cycle per strongly connected component with more than one module (or a self-import),
    as a path ``[a, b, ..., a]``: Tarjan's algorithm, then a shortest way round inside the component."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    comps: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1 or v in graph.get(v, ()):
                comps.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    out = []
    for comp in sorted(comps):
        members, start = set(comp), comp[0]
        # Breadth-first from start back to start, inside the component: the shortest cycle through it.
        prev: dict[str, str] = {}
        frontier, seen, end = [start], {start}, None
        while frontier and end is None:
            nxt = []
            for v in frontier:
                for w in sorted(graph.get(v, ())):
                    if w == start:
                        end = v
                        break
                    if w in members and w not in seen:
                        seen.add(w)
                        prev[w] = v
                        nxt.append(w)
                if end is not None:
                    break
            frontier = nxt
        path = [start]
        v = end
        while v != start:
            path.insert(1, v)
            v = prev[v]
        out.append(path + [start])
    return out


def test_no_import_cycles():
    graph: dict[str, set[str]] = {m: set() for m in MODULES}
    lines: dict[tuple[str, str], Import] = {}
    for m in MODULES.values():
        for i in m.imports:
            if not i.type_checking and i.target in MODULES and i.target != m.name:
                graph[m.name].add(i.target)
                lines.setdefault((m.name, i.target), i)
    cycles = _cycles(graph)
    assert not cycles, "import cycles (lazy imports count):\n" + "\n".join(
        " -> ".join(c) + "\n    " + "\n    ".join(_where(lines[a, b]) for a, b in zip(c, c[1:]))
        for c in cycles)


# ---------------------------------------------------------------------------------------------
# (d) the benchmarks import the product, never the reverse

def test_the_product_never_imports_the_benchmarks():
    bad = [_where(i) for m in MODULES.values() if _layer(m.name) != "posebridge.bench" for i in m.imports
           if _layer(i.target) == "posebridge.bench" and not (m.name == BENCH_DISPATCH and i.lazy)]
    assert not bad, "only `posebridge bench` (cli.py, inside a function) may import posebridge.bench:\n" \
        + "\n".join(bad)


#: The tests of the benchmarks themselves (their options, their entry points).
BENCH_TESTS = {"tests/test_bench.py", "tests/test_inference.py"}


def test_product_tests_need_nothing_from_the_benchmarks():
    # A helper a product test shares with a bench (synthetic poses, counting receivers) lives in
    # the product or beside the tests: the benches can change without touching the product's tests.
    bad = []
    for path in sorted((ROOT / "tests").glob("*.py")):
        rel = path.relative_to(ROOT).as_posix()
        mod = Module(rel, path, ast.parse(path.read_text(encoding="utf-8"), rel), False)
        for node, *_ in _walk(mod.tree):
            if isinstance(node, (ast.Import, ast.ImportFrom)) and rel not in BENCH_TESTS:
                bad += [f"{rel}:{node.lineno} imports {t}" for t in _targets(mod, node)
                        if _layer(t) == "posebridge.bench"]
    assert not bad, "\n".join(bad)


def test_the_benchmarks_measure_the_products_parts_not_the_run_command():
    # What a bench shares with `run` (the estimator's warm-up, say) lives in a product module both use.
    bad = [_where(i) for m in MODULES.values() if _layer(m.name) == "posebridge.bench" for i in m.imports
           if i.target == "posebridge.run"]
    assert not bad, "\n".join(bad)


def test_every_package_is_installed():
    # A package folder pyproject.toml does not list is left out of the wheel: `posebridge bench`
    # (posebridge.bench) would work from a checkout and fail installed.
    listed = set(_SETUPTOOLS["packages"])
    packages = {m.name for m in MODULES.values() if m.is_package}
    assert "posebridge.bench" in packages and packages <= listed, sorted(packages - listed)


def test_the_benchmarks_are_a_package_of_their_own():
    assert any(_layer(m) == "posebridge.bench" for m in MODULES)
    assert not list((ROOT / "bridge").glob("bench_*.py")), "benchmarks belong in bridge/bench/"
    dispatched = {i.target for i in MODULES[BENCH_DISPATCH].imports if _layer(i.target) == "posebridge.bench"}
    assert dispatched, "posebridge bench NAME runs the benchmarks through cli.py"


# ---------------------------------------------------------------------------------------------
# (e) process-wide environment variables: set in one place, at start-up

def _is_environ(node: ast.expr) -> bool:
    return (isinstance(node, ast.Attribute) and node.attr == "environ") or \
        (isinstance(node, ast.Name) and node.id == "environ")


def _env_writes(mod: Module) -> list[tuple[str | None, str]]:
    """(function, where) of each write to ``os.environ``: item assignment or deletion, or a call of
    its setdefault/update/pop/clear/popitem, or ``os.putenv``/``os.unsetenv``."""
    out = []
    for node, _, _, func in _walk(mod.tree):
        hit = False
        if isinstance(node, (ast.Assign, ast.AugAssign, ast.AnnAssign, ast.Delete)):
            targets = node.targets if isinstance(node, (ast.Assign, ast.Delete)) else [node.target]
            hit = any(isinstance(t, ast.Subscript) and _is_environ(t.value) for t in targets)
        elif isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute):
            f = node.func
            hit = (f.attr in ("setdefault", "update", "pop", "clear", "popitem") and _is_environ(f.value)) or \
                (f.attr in ("putenv", "unsetenv") and isinstance(f.value, ast.Name) and f.value.id == "os")
        if hit:
            out.append((func, f"{_rel(mod)}:{node.lineno} {ast.unparse(node).splitlines()[0]}"))
    return out


def test_environment_variables_are_set_in_one_place_at_start_up():
    bad = [where for m in MODULES.values() for func, where in _env_writes(m) if (m.name, func) not in ENV_SETTERS]
    assert not bad, f"set process-wide environment variables only in {sorted(ENV_SETTERS)} " \
                    "(a child's environment: pass env= to it):\n" + "\n".join(bad)


def test_the_start_up_function_sets_them_and_main_calls_it_first():
    (module, func), = ENV_SETTERS
    assert [f for f, _ in _env_writes(MODULES[module]) if f == func], f"{func} sets nothing"
    main = next(n for n in MODULES[module].tree.body if isinstance(n, ast.FunctionDef) and n.name == "main")
    body_calls = [s for s in main.body if isinstance(s, ast.Expr) and isinstance(s.value, ast.Call)]
    assert body_calls and ast.unparse(body_calls[0].value.func) == func, f"main must call {func}() first"


def test_the_env_write_finder_sees_each_form():
    src = ("import os\nos.environ['A'] = '1'\ndef f():\n    os.environ.setdefault('B', '2')\n"
           "    del os.environ['C']\n    os.putenv('D', '4')\n    env = dict(os.environ)\n    env['E'] = '5'\n")
    writes = _env_writes(Module("posebridge.fake", ROOT / "bridge" / "fake.py", ast.parse(src), False))
    assert [f for f, _ in writes] == [None, "f", "f", "f"]
