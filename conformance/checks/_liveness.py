"""Checks on an endpoint that stays silent or refuses a port while it is alive (README, "Deviating
endpoints"): the suite never blames the endpoint for the link's failure, so each takes what the liveness
probe found (``alive``: what a fresh connection or GetStatusRobot() got; ``None``: nothing)."""

from __future__ import annotations

from conformance.checks._findings import Deviation, Finding
from conformance.checks._registry import check


@check(judges=("PROTO-*", "CMD-*", "CODE-*", "MON-*", "SEQ-*", "TX-*"))
def silence_while_alive(requirement: str, awaited: str, timeout_s: float, alive: str | None) -> list[Finding]:
    """A message the spec requires that does not come before its deadline is a deviation on the
    requirement that asked for it, when the endpoint still answers a liveness probe.

    Every reply and event the chapter documents is sent by the robot (§3.2: "responses and messages
    from the robot"); an endpoint that answers a probe but not the command was alive and silent. One that
    answers nothing is the link's failure (``alive`` None): never judged here.
    """
    if alive is None:
        return []
    return [
        Deviation(
            requirement=requirement,
            expected=f"{awaited} within {timeout_s:g} s",
            observed=f"nothing came; the endpoint is alive: {alive}",
            message=f"expected {awaited} within {timeout_s:g} s; nothing came; the endpoint answered the "
            "liveness probe",
        )
    ]


@check(judges=("PROTO-MONITOR-PORT",), enforces=("protocol.ports@monitoring",))
def monitoring_port_served(port: int, error: str, alive: str | None) -> list[Finding]:
    """The monitoring port accepts connections while the control port answers.

    §3.1.2: the robot serves monitoring connections on port 10001 (several at a time); refusing them
    while the control port answers is the endpoint's deviation. Neither port answering (``alive`` None)
    is the link's failure, never judged here.
    """
    if alive is None:
        return []
    return [
        Deviation(
            requirement="PROTO-MONITOR-PORT",
            expected=f"a connection to the monitoring port {port}",
            observed=f"{error}; yet the endpoint is alive: {alive}",
            message="the monitoring port refuses connections while the control port answers",
        )
    ]
