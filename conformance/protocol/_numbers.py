"""Number text of the TCP/Text API.

§3.2: "Return values are provided as either integers or IEEE-754 floating-point numbers with up to nine
decimal places." Clients send Python-style number text (mecademicpy sends ``20``, ``20.5``, ``1e-05``).
"""

from __future__ import annotations

import math
import re

MAX_DECIMALS = 9

_INTEGER = re.compile(r"[+-]?\d+\Z")
_DECIMAL = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)\Z")
_FLOAT = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?\Z")


def parse_int(text: str) -> int | None:
    """The integer ``text`` spells, or None (no blanks, no decimal point)."""
    if _INTEGER.match(text) is None:
        return None
    return int(text)


def parse_float(text: str) -> float | None:
    """The finite number ``text`` spells (integer, decimal or exponent form), or None."""
    if _FLOAT.match(text) is None:
        return None
    value = float(text)
    return value if math.isfinite(value) else None


def decimals_of(text: str) -> int:
    """How many digits follow the decimal point in a plain decimal (0 for exponent forms)."""
    if _DECIMAL.match(text) is None or "." not in text:
        return 0
    return len(text.split(".", 1)[1])


def format_number(value: float | int, decimals: int = 6) -> str:
    """Robot-side number text: an integer as is, a float with at most ``decimals`` (≤ 9) decimals.

    Trailing zeros are kept to ``decimals`` places like the robot's own output (``-0.0000`` in the
    §3.2.3 example); negative zero prints as ``0`` followed by zeros so no ``-0`` sign noise appears.
    """
    if isinstance(value, bool):
        return str(int(value))
    if isinstance(value, int):
        return str(value)
    if not 0 <= decimals <= MAX_DECIMALS:
        raise ValueError(f"decimals must be within 0..{MAX_DECIMALS}")
    if not math.isfinite(value):
        raise ValueError(f"not a finite number: {value!r}")
    text = f"{value:.{decimals}f}"
    if text.startswith("-") and float(text) == 0.0:
        text = text[1:]
    return text
