"""Entering and leaving error mode through the stimulus port (§3.3.1; stimulus ``fault CODE``)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from conformance.engine import SuiteError
from conformance.suite._driver import REPLY_WAIT_S

if TYPE_CHECKING:
    from conformance.suite._driver import Driver

#: Table 1: "[3005][Error of motion.] Motion error. Possibly caused by a collision or overload." — a
#: resettable hardware-type error (§3.3.1), the fault the suite uses to put the robot in error mode.
MOTION_ERROR = 3005


def stimulate(driver: Driver, text: str) -> None:
    """Send one stimulus; a stimulus the endpoint does not offer skips the case (never a deviation)."""
    answer = driver.ctx.stimulus().send(text, timeout=driver.wait_s(REPLY_WAIT_S))
    if answer.strip().lower() != "ok":
        driver.ctx.skip(f"the stimulus port refused {text!r}: {answer}")


def enter_error_mode(driver: Driver, code: int = MOTION_ERROR) -> None:
    """Raise the fault ``code`` and wait for it; the robot must then report es = 1 (else suite error)."""
    mark = driver.control.mark()
    stimulate(driver, f"fault {code}")
    driver.wait_for({code}, since=mark, timeout=REPLY_WAIT_S)
    if driver.status().get("es") != 1:
        raise SuiteError(f"the robot did not enter error mode after the fault [{code}]")


def leave_error_mode(driver: Driver) -> None:
    """ResetError then ResumeMotion (§3.3.1: motion waits for ResumeMotion after a reset)."""
    driver.reset_error()
    driver.resume()
