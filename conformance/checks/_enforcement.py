"""No constraint without a check: the spec keys that constrain an endpoint, where each one applies, and
the lint rule that fails when no registered check enforces a key, or enforces it only on some of the
messages it applies to.

A *spec key* names one kind of constraint the YAML states (``commands.replies``: the success codes a
command is answered with). A constraint applies in one or more *scopes*, derived from the spec data
itself — ``codes.payload`` applies on every port a code with return values is documented on, a profile
joint range applies to the arguments that refer to it and to every message whose fields are those
joints. Each check declares ``enforces=("key@scope", …)`` (``key`` alone: every scope). A gap that is
known and cannot be closed yet is recorded in :data:`RECORDED_GAPS` with the reason; a recorded gap that a
check now covers is a problem too (so the record stays true). A spec directory that does not state a
key (a small test spec) simply has nothing to enforce there.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from types import MappingProxyType
from typing import TYPE_CHECKING

from conformance.checks._registry import Check, registered_checks
from conformance.spec import Problem

if TYPE_CHECKING:
    from conformance.spec import SpecSet

#: The rule name ``spec lint`` prints for a constraint no check enforces.
ENFORCEMENT_RULE = "constraint-enforced"
#: A check's ``enforces`` entry without ``@scope`` covers every scope of the key.
EVERY_SCOPE = "*"

#: Every constraining key: what it constrains, and the spec file that states it.
SPEC_KEYS: Mapping[str, tuple[str, str]] = MappingProxyType(
    {
        "commands.replies": ("commands.yaml", "the success codes a command is answered with"),
        "commands.replies_by_arg": ("commands.yaml", "the reply a command gets for a given argument value"),
        "commands.errors": ("commands.yaml", "the error codes a command may be refused with"),
        "commands.emits": ("commands.yaml", "the messages a command causes besides its reply"),
        "commands.requires": ("commands.yaml", "the state a command needs (refused otherwise)"),
        "commands.args": ("commands.yaml", "argument arity, min/max and allowed values"),
        "commands.readback": ("commands.yaml", "the getter a setting reads back through (the value set)"),
        "commands.default": ("commands.yaml", "the value a setting has at boot or deactivation"),
        "commands.persistence": ("commands.yaml", "whether a setting survives deactivation and reboot"),
        "codes.payload": ("codes.yaml", "the return values of a code: fields, types, allowed values"),
        "codes.ports": ("codes.yaml", "the ports a code may be sent on"),
        "codes.prd": ("codes.yaml", "periodic codes: sent every monitoring cycle when enabled"),
        "codes.opt": ("codes.yaml", "optional periodic codes: off unless enabled"),
        "codes.chg": ("codes.yaml", "codes sent when their state changes"),
        "codes.error_mode": ("codes.yaml", "whether a code enters error mode"),
        "robots.joints": ("robots", "the joint limits of the robot profile"),
        "robots.settings": ("robots", "the ranges of the robot profile's settings"),
        "robots.monitoring": ("robots", "the monitoring interval's range and default"),
        "robots.banner": ("robots", "the pattern of the [3000] banner text"),
        "protocol.ports": ("protocol.yaml", "the control and monitoring ports and what each serves"),
        "protocol.framing": (
            "protocol.yaml",
            "terminators: NUL (or an end-line) from the client, NUL from the robot",
        ),
        "protocol.number_format": (
            "protocol.yaml",
            "numbers in return values: integers, floats of up to 9 decimals",
        ),
        "safety.expect": ("safety.yaml", "the messages a sequence step produces (and on which port)"),
        "safety.refused": ("safety.yaml", "the commands a sequence step refuses, with their code"),
        "safety.status": ("safety.yaml", "the [2007] fields after a sequence step"),
        "safety.connection": ("safety.yaml", "a sequence step that closes the control connection"),
        "safety.motion": ("safety.yaml", "a sequence step after which the robot stands still"),
    }
)

#: Known gaps, ``key@scope`` → why no check enforces it yet. ``spec lint`` accepts these, and fails
#: when one is no longer a gap.
RECORDED_GAPS: Mapping[str, str] = MappingProxyType(
    {
        "commands.emits@control": (
            "emits lists what a command may cause besides its reply; the chapter says when each comes only "
            "in prose (a checkpoint when reached, EOB/EOM when enabled), so presence is judged by the "
            "checks of those messages (checkpoint_reported, eob_eom_conformance, sequence_step_conformance), "
            "and absence of an unlisted message is not stated anywhere"
        ),
        "commands.emits@monitoring": (
            "as on the control port: a per-command rule for caused messages is not stated by the chapter"
        ),
    }
)


def _ports(port_list: Iterable[str]) -> set[str]:
    return {"monitoring" if port.startswith("mon") else "control" for port in port_list}


def constraints_of(specs: SpecSet) -> dict[str, frozenset[str]]:
    """Every spec key the specs use, with the scopes it applies in (derived from the data)."""
    found: dict[str, set[str]] = {}

    def add(key: str, *scopes: str) -> None:
        found.setdefault(key, set()).update(scopes)

    joint_names = set(specs.robot.joints)
    for command in specs.commands.values():
        if command.replies:
            add("commands.replies", "reply")
        if command.replies_by_arg:
            add("commands.replies_by_arg", "reply")
        if command.errors:
            add("commands.errors", "reply")
        if command.requires:
            add("commands.requires", "reply", "client")
        for emitted in command.emits:
            spec = specs.codes.get(emitted)
            if spec is not None:
                add("commands.emits", *_ports(spec.ports))
        if command.readback:
            add("commands.readback", "setting")
        if command.default is not None:
            add("commands.default", "readback")
        if command.persistence not in ("", "none"):
            add("commands.persistence", "readback")
        for arg in command.args:
            if arg.min is not None or arg.max is not None or arg.values or arg.profile:
                add("commands.args", "robot", "client")
            root = (arg.profile or "").split(".", 1)[0]
            if root in ("joints", "settings", "monitoring"):
                add(f"robots.{root}", "arguments")
    for code in specs.codes.values():
        if code.payload.fields:
            add("codes.payload", *_ports(code.ports))
            if joint_names & set(code.payload.fields):
                add("robots.joints", *_ports(code.ports))
        if code.ports:
            add("codes.ports", EVERY_SCOPE)
        if code.prd:
            add("codes.prd", "monitoring")
        if code.opt:
            add("codes.opt", "monitoring")
        if code.chg:
            add("codes.chg", "monitoring")
        if code.error_mode in ("enters", "not-resettable", "none"):
            add("codes.error_mode", "status")
    add("protocol.ports", *_ports(str(port) for port in specs.protocol.ports))
    framing = specs.protocol.framing
    if framing.get("client_terminators"):
        add("protocol.framing", "client")
    if framing.get("robot_terminator"):
        add("protocol.framing", "robot")
    if specs.protocol.number_format:
        add("protocol.number_format", EVERY_SCOPE)
    if specs.robot.banner:
        add("robots.banner", "control", "monitoring")
    interval = specs.robot.monitoring.get("interval")
    if interval is not None and interval.default is not None:
        add("robots.monitoring", "period")
    for sequence in specs.sequences.values():
        for step in (*sequence.setup, *sequence.steps, *sequence.recovery):
            if step.expect is not None:
                for message in step.expect.messages:
                    add(
                        "safety.expect",
                        *(_ports([message.port]) if message.port else ("control", "monitoring")),
                    )
            if step.refused:
                add("safety.refused", "step")
            if step.status:
                add("safety.status", "step")
            if step.connection:
                add("safety.connection", "step")
            if step.motion:
                add("safety.motion", "step")
    return {key: frozenset(scopes) for key, scopes in found.items()}


def enforced_scopes(checks: Iterable[Check[...]]) -> dict[str, dict[str, list[str]]]:
    """key → scope → the checks that declare they enforce it there (``*`` for every scope)."""
    enforced: dict[str, dict[str, list[str]]] = {}
    for check in checks:
        for entry in check.enforces:
            key, _, scope = entry.partition("@")
            enforced.setdefault(key, {}).setdefault(scope or EVERY_SCOPE, []).append(check.name)
    return enforced


def enforcement_problems(
    specs: SpecSet,
    checks: Iterable[Check[...]] | None = None,
    gaps: Mapping[str, str] = RECORDED_GAPS,
) -> list[Problem]:
    """The lint rule: every constraint of ``specs`` is enforced by a check in every scope it applies in.

    Also a problem: a check that declares a key :data:`SPEC_KEYS` does not know (a typo would hide a
    gap), and a recorded gap that is none (a check covers it).
    """
    selected = list(registered_checks().values() if checks is None else checks)
    enforced = enforced_scopes(selected)
    problems: list[Problem] = []
    for key, by_scope in sorted(enforced.items()):
        if key not in SPEC_KEYS:
            names = sorted({name for names in by_scope.values() for name in names})
            problems.append(
                Problem(
                    "",
                    key,
                    ENFORCEMENT_RULE,
                    f"{', '.join(names)} declare(s) enforcing {key!r}, which is no known spec key",
                )
            )
    applies = constraints_of(specs)
    for key, scopes in sorted(applies.items()):
        file, what = SPEC_KEYS[key]
        file = f"robots/{specs.robot.model}.yaml" if file == "robots" else file
        by_scope = enforced.get(key, {})
        covered = set(scopes) if EVERY_SCOPE in by_scope else set(by_scope) & set(scopes)
        missing = sorted(scope for scope in scopes - covered if f"{key}@{scope}" not in gaps)
        if not missing:
            continue
        if not covered:
            message = f"{what}: no check enforces it (it applies on {', '.join(sorted(scopes))})"
        else:
            enforcers = sorted({name for scope in covered for name in by_scope.get(scope, ())})
            message = (
                f"{what}: enforced on {', '.join(sorted(covered))} ({', '.join(enforcers)}) but not on "
                f"{', '.join(missing)}"
            )
        problems.append(Problem(file, key, ENFORCEMENT_RULE, message))
    for gap in sorted(gaps):
        key, _, scope = gap.partition("@")
        if key not in SPEC_KEYS:
            problems.append(Problem("", gap, ENFORCEMENT_RULE, "a recorded gap on no known spec key"))
        elif scope in enforced.get(key, {}) or EVERY_SCOPE in enforced.get(key, {}):
            problems.append(
                Problem("", gap, ENFORCEMENT_RULE, "a recorded gap that a check now enforces: remove it")
            )
    return problems
