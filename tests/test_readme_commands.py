"""The README's set-up commands are the ones CI runs (interfaces.md: ``.ci/run`` proves the README)."""

from __future__ import annotations

from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def _command_after(text: str, heading: str) -> str:
    """The first indented command line after the paragraph that starts with ``heading``."""
    lines = text.splitlines()
    start = next(index for index, line in enumerate(lines) if line.startswith(heading))
    return next(line.strip() for line in lines[start + 1 :] if line.startswith("    ") and line.strip())


def test_ci_runs_exactly_the_readme_test_command() -> None:
    readme = (REPO / "README.md").read_text(encoding="utf-8")
    ci_lines = [line for line in (REPO / ".ci" / "run").read_text().splitlines() if line.strip()]
    assert ci_lines[-1] == _command_after(readme, "Run the project's own tests")


def test_the_readme_set_up_commands_install_into_a_virtual_environment() -> None:
    # PEP 668: a distribution's own python refuses `pip install` outside a virtual environment.
    readme = (REPO / "README.md").read_text(encoding="utf-8")
    for heading in ("Install and run the whole suite", "Run the project's own tests"):
        command = _command_after(readme, heading)
        assert command.startswith("python3 -m venv .venv && .venv/bin/python -m pip install "), command
