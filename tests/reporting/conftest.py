"""Real runs for the report tests (through the command line, against the emulator, a proxy that breaks
it, or a mutant), and a headless Chromium to look at report.html as a person does."""

from __future__ import annotations

import os
import shutil
import subprocess
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from cli_process import meca_conformance
from wire.proxy import RewriteBody, WireProxy

from conformance.emulator import EmulatorConfig, EmulatorThread

REPO = Path(__file__).resolve().parents[2]
#: The emulator loads the specs as it starts: on a loaded CI machine that takes longer than its default.
START_TIMEOUT_S = 60.0

#: What a hostile endpoint writes into its texts: it must show as text and never run.
HOSTILE = "<script>window.__pwned=1</script>"

#: Few cases, chosen to give deviations (the [2007] with one more field), blocked cases (every status
#: says as=0, so activation never holds) and a banner that carries markup; it runs in about 10 s.
HOSTILE_SELECTION = (
    "PROTO-BANNER*,CMD-ActivateRobot,CMD-Delay*,SEQ-ESTOP,MON-STATE-ON-CONNECT,CMD-GetStatusRobot"
)


def run_against(
    report_dir: Path, rules: list[Any] | None = None, *args: str, **emulator: Any
) -> subprocess.CompletedProcess[str]:
    """``meca-conformance run --target`` against an emulator (``emulator``: EmulatorConfig fields, e.g. a
    mutant's ``robot_class``), through a WireProxy with ``rules`` when given."""
    config = EmulatorConfig(host="127.0.0.1", control_port=0, monitor_port=0, stimulus_port=0, **emulator)
    robot = EmulatorThread(config)
    robot.start(timeout=START_TIMEOUT_S)
    try:
        ports = (robot.control_port, robot.monitor_port)
        proxy = WireProxy("127.0.0.1", *ports, rules=rules) if rules is not None else None
        if proxy is not None:
            proxy.start()
            ports = (proxy.control_port, proxy.monitor_port)
        try:
            return meca_conformance(
                "run", "--target", "127.0.0.1", "--control-port", str(ports[0]), "--monitor-port",
                str(ports[1]), "--stimulus-port", str(robot.stimulus_port), "--allow-motion",
                "--report-dir", str(report_dir), *args, cwd=report_dir.parent,
            )  # fmt: skip
        finally:
            if proxy is not None:
                proxy.stop()
    finally:
        robot.stop()


@pytest.fixture(scope="session")
def hostile_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The report directory of a run with deviations, blocked cases and markup in endpoint texts."""
    report_dir = tmp_path_factory.mktemp("hostile") / "report"
    rules = [
        RewriteBody(3000, func=lambda code, body: f"{body} {HOSTILE}"),
        RewriteBody(2007, func=lambda code, body: "0" + body[1:] + "," + HOSTILE),
    ]
    done = run_against(report_dir, rules, "--select", HOSTILE_SELECTION)
    assert done.returncode == 1, done.stderr
    return report_dir


@pytest.fixture(scope="session")
def clean_sequences_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A conformant run of a few safety sequences and monitoring cases (timelines, the period)."""
    report_dir = tmp_path_factory.mktemp("sequences") / "report"
    done = run_against(report_dir, None, "--select", "SEQ-ESTOP,SEQ-PSTOP1,SEQ-PSTOP2-PAUSE,MON-*")
    assert done.returncode == 0, done.stdout + done.stderr
    return report_dir


def chromium_path() -> str | None:
    return (
        os.environ.get("MECA_CONFORMANCE_CHROMIUM")
        or shutil.which("chromium")
        or shutil.which("chromium-browser")
    )


@pytest.fixture(scope="session")
def browser() -> Iterator[Any]:
    """Headless Chromium driven by Playwright (the system's Chromium: .ci/run installs it). Missing in
    CI is a failure; on a developer's machine without it the browser tests are skipped."""
    executable = chromium_path()
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        sync_playwright = None
    if executable is None or sync_playwright is None:
        missing = "chromium" if executable is None else "playwright"
        if os.environ.get("CI"):
            pytest.fail(f"{missing} is not installed: .ci/run installs it")
        pytest.skip(f"{missing} is not installed (apt-get install chromium; pip install playwright)")
    with sync_playwright() as playwright:
        instance = playwright.chromium.launch(executable_path=executable, args=["--no-sandbox"])
        try:
            yield instance
        finally:
            instance.close()
