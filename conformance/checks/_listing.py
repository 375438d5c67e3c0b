"""``meca-conformance checks``: every registered check, the requirements it judges, the spec keys it
enforces, and the constraints recorded as not enforced yet (text, or JSON with ``--json``)."""

from __future__ import annotations

import json
import sys
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING, TextIO

from conformance.checks._enforcement import RECORDED_GAPS, SPEC_KEYS
from conformance.checks._registry import Check, registered_checks

if TYPE_CHECKING:
    from conformance.spec import SpecSet

EXIT_OK = 0
EXIT_USAGE = 2


def judged_requirements(check: Check[...], specs: SpecSet) -> list[str]:
    """The requirement ids of ``specs`` that ``check`` may report on (its ``judges`` patterns)."""
    return sorted(rid for rid in specs.requirements if check.judges_requirement(rid))


def checks_listing(specs: SpecSet, checks: Mapping[str, Check[...]] | None = None) -> dict[str, object]:
    """The listing as data (the ``--json`` form)."""
    chosen = registered_checks() if checks is None else checks
    return {
        "checks": [
            {
                "name": check.name,
                "property": check.property,
                "judges": list(check.judges),
                "requirements": judged_requirements(check, specs),
                "enforces": list(check.enforces),
            }
            for check in sorted(chosen.values(), key=lambda c: c.name)
        ],
        "spec_keys": {key: what for key, (_file, what) in SPEC_KEYS.items()},
        "recorded_gaps": dict(RECORDED_GAPS),
    }


def checks_lines(specs: SpecSet, checks: Mapping[str, Check[...]] | None = None) -> list[str]:
    """The listing as text: one block per check, then the recorded gaps."""
    listing = checks_listing(specs, checks)
    lines: list[str] = []
    entries = listing["checks"]
    assert isinstance(entries, list)
    for entry in entries:
        requirements = entry["requirements"]
        lines.append(f"{entry['name']}")
        lines.append(f"    {entry['property']}")
        lines.append(f"    judges:   {', '.join(entry['judges'])} ({len(requirements)} requirements)")
        lines.append(f"    enforces: {', '.join(entry['enforces']) or '-'}")
    lines.append("")
    lines.append(f"{len(entries)} checks. Constraints recorded as enforced by no check yet:")
    for gap, why in RECORDED_GAPS.items():
        lines.append(f"  {gap}: {why}")
    return lines


def checks_main(specs_dir: Path | None, as_json: bool = False, out: TextIO | None = None) -> int:
    """Print the listing; the specs say which requirement ids each pattern covers."""
    from conformance.spec import SpecError, load_specs

    stream = out if out is not None else sys.stdout
    try:
        specs = load_specs(specs_dir)
    except SpecError as error:
        sys.stderr.write(f"meca-conformance: error: the specs do not load: {error}\n")
        return EXIT_USAGE
    if as_json:
        json.dump(checks_listing(specs), stream, indent=2)
        stream.write("\n")
    else:
        stream.write("\n".join(checks_lines(specs)) + "\n")
    return EXIT_OK
