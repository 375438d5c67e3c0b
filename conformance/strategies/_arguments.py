"""Arguments from the spec: a valid invocation per command, wrong arities, boundary-outside values.

Ranges come from the spec (literal ``min``/``max``, or the robot profile through ``profile:``); values
the spec marks ``also_accepts`` (in-band specials such as 0 = cancel) or ``may_accept`` (what a robot may
accept beyond the manual) are never used as "invalid". Joint positions of motion commands are never
pushed outside the envelope: the suite sends no motion outside the profile's joints (safety first).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from conformance.protocol import split_fields

if TYPE_CHECKING:
    from conformance.spec import ArgSpec, CommandSpec, SpecSet


@dataclass(frozen=True)
class InvalidValue:
    """One boundary-outside value of one argument, and why it is outside."""

    index: int
    value: str
    why: str
    joint: bool = False

    @property
    def slug(self) -> str:
        return self.why.split(" ", 1)[0]


def number_text(value: float) -> str:
    """Plain decimal text (no exponent), at most 6 decimals, no trailing zeros."""
    if float(value).is_integer():
        return str(int(value))
    text = f"{value:.6f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def example_args(specs: SpecSet, command: CommandSpec) -> list[str] | None:
    """The arguments of the spec's ``example`` invocation (None when it gives none)."""
    example = command.example
    if example is None or "(" not in example or not example.rstrip().endswith(")"):
        return None if example is None else ([] if "(" not in example else None)
    inner = example[example.index("(") + 1 : example.rstrip().rindex(")")]
    return [] if inner.strip() == "" else [part.strip() for part in split_fields(inner)]


def invocation(name: str, args: Sequence[str]) -> str:
    return f"{name}({','.join(args)})"


def valid_value(specs: SpecSet, command: CommandSpec, index: int) -> str:
    """A value inside the argument's documented range (its default when it has one)."""
    arg = command.args[index]
    if arg.default is not None and not isinstance(arg.default, Mapping):
        return str(arg.default)
    if arg.values:
        return str(arg.values[0])
    low, high = arg.resolved_range(specs.robot)
    if arg.type in ("int", "float", "code"):
        if low is not None and high is not None:
            middle = (low + high) / 2
            return number_text(round(middle) if arg.type != "float" else round(middle, 3))
        if low is not None:
            return number_text(low)
        if high is not None:
            return number_text(high)
        return "2200" if arg.type == "code" else "0"
    if arg.type == "json":
        return "1"
    return "conformance"


def valid_args(specs: SpecSet, command: CommandSpec) -> list[str]:
    """Arguments of a valid invocation: the spec's example, else values built from the ranges."""
    example = example_args(specs, command)
    if example is not None and (len(example) == len(command.args) or command.variadic or _optional(command)):
        return example
    return [valid_value(specs, command, index) for index, arg in enumerate(command.args) if not arg.optional]


def _optional(command: CommandSpec) -> bool:
    return any(arg.optional for arg in command.args)


def wrong_arity(specs: SpecSet, command: CommandSpec, args: Sequence[str]) -> list[str] | None:
    """The arguments with one too many (or, for a command with arguments, one too few), or None.

    Table 1 [1003]: "Wrong number of arguments". Variadic commands have no wrong count; commands the
    spec lets take another count (``accepts_arity``, errata P-1) get a count outside every accepted one.
    """
    if command.variadic:
        return None
    accepted = set(command.accepts_arity)
    accepted.add(len(command.args))
    accepted.add(len([arg for arg in command.args if not arg.optional]))
    count = max(accepted) + 1
    while count in accepted:
        count += 1
    padded = list(args) + ["0"] * (count - len(args))
    return padded[:count]


def _delta(low: float, high: float, integer: bool) -> float:
    if integer:
        return 1.0
    span = high - low
    step = min(1.0, max(0.001, 0.01 * span))
    return float(f"{step:.3g}")


def _in(value: float, accepted: Sequence[int | float | str]) -> bool:
    """Whether ``value`` is one of the ``also_accepts`` values."""
    return any(_same(value, item) for item in accepted)


def _in_range(value: float, may: tuple[float | None, float | None]) -> bool:
    """Whether ``value`` lies in the ``may_accept`` range (min, max), either bound absent."""
    low, high = may
    return (low is None or value >= low) and (high is None or value <= high)


def _same(value: float, item: Any) -> bool:
    try:
        return math.isclose(value, float(item))
    except (TypeError, ValueError):
        return False


def invalid_values(specs: SpecSet, command: CommandSpec) -> list[InvalidValue]:
    """Boundary-outside values for each argument with a documented range or value set."""
    result: list[InvalidValue] = []
    for index, arg in enumerate(command.args):
        if arg.profile_by is not None:
            continue  # the range depends on another argument (SetJointLimits): not generated
        joint = bool(arg.profile and arg.profile.startswith("joints."))
        if joint and (command.category == "motion" or command.execution == "queued"):
            continue  # never a motion target outside the joint envelope
        for value, why in _outside(arg, specs):
            if _in(value, arg.also_accepts):
                continue  # an in-band special value (e.g. 0 = cancel), not out of range
            if arg.may_accept is not None and _in_range(value, arg.may_accept):
                continue  # a robot may accept it (may_accept): no verdict either way
            result.append(InvalidValue(index, number_text(value), why, joint))
    return result


def _outside(arg: ArgSpec, specs: SpecSet) -> list[tuple[float, str]]:
    integer = arg.type in ("int", "code")
    if arg.values:
        numbers = [float(v) for v in arg.values if isinstance(v, int | float) and not isinstance(v, bool)]
        if not numbers or arg.type not in ("int", "float"):
            return []
        return [
            (max(numbers) + 1, f"above {arg.name} values {list(arg.values)}"),
            (min(numbers) - 1, f"below {arg.name} values {list(arg.values)}"),
        ]
    if arg.type not in ("int", "float"):
        return []
    low, high = arg.resolved_range(specs.robot)
    values: list[tuple[float, str]] = []
    if high is not None:
        step = _delta(low if low is not None else high - 100, high, integer)
        values.append((high + step, f"above {arg.name} max {number_text(high)}"))
    if low is not None:
        step = _delta(low, high if high is not None else low + 100, integer)
        values.append((low - step, f"below {arg.name} min {number_text(low)}"))
    return values
