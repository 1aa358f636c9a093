"""The recipes that put the controller on a 3pi+ 2040 as bytecode: frozen or .mpy.

``firmware/pololu_3pi_2040/manifest.py`` freezes it into Pololu's MicroPython 1.22.1
image; ``build_mpy.py`` compiles what the manifest names with that MicroPython's
``mpy-cross`` (the pinned PyPI wheel). Here: every module compiles for 1.22.1, and the
manifest holds every controller module and every module the robot's main.py imports.
(That the .mpy files run, bit-identical, is tests/test_micropython.py's.)
"""

from __future__ import annotations

import ast
from pathlib import Path

from tests.conftest import ROOT, load_script

FIRMWARE = ROOT / "firmware" / "pololu_3pi_2040"
CONTROLLER = ROOT / "linefollow_sim" / "controller"
# What main.py may import besides the controller: modules built into the rp2 port of
# MicroPython 1.22, and Pololu's library (on the robot's file system).
ROBOT_MODULES = {"array", "collections", "gc", "heapq", "json", "math", "sys", "time"} | {
    "pololu_3pi_2040_robot"
}


build_mpy = load_script(FIRMWARE / "build_mpy.py", "build_mpy")


def _type_checking_only(tree: ast.AST) -> set[int]:
    """ids of the nodes under ``if TYPE_CHECKING:`` (the controller's own False: mypy's
    names, never imported on the robot)."""
    skipped: set[int] = set()
    for node in ast.walk(tree):
        test = node.test if isinstance(node, ast.If) else None
        if isinstance(test, ast.Name) and test.id == "TYPE_CHECKING":
            skipped.update(id(n) for stmt in node.body for n in ast.walk(stmt))
    return skipped


def _imports(path: Path) -> set[str]:
    """Every module ``path`` imports (absolute imports; anywhere in the file but under
    ``if TYPE_CHECKING:``)."""
    names: set[str] = set()
    tree = ast.parse(path.read_text())
    skipped = _type_checking_only(tree)
    for node in ast.walk(tree):
        if id(node) in skipped:
            continue
        if isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            assert node.level == 0, f"{path}: a relative import"
            assert node.module is not None
            names.add(node.module)
    return names


def _robot_path(module: str) -> str:
    """Where a linefollow_sim module lives on the robot (a package: its __init__)."""
    parts = module.split(".")
    as_package = ROOT.joinpath(*parts) / "__init__.py"
    return "/".join(parts) + ("/__init__.py" if as_package.is_file() else ".py")


def _closure(start: Path) -> tuple[set[str], set[str]]:
    """(robot paths of every linefollow_sim module ``start`` needs, other modules)."""
    needed: set[str] = set()
    others: set[str] = set()
    todo = [start]
    while todo:
        for name in _imports(todo.pop()):
            if not name.startswith("linefollow_sim"):
                others.add(name.split(".")[0])
                continue
            parts = name.split(".")
            for k in range(1, len(parts) + 1):  # the packages on the way are imported too
                target = _robot_path(".".join(parts[:k]))
                if target not in needed:
                    needed.add(target)
                    if target != "linefollow_sim/__init__.py":  # the robot's is empty
                        todo.append(ROOT / target)
    return needed, others


def test_every_controller_module_compiles_for_micropython_1_22(tmp_path):
    results = build_mpy.build(tmp_path)
    failed = [(target, error) for target, dest, error in results if dest is None]
    assert failed == []
    controller = sorted(CONTROLLER.rglob("*.py"))
    assert len(results) == len(controller) + 1  # and the package's empty __init__
    for target, dest, _ in results:
        data = dest.read_bytes()
        assert data[:2] == b"M\x06", target  # .mpy version 6: MicroPython 1.22's format
    assert (tmp_path / "linefollow_sim" / "controller" / "mission" / "motion.mpy").is_file()
    assert build_mpy.main(["--out", str(tmp_path / "cli")]) == 0


def test_the_manifest_freezes_every_controller_module_and_an_empty_package_file():
    frozen = dict((target, source) for source, target in build_mpy.frozen_modules())
    want = {
        "linefollow_sim/" + str(p.relative_to(CONTROLLER.parent)) for p in CONTROLLER.rglob("*.py")
    }
    assert set(frozen) - {"linefollow_sim/__init__.py"} == want
    assert frozen["linefollow_sim/__init__.py"].read_text() == ""
    for target, source in frozen.items():
        if target != "linefollow_sim/__init__.py":
            assert source == ROOT / target  # the simulator's own files, not copies


def test_the_manifest_holds_every_module_the_robot_s_main_py_imports():
    frozen = {target for _, target in build_mpy.frozen_modules()}
    needed, others = _closure(FIRMWARE / "main.py")
    assert "linefollow_sim/controller/mission/motion.py" in needed  # walked, not just main's
    assert len(needed) > 20
    assert needed <= frozen, sorted(needed - frozen)
    assert others <= ROBOT_MODULES, sorted(others - ROBOT_MODULES)


def test_a_manifest_naming_a_missing_file_is_refused(tmp_path):
    bad = tmp_path / "manifest.py"
    bad.write_text('package("linefollow_sim", files=["controller/nope.py"], base_path=".")\n')
    try:
        build_mpy.frozen_modules(bad)
    except build_mpy.ManifestError as exc:
        assert "nope.py" in str(exc)
    else:
        raise AssertionError("a missing module was not refused")
