# SPDX-License-Identifier: BSD-3-Clause
"""The package's surface: the type stubs name what the module has, and the docstrings say the
units and frames."""

import ast
import pathlib

import reuleaux

STUBS = pathlib.Path(reuleaux.__file__).with_name("__init__.pyi")


def stub_tree():
    return ast.parse(STUBS.read_text())


def test_the_stubs_match_the_module():
    tree = stub_tree()
    stubbed = set()
    for node in tree.body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            stubbed.add(node.name)
            assert hasattr(reuleaux, node.name), f"the stubs name reuleaux.{node.name}"
        if isinstance(node, ast.ClassDef) and node.name not in ("Error", "ArrayError"):
            cls = getattr(reuleaux, node.name)
            for member in node.body:
                name = getattr(member, "name", None) or getattr(getattr(member, "target", None), "id", None)
                if name is not None:
                    assert hasattr(cls, name), f"the stubs name reuleaux.{node.name}.{name}"
            public = {n for n in dir(cls) if not n.startswith("_")}
            members = {getattr(m, "name", None) or getattr(getattr(m, "target", None), "id", None)
                       for m in node.body}
            assert public <= members, f"{node.name}: {sorted(public - members)} not in the stubs"
    exported = {n for n in reuleaux.__all__ if not n.startswith("__")}
    assert exported <= stubbed, sorted(exported - stubbed)


def test_docstrings_state_units_and_frames():
    for f in (reuleaux.fk, reuleaux.Chain.fk, reuleaux.ik, reuleaux.Chain.ik):
        assert "base frame" in f.__doc__
        assert "rad" in f.__doc__ or "(m)" in f.__doc__
    assert "(m/s)" in reuleaux.jacobian.__doc__ and "(rad/s)" in reuleaux.jacobian.__doc__
    assert "GIL" in reuleaux.build_map.__doc__ and "Ctrl-C" in reuleaux.build_map.__doc__
    assert "reuleaux place" in reuleaux.place.__doc__
    for cls in (reuleaux.Robot, reuleaux.Chain, reuleaux.Map, reuleaux.Placement):
        assert cls.__doc__
