"""Reading return values out of message bodies (shared by the checks; no judgement here)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from conformance.protocol import FieldType, RobotMessage, parse_float

if TYPE_CHECKING:
    from conformance.spec import CodeSpec


def values_of(message: RobotMessage) -> list[str]:
    """The comma-separated return values of a message, blanks stripped ([] for an empty body)."""
    if message.body == "":
        return []
    return [part.strip() for part in message.body.split(",")]


def first_int(message: RobotMessage) -> int | None:
    """The first return value as an integer, or None."""
    values = values_of(message)
    if not values:
        return None
    try:
        return int(values[0])
    except ValueError:
        return None


def floats_of(message: RobotMessage) -> list[float] | None:
    """Every return value as a float, or None when one is not a number."""
    numbers: list[float] = []
    for value in values_of(message):
        number = parse_float(value)
        if number is None:
            return None
        numbers.append(number)
    return numbers


def timestamp_of(message: RobotMessage, code: CodeSpec | None) -> int | None:
    """The µs timestamp of a message whose first documented field is a timestamp, else None."""
    if code is None:
        return None
    spec = code.payload_spec()
    if spec.is_descriptive or not spec.types or spec.types[0] is not FieldType.TIMESTAMP:
        return None
    values = values_of(message)
    return int(values[0]) if values and values[0].isdigit() else None
