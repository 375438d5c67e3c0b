"""The report sub-commands of the CLI (``report``, ``diff``, ``baseline update``), dispatched here so
that cli.py holds only their argparse lines."""

from __future__ import annotations

import argparse
import sys


def report_command_main(args: argparse.Namespace) -> int:
    if args.command == "report":
        from conformance.reporting._regenerate import report_main

        return report_main(args)
    if args.command == "diff":
        from conformance.reporting._diff import diff_main

        return diff_main(args)
    if getattr(args, "baseline_command", None) == "update":
        from conformance.reporting._baseline_update import update_main

        return update_main(args)
    sys.stderr.write("meca-conformance: error: baseline needs a sub-command: update\n")
    return 2
