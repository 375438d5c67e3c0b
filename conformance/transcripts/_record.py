"""The transcript of a failed case, built from what the Recorder captured during it (pure).

It sends what the case sent, byte for byte, on connections named after the recorded ones, drives the
same stimuli, and expects what a conformant robot must answer: the codes the endpoint sent, except that
where a deviation names what was expected (its ``expected`` and ``observed`` texts carry codes) the
expected code replaces the wrong one, or is added where nothing came. On a monitoring connection the
codes of the state changes and events that came after something was sent or stimulated are expected,
each once and in any order (their count and order depend on timing); periodic data and the state sent
on connection are not (they differ from run to run and between endpoints, MON-STATE-ON-CONNECT-SET).
A transcript that sends a motion command needs motion, like the case did. Replayed by
``meca-conformance replay`` against the same or another endpoint, without the seed or the suite.
"""

from __future__ import annotations

import re
from collections.abc import Collection, Sequence
from typing import Any

from conformance.checks import Deviation
from conformance.engine import MotionGuard, MotionNotAllowed
from conformance.protocol import Frame, FrameDecoder, parse_message
from conformance.transcript import TranscriptEntry

_CODE = re.compile(r"\[(\d{4})\]")
_SAFE_ID = re.compile(r"[^A-Za-z0-9._-]+")
#: An expect waits this long unless the case itself waited longer for the reply.
_DEFAULT_WITHIN_S = 5.0


def transcript_file_name(case_id: str) -> str:
    """``transcripts/<case-id>.yaml`` with the characters a file name cannot hold replaced."""
    return f"transcripts/{_SAFE_ID.sub('_', case_id)}.yaml"


def _codes(text: str) -> list[int]:
    return [int(code) for code in _CODE.findall(text)]


def _command_name(requirement: str) -> str | None:
    return requirement[4:] if requirement.startswith("CMD-") else None


class _Builder:
    def __init__(self, start: float, periodic_codes: Collection[int] = frozenset()) -> None:
        self.start = start
        self.periodic_codes = frozenset(periodic_codes)
        self.triggered: set[str] = set()  # monitoring connections past their state on connection
        self.steps: list[dict[str, Any]] = []
        self.names: dict[tuple[str, int], str] = {}
        self.decoders: dict[str, FrameDecoder] = {}
        self.pending: dict[str, dict[str, Any]] = {}  # connection name -> open expect step
        self.last_send: dict[str, float] = {}

    def at(self, entry: TranscriptEntry) -> float:
        return round(max(0.0, entry.time - self.start), 4)

    def name(self, entry: TranscriptEntry) -> str:
        key = (entry.channel, entry.connection)
        if key not in self.names:
            taken = sum(1 for channel, _c in self.names if channel == entry.channel)
            name = entry.channel if taken == 0 else f"{entry.channel}-{taken + 1}"
            self.names[key] = name
            self.decoders[name] = FrameDecoder()
            if entry.direction != "open":  # opened before the case (the shared session): open it now
                self.steps.append({"connect": name, "port": entry.channel, "at": self.at(entry)})
        return self.names[key]

    def flush(self, *, trigger: bool = False) -> None:
        """A new step: what comes next goes to a new expect per connection. ``trigger``: something was
        sent or stimulated, so what the monitoring connections get next answers it."""
        self.pending.clear()
        if trigger:
            self.triggered.update(name for name in self.decoders if name.startswith("monitor"))

    def add(self, entry: TranscriptEntry) -> None:
        if entry.channel == "stimulus":
            if entry.direction == "tx":
                self.flush(trigger=True)
                text = entry.data.decode("latin-1").strip("\r\n\x00 ")
                self.steps.append({"stimulus": text, "at": self.at(entry)})
            return
        new = (entry.channel, entry.connection) not in self.names
        name = self.name(entry)
        if entry.direction == "open":
            if new:
                self.flush()
                self.steps.append({"connect": name, "port": entry.channel, "at": self.at(entry)})
        elif entry.direction == "tx":
            self.flush(trigger=True)
            self.steps.append({"raw": entry.data.decode("latin-1"), "conn": name, "at": self.at(entry)})
            self.last_send[name] = entry.time
        elif entry.direction == "rx":
            for frame in self.decoders[name].feed(entry.data):
                if isinstance(frame, Frame):
                    self.received(name, entry, frame.data)
        elif entry.direction in ("eof", "reset"):
            self.expect(name, entry)["expect"]["closed"] = True
            self.pending.pop(name, None)
        elif entry.direction == "close":
            self.flush()
            self.steps.append({"close": name, "at": self.at(entry)})

    def expect(self, name: str, entry: TranscriptEntry) -> dict[str, Any]:
        step = self.pending.get(name)
        if step is None:
            step = {"expect": {"conn": name, "messages": []}, "at": self.at(entry)}
            self.pending[name] = step
            self.steps.append(step)
        return step

    def received(self, name: str, entry: TranscriptEntry, data: bytes) -> None:
        message = parse_message(data).message
        if message is None:
            return
        shown = data.decode("latin-1")
        if name.startswith("monitor"):
            if name not in self.triggered or message.code in self.periodic_codes:
                return
            step = self.expect(name, entry)
            messages = step["expect"]["messages"]
            if not messages:
                messages.append({"any_order": []})
            group = messages[0]["any_order"]
            if all(item["code"] != message.code for item in group):
                group.append({"code": message.code, "received": shown})
        else:
            step = self.expect(name, entry)
            step["expect"]["messages"].append({"code": message.code, "received": shown})
        waited = entry.time - self.last_send.get(name, entry.time)
        if waited > _DEFAULT_WITHIN_S * 0.8:
            step["expect"]["within"] = round(min(120.0, max(step["expect"].get("within", 0), waited * 2)), 1)


def _apply(steps: list[dict[str, Any]], deviation: Deviation) -> None:
    """Make the expectation the deviation names the one the replay checks (see the module doc)."""
    expected = _codes(deviation.expected)
    if not expected:
        return
    wrong = set(_codes(deviation.observed)) - set(expected)
    replaced = False
    for step in steps:
        for message in step.get("expect", {}).get("messages", []):
            if message.get("code") in wrong:  # a monitoring step's any_order group has no code
                message["received"] = f"{message.get('received', '')} (deviation: {deviation.message})"
                message["code"] = expected[0]
                message["requirement"] = deviation.requirement
                replaced = True
    if replaced:
        return
    command = _command_name(deviation.requirement)
    target: int | None = None
    for index, step in enumerate(steps):
        raw = step.get("raw")
        if isinstance(raw, str) and step.get("conn", "").startswith("control"):
            if target is None or (command is not None and command.lower() in raw.lower()):
                target = index
    if target is None:
        return
    conn = steps[target].get("conn", "control")
    insert = {"expect": {"conn": conn, "messages": []}}
    follower = steps[target + 1] if target + 1 < len(steps) else None
    if follower is not None and follower.get("expect", {}).get("conn") == conn:
        insert = follower
    else:
        steps.insert(target + 1, insert)
    present = {m.get("code") for m in insert["expect"]["messages"]}
    for code in expected:
        if code not in present:
            insert["expect"]["messages"].insert(0, {"code": code, "requirement": deviation.requirement})


def _sends_motion(steps: Sequence[dict[str, Any]], motion_commands: Collection[str]) -> bool:
    """Whether a step sends a command the motion guard would hold back (the guard's own reading)."""
    guard = MotionGuard(motion_commands, allowed=False)
    for step in steps:
        raw = step.get("raw")
        if isinstance(raw, str) and step.get("conn", "").startswith("control"):
            try:
                guard.check(raw.encode("latin-1"))
            except MotionNotAllowed:
                return True
    return False


def failing_case_transcript(
    case_id: str,
    title: str,
    requirements: Sequence[str],
    section: str,
    entries: Sequence[TranscriptEntry],
    deviations: Sequence[Deviation],
    reason: str = "",
    *,
    motion_commands: Collection[str] = frozenset(),
    periodic_codes: Collection[int] = frozenset(),
) -> dict[str, Any]:
    """The transcript document (see :func:`conformance.transcripts.dump_transcript`) of a failed case.

    ``motion_commands`` are the names the motion guard holds back (a transcript sending one needs
    motion); ``periodic_codes`` the monitoring codes sent every cycle (never expected).
    """
    start = entries[0].time if entries else 0.0
    builder = _Builder(start, periodic_codes)
    for entry in entries:
        builder.add(entry)
    steps = [
        s
        for s in builder.steps
        if not ("expect" in s and not s["expect"].get("messages") and not s["expect"].get("closed"))
    ]
    for deviation in deviations:
        _apply(steps, deviation)
    steps = [
        s
        for s in steps
        if not ("expect" in s and not s["expect"].get("messages") and not s["expect"].get("closed"))
    ]
    needs = ["motion"] if _sends_motion(steps, motion_commands) else []
    needs += ["stimulus"] if any("stimulus" in s for s in steps) else []
    if not steps:
        steps = [{"connect": "control", "port": "control"}]
    safe = _SAFE_ID.sub("_", case_id)
    document: dict[str, Any] = {
        "transcript": 1,
        "id": f"TX-{safe}" if not safe.startswith("TX-") else safe,
        "title": f"Reproduction of case {case_id}: {title}",
        "description": "Written by meca-conformance from the bytes the case sent and received. "
        + (f"Outcome: {reason}. " if reason else "")
        + " ".join(
            f"Deviation on {d.requirement}: expected {d.expected}; observed {d.observed}." for d in deviations
        ),
        "requirements": list(requirements) or [case_id],
        "section": section or "3",
        "robot": "mcs500",
        "source": {"case": case_id, "entries": len(entries)},
    }
    if needs:
        document["needs"] = needs
    document["steps"] = steps
    return document
