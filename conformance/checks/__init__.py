"""Named, registered, pure checks: spec objects and observed messages in, deviations and notes out.

Checks never import the transport, Hypothesis or pytest, so a transcript or a capture can be re-judged
offline with the same verdicts (architecture.md). ``registered_checks()`` lists them by name with the
property each verifies; ``select_checks`` picks some by name or glob.
"""

from conformance.checks._findings import Deviation, Finding, Note, locate, merge_findings
from conformance.checks._messages import (
    message_framing,
    message_grammar,
    no_blanks_on_monitoring_port,
    payload_conforms,
    sent_on_documented_port,
)
from conformance.checks._monitoring import (
    cycle_timestamps,
    enabled_set_reported,
    end_of_cycle_last,
    monitoring_period_conformance,
    periodic_codes,
    periodic_set_conformance,
    split_cycles,
    timestamps_monotonic,
)
from conformance.checks._motion import checkpoint_reported, eob_eom_conformance, position_reached
from conformance.checks._observed import (
    CONTROL,
    MONITORING,
    Observed,
    ObservedMessage,
    messages_of,
    observe_stream,
    port_name,
)
from conformance.checks._registry import (
    Check,
    UnknownCheck,
    check,
    check_enabled,
    check_names,
    check_selection,
    registered_checks,
    select_checks,
)
from conformance.checks._replies import (
    alternate_codes,
    banner_received,
    equivalent_reply,
    error_mode_entered,
    generic_codes,
    invalid_argument_rejected,
    is_for_mcs500,
    overlong_command_rejected,
    precondition_refusal,
    refused_in_error_mode,
    reply_code_documented,
    second_control_connection_refused,
    syntax_error_rejected,
    unknown_command_rejected,
    variant_handled,
)
from conformance.checks._requirements import PROTOCOL_RULES, Rule, soften_open
from conformance.checks._sequences import (
    ExpectedMessage,
    sequence_connection_closed,
    sequence_motion_stopped,
    sequence_step_conformance,
)
from conformance.checks._settings import setting_value_conforms
from conformance.checks._status import (
    STATUS_FIELDS,
    status_after_command,
    status_change_announced,
    status_values,
)
from conformance.checks._values import first_int, floats_of, timestamp_of, values_of

__all__ = [
    "CONTROL",
    "MONITORING",
    "PROTOCOL_RULES",
    "STATUS_FIELDS",
    "Check",
    "Deviation",
    "ExpectedMessage",
    "Finding",
    "Note",
    "Observed",
    "ObservedMessage",
    "Rule",
    "UnknownCheck",
    "alternate_codes",
    "banner_received",
    "check",
    "check_enabled",
    "check_names",
    "check_selection",
    "checkpoint_reported",
    "cycle_timestamps",
    "enabled_set_reported",
    "end_of_cycle_last",
    "eob_eom_conformance",
    "equivalent_reply",
    "error_mode_entered",
    "first_int",
    "floats_of",
    "generic_codes",
    "invalid_argument_rejected",
    "is_for_mcs500",
    "locate",
    "merge_findings",
    "message_framing",
    "message_grammar",
    "messages_of",
    "monitoring_period_conformance",
    "no_blanks_on_monitoring_port",
    "observe_stream",
    "overlong_command_rejected",
    "payload_conforms",
    "periodic_codes",
    "periodic_set_conformance",
    "port_name",
    "position_reached",
    "precondition_refusal",
    "refused_in_error_mode",
    "registered_checks",
    "reply_code_documented",
    "second_control_connection_refused",
    "select_checks",
    "sent_on_documented_port",
    "sequence_connection_closed",
    "sequence_motion_stopped",
    "sequence_step_conformance",
    "setting_value_conforms",
    "soften_open",
    "split_cycles",
    "status_after_command",
    "status_change_announced",
    "status_values",
    "syntax_error_rejected",
    "timestamp_of",
    "timestamps_monotonic",
    "unknown_command_rejected",
    "values_of",
    "variant_handled",
]
