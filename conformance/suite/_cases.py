"""Building :class:`~conformance.engine.Case` objects for the suite (one place for ids, markers, needs)."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from typing import TYPE_CHECKING

from conformance.engine import Case

if TYPE_CHECKING:
    from conformance.engine import CaseContext
    from conformance.spec import SpecSet


def section_of(specs: SpecSet, requirement_id: str) -> str:
    """The manual section of ``requirement_id`` ("" when the spec does not list it)."""
    requirement = specs.requirements.get(requirement_id)
    return requirement.section if requirement is not None else ""


def rule(specs: SpecSet, requirement_id: str) -> tuple[str, str]:
    """``requirement_id`` and its section: the first two fields of every finding a case reports."""
    return requirement_id, section_of(specs, requirement_id)


def make_case(
    specs: SpecSet,
    case_id: str,
    title: str,
    func: Callable[[CaseContext], None],
    *,
    requirements: Iterable[str] = (),
    section: str | None = None,
    markers: Iterable[str] = (),
    needs: Iterable[str] = (),
    planned: Iterable[str] = (),
    budget_s: float = 20.0,
) -> Case:
    """A case whose id starts with its main requirement id; requirements unknown to the spec are dropped."""
    main = case_id.split("/", 1)[0]
    listed = [main, *requirements]
    known = [req for req in dict.fromkeys(listed) if req in specs.requirements]
    if section is None:
        section = section_of(specs, main)
    return Case(
        id=case_id,
        title=title,
        requirements=tuple(known) if known else (main,),
        section=section,
        markers=frozenset(markers),
        needs=frozenset(needs),
        func=func,
        planned_commands=tuple(planned),
        budget_s=budget_s,
    )
