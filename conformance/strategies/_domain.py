"""What one argument may be, as the spec says it (pure: no Hypothesis here).

An :class:`ArgumentDomain` joins an argument's entry in commands.yaml with the robot profile
(``profile:`` keys of specs/robots/<model>.yaml): its type, its bounds, its allowed values, the in-band
specials (``also_accepts``) and what a robot may accept beyond the manual (``may_accept``). The valid
and invalid strategies, the fixed cases' boundary values and the boundary examples all read it, so a
range written once in the spec is tested everywhere.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

from conformance.strategies._arguments import number_text

if TYPE_CHECKING:
    from conformance.spec import ArgSpec, CommandSpec, SpecSet

#: Numeric types of commands.yaml (``code`` is a message code given as an integer).
NUMERIC_TYPES = frozenset({"int", "float", "code"})
INTEGER_TYPES = frozenset({"int", "code"})
#: The spec states no bound for some numbers (SetTrf offsets, relative moves): valid values are then
#: drawn from ±this much, the suite's own choice (never a verdict on values beyond it).
UNBOUNDED_SPAN = 1000.0
#: Decimal places of generated floats (the robot reads back at least six, §3.2 allows nine).
MAX_GENERATED_PLACES = 3


@dataclass(frozen=True)
class ArgumentDomain:
    """The values one argument may take (``low``/``high`` inclusive; ``values`` when it is a set)."""

    name: str
    type: str
    low: float | None
    high: float | None
    values: tuple[int | float | str, ...] | None
    also_accepts: tuple[int | float | str, ...]
    may_accept: tuple[float | None, float | None] | None
    pattern: str | None
    max_length: int | None
    joint: bool  # a joint position of a motion command: never sent outside the envelope
    optional: bool
    range_error: int | None

    @property
    def numeric(self) -> bool:
        return self.type in NUMERIC_TYPES

    @property
    def integer(self) -> bool:
        return self.type in INTEGER_TYPES

    @property
    def bounded(self) -> bool:
        return self.low is not None or self.high is not None or bool(self.numbers)

    @property
    def numbers(self) -> tuple[float, ...]:
        """The numeric allowed values (``values``), sorted; () when the argument has no value set."""
        if not self.values:
            return ()
        found = {float(v) for v in self.values if isinstance(v, int | float) and not isinstance(v, bool)}
        return tuple(sorted(found))

    @property
    def specials(self) -> tuple[float, ...]:
        """Numeric ``also_accepts`` values (in-band specials outside the range, e.g. 0 = cancel)."""
        return tuple(
            float(v) for v in self.also_accepts if isinstance(v, int | float) and not isinstance(v, bool)
        )

    @property
    def generated_low(self) -> float:
        """The lowest value the valid strategy draws (the spec's bound, else the suite's span)."""
        if self.numbers:
            return self.numbers[0]
        return self.low if self.low is not None else -UNBOUNDED_SPAN

    @property
    def generated_high(self) -> float:
        if self.numbers:
            return self.numbers[-1]
        return self.high if self.high is not None else UNBOUNDED_SPAN

    def step(self) -> float:
        """The distance from a bound to its neighbour (1 for integers; about 1 % of the span for floats,
        as the fixed range cases use)."""
        if self.integer:
            return 1.0
        span = self.generated_high - self.generated_low
        return float(f"{min(1.0, max(0.001, 0.01 * span)):.3g}")

    def accepts(self, value: float) -> bool:
        """Whether ``value`` is valid by the spec: in the range or the value set, or an in-band special."""
        if any(math.isclose(value, special) for special in self.specials):
            return True
        if self.integer and not float(value).is_integer():
            return False
        if self.numbers:
            return any(math.isclose(value, allowed) for allowed in self.numbers)
        return (self.low is None or value >= self.low) and (self.high is None or value <= self.high)

    def may_be_accepted(self, value: float) -> bool:
        """Inside ``may_accept``: a robot may take it or not, no verdict either way (never generated)."""
        if self.may_accept is None:
            return False
        low, high = self.may_accept
        return (low is None or value >= low) and (high is None or value <= high)

    def outer_high(self) -> float | None:
        """The first value above every accepted one (``may_accept`` included), or None (no upper bound)."""
        top = self.numbers[-1] if self.numbers else self.high
        if top is None:
            return None
        if self.may_accept is not None and self.may_accept[1] is not None and self.may_accept[1] >= top:
            top = self.may_accept[1]
        elif self.may_accept is not None and self.may_accept[1] is None:
            return None
        return top

    def outer_low(self) -> float | None:
        bottom = self.numbers[0] if self.numbers else self.low
        if bottom is None:
            return None
        if self.may_accept is not None and self.may_accept[0] is not None and self.may_accept[0] <= bottom:
            bottom = self.may_accept[0]
        elif self.may_accept is not None and self.may_accept[0] is None:
            return None
        return bottom


def domain_of(specs: SpecSet, command: CommandSpec, index: int) -> ArgumentDomain:
    """The domain of argument ``index`` of ``command`` (profile bounds win over literal ones)."""
    arg: ArgSpec = command.args[index]
    low, high = arg.resolved_range(specs.robot)
    joint = bool(arg.profile and arg.profile.startswith("joints."))
    return ArgumentDomain(
        name=arg.name,
        type=arg.type,
        low=low,
        high=high,
        values=arg.resolved_values(specs.robot),
        also_accepts=tuple(arg.also_accepts),
        may_accept=arg.may_accept,
        pattern=arg.pattern,
        max_length=arg.max_length,
        joint=joint and (command.category == "motion" or command.execution == "queued"),
        optional=arg.optional,
        range_error=arg.range_error,
    )


def domains_of(specs: SpecSet, command: CommandSpec) -> tuple[ArgumentDomain, ...]:
    return tuple(domain_of(specs, command, index) for index in range(len(command.args)))


def text_of(value: float, integer: bool) -> str:
    """Plain decimal text of a value the suite sends (no exponent; see :func:`number_text`)."""
    return str(round(value)) if integer else number_text(value)


def boundary_values(domain: ArgumentDomain) -> tuple[str, ...]:
    """The argument's boundaries and their inside neighbours, most telling first: the upper bound, the
    lower bound, one step inside each, then the other allowed values (a value set) or the middle."""
    if not domain.numeric:
        return ()
    if domain.numbers:
        ordered = [domain.numbers[-1], domain.numbers[0], *domain.numbers[1:-1][::-1]]
        return tuple(dict.fromkeys(text_of(v, domain.integer) for v in ordered))
    low, high, step = domain.generated_low, domain.generated_high, domain.step()
    candidates = [high, low, high - step, low + step, (low + high) / 2]
    if domain.integer:
        candidates = [
            math.floor(high),
            math.ceil(low),
            math.floor(high) - 1,
            math.ceil(low) + 1,
            candidates[4],
        ]
    texts: list[str] = []
    for value in candidates:
        if domain.integer:
            value = float(round(value))
        text = text_of(value, domain.integer)
        if domain.accepts(float(text)) and text not in texts:
            texts.append(text)
    return tuple(texts)


def decimal_text(units: int, places: int) -> str:
    """``units`` × 10^-``places`` written exactly (``decimal_text(-1234, 3) == "-1.234"``)."""
    if places == 0:
        return str(units)
    sign = "-" if units < 0 else ""
    digits = str(abs(units)).rjust(places + 1, "0")
    whole, fraction = digits[:-places], digits[-places:].rstrip("0")
    return f"{sign}{whole}.{fraction}" if fraction else f"{sign}{whole}"
