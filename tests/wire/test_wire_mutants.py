"""Wire-level mutants: a conformant emulator behind a WireProxy that breaks one thing on the wire.

For each mutant the suite, run in-process through the CLI's own parser and ``run_suite``, must find a
deviation on the requirement the mutation breaks, and must not turn the mutation into an ``error``
anywhere else: the selection of each mutant has the case written for its requirement AND the shared
paths the mutation also hits (activation, the barrier, the banner, motion), which must give verdicts.
"""

from __future__ import annotations

import io
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest

from conformance.app import run_suite
from conformance.cli import build_parser, run_config
from conformance.emulator import EmulatorConfig, EmulatorThread
from wire.proxy import (
    AddField,
    DropBanner,
    DropCode,
    DropCommand,
    DropField,
    Duplicate,
    ReorderPair,
    ReplaceCode,
    RewriteBody,
    Rule,
    TruncateBanner,
)

BOUND_S = 40.0
#: Reports written after the bound (closing the last case, the reports) take at most this.
MARGIN_S = 5.0

#: Shared paths most mutants also hit: activation (with its barrier), a data request, a motion.
SHARED = "CMD-ActivateRobot,CMD-GetJointVel,CMD-MoveJoints/reached"


@dataclass(frozen=True)
class Mutant:
    name: str
    rules: tuple[Rule, ...]
    #: At least one deviation must be on one of these.
    requirements: frozenset[str]
    select: str

    def __str__(self) -> str:
        return self.name


def _mutant(name: str, rules: list[Rule], requirements: set[str], select: str) -> Mutant:
    return Mutant(name, tuple(rules), frozenset(requirements), select)


MUTANTS = [
    _mutant(
        "ActivateRobot answered [2001] instead of [2000]",
        [ReplaceCode(2000, 2001)],
        {"CMD-ActivateRobot"},
        SHARED,
    ),
    _mutant(
        "DeactivateRobot answered [2001] instead of [2004]",
        [ReplaceCode(2004, 2001)],
        {"CMD-DeactivateRobot"},
        f"CMD-DeactivateRobot,CMD-DeactivateRobot/not-activated,{SHARED}",
    ),
    _mutant(
        "checkpoints [3030] never reported",
        [DropCode(3030)],
        {"CODE-3030", "CMD-SetCheckpoint"},
        f"CODE-3030,CMD-SetCheckpoint,{SHARED}",
    ),
    _mutant(
        "SyncCmdQueue never answered",
        [DropCommand("SyncCmdQueue")],
        {"CMD-SyncCmdQueue"},
        f"CMD-SyncCmdQueue,PROTO-BANNER/control,{SHARED}",
    ),
    _mutant(
        "[2097] echoes a wrong token",
        [RewriteBody(2097, pattern=r"^\d+$", repl="99999")],
        {"CMD-SyncCmdQueue"},
        f"CMD-SyncCmdQueue,{SHARED}",
    ),
    _mutant(
        "control banner dropped",
        [DropBanner(port="control")],
        {"PROTO-BANNER", "PROTO-BANNER-FIRST"},
        f"PROTO-BANNER/control,{SHARED}",
    ),
    _mutant(
        "control banner truncated",
        # Cut inside the body, closing bracket included: a text that only differs would be no deviation
        # (PROTO-CODE-ONLY, PROTO-BANNER-TEXT is open), a broken frame is one.
        [TruncateBanner(12, keep_framing=False, port="control")],
        {"PROTO-MESSAGE-FORMAT", "PROTO-BANNER"},
        f"PROTO-BANNER/control,PROTO-MESSAGE-FORMAT,{SHARED}",
    ),
    _mutant(
        "monitoring banner dropped",
        [DropBanner(port="monitor")],
        {"PROTO-BANNER", "PROTO-BANNER-FIRST"},
        f"PROTO-BANNER/monitoring,MON-INTERVAL,{SHARED}",
    ),
    _mutant(
        "banner sent twice",
        [Duplicate(3000, port="control")],
        {"PROTO-BANNER", "PROTO-BANNER-FIRST"},
        f"PROTO-BANNER/control,{SHARED}",
    ),
    _mutant(
        "[2007] with a field dropped",
        [DropField(2007, 6, port="control")],
        {"CMD-GetStatusRobot", "CODE-2007"},
        f"CMD-GetStatusRobot,{SHARED}",
    ),
    _mutant(
        "[2007] with a field added",
        [AddField(2007, "0", port="control")],
        {"CMD-GetStatusRobot", "CODE-2007"},
        f"CMD-GetStatusRobot,{SHARED}",
    ),
    _mutant(
        "GetJointVel answered [2153] instead of [2152]",
        [ReplaceCode(2152, 2153)],
        {"CMD-GetJointVel"},
        f"CMD-GetJointVel/not-activated,{SHARED}",
    ),
    _mutant(
        "ResumeMotion's [2043] dropped",
        [DropCode(2043, port="control")],
        {"CMD-ResumeMotion"},
        f"CMD-ResumeMotion,CMD-PauseMotion,{SHARED}",
    ),
    _mutant(
        "PauseMotion's [2042] dropped",
        [DropCode(2042, port="control")],
        {"CMD-PauseMotion"},
        f"CMD-PauseMotion,CMD-ResumeMotion,{SHARED}",
    ),
    _mutant(
        "ClearMotion answered [2043] instead of [2044]",
        [ReplaceCode(2044, 2043, port="control")],
        {"CMD-ClearMotion"},
        f"CMD-ClearMotion,{SHARED}",
    ),
    _mutant(
        "ResetError answered [2006] instead of [2005]",
        [ReplaceCode(2005, 2006)],
        {"CMD-ResetError", "PROTO-ERROR-MODE-RESET", "CODE-2005"},
        f"PROTO-ERROR-MODE-RESET,CMD-ResetError,{SHARED}",
    ),
    _mutant(
        "end of block [3012] never sent",
        [DropCode(3012)],
        {"CODE-3012", "CMD-SetEob"},
        f"CODE-3012,{SHARED}",
    ),
    _mutant(
        "end of movement [3004] never sent",
        [DropCode(3004)],
        {"CODE-3004", "CODE-3012", "CMD-SetEom"},
        f"CODE-3012,{SHARED}",
    ),
    _mutant(
        "end of cycle [2230] dropped on the monitoring port",
        [DropCode(2230, port="monitor")],
        {"MON-END-OF-CYCLE"},
        f"MON-END-OF-CYCLE,MON-INTERVAL,{SHARED}",
    ),
    _mutant(
        "monitoring [2026] with a field dropped",
        [DropField(2026, 3, port="monitor")],
        {"CODE-2026", "MON-DEFAULT-PERIODIC", "PROTO-MESSAGE-FORMAT"},
        f"MON-DEFAULT-PERIODIC,{SHARED}",
    ),
    _mutant(
        "monitoring [2027] with a field dropped",
        [DropField(2027, 3, port="monitor")],
        {"CODE-2027", "MON-DEFAULT-PERIODIC", "PROTO-MESSAGE-FORMAT"},
        f"MON-DEFAULT-PERIODIC,{SHARED}",
    ),
    _mutant(
        "every checkpoint [3030] delivered twice",
        [Duplicate(3030, port="control")],
        {"CODE-3030"},
        f"CODE-3030,CMD-SetCheckpoint,{SHARED}",
    ),
    _mutant(
        "end of cycle [2230] sent twice (an empty cycle after each)",
        [Duplicate(2230, port="monitor")],
        {"MON-DEFAULT-PERIODIC", "MON-INTERVAL", "MON-END-OF-CYCLE"},
        f"MON-END-OF-CYCLE,MON-DEFAULT-PERIODIC,MON-INTERVAL,{SHARED}",
    ),
    _mutant(
        "monitoring banner after the initial [2007]",
        [ReorderPair(3000, 2007, port="monitor")],
        {"PROTO-BANNER", "PROTO-BANNER-FIRST"},
        f"PROTO-BANNER/monitoring,MON-STATE-ON-CONNECT,{SHARED}",
    ),
    _mutant(
        "argument error [1003] answered as [1001]",
        [ReplaceCode(1003, 1001)],
        {"CMD-SetJointVel", "CODE-1003"},
        f"CMD-SetJointVel/arity,CMD-SetJointVel/range-p-above,{SHARED}",
    ),
    _mutant(
        "not activated [1005] answered as [1011]",
        [ReplaceCode(1005, 1011)],
        {"CMD-GetJointVel", "CODE-1005"},
        f"CMD-GetJointVel/not-activated,{SHARED}",
    ),
    _mutant(
        "unknown command [1001] answered as [1002]",
        [ReplaceCode(1001, 1002)],
        {"PROTO-UNKNOWN-COMMAND", "CODE-1001"},
        f"PROTO-UNKNOWN-COMMAND,{SHARED}",
    ),
    _mutant(
        "second control connection not refused with [3001]",
        [ReplaceCode(3001, 3000)],
        {"PROTO-CONTROL-SECOND-REFUSED", "CODE-3001"},
        f"PROTO-CONTROL-SECOND-REFUSED,{SHARED}",
    ),
    _mutant(
        "monitoring [2026] reports theta1 beyond its limit",
        [RewriteBody(2026, pattern=r"^[^,]+", repl="170", port="monitor")],
        {"CODE-2026"},
        f"PROTO-MESSAGE-FORMAT,MON-DEFAULT-PERIODIC,{SHARED}",
    ),
    _mutant(
        "GetJoints reports theta1 beyond its limit",
        [RewriteBody(2026, pattern=r"^[^,]+", repl="170", port="control")],
        {"CODE-2026"},
        f"CMD-GetJoints,PROTO-MESSAGE-FORMAT,{SHARED}",
    ),
    _mutant(
        "SetEob(1) answered with the reply of SetEob(0)",
        [ReplaceCode(2054, 2055, port="control")],
        {"CMD-SetEob"},
        f"CMD-SetEob,{SHARED}",
    ),
    _mutant(
        "commands not refused in the error-mode sequence ([1011] dropped)",
        [DropCode(1011, port="control")],
        {"SEQ-ERROR-MODE"},
        f"SEQ-ERROR-MODE,{SHARED}",
    ),
    _mutant(
        "[3086] dropped in the connection drop sequence",
        [DropCode(3086)],
        {"SEQ-COMMUNICATION-DROP", "CODE-3086"},
        f"SEQ-COMMUNICATION-DROP,{SHARED}",
    ),
]


def _empty_text(code: int, body: str) -> str:
    return ""


#: Mutations the manual allows: the suite must find nothing (a false positive here is a suite bug).
CONFORMANT = [
    _mutant(
        "error texts emptied (only the code is stable: PROTO-CODE-ONLY)",
        [RewriteBody(code, func=_empty_text) for code in (1001, 1003, 1005)],
        set(),
        f"PROTO-UNKNOWN-COMMAND,CMD-SetJointVel/arity,{SHARED},PROTO-MESSAGE-FORMAT",
    ),
]


def run_mutant(mutant: Mutant, report_dir: Path, *extra: str) -> tuple[int, dict[str, Any]]:
    """Run the mutant's selection through the CLI parser and ``run_suite``; give the exit code and report.

    ``extra`` arguments are added to the command line (e.g. ``--exclude-checks NAME``)."""
    from wire.proxy import WireProxy

    config = EmulatorConfig(control_port=0, monitor_port=0, stimulus_port=0)
    with (
        EmulatorThread(config) as robot,
        WireProxy("127.0.0.1", robot.control_port, robot.monitor_port, rules=list(mutant.rules)) as proxy,
    ):
        argv = ["run", "--target", "127.0.0.1"]
        argv += ["--control-port", str(proxy.control_port), "--monitor-port", str(proxy.monitor_port)]
        argv += ["--stimulus-port", str(robot.stimulus_port), "--allow-motion", "--profile", "quick"]
        argv += ["--max-duration", f"{BOUND_S:g}", "--report-dir", str(report_dir), "--select", mutant.select]
        argv += list(extra)
        code = run_suite(run_config(build_parser().parse_args(argv)), out=io.StringIO(), err=io.StringIO())
    return code, json.loads((report_dir / "report.json").read_text(encoding="utf-8"))


def describe(report: dict[str, Any]) -> str:
    lines = [f"summary {report['summary']}"]
    for case in report["cases"]:
        lines.append(f"  {case['id']}: {case['outcome']} {(case.get('reason') or '')[:200]}")
        lines += [f"      {d['requirement']}: {d['message'][:200]}" for d in case["deviations"]]
    return "\n".join(lines)


@pytest.mark.parametrize("mutant", MUTANTS, ids=str)
def test_a_wire_mutant_is_caught_on_its_requirement_without_errors(mutant: Mutant, tmp_path: Path) -> None:
    code, report = run_mutant(mutant, tmp_path / "report")
    text = describe(report)
    found = {d["requirement"] for case in report["cases"] for d in case["deviations"]}
    assert code == 1, text
    assert found & mutant.requirements, f"no deviation on {sorted(mutant.requirements)}\n{text}"
    errors = [case["id"] for case in report["cases"] if case["outcome"] == "error"]
    assert not errors, f"cases in error: {errors}\n{text}"
    assert report["suite"]["duration_s"] <= BOUND_S + MARGIN_S, text


@pytest.mark.parametrize("mutant", CONFORMANT, ids=str)
def test_a_mutation_the_manual_allows_gives_no_deviation(mutant: Mutant, tmp_path: Path) -> None:
    code, report = run_mutant(mutant, tmp_path / "report")
    assert code == 0, describe(report)
