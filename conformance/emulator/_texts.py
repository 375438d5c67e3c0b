"""Descriptive texts of the robot's messages (chapter Tables 1 and 2), in ASCII.

§3.2: "Descriptive text is intended to provide information to the user and is subject to change without
prior notice ... you should rely solely on the four-digit code". The manual typesets quotes as ‘…’; the
emulator sends plain ASCII quotes because a non-ASCII byte is fatal to the vendor client (interop notes).
``{command}`` is replaced by the text of the offending command. A spec text (codes.yaml) replaces the
built-in one when it is plain ASCII without placeholders.
"""

from __future__ import annotations

BUILTIN_TEXTS: dict[int, str] = {
    1000: "Command buffer is full.",
    1001: "Empty command or command unrecognized. - Command: '{command}'",
    1002: "Syntax error, symbol missing. - Command: '{command}'",
    1003: "Argument error. - Command: '{command}'",
    1005: "The robot is not activated.",
    1006: "The robot is not homed.",
    1011: "The robot is in error.",
    1013: "Activation failed.",
    1016: "Destination pose out of reach for any configuration. - Command: '{command}'",
    1022: "Robot was not saving the program.",
    1025: "Impossible to reset the error. Please, power-cycle the robot.",
    1026: "Deactivation needed to execute the command. - Command: '{command}'",
    1027: "Simulation mode can only be enabled/disabled while the robot is deactivated.",
    1030: "Already saving.",
    1031: "Program saving aborted after receiving illegal command. - Command: '{command}'",
    1040: "Command failed.",
    1043: "The specified IO bank is not present on this robot",
    1044: "There is no vacuum module present on this robot.",
    2000: "Motors activated.",
    2002: "Homing done.",
    2004: "Motors deactivated.",
    2005: "The error was reset.",
    2006: "There was no error to reset.",
    2042: "Motion paused.",
    2043: "Motion resumed.",
    2044: "The motion was cleared.",
    2045: "The simulation mode is enabled.",
    2046: "The simulation mode is disabled.",
    2049: "Robot is in recovery mode",
    2050: "Robot is not in recovery mode",
    2052: "End of movement is enabled.",
    2053: "End of movement is disabled.",
    2054: "End of block is enabled.",
    2055: "End of block is disabled.",
    2060: "Start saving program.",
    2064: "Offline program looping is enabled.",
    2065: "Offline program looping is disabled.",
    2085: "Command successful: '{command}'.",
    2164: "Work zone configuration set successfully.",
    2166: "Workspace limits set successfully.",
    2168: "Tool sphere set successfully.",
    2178: "PStop2 configuration set successfully",
    2180: "Collision configuration set successfully.",
    2188: "Simulation mode configuration set successfully.",
    3001: "Another user is already connected, closing connection.",
    3003: "Command has reached the maximum length.",
    3004: "End of movement.",
    3005: "Error of motion.",
    3006: "Error of communication with drives",
    3009: "Robot initialization failed due to an internal error. Restart the robot.",
    3012: "End of block.",
    3013: "End of offline program.",
    3014: "Problem with saved program, save a new program.",
    3017: "No offline program saved.",
    3026: (
        "Robot's maintenance check has discovered a problem. Mecademic cannot guarantee correct movements. "
        "Please contact Mecademic."
    ),
    3027: "Internal error occurred.",
    3029: "Excessive torque error occurred",
    3036: "TCP dump capture stopped.",
    3037: "Pneumatic module error",
    3041: "Robot error due to imminent collision.",
    3042: "Detected failure in previous firmware update. Please re-install the firmware again.",
    3043: "Excessive communication errors with external tool.",
    3044: "Abnormal communication error with external port.",
    3045: "Imminent collision detected, robot will decelerate now.",
    3046: (
        "Power-supply detected a non-resettable power error. Please check power connection"
        " then power-cycle the robot"
    ),
    3047: (
        "Robot failed to mount drive. Please try to power-cycle the robot. If the problem"
        " persists contact Mecademic support."
    ),
    3049: "Robot error at work zone limit",
    3050: "A power lost error was detected, robot is going to shutdown",
}


def is_plain_text(text: str) -> bool:
    """ASCII, no placeholder, no template braces: safe to send as is."""
    return text.isascii() and "..." not in text and "{" not in text and "'" not in text and text.strip() != ""
