"""Hypothesis strategies for commands as sent: valid argument tuples and invalid or open forms.

Everything is derived from specs/commands.yaml and the robot profile through :mod:`._domain`, so a
command added to the YAML is generated with no new code. Strategies take the commands to draw from as
arguments: which commands a case may send (safety, set-up, undo) is the suite's decision, not theirs,
and a ``RuleBasedStateMachine`` can reuse them as rule arguments (``invocations(specs, allowed)`` for
the commands its model state allows).
"""

from __future__ import annotations

import enum
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from hypothesis import strategies as st

from conformance.strategies._arguments import wrong_arity
from conformance.strategies._domain import (
    MAX_GENERATED_PLACES,
    ArgumentDomain,
    boundary_values,
    decimal_text,
    domains_of,
    text_of,
)

if TYPE_CHECKING:
    from conformance.spec import CommandSpec, SpecSet

#: Table 1 codes (§3.2.1) an argument, a name or a frame is refused with.
UNKNOWN_COMMAND = 1001
SYNTAX_ERROR = 1002
ARGUMENT_ERROR = 1003
#: Every Table 1 code a malformed command may get when the manual does not say which one.
MALFORMED_CODES = frozenset({UNKNOWN_COMMAND, SYNTAX_ERROR, ARGUMENT_ERROR})
#: Generated unknown names start with this: no documented command does, so an endpoint that knows an
#: undocumented command cannot be made to run it by a random name.
UNKNOWN_PREFIX = "Xq"


@dataclass(frozen=True)
class Invocation:
    """A command as the suite sends it: the name, the argument texts and the separators between them."""

    name: str
    args: tuple[str, ...]
    separators: tuple[str, ...] = ()  # len(args) - 1 of them; "," by default

    @property
    def text(self) -> str:
        if not self.args:
            return f"{self.name}()"
        parts = [self.args[0]]
        for index, arg in enumerate(self.args[1:]):
            parts.append(self.separators[index] if index < len(self.separators) else ",")
            parts.append(arg)
        return f"{self.name}({''.join(parts)})"

    def __str__(self) -> str:
        return self.text


# ---------------------------------------------------------------------------------------- valid values
def float_texts(low: float, high: float) -> st.SearchStrategy[str]:
    """Plain decimals in [low, high] with up to three places, written exactly (no binary rounding)."""

    def in_places(places: int) -> st.SearchStrategy[str]:
        scale = 10**places
        first, last = math.ceil(low * scale - 1e-9), math.floor(high * scale + 1e-9)
        if first > last:
            return st.nothing()
        return st.integers(first, last).map(lambda units: decimal_text(units, places))

    return st.integers(0, MAX_GENERATED_PLACES).flatmap(in_places)


def valid_values(domain: ArgumentDomain) -> st.SearchStrategy[str]:
    """A value the spec accepts for ``domain``: its boundaries and their neighbours first (Hypothesis
    shrinks towards the first branch), then anything inside the range or the value set."""
    edges = boundary_values(domain)
    if domain.numbers:
        inner: st.SearchStrategy[str] = st.sampled_from([text_of(v, domain.integer) for v in domain.numbers])
    elif domain.integer:
        inner = st.integers(math.ceil(domain.generated_low), math.floor(domain.generated_high)).map(str)
    elif domain.numeric:
        inner = float_texts(domain.generated_low, domain.generated_high)
    elif domain.pattern is not None:
        inner = st.from_regex(domain.pattern, fullmatch=True, alphabet=st.characters(codec="ascii"))
        if domain.max_length is not None:
            limit = domain.max_length
            inner = inner.filter(lambda text: 0 < len(text) <= limit)
        return inner
    else:
        return st.nothing()
    specials = [text_of(v, domain.integer) for v in domain.specials]
    choices = [st.sampled_from(edges)] if edges else []
    if specials:
        choices.append(st.sampled_from(specials))
    return st.one_of(*choices, inner)


def generatable(specs: SpecSet, command: CommandSpec) -> bool:
    """Whether the spec says enough to generate valid arguments: every argument has a numeric domain
    or a pattern, none depends on another (``profile_by``), no constraint relates them, the entry does
    not leave its arguments open (``open_keys: [args]``), and the command is not variadic."""
    if command.variadic or command.constraints or "args" in command.open_keys:
        return False
    for arg, domain in zip(command.args, domains_of(specs, command), strict=True):
        if arg.profile_by is not None or arg.depends_on is not None:
            return False
        if not domain.numeric and domain.pattern is None:
            return False
    return True


def separators(count: int) -> st.SearchStrategy[tuple[str, ...]]:
    """Separators between ``count + 1`` arguments: a comma, or a comma and a blank (§3.1.3: arguments
    are "separated by commas and spaces (optional)"; PROTO-COMMAND-SYNTAX: "a blank after a comma is
    optional"). Other blanks are open forms (:attr:`ProbeKind.BLANK_ELSEWHERE`)."""
    return st.tuples(*[st.sampled_from([",", ", "]) for _ in range(count)])


def valid_arguments(specs: SpecSet, command: CommandSpec) -> st.SearchStrategy[tuple[str, ...]]:
    """Argument texts of a valid invocation (optional trailing arguments present or not)."""
    domains = domains_of(specs, command)
    required = [d for d in domains if not d.optional]
    optional = [d for d in domains if d.optional]
    head = st.tuples(*[valid_values(d) for d in required])
    if not optional:
        return head
    tails = st.integers(0, len(optional)).flatmap(
        lambda n: st.tuples(*[valid_values(d) for d in optional[:n]])
    )
    return st.tuples(head, tails).map(lambda parts: parts[0] + parts[1])


def valid_invocation(specs: SpecSet, command: CommandSpec) -> st.SearchStrategy[Invocation]:
    def spelled(args: tuple[str, ...]) -> st.SearchStrategy[Invocation]:
        return separators(max(0, len(args) - 1)).map(lambda seps: Invocation(command.name, args, seps))

    return valid_arguments(specs, command).flatmap(spelled)


def invocations(specs: SpecSet, commands: Sequence[CommandSpec]) -> st.SearchStrategy[Invocation]:
    """A valid invocation of one of ``commands`` (each :func:`generatable`)."""
    if not commands:
        return st.nothing()
    return st.sampled_from(list(commands)).flatmap(lambda command: valid_invocation(specs, command))


def boundary_invocations(specs: SpecSet, command: CommandSpec) -> list[Invocation]:
    """The explicit examples run before Hypothesis draws any: every argument at its upper bound with a
    blank after each comma, then all at the lower bound, then one step inside each bound."""
    domains = [d for d in domains_of(specs, command) if not d.optional]
    if not domains:
        return [Invocation(command.name, ())]
    edges = [boundary_values(d) or _one_valid(d) for d in domains]
    if any(not e for e in edges):
        return []
    examples: list[Invocation] = []
    for position in range(max(len(e) for e in edges)):
        args = tuple(e[min(position, len(e) - 1)] for e in edges)
        blank = ", " if position % 2 == 0 else ","
        example = Invocation(command.name, args, (blank,) * (len(args) - 1))
        if example not in examples:
            examples.append(example)
    return examples


def _one_valid(domain: ArgumentDomain) -> tuple[str, ...]:
    """A valid text for a non-numeric domain (a string argument with a pattern)."""
    if domain.pattern is not None:
        return ("conformance",) if _matches(domain, "conformance") else ("c",)
    return ()


def _matches(domain: ArgumentDomain, text: str) -> bool:
    import re

    assert domain.pattern is not None
    return re.fullmatch(domain.pattern, text) is not None and (
        domain.max_length is None or len(text) <= domain.max_length
    )


# ---------------------------------------------------------------------------------------- invalid forms
class ProbeKind(enum.StrEnum):
    """How a generated probe departs from a valid command. The first group has a documented answer
    (Table 1); the second is what §3.1.3 leaves open (recorded as notes, never a deviation)."""

    PAST_BOUND = "past-bound"  # just past a bound or further out ([1003] or the argument's range_error)
    HUGE = "huge"  # a number of 20+ digits for a bounded argument
    WRONG_TYPE = "wrong-type"  # a word, or a fraction for an integer
    WRONG_ARITY = "wrong-arity"  # a count no reading accepts
    UNKNOWN_NAME = "unknown-name"  # [1001]
    SYNTAX = "syntax"  # a parenthesis omitted: [1002]
    # Open: what the rules of §3.1.3 do not state (OPEN_RULES names the rule that leaves each open).
    EXPONENT = "exponent"  # 5e1 for a value in range
    MANY_DECIMALS = "many-decimals"  # more than nine decimals, in range (§3.2 bounds the robot's only)
    NON_ASCII = "non-ascii"  # a non-ASCII character after a number
    WRONG_CASE = "wrong-case"
    EMPTY_ARGUMENT = "empty-argument"  # Name(1,,2)
    BLANK_ELSEWHERE = "blank-elsewhere"  # a blank before a comma or the parenthesis, two after a comma


DECIDED_KINDS = frozenset(
    {
        ProbeKind.PAST_BOUND,
        ProbeKind.HUGE,
        ProbeKind.WRONG_TYPE,
        ProbeKind.WRONG_ARITY,
        ProbeKind.UNKNOWN_NAME,
        ProbeKind.SYNTAX,
    }
)
#: The protocol rule whose text leaves each open kind open: number spellings and case are ``kind:
#: open`` rules of their own; the syntax rule states commas and one optional blank after a comma, and
#: nothing of an empty argument or other blanks. What an endpoint does with them is recorded (a note).
OPEN_RULES = {
    ProbeKind.EXPONENT: "PROTO-ARGUMENT-NUMBERS",
    ProbeKind.MANY_DECIMALS: "PROTO-ARGUMENT-NUMBERS",
    ProbeKind.NON_ASCII: "PROTO-ARGUMENT-NUMBERS",
    ProbeKind.WRONG_CASE: "PROTO-COMMAND-CASE",
    ProbeKind.EMPTY_ARGUMENT: "PROTO-COMMAND-SYNTAX",
    ProbeKind.BLANK_ELSEWHERE: "PROTO-COMMAND-SYNTAX",
}


@dataclass(frozen=True)
class Probe:
    """A generated command text that is not a valid invocation, and what the spec says it gets.

    ``expected`` are the codes that answer it (empty for the open kinds: nothing is demanded);
    ``argument`` is the index of the argument it breaks, if any.
    """

    text: str
    command: str | None  # the command it is a form of (None for an unknown name)
    kind: ProbeKind
    expected: frozenset[int]
    why: str
    argument: int | None = None

    @property
    def decided(self) -> bool:
        return self.kind in DECIDED_KINDS

    def __str__(self) -> str:
        return f"{self.text}  ({self.kind.value}: {self.why})"


def _with(base: Sequence[str], index: int, value: str) -> tuple[str, ...]:
    args = list(base)
    while len(args) <= index:
        args.append("0")
    args[index] = value
    return tuple(args)


def _past_bound(domain: ArgumentDomain) -> st.SearchStrategy[tuple[float, str]]:
    """Values outside every accepted one: just past a bound (its neighbour outside) or further out."""
    options: list[st.SearchStrategy[tuple[float, str]]] = []
    step = domain.step()
    high, low = domain.outer_high(), domain.outer_low()
    if high is not None:
        options.append(
            st.just((high + step, f"just above {domain.name} max {text_of(high, domain.integer)}"))
        )
        further = st.integers(2, 10**6).map(lambda k: (high + k * step, f"above {domain.name} max"))
        options.append(further)
    if low is not None:
        options.append(st.just((low - step, f"just below {domain.name} min {text_of(low, domain.integer)}")))
        options.append(st.integers(2, 10**6).map(lambda k: (low - k * step, f"below {domain.name} min")))
    if not options:
        return st.nothing()

    def outside(item: tuple[float, str]) -> bool:
        value = item[0]
        return not domain.accepts(value) and not domain.may_be_accepted(value)

    return st.one_of(*options).filter(outside)


class _Options:
    """The strategies of the probe kinds asked for (the others are not even built: no draw is wasted
    on a kind the caller would filter out)."""

    def __init__(self, kinds: frozenset[ProbeKind]) -> None:
        self.kinds = kinds
        self.strategies: list[st.SearchStrategy[Probe]] = []

    def wants(self, kind: ProbeKind) -> bool:
        return kind in self.kinds

    def add(self, kind: ProbeKind, strategy: st.SearchStrategy[Probe]) -> None:
        if kind in self.kinds:
            self.strategies.append(strategy)


def _argument_probes(
    command: CommandSpec, index: int, domain: ArgumentDomain, base: Sequence[str], options: _Options
) -> None:
    """Invalid and open forms of argument ``index`` (joint positions of motion commands are never sent
    outside the envelope: only arity breaks them)."""
    if not domain.numeric or domain.joint:
        return
    refusal = frozenset({domain.range_error or ARGUMENT_ERROR})
    name = command.name

    def probe(kind: ProbeKind, value: str, why: str, expected: frozenset[int] = refusal) -> Probe:
        args = _with(base, index, value)
        return Probe(f"{name}({','.join(args)})", name, kind, expected, why, index)

    high, low = domain.outer_high(), domain.outer_low()
    if domain.bounded:
        options.add(
            ProbeKind.PAST_BOUND,
            _past_bound(domain).map(
                lambda item: probe(ProbeKind.PAST_BOUND, text_of(item[0], domain.integer), item[1])
            ),
        )
    if high is not None:
        top = high
        options.add(
            ProbeKind.HUGE,
            st.integers(20, 60).map(
                lambda digits: probe(ProbeKind.HUGE, "9" * digits, f"{digits} digits, above {top:g}")
            ),
        )
        # Past the bound in exponent notation: refused whether or not the spelling is read (either
        # way the value is not a valid one).
        options.add(
            ProbeKind.PAST_BOUND,
            st.integers(max(1, len(str(int(abs(top)))) + 1), 12).map(
                lambda exponent: probe(ProbeKind.PAST_BOUND, f"1e{exponent}", f"1e{exponent} > {top:g}")
            ),
        )
    if low is not None:
        bottom = low
        options.add(
            ProbeKind.HUGE,
            st.integers(20, 60).map(
                lambda digits: probe(ProbeKind.HUGE, "-" + "9" * digits, f"{digits} digits, below {bottom:g}")
            ),
        )
    options.add(
        ProbeKind.WRONG_TYPE,
        st.sampled_from(["abc", "x1", "true", "0x10", "1.2.3", "--1", "1-"]).map(
            lambda word: probe(ProbeKind.WRONG_TYPE, word, f"{word!r} for the {domain.type} {domain.name}")
        ),
    )
    if domain.integer:
        whole = _inside_integer(domain)
        options.add(
            ProbeKind.WRONG_TYPE,
            st.integers(1, 9).map(
                lambda tenths: probe(ProbeKind.WRONG_TYPE, f"{whole}.{tenths}", "a fraction for an integer")
            ),
        )
    if options.wants(ProbeKind.EXPONENT) or options.wants(ProbeKind.MANY_DECIMALS):
        inside = valid_values(domain)
        options.add(
            ProbeKind.EXPONENT,
            inside.map(lambda text: (text, _exponent_form(text)))
            .filter(lambda item: item[1] is not None)
            .map(
                lambda item: probe(
                    ProbeKind.EXPONENT, str(item[1]), f"{item[0]} in exponent form", frozenset()
                )
            ),
        )
        if not domain.integer:
            options.add(
                ProbeKind.MANY_DECIMALS,
                st.tuples(inside, st.integers(10, 15))
                .map(lambda item: (_many_decimals(item[0], item[1]), item[1]))
                .filter(lambda item: domain.accepts(float(item[0])))
                .map(
                    lambda item: probe(ProbeKind.MANY_DECIMALS, item[0], f"{item[1]} decimals", frozenset())
                ),
            )
    if len(base) >= 2:  # with one argument, an empty one is no argument at all (a wrong arity)
        options.add(
            ProbeKind.EMPTY_ARGUMENT,
            st.just(probe(ProbeKind.EMPTY_ARGUMENT, "", f"{domain.name} empty", frozenset())),
        )
    kept = base[index] if index < len(base) else "0"
    options.add(
        ProbeKind.NON_ASCII,
        st.sampled_from(["é", "µ", "１", "\u00a0"]).map(
            lambda char: probe(ProbeKind.NON_ASCII, f"{kept}{char}", f"{char!r} appended", frozenset())
        ),
    )


def _inside_integer(domain: ArgumentDomain) -> int:
    """An integer inside the domain whose fraction (x.1 … x.9) is not itself an allowed value."""
    value = math.floor(domain.generated_high) - 1 if domain.generated_high - domain.generated_low >= 1 else 0
    return int(max(domain.generated_low, value))


def _exponent_form(text: str) -> str | None:
    """``text`` in exponent notation (``50`` -> ``5e1``, ``0.25`` -> ``2.5e-1``), or None for 0."""
    value = float(text)
    if value == 0 or not math.isfinite(value):
        return None
    exponent = math.floor(math.log10(abs(value)))
    mantissa = value / 10**exponent
    mantissa_text = f"{mantissa:.6f}".rstrip("0").rstrip(".")
    if float(f"{mantissa_text}e{exponent}") != float(text):
        return None
    return f"{mantissa_text}e{exponent}"


def _many_decimals(text: str, places: int) -> str:
    """``text`` with trailing digits up to ``places`` decimals (the value changes by less than 1e-9)."""
    whole, _, fraction = text.partition(".")
    fraction = (fraction + "0" * places)[: places - 1] + "1"
    return f"{whole}.{fraction}"


def argument_probes(
    specs: SpecSet,
    command: CommandSpec,
    base: Sequence[str],
    kinds: frozenset[ProbeKind] | None = None,
) -> st.SearchStrategy[Probe]:
    """The invalid and open forms of ``command`` built on ``base``, valid arguments the suite chose (a
    motion command's ``base`` leaves the robot where it is, should the endpoint accept the probe);
    ``kinds`` limits them (default: every kind)."""
    options = _Options(frozenset(ProbeKind) if kinds is None else kinds)
    for index, domain in enumerate(domains_of(specs, command)):
        _argument_probes(command, index, domain, base, options)
    arity = _wrong_arities(specs, command, base)
    if arity:
        options.add(ProbeKind.WRONG_ARITY, st.sampled_from(arity))
    name = command.name
    if len(base) >= 2:
        options.add(
            ProbeKind.BLANK_ELSEWHERE,
            st.integers(0, len(base) - 2).map(
                lambda i: Probe(
                    f"{name}({','.join(base[: i + 1])} ,{','.join(base[i + 1 :])})",
                    name,
                    ProbeKind.BLANK_ELSEWHERE,
                    frozenset(),
                    "a blank before a comma",
                )
            ),
        )
    if len(base) >= 2:
        two = Probe(f"{name}({',  '.join(base)})", name, ProbeKind.BLANK_ELSEWHERE, frozenset(), "two blanks")
        options.add(ProbeKind.BLANK_ELSEWHERE, st.just(two))
    blank = Probe(
        f"{name} ({','.join(base)})", name, ProbeKind.BLANK_ELSEWHERE, frozenset(), "a blank before '('"
    )
    options.add(ProbeKind.BLANK_ELSEWHERE, st.just(blank))
    options.add(ProbeKind.SYNTAX, st.just(syntax_probe(name, base)))
    return st.one_of(*options.strategies) if options.strategies else st.nothing()


def syntax_probe(name: str, args: Sequence[str]) -> Probe:
    """The closing parenthesis omitted: Table 1 [1002] "A parenthesis or a comma has been omitted"."""
    return Probe(f"{name}({','.join(args)}", name, ProbeKind.SYNTAX, frozenset({SYNTAX_ERROR}), "no ')'")


def _wrong_arities(specs: SpecSet, command: CommandSpec, base: Sequence[str]) -> list[Probe]:
    """Argument counts no reading accepts (Table 1 [1003] "Wrong number of arguments"): one more than
    any accepted count (as the fixed arity case), and none at all for a command that needs some. A
    motion command only ever gets more arguments: fewer could be read with defaults and move it."""
    if command.variadic:
        return []
    probes: list[Probe] = []
    more = wrong_arity(specs, command, base)
    if more is not None:
        padded = list(base) + list(more[len(base) :])
        probes.append(
            Probe(
                f"{command.name}({','.join(padded)})",
                command.name,
                ProbeKind.WRONG_ARITY,
                frozenset({ARGUMENT_ERROR}),
                f"{len(padded)} arguments",
            )
        )
    accepted = {len(command.args), len([a for a in command.args if not a.optional]), *command.accepts_arity}
    moves = command.category == "motion" or command.execution == "queued"
    if not moves and 0 not in accepted:
        probes.append(
            Probe(
                f"{command.name}()",
                command.name,
                ProbeKind.WRONG_ARITY,
                frozenset({ARGUMENT_ERROR}),
                "no arguments",
            )
        )
    return probes


def unknown_names(specs: SpecSet) -> st.SearchStrategy[Probe]:
    """Names no command has, with or without arguments: [1001] (Table 1, PROTO-UNKNOWN-COMMAND)."""
    known = {name.lower() for name in specs.commands}
    tails = st.text(alphabet="abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_", max_size=12)
    arguments = st.lists(st.sampled_from(["0", "1", "2.5", "-1"]), max_size=3)
    return (
        st.tuples(tails, arguments)
        .filter(lambda item: (UNKNOWN_PREFIX + item[0]).lower() not in known)
        .map(
            lambda item: Probe(
                f"{UNKNOWN_PREFIX}{item[0]}({','.join(item[1])})",
                None,
                ProbeKind.UNKNOWN_NAME,
                frozenset({UNKNOWN_COMMAND}),
                "no command has this name",
            )
        )
    )


def wrong_case_names(commands: Sequence[CommandSpec]) -> st.SearchStrategy[Probe]:
    """A command without arguments with its name in another case (PROTO-COMMAND-CASE: open). Only
    for the ``commands`` given: the caller passes queries, so that an endpoint that takes the name
    anyway changes nothing."""
    names = [c.name for c in commands if not [a for a in c.args if not a.optional]]
    if not names:
        return st.nothing()

    def recase(name: str, mask: int) -> str:
        letters = [
            ch.swapcase() if ch.isalpha() and mask >> (i % 30) & 1 else ch for i, ch in enumerate(name)
        ]
        text = "".join(letters)
        return text if text != name else name.lower() if name.lower() != name else name.upper()

    return st.tuples(st.sampled_from(names), st.integers(1, 2**30 - 1)).map(
        lambda item: Probe(
            f"{recase(item[0], item[1])}()",
            item[0],
            ProbeKind.WRONG_CASE,
            frozenset(),
            "the name in another case",
        )
    )
