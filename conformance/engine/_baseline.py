"""Known deviations (``--baseline FILE``): matching deviations become ``expected-deviation``.

A baseline file (``meca-conformance baseline update`` writes one) is::

    {"schema": "meca-conformance/baseline/2",
     "entries": [{"case": ID, "requirement": ID, "reason": TEXT,
                  "link": URL-or-null, "firmware": RANGE-or-null}]}

``case`` or ``requirement`` may be ``"*"`` (any); ``reason`` says why the deviation is accepted (never
empty); ``firmware`` is a version range (PEP 440 specifiers: ``">=11.1,<11.2"``) outside which the
entry does not apply. An entry that applies to the run's firmware, whose case reached a verdict and did
not deviate on its requirement, is *stale*: the run fails on it (exit 1) unless ``--allow-stale``.

Older baselines still load: a JSON list of ``{"case": ID, "requirement": ID}`` (either key optional)
and a previous ``report.json`` (its deviations), both without reasons.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from packaging.specifiers import InvalidSpecifier, SpecifierSet
from packaging.version import InvalidVersion, Version

from conformance.engine._case import CaseResult

ANY = "*"
BASELINE_SCHEMA_ID = "meca-conformance/baseline/2"
#: The reason of an entry read from a baseline format that had none.
NO_REASON = "no reason given (an older baseline format)"


class BaselineError(ValueError):
    """The baseline file cannot be read; the message is one line for stderr."""


def firmware_version(firmware: str | None) -> Version | None:
    """``"v11.1.4"`` or ``"11.1.4"`` as a version; None when there is none or it is not one."""
    if not firmware:
        return None
    try:
        return Version(firmware.strip().lstrip("vV"))
    except InvalidVersion:
        return None


@dataclass(frozen=True)
class BaselineEntry:
    """One accepted deviation: which case and requirement, why, where it is tracked, for which firmware."""

    case: str = ANY
    requirement: str = ANY
    reason: str = NO_REASON
    link: str | None = None
    firmware: str | None = None  # a PEP 440 specifier set; None: every firmware

    def matches(self, case_id: str, requirement: str) -> bool:
        return self.case in (ANY, case_id) and self.requirement in (ANY, requirement)

    def applies_to(self, firmware: str | None) -> bool:
        """True for every firmware when the entry names no range; else only for a known firmware in it
        (an endpoint whose banner gives no version is not in any range)."""
        if self.firmware is None:
            return True
        version = firmware_version(firmware)
        return version is not None and SpecifierSet(self.firmware).contains(version, prereleases=True)

    def as_json(self) -> dict[str, Any]:
        return {
            "case": self.case,
            "requirement": self.requirement,
            "reason": self.reason,
            "link": self.link,
            "firmware": self.firmware,
        }


@dataclass(frozen=True)
class Baseline:
    entries: tuple[BaselineEntry, ...] = ()

    def entry_for(self, case_id: str, requirement: str, firmware: str | None = None) -> BaselineEntry | None:
        """The first entry that accepts this deviation on this firmware."""
        return next(
            (e for e in self.entries if e.matches(case_id, requirement) and e.applies_to(firmware)), None
        )

    def expects(self, case_id: str, requirement: str, firmware: str | None = None) -> bool:
        return self.entry_for(case_id, requirement, firmware) is not None

    def stale(self, results: Sequence[CaseResult], firmware: str | None) -> list[BaselineEntry]:
        """Entries that apply to ``firmware`` and were judged by ``results`` (a case they name reached a
        verdict) without the deviation they accept being found: they no longer describe the endpoint."""
        stale = []
        for entry in self.entries:
            if not entry.applies_to(firmware):
                continue
            judged = [r for r in results if entry.case in (ANY, r.case_id) and r.reached_verdict]
            if not judged:
                continue
            found = any(entry.matches(r.case_id, d.requirement) for r in judged for d in r.deviations)
            if not found:
                stale.append(entry)
        return stale

    @classmethod
    def of(cls, pairs: Iterable[tuple[str, str]]) -> Baseline:
        return cls(tuple(BaselineEntry(case, requirement) for case, requirement in sorted(set(pairs))))


def load_baseline(path: Path) -> Baseline:
    try:
        data: Any = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise BaselineError(f"baseline file not found: {path}") from None
    except (OSError, UnicodeDecodeError) as error:
        raise BaselineError(f"cannot read baseline {path}: {error}") from None
    except json.JSONDecodeError as error:
        raise BaselineError(f"baseline {path} is not JSON: {error.msg} (line {error.lineno})") from None
    return baseline_from_json(data, path)


def baseline_from_json(data: Any, path: Path | str) -> Baseline:
    """A loaded baseline document in any of the formats of the module doc."""
    if isinstance(data, dict) and isinstance(data.get("cases"), list):
        return _from_report(data["cases"], path)
    if isinstance(data, dict) and "entries" in data:
        schema = data.get("schema")
        if schema != BASELINE_SCHEMA_ID:
            raise BaselineError(f"baseline {path}: schema {schema!r} is not {BASELINE_SCHEMA_ID!r}")
        if not isinstance(data["entries"], list):
            raise BaselineError(f"baseline {path}: entries must be a list")
        return Baseline(tuple(_entry(item, index, path) for index, item in enumerate(data["entries"])))
    if isinstance(data, list):
        return _from_list(data, path)
    raise BaselineError(
        f"baseline {path}: expected a baseline ({BASELINE_SCHEMA_ID}), a JSON list of "
        "{case, requirement} or a report.json"
    )


def _string(item: dict[str, Any], key: str, index: int, path: Path | str, *, optional: bool) -> str | None:
    value = item.get(key)
    if value is None and optional:
        return None
    if not isinstance(value, str) or not value.strip():
        raise BaselineError(f"baseline {path}: entry {index}: {key} must be a non-empty string")
    return value


def _entry(item: Any, index: int, path: Path | str) -> BaselineEntry:
    if not isinstance(item, dict):
        raise BaselineError(f"baseline {path}: entry {index} is not an object")
    unknown = set(item) - {"case", "requirement", "reason", "link", "firmware"}
    if unknown:
        raise BaselineError(f"baseline {path}: entry {index}: unknown keys {', '.join(sorted(unknown))}")
    case = _string(item, "case", index, path, optional=False)
    requirement = _string(item, "requirement", index, path, optional=False)
    reason = _string(item, "reason", index, path, optional=False)
    firmware = _string(item, "firmware", index, path, optional=True)
    if firmware is not None:
        try:
            SpecifierSet(firmware)
        except InvalidSpecifier:
            raise BaselineError(
                f"baseline {path}: entry {index}: firmware {firmware!r} is not a version range "
                "such as '>=11.1,<11.2'"
            ) from None
    assert case is not None and requirement is not None and reason is not None
    return BaselineEntry(
        case, requirement, reason, _string(item, "link", index, path, optional=True), firmware
    )


def _from_list(items: list[Any], path: Path | str) -> Baseline:
    entries: list[BaselineEntry] = []
    for index, item in enumerate(items):
        if not isinstance(item, dict) or not ({"case", "requirement"} & item.keys()):
            raise BaselineError(
                f"baseline {path}: entry {index} is not an object with case and/or requirement"
            )
        case, requirement = item.get("case", ANY), item.get("requirement", ANY)
        if not isinstance(case, str) or not isinstance(requirement, str):
            raise BaselineError(f"baseline {path}: entry {index}: case and requirement must be strings")
        reason = item.get("reason")
        entries.append(
            BaselineEntry(case, requirement, reason if isinstance(reason, str) and reason else NO_REASON)
        )
    return Baseline(tuple(entries))


def _from_report(cases: list[Any], path: Path | str) -> Baseline:
    pairs: set[tuple[str, str]] = set()
    for case in cases:
        if not isinstance(case, dict) or not isinstance(case.get("id"), str):
            raise BaselineError(f"baseline {path}: a case of the report has no id")
        for deviation in case.get("deviations") or []:
            if isinstance(deviation, dict) and isinstance(deviation.get("requirement"), str):
                pairs.add((case["id"], deviation["requirement"]))
    return Baseline.of(pairs)
