"""Benchmark of the generated cases (not a test; performance goals live here).

Runs ``meca-conformance run`` against the bundled emulator once without the generated cases
(``--select 'not GEN-*'``, the reference) and then once per seed with everything, one subprocess each,
and prints per run: wall time, the run's own duration, exit code, deviations, errors, and the examples
the generated cases ran (report.json ``cases[].examples``). Goals (issue 12): every seed exits 0 with
zero deviations; the generated cases add at most ~10 s to the standard run.

    python3 bench/generated_seeds.py [--seeds 20] [--first 0] [--profile quick|standard|thorough]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[1]


def run(profile: str, seed: int | None, report_dir: Path) -> dict[str, Any]:
    """One run in its own process; what its report says."""
    command = [
        sys.executable,
        "-m",
        "conformance",
        "run",
        "--profile",
        profile,
        "--report-dir",
        str(report_dir),
    ]
    command += ["--select", "not GEN-*"] if seed is None else ["--seed", str(seed)]
    env = dict(os.environ, PYTHONPATH=str(REPO) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    started = time.monotonic()
    finished = subprocess.run(command, cwd=REPO, env=env, capture_output=True, text=True, check=False)
    wall = time.monotonic() - started
    report = json.loads((report_dir / "report.json").read_text(encoding="utf-8"))
    cases = report["cases"]
    generated = [case for case in cases if case["id"].startswith("GEN-")]
    return {
        "wall": wall,
        "duration": report["suite"]["duration_s"],
        "exit": finished.returncode,
        "deviations": report["summary"]["deviations"],
        "errors": report["summary"]["errors"],
        "generated_s": sum(case["duration_s"] for case in generated),
        "examples": sum(case["examples"] or 0 for case in generated),
        "failed": [case["id"] for case in cases if case["outcome"] in ("deviation", "error")],
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0] if __doc__ else None)
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--first", type=int, default=0, help="the first seed")
    parser.add_argument("--profile", choices=["quick", "standard", "thorough"], default="standard")
    args = parser.parse_args()
    header = (
        f"{'run':<14}{'wall s':>8}{'run s':>8}{'GEN s':>8}{'examples':>10}{'exit':>6}{'dev':>5}{'err':>5}"
    )
    print(f"profile {args.profile}\n{header}")
    bad = 0
    with tempfile.TemporaryDirectory(prefix="meca-generated-") as scratch:
        seeds: list[int | None] = [None, *range(args.first, args.first + args.seeds)]
        for seed in seeds:
            result = run(args.profile, seed, Path(scratch) / f"seed-{seed}")
            name = "fixed only" if seed is None else f"seed {seed}"
            print(
                f"{name:<14}{result['wall']:>8.1f}{result['duration']:>8.1f}{result['generated_s']:>8.1f}"
                f"{result['examples']:>10}{result['exit']:>6}{result['deviations']:>5}{result['errors']:>5}"
                + (f"  {', '.join(result['failed'])}" if result["failed"] else "")
            )
            bad += int(result["exit"] != 0)
    print(f"{bad} run(s) did not exit 0")
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
