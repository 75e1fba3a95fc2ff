"""The import contract: dependencies between htask's layers run one way.

``core`` <- ``ontology``; ``core`` <- ``recipes`` <- ``robot``; everything <- ``agent``
(the decision layer) <- ``cli``; ``bench`` uses any layer but ``cli``.  ``recipes``
owns the team protocol (``recipes/team.py``) that ``robot`` implements, so the
executor never imports a robot, and ``ontology`` is handed what it needs of
scenes and skills instead of importing ``recipes``.

The check walks the AST of every module (module level, inside functions and
under ``if TYPE_CHECKING:`` alike), the equivalent of import-linter's layers
contract without a tool to install; ``test_a_forbidden_import_fails`` shows that
one added import breaks it.  docs/architecture.md draws the same graph.
"""

from __future__ import annotations

import ast
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

ALLOWED: dict[str, frozenset[str]] = {
    "core": frozenset(),
    "ontology": frozenset({"core"}),
    "recipes": frozenset({"core"}),
    "robot": frozenset({"core", "recipes"}),
    "agent": frozenset({"core", "ontology", "recipes", "robot"}),
    "cli": frozenset({"core", "ontology", "recipes", "robot", "agent"}),
    "bench": frozenset({"core", "ontology", "recipes", "robot", "agent"}),
}
"""Layer -> the layers it may import (besides itself)."""

KNOWN_TYPE_ONLY: dict[str, frozenset[str]] = {}
"""Annotation-only imports (under ``if TYPE_CHECKING:``) left in files that another
piece of work owns (issue 12's report lists them); each is named exactly, so no
new one slips through."""


@dataclass(frozen=True)
class Violation:
    module: str
    imported: str
    line: int

    def __str__(self) -> str:
        return f"{self.module}:{self.line} imports {self.imported}"


def _module_name(layer: str, relative: Path) -> str:
    parts = [layer, *relative.with_suffix("").parts]
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(["htask" if layer != "bench" else "", *parts]).lstrip(".")


def _type_checking_lines(tree: ast.AST) -> set[int]:
    """Line numbers of statements under ``if TYPE_CHECKING:``."""
    lines: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            for child in node.body:
                lines.update(range(child.lineno, (child.end_lineno or child.lineno) + 1))
    return lines


def imports_of(module: str, source: str, is_package: bool) -> list[tuple[str, int, bool]]:
    """``(imported module, line, type_only)`` for every import in ``source``, relative ones resolved."""
    tree = ast.parse(source)
    type_only = _type_checking_lines(tree)
    package = module if is_package else module.rpartition(".")[0]
    found: list[tuple[str, int, bool]] = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found += [(alias.name, node.lineno, node.lineno in type_only) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join([*anchor, base]).rstrip(".")
            names = [f"{base}.{alias.name}" for alias in node.names] if base in ("htask", "bench") else [base]
            found += [(name, node.lineno, node.lineno in type_only) for name in names]
    return found


def _layer_of(module: str) -> str | None:
    parts = module.split(".")
    if parts[0] == "bench":
        return "bench"
    if parts[0] == "htask" and len(parts) > 1 and parts[1] in ALLOWED:
        return parts[1]
    return None


def violations(root: Path = ROOT, extra: dict[str, str] | None = None) -> list[Violation]:
    """Every import that crosses layers against :data:`ALLOWED`.

    ``extra`` maps a path relative to ``root`` (``recipes/probe.py``) to source
    text checked as if the file were there.
    """
    sources: dict[Path, str] = {}
    for layer in ALLOWED:
        for path in sorted((root / layer).rglob("*.py")):
            sources[path.relative_to(root)] = path.read_text(encoding="utf-8")
    sources.update({Path(name): text for name, text in (extra or {}).items()})
    found: list[Violation] = []
    for relative, source in sources.items():
        layer = relative.parts[0]
        module = _module_name(layer, relative.relative_to(layer))
        for imported, line, type_only in imports_of(module, source, relative.name == "__init__.py"):
            target = _layer_of(imported)
            if target is None or target == layer or target in ALLOWED[layer]:
                continue
            if type_only and any(imported == known or imported.startswith(known + ".")
                                 for known in KNOWN_TYPE_ONLY.get(module, ())):
                continue
            found.append(Violation(module, imported, line))
    return found


def test_layers_import_one_way() -> None:
    assert [str(v) for v in violations()] == []


def test_a_forbidden_import_fails() -> None:
    """One added import from ``recipes`` into ``robot`` (the old cycle) breaks the contract."""
    probe = {"recipes/_probe.py": "from __future__ import annotations\n\nfrom htask.robot.fake import FakeTeam\n"}
    assert [str(v) for v in violations(extra=probe)] == ["htask.recipes._probe:3 imports htask.robot.fake"]


def test_type_only_imports_count_too() -> None:
    """An import under ``if TYPE_CHECKING:`` is still a dependency (the checker would miss a cycle otherwise)."""
    probe = {"ontology/_probe.py": "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n"
                                   "    from htask.recipes.scene import Scene\n"}
    assert [str(v) for v in violations(extra=probe)] == ["htask.ontology._probe:3 imports htask.recipes.scene"]


def test_relative_imports_resolve() -> None:
    probe = {"core/_probe.py": "from ..cli import output\n"}
    assert [str(v) for v in violations(extra=probe)] == ["htask.core._probe:1 imports htask.cli"]


def test_scene_spacing_leaves_room_for_baxters_gripper() -> None:
    """The scene format promises a gap; the robot that implements the protocol must need no more."""
    from htask.recipes.scene import MIN_OBJECT_GAP_M
    from htask.robot.kinematics import GRIPPER_CLEARANCE_M

    assert GRIPPER_CLEARANCE_M <= MIN_OBJECT_GAP_M
