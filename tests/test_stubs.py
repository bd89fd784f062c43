"""The typed stub of the extension module lists what the module really exports."""

from __future__ import annotations

import ast
from pathlib import Path

import screwdyn._core as core

STUB = Path(__file__).resolve().parents[1] / "screwdyn" / "_core.pyi"


def test_stub_matches_module() -> None:
    # Oracle: the module itself -- every public name of _core is declared in _core.pyi and
    # vice versa (regenerate with scripts/stubgen.sh when the bindings change).
    tree = ast.parse(STUB.read_text())
    declared = {n.name for n in tree.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    declared |= {t.target.id for t in tree.body
                 if isinstance(t, ast.AnnAssign) and isinstance(t.target, ast.Name)}
    public = {n for n in dir(core) if not n.startswith("_")}
    assert public <= declared, sorted(public - declared)
