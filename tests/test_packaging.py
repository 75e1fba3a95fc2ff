"""Packaging: every subpackage is declared, and a wheel from a clean clone works.

The layout maps top-level folders to ``htask.<name>`` with setuptools'
``package-dir``; a folder added without listing it in pyproject.toml would be
silently missing from the wheel, so this test walks the tree and compares.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tomllib
import venv
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
ROOTS = ("agent", "cli", "core", "recipes", "ontology", "robot")


def _declared() -> tuple[set[str], dict[str, str]]:
    config = tomllib.loads((REPO / "pyproject.toml").read_text())["tool"]["setuptools"]
    return set(config["packages"]), dict(config["package-dir"])


def _on_disk() -> set[str]:
    """Code packages (folders with ``__init__.py``) and data folders (files, no Python) under the roots."""
    found = set()
    for root in ROOTS:
        for folder in [REPO / root, *(p for p in (REPO / root).rglob("*") if p.is_dir())]:
            rel = folder.relative_to(REPO / root)
            parts = [] if str(rel) == "." else list(rel.parts)
            if "__pycache__" in parts:
                continue
            files = [p for p in folder.iterdir() if p.is_file()]
            if (folder / "__init__.py").exists() or files:
                found.add(".".join(["htask", root, *parts]))
    return found


def test_every_subpackage_is_declared():
    packages, mapping = _declared()
    assert _on_disk() == packages
    for root in ROOTS:
        assert mapping[f"htask.{root}"] == root


def test_no_bare_imports_of_top_level_folders():
    offenders = []
    for path in REPO.glob("*/**/*.py"):
        if ".venv" in path.parts or "build" in path.parts:
            continue
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            stripped = line.strip()
            for root in ROOTS:
                if stripped.startswith((f"import {root}", f"from {root} ", f"from {root}.")):
                    offenders.append(f"{path.relative_to(REPO)}:{number}: {stripped}")
    assert offenders == []


@pytest.mark.slow
def test_wheel_from_clean_clone_installs_and_runs(tmp_path: Path):
    if shutil.which("git") is None:
        pytest.skip("git is not installed")
    clone = tmp_path / "clone"
    subprocess.run(["git", "clone", "-q", str(REPO), str(clone)], check=True)
    dist = tmp_path / "dist"
    built = subprocess.run([sys.executable, "-m", "build", "--wheel", "--outdir", str(dist), str(clone)],
                           check=True, capture_output=True, text=True)
    # A quiet install: no setuptools warning about data folders or the licence field.
    assert "absent from the `packages` configuration" not in built.stdout + built.stderr
    assert "project.license` as a TOML table is deprecated" not in built.stdout + built.stderr
    wheels = list(dist.glob("htask-*.whl"))
    assert len(wheels) == 1
    import zipfile

    names = zipfile.ZipFile(wheels[0]).namelist()
    assert "htask/ontology/data/objects.ttl" in names and "htask/robot/urdf/baxter.urdf" in names
    # The semantic memory is built on each machine, never shipped.
    assert not [n for n in names if n.endswith((".npz", ".csv.gz", ".sst")) or "oxigraph" in n]
    env_dir = tmp_path / "venv"
    venv.EnvBuilder(with_pip=True).create(env_dir)
    python = env_dir / "bin" / "python"
    subprocess.run([str(python), "-m", "pip", "install", "-q", str(wheels[0])], check=True, capture_output=True)
    helped = subprocess.run([str(env_dir / "bin" / "htask"), "--help"], capture_output=True, text=True, cwd=tmp_path)
    assert helped.returncode == 0, helped.stderr
    assert "Usage" in helped.stdout
    # Package data travels: the paper's recipes and scenes are importable resources.
    probe = (
        "from importlib import resources as r; f = r.files('htask.recipes');"
        "print(sorted(p.name for p in f.iterdir() if p.name.endswith('.yaml')));"
        "print(sorted(p.name for p in f.joinpath('scenes').iterdir()))"
    )
    listed = subprocess.run([str(python), "-c", probe], capture_output=True, text=True, cwd=tmp_path, check=True)
    assert "tea.yaml" in listed.stdout and "sandwich.yaml" in listed.stdout
    assert "table-1.yaml" in listed.stdout
