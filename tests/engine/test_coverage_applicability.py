"""Which requirements coverage counts as applicable to the profile's robot (issue 9, coverage).

That the pass over every message exercises the codes of no TCP port (CODE-3031) is shown end to end by
tests/engine/test_end_to_end.py (README's unreachable table equals the run's not-exercised ids) and that
it flags a [3031] on the control port by tests/checks/test_spec_fidelity.py."""

from __future__ import annotations

from conformance.reporting._coverage import _not_applicable
from conformance.spec import load_specs


def test_an_erratum_whose_affected_requirements_are_all_meca500_only_is_not_applicable_on_an_mcs500() -> None:
    specs = load_specs()
    not_applicable = _not_applicable(specs)
    assert specs.errata["ERRATA-I-10"].affects == ("CODE-2322",)
    assert {"CODE-2322", "ERRATA-I-10"} <= not_applicable


def test_an_erratum_with_one_applicable_affected_requirement_stays_applicable() -> None:
    specs = load_specs()
    not_applicable = _not_applicable(specs)
    assert "ERRATA-R-3" not in not_applicable and "CODE-3031" not in not_applicable
    mixed = [
        erratum_id
        for erratum_id, erratum in specs.errata.items()
        if set(erratum.affects) & not_applicable and set(erratum.affects) - not_applicable
    ]
    assert mixed and not set(mixed) & not_applicable
