"""--checks / --exclude-checks change what a run judges: the same wire mutant is found by the check that
enforces its rule, and by nothing once that check is left out."""

from __future__ import annotations

from pathlib import Path

from wire.proxy import RewriteBody
from wire.test_wire_mutants import SHARED, Mutant, describe, run_mutant

BEYOND_LIMIT = Mutant(
    "monitoring [2026] reports theta1 beyond its limit",
    (RewriteBody(2026, pattern=r"^[^,]+", repl="170", port="monitor"),),
    frozenset({"CODE-2026"}),
    f"PROTO-MESSAGE-FORMAT,MON-DEFAULT-PERIODIC,{SHARED}",
)


def _deviations(report: dict[str, object]) -> set[str]:
    cases = report["cases"]
    assert isinstance(cases, list)
    return {d["requirement"] for case in cases for d in case["deviations"]}


def test_the_check_that_enforces_the_rule_finds_the_mutant_when_it_is_the_only_one_selected(
    tmp_path: Path,
) -> None:
    code, report = run_mutant(BEYOND_LIMIT, tmp_path / "r", "--checks", "joint_positions_within_limits")
    assert code == 1, describe(report)
    assert "CODE-2026" in _deviations(report), describe(report)


def test_leaving_that_check_out_leaves_the_mutant_unjudged(tmp_path: Path) -> None:
    excluded = ("--exclude-checks", "joint_positions_within_limits")
    code, report = run_mutant(BEYOND_LIMIT, tmp_path / "r", *excluded)
    assert "CODE-2026" not in _deviations(report), describe(report)
    assert code == 0, describe(report)


def test_a_selection_of_other_checks_does_not_judge_the_joint_limits(tmp_path: Path) -> None:
    code, report = run_mutant(BEYOND_LIMIT, tmp_path / "r", "--checks", "payload_conforms,message_*")
    assert "CODE-2026" not in _deviations(report), describe(report)
    assert code == 0, describe(report)
