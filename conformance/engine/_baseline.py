"""Known deviations (``--baseline FILE``): matching deviations become ``expected-deviation``.

The file is either a JSON list of ``{"case": ID, "requirement": ID}`` (either key may be omitted or
``"*"`` to match any), or a previous ``report.json``, whose deviations (and expected deviations) are
taken as the baseline.
"""

from __future__ import annotations

import json
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

ANY = "*"


class BaselineError(ValueError):
    """The baseline file cannot be read; the message is one line for stderr."""


@dataclass(frozen=True)
class Baseline:
    entries: frozenset[tuple[str, str]] = frozenset()  # (case id or "*", requirement id or "*")

    def expects(self, case_id: str, requirement: str) -> bool:
        return any((case in (ANY, case_id)) and (req in (ANY, requirement)) for case, req in self.entries)

    @classmethod
    def of(cls, pairs: Iterable[tuple[str, str]]) -> Baseline:
        return cls(frozenset(pairs))


def load_baseline(path: Path) -> Baseline:
    try:
        data: Any = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise BaselineError(f"baseline file not found: {path}") from None
    except (OSError, UnicodeDecodeError) as error:
        raise BaselineError(f"cannot read baseline {path}: {error}") from None
    except json.JSONDecodeError as error:
        raise BaselineError(f"baseline {path} is not JSON: {error.msg} (line {error.lineno})") from None
    if isinstance(data, dict) and isinstance(data.get("cases"), list):
        return _from_report(data["cases"], path)
    if isinstance(data, list):
        return _from_list(data, path)
    raise BaselineError(f"baseline {path}: expected a JSON list of {{case, requirement}} or a report.json")


def _from_list(items: list[Any], path: Path) -> Baseline:
    pairs: set[tuple[str, str]] = set()
    for index, item in enumerate(items):
        if not isinstance(item, dict) or not ({"case", "requirement"} & item.keys()):
            raise BaselineError(
                f"baseline {path}: entry {index} is not an object with case and/or requirement"
            )
        case, requirement = item.get("case", ANY), item.get("requirement", ANY)
        if not isinstance(case, str) or not isinstance(requirement, str):
            raise BaselineError(f"baseline {path}: entry {index}: case and requirement must be strings")
        pairs.add((case, requirement))
    return Baseline.of(pairs)


def _from_report(cases: list[Any], path: Path) -> Baseline:
    pairs: set[tuple[str, str]] = set()
    for case in cases:
        if not isinstance(case, dict) or not isinstance(case.get("id"), str):
            raise BaselineError(f"baseline {path}: a case of the report has no id")
        for deviation in case.get("deviations") or []:
            if isinstance(deviation, dict) and isinstance(deviation.get("requirement"), str):
                pairs.add((case["id"], deviation["requirement"]))
    return Baseline.of(pairs)
