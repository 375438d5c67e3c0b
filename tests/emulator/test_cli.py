"""``meca-conformance emulate``: one line when listening, clean stop on SIGTERM, exit 2 on a busy port."""

from __future__ import annotations

import os
import re
import signal
import socket
import subprocess
import sys
from pathlib import Path

import pytest

from conformance.emulator import EmulatorConfig, EmulatorThread, SpecsNotLoaded

REPO = Path(__file__).resolve().parents[2]
LISTENING = re.compile(r"control (\d+), monitoring (\d+), stimulus (\d+)")


def _emulate(*args: str) -> subprocess.Popen[str]:
    env = dict(os.environ, PYTHONPATH=str(REPO) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    return subprocess.Popen(
        [sys.executable, "-m", "conformance", "emulate", *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )


def test_emulate_prints_its_ports_and_stops_cleanly_on_sigterm() -> None:
    process = _emulate("--control-port", "0", "--monitor-port", "0", "--stimulus-port", "0")
    try:
        assert process.stdout is not None
        line = process.stdout.readline()
        match = LISTENING.search(line)
        assert match is not None, line
        control = socket.create_connection(("127.0.0.1", int(match.group(1))), timeout=5)
        assert control.recv(4096).startswith(b"[3000][Connected to MCS500 R1 v11.1.4]")
        control.close()
        process.send_signal(signal.SIGTERM)
        assert process.wait(timeout=10) == 0
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()


def test_emulate_on_a_busy_port_says_so_in_one_line_and_exits_2() -> None:
    busy = socket.socket()
    busy.bind(("127.0.0.1", 0))
    busy.listen()
    port = busy.getsockname()[1]
    try:
        process = _emulate("--control-port", str(port), "--monitor-port", "0", "--stimulus-port", "0")
        _, stderr = process.communicate(timeout=20)
        assert process.returncode == 2
        errors = [line for line in stderr.splitlines() if line.startswith("meca-conformance: error")]
        assert len(errors) == 1 and "in use" in errors[0]
        assert "Traceback" not in stderr
    finally:
        busy.close()


def test_emulate_with_specs_that_do_not_load_says_so_in_one_line_and_exits_2(tmp_path: Path) -> None:
    broken = tmp_path / "specs"
    broken.mkdir()
    for source in (REPO / "specs").rglob("*"):
        target = broken / source.relative_to(REPO / "specs")
        if source.is_dir():
            target.mkdir(exist_ok=True)
        else:
            target.write_bytes(source.read_bytes())
    (broken / "commands.yaml").write_text("commands: [unclosed\n", encoding="utf-8")
    process = _emulate("--specs", str(broken), "--control-port", "0", "--monitor-port", "0")
    _, stderr = process.communicate(timeout=30)
    assert process.returncode == 2
    assert "Traceback" not in stderr
    lines = stderr.splitlines()
    assert len(lines) == 1, stderr
    assert lines[0].startswith("meca-conformance: error: the specs do not load: commands.yaml: "), lines[0]
    assert len(lines[0].split(": ")) >= 6  # <file>: <entry>: <rule>: <message>


def test_emulate_with_a_missing_spec_directory_exits_2_in_one_line(tmp_path: Path) -> None:
    process = _emulate("--specs", str(tmp_path / "nowhere"), "--control-port", "0", "--monitor-port", "0")
    _, stderr = process.communicate(timeout=30)
    assert process.returncode == 2
    lines = stderr.splitlines()
    assert len(lines) == 1 and "Traceback" not in stderr, stderr
    assert lines[0].startswith("meca-conformance: error: the specs do not load: "), lines[0]
    assert ": file-missing: " in lines[0]


def test_emulator_thread_raises_specs_not_loaded_for_a_broken_spec_directory(tmp_path: Path) -> None:
    with pytest.raises(SpecsNotLoaded, match=r"^the specs do not load: .*: file-missing: "):
        EmulatorThread(EmulatorConfig(specs_dir=tmp_path / "nowhere")).start()
