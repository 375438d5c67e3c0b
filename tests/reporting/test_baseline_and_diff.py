"""Baselines with reasons, stale entries and ``diff`` on real runs: the emulator and a mutant whose
GetJointVel answers [2153] instead of [2152] (through the command line, as CI uses them)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
from cli_process import meca_conformance
from mutants.mutants import WrongJointVelReplyCode

from .conftest import run_against

SELECTION = "CMD-GetJointVel and not Limit and not TX,CMD-GetStatusRobot and not TX"
DEVIATION = ("CMD-GetJointVel", "CMD-GetJointVel")


def _report(report_dir: Path) -> dict[str, Any]:
    document: dict[str, Any] = json.loads((report_dir / "report.json").read_text(encoding="utf-8"))
    return document


def _outcome(report_dir: Path, case_id: str) -> str:
    return str(next(c["outcome"] for c in _report(report_dir)["cases"] if c["id"] == case_id))


@pytest.fixture(scope="module")
def runs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """One clean run and one run of the mutant, with the same selection."""
    root = tmp_path_factory.mktemp("runs")
    clean = run_against(root / "clean", None, "--select", SELECTION)
    assert clean.returncode == 0, clean.stdout + clean.stderr
    mutant = run_against(root / "mutant", None, "--select", SELECTION, robot_class=WrongJointVelReplyCode)
    assert mutant.returncode == 1, mutant.stdout + mutant.stderr
    return {"clean": root / "clean", "mutant": root / "mutant", "root": root}


def _write(path: Path, document: object) -> Path:
    path.write_text(json.dumps(document), encoding="utf-8")
    return path


def _update(*args: str, cwd: Path) -> dict[str, Any]:
    done = meca_conformance("baseline", "update", *args, cwd=cwd)
    assert done.returncode == 0, done.stderr
    output = Path(args[args.index("--output") + 1])
    document: dict[str, Any] = json.loads(output.read_text(encoding="utf-8"))
    return document


def test_baseline_update_writes_every_deviation_of_a_report_with_the_reason_given(
    runs: dict[str, Path], tmp_path: Path
) -> None:
    out = tmp_path / "baseline.json"
    baseline = _update(
        str(runs["mutant"] / "report.json"),
        "--output",
        str(out),
        "--reason",
        "FW-123: fixed in 11.2",
        cwd=tmp_path,
    )
    assert baseline["schema"] == "meca-conformance/baseline/2"
    assert [(e["case"], e["requirement"], e["reason"]) for e in baseline["entries"]] == [
        (*DEVIATION, "FW-123: fixed in 11.2")
    ]


def test_a_baselined_deviation_is_expected_and_the_run_conforms(
    runs: dict[str, Path], tmp_path: Path
) -> None:
    baseline = _write(tmp_path / "b.json", {"schema": "meca-conformance/baseline/2", "entries": [
        {"case": DEVIATION[0], "requirement": DEVIATION[1], "reason": "FW-123", "link": "https://tracker/FW-123"}
    ]})  # fmt: skip
    done = run_against(tmp_path / "r", None, "--select", SELECTION, "--baseline", str(baseline),
                       robot_class=WrongJointVelReplyCode)  # fmt: skip
    assert done.returncode == 0, done.stdout
    assert _outcome(tmp_path / "r", "CMD-GetJointVel") == "expected-deviation"
    assert _report(tmp_path / "r")["baseline"]["stale"] == []


def test_an_entry_that_no_longer_deviates_is_stale_and_fails_the_run_unless_allowed(
    runs: dict[str, Path], tmp_path: Path
) -> None:
    entry = {"case": DEVIATION[0], "requirement": DEVIATION[1], "reason": "FW-123"}
    baseline = _write(tmp_path / "b.json", {"schema": "meca-conformance/baseline/2", "entries": [entry]})
    done = run_against(tmp_path / "strict", None, "--select", SELECTION, "--baseline", str(baseline))
    assert done.returncode == 1
    assert (
        "stale baseline entries (1" in done.stdout
        and "CMD-GetJointVel / CMD-GetJointVel: FW-123" in done.stdout
    )
    report = _report(tmp_path / "strict")
    assert report["summary"]["deviations"] == 0 and report["suite"]["exit_code"] == 1
    assert [(s["case"], s["requirement"], s["reason"]) for s in report["baseline"]["stale"]] == [
        (*DEVIATION, "FW-123")
    ]
    allowed = run_against(tmp_path / "allowed", None, "--select", SELECTION, "--baseline", str(baseline),
                          "--allow-stale")  # fmt: skip
    assert allowed.returncode == 0
    assert _report(tmp_path / "allowed")["baseline"]["allow_stale"] is True


def test_an_entry_for_other_firmware_neither_accepts_nor_goes_stale(
    runs: dict[str, Path], tmp_path: Path
) -> None:
    entry = {"case": DEVIATION[0], "requirement": DEVIATION[1], "reason": "FW-9", "firmware": "<11"}
    baseline = _write(tmp_path / "b.json", {"schema": "meca-conformance/baseline/2", "entries": [entry]})
    mutant = run_against(tmp_path / "m", None, "--select", SELECTION, "--baseline", str(baseline),
                         robot_class=WrongJointVelReplyCode)  # fmt: skip
    assert mutant.returncode == 1  # 11.1.4 is not < 11: the deviation is not accepted
    clean = run_against(tmp_path / "c", None, "--select", SELECTION, "--baseline", str(baseline))
    assert clean.returncode == 0 and _report(tmp_path / "c")["baseline"]["stale"] == []


def test_baseline_update_from_an_old_baseline_keeps_reasons_drops_stale_and_keeps_what_it_cannot_judge(
    runs: dict[str, Path], tmp_path: Path
) -> None:
    old = _write(tmp_path / "old.json", {"schema": "meca-conformance/baseline/2", "entries": [
        {"case": DEVIATION[0], "requirement": DEVIATION[1], "reason": "FW-123", "link": "https://tracker/FW-123",
         "firmware": ">=11.1"},
        {"case": "CMD-GetStatusRobot", "requirement": "CODE-2007", "reason": "FW-77: fixed since"},
        {"case": "CMD-MoveLin", "requirement": "CMD-MoveLin", "reason": "FW-88: not in this selection"},
    ]})  # fmt: skip
    mutant = str(runs["mutant"] / "report.json")
    kept = _update(mutant, "--from", str(old), "--output", str(tmp_path / "n.json"), cwd=tmp_path)
    assert kept["entries"] == [
        {"case": DEVIATION[0], "requirement": DEVIATION[1], "reason": "FW-123", "link": "https://tracker/FW-123",
         "firmware": ">=11.1"},
        {"case": "CMD-MoveLin", "requirement": "CMD-MoveLin", "reason": "FW-88: not in this selection",
         "link": None, "firmware": None},
    ]  # fmt: skip
    clean = str(runs["clean"] / "report.json")
    fixed = _update(clean, "--from", str(old), "--output", str(tmp_path / "f.json"), cwd=tmp_path)
    assert [e["case"] for e in fixed["entries"]] == ["CMD-MoveLin"]


def test_baseline_update_in_place_rewrites_the_old_file(runs: dict[str, Path], tmp_path: Path) -> None:
    old = _write(tmp_path / "old.json", [{"case": "CMD-GetStatusRobot", "requirement": "CODE-2007"}])
    done = meca_conformance("baseline", "update", str(runs["mutant"]), "--from", str(old), cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert "1 stale dropped" in done.stderr
    entries = json.loads(old.read_text(encoding="utf-8"))["entries"]
    assert [(e["case"], e["requirement"]) for e in entries] == [DEVIATION]


def test_an_old_list_baseline_still_loads(runs: dict[str, Path], tmp_path: Path) -> None:
    baseline = _write(tmp_path / "b.json", [{"case": DEVIATION[0], "requirement": DEVIATION[1]}])
    done = run_against(tmp_path / "r", None, "--select", SELECTION, "--baseline", str(baseline),
                       robot_class=WrongJointVelReplyCode)  # fmt: skip
    assert done.returncode == 0, done.stdout + done.stderr


@pytest.mark.parametrize(
    ("document", "message"),
    [
        ({"schema": "meca-conformance/baseline/2", "entries": [{"case": "A", "requirement": "B"}]},
         "entry 0: reason must be a non-empty string"),
        ({"schema": "meca-conformance/baseline/2", "entries": [
            {"case": "A", "requirement": "B", "reason": "r", "firmware": "eleven"}]},
         "firmware 'eleven' is not a version range"),
        ({"schema": "meca-conformance/baseline/9", "entries": []}, "is not 'meca-conformance/baseline/2'"),
    ],
)  # fmt: skip
def test_a_baseline_that_does_not_read_is_one_line_and_exit_2(
    tmp_path: Path, document: object, message: str
) -> None:
    baseline = _write(tmp_path / "b.json", document)
    done = meca_conformance("run", "--select", SELECTION, "--baseline", str(baseline), "--report-dir",
                            str(tmp_path / "r"), cwd=tmp_path)  # fmt: skip
    assert done.returncode == 2
    assert done.stderr.count("\n") == 1 and message in done.stderr and "Traceback" not in done.stderr


def test_diff_names_the_new_deviation_and_exits_1_on_the_regression(
    runs: dict[str, Path], tmp_path: Path
) -> None:
    done = meca_conformance("diff", str(runs["clean"] / "report.json"), str(runs["mutant"] / "report.json"),
                            "--json", cwd=tmp_path)  # fmt: skip
    assert done.returncode == 1, done.stderr
    document = json.loads(done.stdout)
    assert [(d["case"], d["requirement"]) for d in document["new_deviations"]] == [DEVIATION]
    assert document["fixed_deviations"] == [] and document["regression"] is True
    assert {"requirement": "CMD-GetJointVel", "old": "conforms", "new": "deviates"} in document[
        "by_requirement"
    ]
    text = meca_conformance("diff", str(runs["clean"]), str(runs["mutant"]), cwd=tmp_path)
    assert text.returncode == 1
    assert "new deviations: 1" in text.stdout and text.stdout.rstrip().endswith("REGRESSION (1)")


def test_diff_of_a_fixed_firmware_lists_the_fix_and_exits_0(runs: dict[str, Path], tmp_path: Path) -> None:
    done = meca_conformance("diff", str(runs["mutant"]), str(runs["clean"]), "--json", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    document = json.loads(done.stdout)
    assert [(d["case"], d["requirement"]) for d in document["fixed_deviations"]] == [DEVIATION]
    assert document["new_deviations"] == [] and document["regression"] is False


def test_diff_reports_new_blocked_cases_and_coverage_lost_as_a_regression(
    runs: dict[str, Path], hostile_run: Path, tmp_path: Path
) -> None:
    clean = run_against(tmp_path / "clean", None, "--select", "CMD-Delay*")
    assert clean.returncode == 0
    done = meca_conformance("diff", str(tmp_path / "clean"), str(hostile_run), "--json", cwd=tmp_path)
    assert done.returncode == 1
    document = json.loads(done.stdout)
    assert {b["case"] for b in document["new_blocked"]} >= {"CMD-Delay/arity"}
    assert document["coverage"]["requirements"]["change"] != 0


def test_diff_of_a_file_that_is_not_a_report_is_one_line_and_exit_2(
    runs: dict[str, Path], tmp_path: Path
) -> None:
    done = meca_conformance("diff", str(runs["clean"]), str(tmp_path / "missing.json"), cwd=tmp_path)
    assert done.returncode == 2 and done.stderr.count("\n") == 1 and "report not found" in done.stderr
