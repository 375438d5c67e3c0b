"""Fixtures of the spec tests: the baseline and the repository's specs, copied to break one thing."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from conformance.spec import SpecSet, inspect_specs, load_specs
from spec.spec_tree import BASELINE, REPO_SPECS, SpecTree, repository_skip_reason

_CLEAN: dict[str, bool] = {}


def _repository_lints_clean() -> bool:
    if "repo" not in _CLEAN:
        _CLEAN["repo"] = not inspect_specs(REPO_SPECS).problems
    return _CLEAN["repo"]


@pytest.fixture(params=["baseline", "repository"])
def specs(request: pytest.FixtureRequest, tmp_path: Path) -> Iterator[SpecTree]:
    """A copy to break: of the small baseline, and of the repository's own specs."""
    if request.param == "baseline":
        yield SpecTree(BASELINE, tmp_path / "specs")
        return
    reason = repository_skip_reason()
    if reason is not None:
        pytest.skip(reason)
    if not _repository_lints_clean():
        pytest.skip("the repository's specs do not lint clean (see test_repository_specs_lint_clean)")
    yield SpecTree(REPO_SPECS, tmp_path / "specs")


@pytest.fixture(scope="session")
def baseline_specs() -> SpecSet:
    return load_specs(BASELINE)


@pytest.fixture(scope="session")
def repository_specs() -> SpecSet:
    reason = repository_skip_reason()
    if reason is not None:
        pytest.skip(reason)
    return load_specs(REPO_SPECS)
