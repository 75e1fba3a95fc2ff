"""Exit codes and output streams of ``htask validate-recipe`` and ``htask tree``."""

from __future__ import annotations

import json
from pathlib import Path

from htask.core.errors import ExitCode
from htask.recipes.loader import builtin_recipe_paths

BROKEN = Path(__file__).resolve().parent / "broken_recipes"


def test_valid_files_exit_zero_with_nothing_on_stdout(cli):
    result = cli("validate-recipe", *builtin_recipe_paths())
    assert result.code == ExitCode.OK
    assert result.stdout == ""
    assert "3 recipe file(s) valid" in result.stderr


def test_problems_are_the_result_on_stdout(cli):
    bad = [BROKEN / "unknown_action_key.yaml", BROKEN / "empty_then.yaml"]
    result = cli("validate-recipe", builtin_recipe_paths()[0], *bad)
    assert result.code == ExitCode.FAILED
    lines = result.stdout.splitlines()
    assert len(lines) == 3
    assert all(": error: " in line for line in lines)
    assert lines[0].startswith(f"{bad[0]}:") and lines[2].startswith(f"{bad[1]}:")
    assert result.stderr.strip() == "htask: error: 2 of 3 recipe file(s) invalid, 3 problem(s)"


def test_missing_file_is_a_problem_and_the_rest_are_still_checked(cli, tmp_path):
    absent = tmp_path / "absent.yaml"
    result = cli("validate-recipe", absent, BROKEN / "empty_then.yaml", builtin_recipe_paths()[1])
    assert result.code == ExitCode.FAILED
    assert result.stdout.splitlines()[0].startswith(f"{absent}:1:1: error: cannot read file")
    assert len(result.stdout.splitlines()) == 2


def test_json_report(cli):
    broken = BROKEN / "unknown_variant.yaml"
    result = cli("validate-recipe", "--json", builtin_recipe_paths()[2], broken)
    assert result.code == ExitCode.FAILED
    document = json.loads(result.stdout)
    good, bad = document["files"]
    assert good == {"path": str(builtin_recipe_paths()[2]), "valid": True, "problems": []}
    assert bad["valid"] is False
    [problem] = bad["problems"]
    assert (problem["line"], problem["col"]) == (15, 60)
    assert problem["message"].startswith("unknown variant 'pur'")


def test_duplicate_skills_across_given_files(cli, tmp_path):
    copy = tmp_path / "tea-again.yaml"
    copy.write_text(builtin_recipe_paths()[2].read_text(encoding="utf-8"), encoding="utf-8")
    tea = builtin_recipe_paths()[2]
    assert cli("validate-recipe", tea, tea).code == ExitCode.OK  # one file named twice
    result = cli("validate-recipe", tea, copy)
    assert result.code == ExitCode.FAILED
    assert result.stdout.startswith(f"{copy}:3:8: error: duplicate skill id 'tea'")


def test_no_files_is_a_usage_error(cli):
    assert cli("validate-recipe").code == ExitCode.USAGE


def test_tree_of_unknown_skill_or_broken_file(cli):
    unknown = cli("tree", "sandwhich")
    assert unknown.code == ExitCode.FAILED and unknown.stdout == ""
    assert "did you mean 'sandwich'?" in unknown.stderr
    broken = cli("tree", BROKEN / "empty_then.yaml", "--format", "infix")
    assert broken.code == ExitCode.FAILED and broken.stdout == ""
    assert f"{BROKEN / 'empty_then.yaml'}:11:9: error:" in broken.stderr
    assert "Traceback" not in broken.stderr


def test_tree_unknown_format_is_a_usage_error(cli):
    assert cli("tree", "tea", "--format", "svg").code == ExitCode.USAGE


def test_tree_from_a_path(cli):
    result = cli("tree", builtin_recipe_paths()[2], "--format", "infix")
    assert result.code == ExitCode.OK
    assert result.stdout.startswith("((PicknPlace Cup) THEN")
