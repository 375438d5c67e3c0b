"""Run selected suite cases in-process against an emulator (clean or a mutant) and read the verdicts."""

from __future__ import annotations

import fnmatch
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

from conformance.app import bundled_emulator
from conformance.engine import CaseResult, Outcome, Runner, RunOptions, TransportChannelFactory
from conformance.engine._options import DEFAULT_EMULATOR_VELOCITY_PERCENT, Profile
from conformance.spec import SpecSet, load_specs
from conformance.suite import collect_cases

_SPECS: SpecSet | None = None


def specs() -> SpecSet:
    global _SPECS
    if _SPECS is None:
        _SPECS = load_specs()
    return _SPECS


@dataclass
class Verdicts:
    """The results of one run, by case id."""

    results: list[CaseResult] = field(default_factory=list)

    def by_id(self) -> dict[str, CaseResult]:
        return {result.case_id: result for result in self.results}

    def deviations(self) -> list[tuple[str, str]]:
        """(case id, requirement) of every deviation found."""
        return [(r.case_id, d.requirement) for r in self.results for d in r.deviations]

    def deviation_requirements(self) -> set[str]:
        return {requirement for _case, requirement in self.deviations()}

    def errors(self) -> list[tuple[str, str]]:
        return [(r.case_id, r.reason) for r in self.results if r.outcome is Outcome.ERROR]

    def describe(self) -> str:
        lines = []
        for result in self.results:
            lines.append(f"{result.case_id}: {result.outcome.value} {result.reason}")
            lines += [f"    {d.requirement}: {d.message} | observed {d.observed}" for d in result.deviations]
        return "\n".join(lines)


#: The reference emulator (or a mutant: ``robot_class=…``) on free loopback ports, as a run's target.
emulator = bundled_emulator


def run_cases(patterns: Iterable[str], time_scale: float | None = None, **config: Any) -> Verdicts:
    """Run the cases whose id matches one of ``patterns`` (globs) against an emulator made from ``config``.

    ``time_scale`` shortens every wait below the quick profile's: for a mutant whose deviation is a
    message that never comes, so the test does not wait the whole step deadline for it.
    """
    wanted = list(patterns)
    cases = [case for case in collect_cases(specs()) if any(fnmatch.fnmatchcase(case.id, p) for p in wanted)]
    if not cases:
        raise AssertionError(f"no case matches {wanted}")
    with emulator(**config) as target:
        settings: dict[str, Any] = {
            "allow_motion": True,
            "profile": Profile.QUICK,
            "velocity_percent": DEFAULT_EMULATOR_VELOCITY_PERCENT,
            "connect_timeout_s": 3.0,
        }
        options = RunOptions(**settings, time_scale_override=time_scale)
        runner = Runner(
            specs=specs(), target=target, options=options, factory=TransportChannelFactory(target)
        )
        record = runner.run(cases)
    return Verdicts(list(record.results))
