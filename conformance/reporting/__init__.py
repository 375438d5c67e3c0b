"""Reports of a run: report.json (with its JSON Schema), junit.xml, capture.pcap and the console."""

from conformance.reporting._console import ConsoleProgress, print_summary, summary_text
from conformance.reporting._coverage import WireTally, coverage, observed_codes, sent_command_names
from conformance.reporting._json import REPORT_SCHEMA_ID, build_report, report_schema, write_report_json
from conformance.reporting._junit import build_junit, write_junit
from conformance.reporting._pcap import CaptureWriter, write_pcap
from conformance.reporting._writer import CAPTURE_PCAP, JUNIT_XML, REPORT_JSON, ReportWriter

__all__ = [
    "CAPTURE_PCAP",
    "JUNIT_XML",
    "REPORT_JSON",
    "REPORT_SCHEMA_ID",
    "CaptureWriter",
    "ConsoleProgress",
    "ReportWriter",
    "WireTally",
    "build_junit",
    "build_report",
    "coverage",
    "observed_codes",
    "print_summary",
    "report_schema",
    "sent_command_names",
    "summary_text",
    "write_junit",
    "write_pcap",
    "write_report_json",
]
