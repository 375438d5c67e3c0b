"""The connect-failure count that declares an endpoint gone; the velocity option of CLI and plugin."""

from __future__ import annotations

from typing import Any

import pytest

from conformance.engine import (
    MotionGuard,
    SuiteError,
    TrackingFactory,
    velocity_percent,
)
from conformance.transcript import Recorder


class _Factory:
    """Opens nothing: raises what it is told to, else returns a token."""

    def __init__(self, error: BaseException | None = None) -> None:
        self.error = error

    def _open(self, *args: Any) -> Any:
        if self.error is not None:
            raise self.error
        return "channel"

    open_control = open_monitor = open_stimulus = _open


def test_link_failures_in_a_row_declare_the_endpoint_gone_and_a_success_resets_the_count() -> None:
    inner = _Factory(ConnectionRefusedError("refused"))
    tracking = TrackingFactory(inner, gone_after=2)
    with pytest.raises(ConnectionRefusedError):
        tracking.open_monitor(Recorder(), 1.0)
    assert not tracking.endpoint_gone
    inner.error = None
    assert tracking.open_control(Recorder(), MotionGuard((), True), 1.0) == "channel"
    inner.error = ConnectionRefusedError("refused")
    for _ in range(2):
        with pytest.raises(ConnectionRefusedError):
            tracking.open_stimulus(Recorder(), 1.0)
    assert tracking.endpoint_gone
    assert tracking.last_failure == "ConnectionRefusedError: refused"


def test_a_suite_error_while_opening_is_never_counted_against_the_endpoint() -> None:
    tracking = TrackingFactory(_Factory(SuiteError("the run has no stimulus port")), gone_after=1)
    with pytest.raises(SuiteError):
        tracking.open_stimulus(Recorder(), 1.0)
    assert tracking.consecutive_failures == 0
    assert not tracking.endpoint_gone


def test_velocity_defaults_to_full_speed_on_the_emulator_and_a_tenth_on_a_robot() -> None:
    assert velocity_percent(None, emulated=True) == 100.0
    assert velocity_percent(None, emulated=False) == 10.0
    assert velocity_percent(25, emulated=False) == 25.0


@pytest.mark.parametrize("requested", [0.0, -5.0, 100.5])
def test_velocity_outside_0_to_100_percent_is_refused(requested: float) -> None:
    with pytest.raises(ValueError, match=r"\(0, 100\]"):
        velocity_percent(requested, emulated=True)
