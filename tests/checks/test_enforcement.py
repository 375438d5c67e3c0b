"""The "no constraint without a check" lint rule: it fails when a constraining key of the specs is
enforced by no check, or only on some of the messages it applies to, and it keeps the gap record true."""

from __future__ import annotations

import io
import subprocess
import sys
from functools import partial
from pathlib import Path

import pytest

from conformance.checks import (
    ENFORCEMENT_RULE,
    SPEC_KEYS,
    Check,
    constraints_of,
    enforcement_problems,
    registered_checks,
)
from conformance.spec import SpecSet, default_specs_dir, lint_main, load_specs

BASELINE = Path(__file__).resolve().parents[2] / "fixtures" / "broken-specs" / "baseline"


@pytest.fixture(scope="module")
def specs() -> SpecSet:
    return load_specs()


def _without(*names: str) -> list[Check[...]]:
    return [check for name, check in registered_checks().items() if name not in names]


def test_the_repository_specs_have_every_constraint_enforced(specs: SpecSet) -> None:
    assert enforcement_problems(specs) == []


def test_every_key_a_check_enforces_is_a_known_spec_key() -> None:
    for check in registered_checks().values():
        for entry in check.enforces:
            assert entry.partition("@")[0] in SPEC_KEYS, (check.name, entry)


def test_a_constraint_no_check_enforces_is_a_problem_on_its_file_and_key(specs: SpecSet) -> None:
    (problem,) = enforcement_problems(specs, _without("reply_for_argument"))
    assert (problem.file, problem.entry, problem.rule) == (
        "commands.yaml",
        "commands.replies_by_arg",
        ENFORCEMENT_RULE,
    )
    assert "no check enforces it" in problem.message


def test_a_constraint_enforced_on_only_some_of_its_messages_is_a_problem(specs: SpecSet) -> None:
    # The profile's joint limits: the arguments are checked, the positions reported are not.
    (problem,) = enforcement_problems(specs, _without("joint_positions_within_limits"))
    assert problem.entry == "robots.joints" and problem.file == "robots/mcs500.yaml"
    assert "enforced on arguments" in problem.message
    assert problem.message.endswith("but not on control, monitoring")


def test_the_scopes_of_a_constraint_come_from_the_spec_data(specs: SpecSet) -> None:
    applies = constraints_of(specs)
    # [2026] and [2200] carry joint positions and are documented on both ports.
    assert applies["robots.joints"] == {"arguments", "control", "monitoring"}
    assert applies["codes.payload"] == {"control", "monitoring"}
    assert applies["safety.refused"] == {"step"}


def test_a_declared_key_that_does_not_exist_is_a_problem(specs: SpecSet) -> None:
    typo = Check("typo_check", lambda: [], "p", ("CMD-*",), ("commands.replys",))
    problems = enforcement_problems(specs, [*registered_checks().values(), typo])
    assert [p.entry for p in problems] == ["commands.replys"]


def test_a_recorded_gap_that_a_check_closes_must_be_removed(specs: SpecSet) -> None:
    closes = Check("emits_check", lambda: [], "p", ("CMD-*",), ("commands.emits@control",))
    problems = enforcement_problems(specs, [*registered_checks().values(), closes])
    assert [(p.entry, "now enforces" in p.message) for p in problems] == [("commands.emits@control", True)]


def test_spec_lint_fails_with_one_line_per_unenforced_constraint() -> None:
    out = io.StringIO()
    without = partial(enforcement_problems, checks=_without("refused_during_step", "reply_for_argument"))
    assert lint_main(default_specs_dir(), out=out, extra_rules=(without,)) == 1
    lines = out.getvalue().splitlines()
    assert len(lines) == 2, lines
    assert lines[0].endswith(
        f"commands.yaml: commands.replies_by_arg: {ENFORCEMENT_RULE}: the reply a command gets for a "
        "given argument value: no check enforces it (it applies on reply)"
    )
    assert f"safety.yaml: safety.refused: {ENFORCEMENT_RULE}:" in lines[1]


def test_spec_lint_of_the_repository_runs_the_rule_and_passes() -> None:
    result = subprocess.run(
        [sys.executable, "-m", "conformance", "spec", "lint"],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert result.returncode == 0, result.stdout + result.stderr
    assert result.stdout.startswith("ok: ")


def test_a_small_spec_that_states_no_emits_has_no_gap_to_record() -> None:
    from conformance.checks import RECORDED_GAPS

    assert RECORDED_GAPS  # the repository's specs state emits, the baseline fixture does not
    assert enforcement_problems(load_specs(BASELINE)) == []
