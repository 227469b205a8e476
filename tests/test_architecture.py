"""The layer rule of the architecture chapter: imports point down only, and the domain is free of Qt and OpenGL."""

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "build" / "qde"

# Layer of each top-level subpackage; a module may import only from its own layer or lower ones.
LAYERS = {
    "editor": 4, "player": 4,
    "app": 3,
    "model": 2, "compiler": 2, "bench": 3,
    "render": 1, "storage": 1,
    "foundation": 0,
}
FORBIDDEN_IN_DOMAIN = ("PyQt5", "OpenGL")


def layer_of(module: str, path: Path) -> int:
    """The layer of a dotted qde module name; a package's __main__ is its command-line front end
    (application), or the user interface's own where the package is one (qde.editor)."""
    parts = module.split(".")
    if len(parts) < 2 or parts[1] not in LAYERS:
        return 0
    if path.name == "__main__.py" and module == ".".join(parts[:2]) + ".__main__":
        return max(LAYERS["app"], LAYERS[parts[1]])
    return LAYERS[parts[1]]


def imported_modules(path: Path):
    tree = ast.parse(path.read_text(), filename=str(path))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            yield from (alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            yield node.module


def modules():
    if not PACKAGE.is_dir():
        pytest.fail("build/qde is missing: run make tangle")
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(PACKAGE.parent).with_suffix("")
        name = ".".join(p for p in rel.parts if p != "__init__")
        yield name, path


def test_imports_point_down_only():
    wrong = []
    for name, path in modules():
        own = layer_of(name, path)
        for target in imported_modules(path):
            if target.startswith("qde.") and layer_of(target, Path(target)) > own:
                wrong.append(f"{name} (layer {own}) imports {target} (layer {layer_of(target, Path(target))})")
    assert not wrong, "\n".join(wrong)


def test_domain_needs_neither_qt_nor_opengl():
    wrong = []
    for name, path in modules():
        if layer_of(name, path) == LAYERS["model"] or name.split(".")[1:2] == ["foundation"]:
            wrong += [f"{name} imports {t}" for t in imported_modules(path) if t.split(".")[0] in FORBIDDEN_IN_DOMAIN]
    assert not wrong, "\n".join(wrong)


def test_the_rule_catches_an_upward_import(tmp_path):
    """The check itself can fail: a foundation module that imports the renderer is reported."""
    upward = tmp_path / "signals.py"
    upward.write_text("import qde.render.context\n")
    assert layer_of("qde.foundation.signals", upward) < layer_of("qde.render.context", Path("x"))
    assert list(imported_modules(upward)) == ["qde.render.context"]


def test_only_the_qt_door_imports_qt():
    """The editor reaches Qt through qde.editor.qt alone, so a move to PyQt6 touches one file."""
    wrong = [f"{name} imports {t}" for name, path in modules() if name != "qde.editor.qt"
             for t in imported_modules(path) if t.split(".")[0] in ("PyQt5", "PyQt6")]
    assert not wrong, "\n".join(wrong)
