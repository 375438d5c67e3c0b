"""Markers of the engine's tests."""

from __future__ import annotations

import pytest


def pytest_configure(config: pytest.Config) -> None:
    config.addinivalue_line(
        "markers", "end_to_end: runs the real suite against the bundled emulator (select with -m end_to_end)"
    )
