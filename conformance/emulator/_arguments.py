"""Arguments checked against their commands.yaml entry: count, type, values, range (Table 1: 1003).

A range comes from the entry's ``min``/``max`` or from the robot profile key it names (``profile:``,
``ArgSpec.resolved_range``); the allowed values likewise (``resolved_values``). Joint-limit ranges
(``range_error: 1007``) are not checked on receipt: a move beyond a joint limit is refused when it
executes (Table 1; MC › MoveJoints).
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping

from conformance.emulator._refusal import CommandRefused
from conformance.protocol import parse_float, parse_int
from conformance.spec import ArgSpec, CommandSpec, RobotProfile

Value = float | int | str

#: Argument types whose text is an integer (commands.yaml ``type``).
INTEGER_TYPES = frozenset({"int", "integer", "code", "checkpoint", "bool"})
#: Argument types whose text is a number.
NUMBER_TYPES = frozenset({"float", "number", "double"})
#: Argument types whose text is kept as received.
TEXT_TYPES = frozenset({"string", "text", "name"})
#: The code of an out-of-range value when the entry gives no ``range_error`` (Table 1).
ARGUMENT_ERROR = 1003
#: The ``range_error`` of a joint limit, checked when the motion executes (Table 1 [1007]).
JOINT_LIMIT_ERROR = 1007


def loose_value(text: str) -> Value:
    """An argument without an entry to type it: an integer, else a number, else the text."""
    integer = parse_int(text)
    if integer is not None:
        return integer
    number = parse_float(text)
    return number if number is not None else text


def validate(command: CommandSpec | None, profile: RobotProfile, args: tuple[str, ...]) -> tuple[Value, ...]:
    """The values of ``args`` as ``command`` types them; :class:`CommandRefused` when one is not allowed."""
    if command is None:
        return tuple(loose_value(a) for a in args)
    specs = command.args
    if command.variadic:
        if not specs:
            return tuple(loose_value(a) for a in args)
        return tuple(check_argument(specs[min(i, len(specs) - 1)], profile, a) for i, a in enumerate(args))
    required = sum(1 for spec in specs if not spec.optional)
    if not required <= len(args) <= len(specs):
        raise CommandRefused(ARGUMENT_ERROR)
    return tuple(check_argument(spec, profile, arg) for spec, arg in zip(specs, args, strict=False))


def also_accepted(spec: ArgSpec, profile: RobotProfile) -> tuple[int | float | str, ...]:
    """In-band special values outside the range: the entry's and its profile key's (``also_accepts``)."""
    limits = profile.lookup(spec.profile) if spec.profile is not None else None
    return spec.also_accepts + (limits.also_accepts if limits is not None else ())


def _special_value(spec: ArgSpec, profile: RobotProfile, text: str) -> Value | None:
    """An ``also_accepts`` value (e.g. 0 = cancel, ``All``), matched case-insensitively for names."""
    number = parse_float(text)
    for special in also_accepted(spec, profile):
        if isinstance(special, str) and text.lower() == special.lower():
            return text
        if isinstance(special, int | float) and not isinstance(special, bool) and number == float(special):
            integer = parse_int(text)
            return integer if integer is not None else number
    return None


def check_argument(spec: ArgSpec, profile: RobotProfile, text: str) -> Value:
    """One argument against its commands.yaml entry (type, values, range; Table 1: 1003)."""
    special = _special_value(spec, profile, text)
    if special is not None:
        return special
    kind = spec.type.lower()
    range_error = spec.range_error if spec.range_error is not None else ARGUMENT_ERROR
    value: Value
    if kind in INTEGER_TYPES:
        integer = parse_int(text)
        if integer is None:
            number = parse_float(text)
            if number is None or not number.is_integer():
                raise CommandRefused(ARGUMENT_ERROR)
            integer = int(number)
        value = integer
    elif kind in NUMBER_TYPES:
        number = parse_float(text)
        if number is None:
            raise CommandRefused(ARGUMENT_ERROR)
        value = number
    else:
        if text == "" or (spec.max_length is not None and len(text) > spec.max_length):
            raise CommandRefused(ARGUMENT_ERROR)
        if spec.pattern is not None and re.fullmatch(spec.pattern, text) is None:
            raise CommandRefused(range_error)
        return text
    if isinstance(value, float) and not math.isfinite(value):
        raise CommandRefused(ARGUMENT_ERROR)
    if spec.may_accept is not None:
        low, high = spec.may_accept
        if (low is None or value >= low) and (high is None or value <= high):
            return value
    if range_error == JOINT_LIMIT_ERROR:
        return value  # MC › MoveJoints: a joint over its limit is refused with 1007 when executed
    allowed_values = spec.resolved_values(profile)
    if allowed_values is not None:
        allowed = {float(v) for v in allowed_values if isinstance(v, int | float) and not isinstance(v, bool)}
        if allowed and float(value) not in allowed:
            raise CommandRefused(range_error)
    low, high = spec.resolved_range(profile)
    if low is not None and float(value) < low - 1e-12:
        raise CommandRefused(range_error)
    if high is not None and float(value) > high + 1e-12:
        raise CommandRefused(range_error)
    return value


def as_value(value: object) -> Value | None:
    """A spec value (a default, a stored value) as a command value; None for anything else."""
    if isinstance(value, bool):
        return int(value)
    if isinstance(value, int | float | str):
        return value
    return None


def default_values(command: CommandSpec) -> tuple[object, ...] | None:
    """commands.yaml ``default`` as a value per argument (a mapping gives its values in order)."""
    default = command.default
    if default is None:
        return None
    if isinstance(default, Mapping):
        return tuple(default.values())
    if isinstance(default, list | tuple):
        return tuple(default)
    return (default,)
