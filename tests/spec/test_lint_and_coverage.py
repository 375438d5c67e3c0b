"""lint_main, coverage_main, load_specs errors and default_specs_dir, as a user meets them."""

from __future__ import annotations

import io
import os
import subprocess
import sys
from pathlib import Path

import pytest

from conformance.spec import SpecError, coverage_main, default_specs_dir, lint_main, load_specs
from spec.spec_tree import BASELINE, REPO_ROOT, SpecTree


def test_lint_prints_ok_with_the_file_and_requirement_counts() -> None:
    out = io.StringIO()
    assert lint_main(BASELINE, out=out) == 0
    assert out.getvalue() == "ok: 7 files, 41 requirements\n"


def test_lint_of_a_directory_that_does_not_exist_is_one_line_and_exit_1(tmp_path: Path) -> None:
    out = io.StringIO()
    assert lint_main(tmp_path / "nowhere", out=out) == 1
    lines = out.getvalue().splitlines()
    assert lines == [
        f"{tmp_path / 'nowhere'}: -: file-missing: no such spec directory: {tmp_path / 'nowhere'}"
    ]


def test_lint_of_an_empty_file_reports_the_schema_not_a_traceback(tmp_path: Path) -> None:
    tree = SpecTree(BASELINE, tmp_path / "specs")
    tree.set_text("errata.yaml", "")
    problem = tree.assert_rejected("errata.yaml", "-", "schema")
    assert "None is not of type 'object'" in problem.message


def test_a_schema_problem_names_the_entry_and_the_path_inside_it(tmp_path: Path) -> None:
    tree = SpecTree(BASELINE, tmp_path / "specs")
    tree.first("commands.yaml", "commands", lambda c: c["name"] == "MoveJoints")["args"][1]["unit"] = 7
    problem = tree.assert_rejected("commands.yaml", "CMD-MoveJoints", "schema")
    assert problem.message.startswith("args[1].unit: 7 is not of type 'string'")


def test_a_repeated_key_names_its_line(tmp_path: Path) -> None:
    tree = SpecTree(BASELINE, tmp_path / "specs")
    text = tree.text("robots/mcs500.yaml").replace("model: mcs500\n", "model: mcs500\nmodel: mcs500\n")
    tree.set_text("robots/mcs500.yaml", text)
    problem = tree.assert_rejected("robots/mcs500.yaml", "-", "duplicate-key")
    assert problem.message.startswith("line ") and "'model'" in problem.message


def test_cli_spec_lint_exits_0_and_prints_ok_on_a_valid_spec_directory() -> None:
    result = subprocess.run(
        [sys.executable, "-m", "conformance", "spec", "lint", "--specs", str(BASELINE)],
        capture_output=True,
        text=True,
        cwd=REPO_ROOT,
        env={**os.environ, "PYTHONPATH": str(REPO_ROOT)},
        timeout=120,
        check=False,
    )
    assert (result.returncode, result.stdout, result.stderr) == (0, "ok: 7 files, 41 requirements\n", "")


def test_coverage_prints_counts_per_table_category_chapter_and_section() -> None:
    out = io.StringIO()
    assert coverage_main(BASELINE, out=out) == 0
    lines = out.getvalue().splitlines()
    for expected in (
        "codes: 13",
        "  error codes (Table 1): 4",
        "  response codes (Table 2): 9",
        "  monitoring codes (Table 3): 5 (chg 3, opt 1, prd 1)",
        "commands: 10",
        "  motion: 3",
        "  meca500-only: 1",
        "chapter commands covered: 7/7",
        "sections §3.3.x covered: 11/11",
        "requirements: 41 (must 39, open 2)",
    ):
        assert expected in lines


def test_coverage_of_broken_specs_still_counts_and_exits_1(tmp_path: Path) -> None:
    tree = SpecTree(BASELINE, tmp_path / "specs")
    tree.doc("protocol.yaml")["chapter_commands"].append("NoSuchCommand")
    tree.flush()
    out = io.StringIO()
    assert coverage_main(tree.root, out=out) == 1
    assert "chapter commands covered: 7/8" in out.getvalue().splitlines()
    assert any(": NoSuchCommand: chapter-commands-covered: " in line for line in out.getvalue().splitlines())


def test_load_specs_raises_spec_error_with_file_entry_rule_and_message(tmp_path: Path) -> None:
    tree = SpecTree(BASELINE, tmp_path / "specs")
    tree.first("commands.yaml", "commands", lambda c: c["name"] == "GetJointVel")["replies"] = [9998]
    tree.flush()
    with pytest.raises(SpecError) as caught:
        load_specs(tree.root)
    error = caught.value
    assert (error.file, error.entry, error.rule) == ("commands.yaml", "CMD-GetJointVel", "code-exists")
    assert "9998" in error.message and error.problems[0].rule == "code-exists"
    assert str(error).startswith("commands.yaml: CMD-GetJointVel: code-exists: ")


def test_default_specs_dir_is_the_checkout_specs_when_imported_from_the_checkout() -> None:
    import conformance

    if Path(conformance.__file__).resolve().parent != REPO_ROOT / "conformance":
        pytest.skip("conformance is imported from an installed copy, not from this checkout")
    assert default_specs_dir() == REPO_ROOT / "specs"


def test_default_specs_dir_prefers_a_checkouts_specs_over_packaged_ones(tmp_path: Path) -> None:
    package = tmp_path / "conformance"
    (package / "_specs").mkdir(parents=True)
    (tmp_path / "specs").mkdir()
    (tmp_path / "pyproject.toml").write_text("[project]\n", encoding="utf-8")
    assert default_specs_dir(package) == tmp_path / "specs"


def test_default_specs_dir_is_the_packaged_copy_in_an_installed_package(tmp_path: Path) -> None:
    # site-packages: conformance/_specs (setup.py maps specs/ there), no pyproject.toml beside it
    package = tmp_path / "site-packages" / "conformance"
    (package / "_specs").mkdir(parents=True)
    (tmp_path / "site-packages" / "specs").mkdir()  # some other distribution's top-level folder
    assert default_specs_dir(package) == package / "_specs"


def test_default_specs_dir_names_the_checkout_location_when_neither_exists(tmp_path: Path) -> None:
    package = tmp_path / "conformance"
    package.mkdir()
    assert default_specs_dir(package) == tmp_path / "specs"
