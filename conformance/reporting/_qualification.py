"""The qualification statement of a run (report.json ``qualification``, shown first in report.html):
which requirement groups the target conforms to for its firmware, with the suite and spec versions and
the baseline used — short enough to attach to a firmware release.

Groups are the manual sections of the chapter (``3.2.1``, ``3.3.4``, …: a requirement's section, or for
a command its chapter section) and the command categories of commands.yaml (motion, control, …).
Errata are readings, not behaviours: they belong to no group. Per group, over its applicable
requirements:

- ``does not conform``: an unexpected deviation on one of them;
- ``conforms``: every one exercised, none deviating (deviations the baseline accepts are listed);
- ``not fully judged``: none deviating, some not exercised (skipped, blocked, errored or not selected).
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from typing import Any

from conformance.engine import RunRecord

_SECTION = re.compile(r"^\d+(\.\d+){0,2}$")
CONFORMS, DOES_NOT_CONFORM, NOT_FULLY_JUDGED = "conforms", "does not conform", "not fully judged"


def _groups_of(specs: Any, requirement: str) -> list[tuple[str, str]]:
    """(kind, name) of the groups ``requirement`` belongs to."""
    groups: list[tuple[str, str]] = []
    commands = getattr(specs, "commands", None)
    command = (
        commands.get(requirement[4:])
        if requirement.startswith("CMD-") and isinstance(commands, Mapping)
        else None
    )
    found = getattr(specs, "requirements", {}).get(requirement)
    section = getattr(command, "chapter_section", None) or str(getattr(found, "section", "") or "")
    if _SECTION.match(section):
        groups.append(("section", section))
    category = getattr(command, "category", None)
    if category:
        groups.append(("category", str(category)))
    return groups


def _section_key(name: str) -> tuple[int, ...]:
    return tuple(int(part) for part in name.split("."))


def qualification(record: RunRecord, cases: list[dict[str, Any]], coverage: dict[str, Any]) -> dict[str, Any]:
    specs = record.specs
    requirements = coverage.get("requirements", {})
    not_applicable = set(requirements.get("not_applicable_ids", []))
    exercised = set(requirements.get("exercised_ids", []))
    deviating: set[str] = set()
    accepted: set[str] = set()
    for case in cases:
        for deviation in case["deviations"]:
            (accepted if deviation.get("expected_deviation") else deviating).add(deviation["requirement"])
    members: dict[tuple[str, str], list[str]] = {}
    for requirement in getattr(specs, "requirements", {}) or {}:
        if requirement in not_applicable or requirement.startswith("ERRATA-"):
            continue
        for group in _groups_of(specs, requirement):
            members.setdefault(group, []).append(requirement)
    groups: list[dict[str, Any]] = []
    order = sorted(
        members, key=lambda g: (g[0] != "section", _section_key(g[1]) if g[0] == "section" else (), g[1])
    )
    for kind, name in order:
        ids = members[(kind, name)]
        bad = sorted(set(ids) & deviating)
        judged = [r for r in ids if r in exercised]
        verdict = DOES_NOT_CONFORM if bad else CONFORMS if len(judged) == len(ids) else NOT_FULLY_JUDGED
        groups.append(
            {
                "kind": kind,
                "name": f"§{name}" if kind == "section" else name,
                "verdict": verdict,
                "requirements": len(ids),
                "exercised": len(judged),
                "deviating": bad,
                "accepted": sorted((set(ids) & accepted) - set(bad)),
            }
        )
    target = record.target
    model = str(getattr(getattr(specs, "robot", None), "model", "") or "robot").upper()
    firmware = target.firmware or "unknown firmware"
    spec_version = getattr(specs, "version", None)
    baseline = record.baseline
    by_verdict: dict[str, list[str]] = {
        v: [str(g["name"]) for g in groups if g["verdict"] == v]
        for v in (CONFORMS, DOES_NOT_CONFORM, NOT_FULLY_JUDGED)
    }
    endpoint = "the bundled emulator" if target.emulated else target.host
    text = (
        f"{model} firmware {firmware} ({endpoint}), {record.started_at.date().isoformat()}: "
        f"conforms to {_names(by_verdict[CONFORMS])}; "
        f"does not conform to {_names(by_verdict[DOES_NOT_CONFORM])}; "
        f"not fully judged: {_names(by_verdict[NOT_FULLY_JUDGED])}. "
        f"meca-conformance {_suite_version()}, specs {spec_version or 'unknown'}, "
        f"profile {record.options.profile.value}, "
        + (
            f"baseline {baseline} ({len(accepted - deviating)} requirements with accepted deviations)."
            if baseline
            else "no baseline."
        )
    )
    if not record.complete:
        text += " The run did not complete: this statement covers only the cases that ran."
    return {
        "target": {
            "model": model,
            "firmware": target.firmware,
            "host": target.host,
            "emulated": target.emulated,
        },
        "suite_version": _suite_version(),
        "spec_version": None if spec_version is None else str(spec_version),
        "baseline": baseline,
        "complete": record.complete,
        "conforms": by_verdict[CONFORMS],
        "does_not_conform": by_verdict[DOES_NOT_CONFORM],
        "not_fully_judged": by_verdict[NOT_FULLY_JUDGED],
        "groups": groups,
        "text": text,
    }


def _names(names: list[str]) -> str:
    return ", ".join(names) if names else "none"


def _suite_version() -> str:
    from conformance import __version__

    return str(__version__)
