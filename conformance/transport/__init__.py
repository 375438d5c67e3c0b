"""The suite's only sockets: control, monitoring and stimulus channels, with deadlines and recording."""

from conformance.transport._channels import (
    DEFAULT_TIMEOUT,
    ControlChannel,
    DeadlineExceeded,
    LinkError,
    MessageMatch,
    MonitoringChannel,
    ReceivedMessage,
    StimulusChannel,
)

__all__ = [
    "DEFAULT_TIMEOUT",
    "ControlChannel",
    "DeadlineExceeded",
    "LinkError",
    "MessageMatch",
    "MonitoringChannel",
    "ReceivedMessage",
    "StimulusChannel",
]
