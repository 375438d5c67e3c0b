"""The real CLI, as a subprocess, against each hostile endpoint: it ends on its own within its bound, exits
with the code the endpoint deserves, never crashes, and leaves a report.json that is valid and honest
(reasons for every error, blocked and skipped case; no deviation blamed on a link failure).

Each test starts its own endpoint on free loopback ports and its own subprocess, so the tests are
independent and spread over xdist workers (``-n 2``); the slowest kinds come first in the
parametrization so that the load is balanced.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from contextlib import AbstractContextManager, suppress
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import jsonschema
import pytest

from conformance.reporting._json import report_schema
from hostile.endpoints import HOSTILE_ENDPOINTS, HostileEndpoint, ResetMidRun

REPO = Path(__file__).resolve().parents[2]
BOUND_S = 15.0
#: What the run may take beyond its bound: closing the last case, writing the reports.
MARGIN_S = 10.0
#: The hard limit of the subprocess: far above bound + margin, so a hang is a test failure, not a stall.
HARD_TIMEOUT_S = 90.0

#: Shared paths in few cases: the banners (both ports), an unknown command ([1001]), accepted and
#: refused commands ([1005], [1003]), activation, a data request that needs activation, a motion, a
#: monitoring case, one safety sequence (run only where the emulator's stimulus port is offered) and
#: PROTO-MESSAGE-FORMAT, which judges every message of the run (grammar, framing, ASCII). The generated
#: cases that name these requirements are left out (their examples would only repeat the paths).
SELECTION = ",".join(
    f"{term} and not GEN-*"
    for term in [
        "PROTO-BANNER*",
        "PROTO-UNKNOWN-COMMAND",
        "CMD-GetJointVel",
        "CMD-GetJointVel/not-activated",
        "CMD-SetJointVel/arity",
        "CMD-ActivateRobot",
        "CMD-MoveJoints/reached",
        "MON-INTERVAL",
        "SEQ-ESTOP",
        "PROTO-MESSAGE-FORMAT",
    ]
)


@dataclass(frozen=True)
class Kind:
    name: str
    #: Exit codes the principles allow, and why (in the table below).
    exit_codes: frozenset[int]
    #: The endpoint fails as a link (closes, resets, never talks): no deviation may blame it for that.
    link_failure: bool = False
    factory: Callable[[], AbstractContextManager[HostileEndpoint]] | None = None
    #: A requirement that must carry a deviation (where one is certain whatever the seed).
    requirement: str | None = None


KINDS = [
    # Slowest first (xdist balance).
    # 2 s on every control frame: no requirement bounds the reply latency, so slowness is no
    # deviation; the run cannot finish its cases within the bound, and the cases it could not finish
    # are errors (the suite's bound, not the endpoint's fault) -> 2.
    Kind("slow_replies", frozenset({2})),
    # Accepts TCP and never sends a byte: it never proves to be alive (no banner, no answer to a
    # liveness probe), so nothing can be blamed on it -> 2.
    Kind("silent", frozenset({2}), link_failure=True),
    # A valid banner on every new connection proves it alive; its silence to commands is a deviation
    # on the requirement that asked for the reply (CMD-SyncCmdQueue, CMD-GetStatusRobot) -> 1.
    Kind("never_answers", frozenset({1}), requirement="CMD-SyncCmdQueue"),
    # A banner-like start that never ends, then frame-like bytes without NUL: the banner is missing and
    # the shared set-ups fail on an endpoint that is connected and talking -> 1.
    Kind("flood_without_terminators", frozenset({1})),
    # Random bytes: no banner, no framing; alive (it talks) and wrong -> 1.
    Kind("random_bytes", frozenset({1})),
    # Valid banner, every command answered with a random documented code: wrong replies -> 1.
    Kind("random_codes", frozenset({1})),
    # The emulator, reset 1 s after the first connection and refusing every connection afterwards: the
    # cases before the reset pass, the ones after are link errors; no deviation comes out of it -> 2.
    Kind("reset_mid_run", frozenset({2}), link_failure=True, factory=lambda: ResetMidRun(seconds=1.0)),
    # Sends the banner, then closes every connection: a link that fails, not a deviating robot -> 2.
    Kind("banner_then_close", frozenset({2}), link_failure=True),
    # The control port works, the monitoring port refuses: PROTO-MONITOR-PORT deviation -> 1.
    Kind("monitor_refuses", frozenset({1}), requirement="PROTO-MONITOR-PORT"),
    # The emulator with HTML and terminal escapes appended to every descriptive text (banner, error
    # texts): the wording of a text is never a deviation (PROTO-CODE-ONLY), but ESC and BEL are control
    # bytes, which PROTO-ASCII forbids in any message -> 1 (found by PROTO-MESSAGE-FORMAT). The other
    # test below checks that the texts reach the console escaped and report.json as data.
    Kind("hostile_texts", frozenset({1}), requirement="PROTO-ASCII"),
]
assert {kind.name for kind in KINDS} == set(HOSTILE_ENDPOINTS), "every hostile kind has its test"

#: Words of a deviation that would blame the endpoint for the link failing under it.
LINK_WORDS = ("connection refused", "reset by peer", "broken pipe", "connection closed", "is closed")


@dataclass
class Run:
    exit_code: int
    wall_s: float
    stdout: str
    stderr: str
    report: dict[str, Any]


def _run_cli(endpoint: HostileEndpoint, report_dir: Path) -> Run:
    command = [sys.executable, "-m", "conformance", "run", "--target", "127.0.0.1"]
    command += ["--control-port", str(endpoint.control_port), "--monitor-port", str(endpoint.monitor_port)]
    emulator = getattr(endpoint, "emulator", None)
    if emulator is not None:  # an emulator behind a proxy: its lab rig can drive the safety sequence
        command += ["--stimulus-port", str(emulator.stimulus_port)]
    command += ["--allow-motion", "--profile", "quick", "--max-duration", f"{BOUND_S:g}"]
    command += ["--report-dir", str(report_dir), "--select", SELECTION]
    started = time.monotonic()
    process = subprocess.Popen(
        command,
        cwd=REPO,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        start_new_session=True,  # a hang is killed with everything it started
        env={**os.environ, "PYTHONPATH": str(REPO), "MECA_CONFORMANCE_DEBUG": ""},
    )
    try:
        out, err = process.communicate(timeout=HARD_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        with suppress(ProcessLookupError):
            os.killpg(process.pid, signal.SIGKILL)
        process.communicate()
        pytest.fail(f"the run did not end within the hard timeout of {HARD_TIMEOUT_S:g} s")
    wall = time.monotonic() - started
    stdout, stderr = out.decode("utf-8", "replace"), err.decode("utf-8", "replace")
    path = report_dir / "report.json"
    assert path.exists(), f"no report.json; stderr:\n{stderr[-2000:]}"
    return Run(process.returncode, wall, stdout, stderr, json.loads(path.read_text(encoding="utf-8")))


def _describe(run: Run) -> str:
    lines = [f"exit {run.exit_code} after {run.wall_s:.1f} s; summary {run.report.get('summary')}"]
    for case in run.report["cases"]:
        lines.append(f"  {case['id']}: {case['outcome']} {(case.get('reason') or '')[:160]}")
        lines += [f"      {d['requirement']}: {d.get('message', '')[:160]}" for d in case["deviations"]]
    return "\n".join(lines)


@pytest.mark.parametrize("kind", KINDS, ids=[kind.name for kind in KINDS])
def test_a_run_against_a_hostile_endpoint_ends_in_its_bound_with_an_honest_report(
    kind: Kind, tmp_path: Path
) -> None:
    factory = kind.factory or HOSTILE_ENDPOINTS[kind.name]
    with factory() as endpoint:
        run = _run_cli(endpoint, tmp_path / "report")
    described = _describe(run)

    assert run.wall_s <= BOUND_S + MARGIN_S, described
    assert run.exit_code in kind.exit_codes, described
    assert "Traceback" not in run.stderr, run.stderr[-3000:]
    last = run.stderr.strip().splitlines()[-1] if run.stderr.strip() else ""
    assert not last.startswith(("Traceback", "  File ")) and "Error:" not in last.split(" ", 1)[0], last

    report = run.report
    jsonschema.validate(report, report_schema())
    assert report["suite"]["exit_code"] == run.exit_code
    assert report["suite"]["interrupted"] is False
    for case in report["cases"]:
        if case["outcome"] in ("error", "blocked", "skipped"):
            assert case["reason"], f"{case['id']} is {case['outcome']} without a reason\n{described}"
        if case["outcome"] == "error":
            assert not case["deviations"], f"{case['id']} errored and still reports deviations\n{described}"
    if kind.link_failure:
        for case in report["cases"]:
            for deviation in case["deviations"]:
                text = json.dumps(deviation).lower()
                assert not any(word in text for word in LINK_WORDS), (
                    f"{case['id']} blames the endpoint for the link failing: {deviation}\n{described}"
                )
    if kind.name == "reset_mid_run":
        outcomes = [case["outcome"] for case in report["cases"]]
        assert "error" in outcomes, f"the reset was not reached: choose a longer selection\n{described}"
    if kind.exit_codes == frozenset({1}):
        assert report["summary"]["deviations"] >= 1, described
    if kind.requirement is not None:
        found = {d["requirement"] for case in report["cases"] for d in case["deviations"]}
        assert kind.requirement in found, described


def test_hostile_texts_reach_the_console_escaped_and_the_report_as_data(tmp_path: Path) -> None:
    from hostile.endpoints import HOSTILE_TEXT, HostileTexts

    with HostileTexts() as endpoint:
        run = _run_cli(endpoint, tmp_path / "report")
    console = run.stdout + run.stderr
    assert "\x1b" not in console and "\x07" not in console, console[-2000:]
    # The banner carries the injected text; report.json keeps it verbatim, as a JSON string.
    assert HOSTILE_TEXT in (run.report["target"]["banner"] or ""), run.report["target"]
    raw = (tmp_path / "report" / "report.json").read_text(encoding="utf-8")
    assert "\x1b" not in raw and "\x07" not in raw, "control characters must be escaped in the JSON text"
