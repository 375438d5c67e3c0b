"""The sub-commands that hand their work to one part: ``spec lint|coverage``, ``emulate``, ``analyze``.

The specs, the emulator and capture analysis are imported when their command runs: the plugin, which
loads this package in every pytest session, and ``spec lint`` do not pay for them.
"""

from __future__ import annotations

import argparse
from pathlib import Path


def spec_lint(specs_dir: Path | None) -> int:
    """``spec lint``: 0 when ``specs_dir`` (default: the bundled specs) is valid, else 1. Besides the
    spec's own rules, every constraining key must be enforced by a registered check (constraint-enforced,
    checks/_enforcement.py: the spec package may not import the checks, so the rule comes in here)."""
    from conformance import spec
    from conformance.checks import enforcement_problems

    specs = specs_dir if specs_dir is not None else spec.default_specs_dir()
    return spec.lint_main(specs, extra_rules=(enforcement_problems,))


def list_checks(specs_dir: Path | None, *, as_json: bool) -> int:
    """``checks``: every registered check with the requirements it judges and the spec keys it enforces."""
    from conformance.checks import checks_main

    return checks_main(specs_dir, as_json=as_json)


def spec_coverage(specs_dir: Path | None) -> int:
    """``spec coverage``: the counts of ``specs_dir``; 1 when the specs have problems."""
    from conformance import spec

    return spec.coverage_main(specs_dir if specs_dir is not None else spec.default_specs_dir())


def emulate(args: argparse.Namespace) -> int:
    """``emulate``: serve the reference emulator until Ctrl-C or SIGTERM (the emulator reads its own
    options: conformance/emulator/_main.py)."""
    from conformance.emulator import emulate_main

    return emulate_main(args)


def analyze(args: argparse.Namespace) -> int:
    """``analyze CAPTURE``: judge a capture offline and write the report (conformance/capture)."""
    from conformance.capture import analyze_main

    return analyze_main(args)
