"""The closed vocabularies of the spec files (docs/contracts.md, "Spec files").

The JSON Schemas in ``specs/schema/`` repeat these lists as enums, so that an editor can check a YAML
file on its own; ``tests/spec`` proves that each schema enum equals the tuple here.
"""

from __future__ import annotations

# The three tables of the chapter: Table 1 error messages (§3.2.1), Table 2 command responses (§3.2.2),
# Table 3 monitoring port messages (§3.2.3).
TABLES = ("error", "response", "monitoring")

# One type per return value; the same names as conformance.protocol.FieldType's values.
FIELD_TYPES = ("int", "float", "timestamp", "text", "string", "conf", "json")

PORTS = ("control", "monitoring")

# error_mode of a code: whether it puts the robot in error mode (§3.2.1, §3.3.1).
ERROR_MODES = ("enters", "none", "reports", "not-stated", "not-resettable")

ROBOT_MODELS = ("mcs500", "meca500")

# §3.1.4 lists the categories; "configuration" is the manual's chapter of persistent settings (CC).
CATEGORIES = ("motion", "control", "data", "realtime", "workzone", "accessory", "variables", "configuration")

# §3.1.4: queued commands go to the FIFO motion queue, instantaneous ones run on receipt.
EXECUTIONS = ("queued", "instantaneous")

# §3.1.5: defaults reload at boot; motion settings also at deactivation; persistent ones survive reboots.
PERSISTENCES = ("persistent", "boot", "deactivation", "none")

REQUIRES = ("activated", "deactivated", "not-in-error", "module-present", "any")

REQUIREMENT_KINDS = ("must", "open")

# The seven fields of [2007][as, hs, sm, es, pm, eob, eom] (RT › GetStatusRobot, p. 288).
STATUS_FIELDS = ("as", "hs", "sm", "es", "pm", "eob", "eom")

# The sub-sections of §3.3 "Management of errors and safety stops"; each needs a safety sequence.
SAFETY_SECTIONS = tuple(f"3.3.{number}" for number in range(1, 12))

# The stimulus-port commands of docs/contracts.md ("Stimulus port"): the first word of a step's stimulus.
STIMULUS_COMMANDS = (
    "estop",
    "pstop1",
    "pstop2",
    "reset",
    "enabling-device",
    "operation-mode",
    "voltage-fluctuation",
    "reboot",
    "redundancy-fault",
    "standstill-fault",
    "minor-error",
    "fault",
    "torque-limit",
    "drop-connection",
    "drive-overload",
    "hard-deceleration",
    "firmware-upgrade",
    "mastering-lost",
    "tool-firmware-outdated",
    "variable-store-fault",
    "status",
)

# What a sequence may need from the run (docs/contracts.md, Engine: Case.needs).
NEEDS_PLAIN = ("motion", "stimulus", "deactivation")
