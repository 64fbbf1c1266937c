"""The stub python/mapless/_core.pyi matches the native module (a small mypy.stubtest)."""

from __future__ import annotations

import ast
import inspect
from pathlib import Path

import mapless
from mapless import _core

STUB = Path(mapless.__file__).with_name("_core.pyi")


def stub_functions():
    tree = ast.parse(STUB.read_text())
    out = {}
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            a = node.args
            names = [x.arg for x in a.args]
            defaults = [ast.literal_eval(d) for d in a.defaults]
            out[node.name] = (names, dict(zip(names[len(names) - len(defaults):], defaults)))
    return out


def test_py_typed_is_shipped():
    assert STUB.with_name("py.typed").exists()


def test_stub_matches_runtime():
    stubs = stub_functions()
    runtime = {n: f for n, f in vars(_core).items() if callable(f) and not isinstance(f, type) and not n.startswith("_")}
    assert set(stubs) == set(runtime), "functions in _core.pyi vs mapless._core"
    for name, (names, defaults) in stubs.items():
        sig = inspect.signature(runtime[name])
        assert list(sig.parameters) == names, name
        got = {k: p.default for k, p in sig.parameters.items() if p.default is not inspect.Parameter.empty}
        assert got == defaults, name
    assert isinstance(_core.__version__, str)


def test_stub_classes_match_runtime():
    tree = ast.parse(STUB.read_text())
    stub = {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            members = set()
            for b in node.body:
                if isinstance(b, ast.FunctionDef) and not b.name.startswith("__"):
                    members.add(b.name)
                elif isinstance(b, ast.AnnAssign):
                    members.add(b.target.id)
            stub[node.name] = members
    runtime = {n: f for n, f in vars(_core).items() if isinstance(f, type) and not n.startswith("_")
               and f.__module__.startswith("mapless")}
    assert set(stub) == set(runtime), "classes in _core.pyi vs mapless._core"
    for name, members in stub.items():
        assert members == {m for m in dir(runtime[name]) if not m.startswith("__")}, name
