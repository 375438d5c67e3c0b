"""The robot's settings: what each Set* last received, what is in force, and what survives a reboot.

§3.1.5: motion-command settings return to their defaults at boot and at every deactivation, robot-control
settings at boot only, persistent ones are kept on the SD card. commands.yaml gives each setter its
``default`` and ``persistence``; the DR chapter says a query returns "the most recently received" value,
while a queued setter is in force only once the queue reaches it (``active``).
"""

from __future__ import annotations

from conformance.emulator._arguments import TEXT_TYPES, Value, as_value, default_values
from conformance.emulator._specs import EmulatedSpec
from conformance.emulator._state_store import JsonValue, StateStore
from conformance.protocol import parse_float

#: Defaults commands.yaml does not state (not a copy of it: the emulator's own choices where it is silent).
#: SetConf / SetConfTurn: the spec's default is ``*`` (automatic selection, DR › GetConf p. 232, GetConfTurn
#: p. 233); which configuration is in force when SetAutoConf(0) comes without a SetConf is not stated:
#: elbow 1 and turn 0. SetPayload: the spec states m = 0 only (commands.yaml notes: "the default centre
#: of mass is not stated", RC › SetPayload): the centre of mass is taken as 0,0,0 in the FRF.
UNSTATED_DEFAULTS: dict[str, tuple[Value, ...]] = {
    "SetConf": (1,),
    "SetConfTurn": (0,),
    "SetPayload": (0.0, 0.0, 0.0, 0.0),
}
#: commands.yaml ``persistence`` classes that the settings store keeps (§3.1.5).
PERSISTENCE_CLASSES = frozenset({"persistent", "boot", "deactivation"})


class Settings:
    """Every setter's values, by setter name (``SetJointVel`` → ``(25,)``)."""

    def __init__(self, spec: EmulatedSpec, store: StateStore) -> None:
        self.spec = spec
        self.store = store
        #: As last received (what a Get* reads back).
        self.received: dict[str, tuple[Value, ...]] = {}
        #: In force for the motion being executed (a queued setter applies when dequeued).
        self.in_force: dict[str, tuple[Value, ...]] = {}

    def boot(self) -> None:
        """Power-on: defaults for every boot and deactivation setting, persistent ones restored."""
        self.received = {name: self.stored_or_default(name) for name in self.names()}
        self.in_force = dict(self.received)

    def names(self) -> list[str]:
        """Every setter with a default in commands.yaml (the only source of defaults)."""
        return [
            command.name
            for command in self.spec.specs.commands.values()
            if command.default is not None and command.name.startswith(("Set", "Enable"))
        ]

    def default_of(self, name: str) -> tuple[Value, ...]:
        """commands.yaml ``default`` when it gives a value of the right type for every argument; else
        the emulator's choice where the spec leaves a value unstated (``UNSTATED_DEFAULTS``); else none."""
        command = self.spec.command(name)
        if command is None:
            return ()
        values = tuple(as_value(v) for v in default_values(command) or ())
        usable = tuple(v for v in values if v is not None)
        textual = any(a.type.lower() in TEXT_TYPES for a in command.args)
        typed = len(usable) == len(values) and (textual or not any(isinstance(v, str) for v in usable))
        complete = not command.args or len(usable) == len(command.args)
        if usable and typed and (complete or name not in UNSTATED_DEFAULTS):
            return usable
        return UNSTATED_DEFAULTS.get(name, ())

    def persistence_of(self, name: str) -> str:
        """commands.yaml ``persistence`` (§3.1.5): persistent, boot, deactivation or none."""
        command = self.spec.command(name)
        if command is not None and command.persistence in PERSISTENCE_CLASSES:
            return command.persistence
        return "none"

    def stored_or_default(self, name: str) -> tuple[Value, ...]:
        if self.persistence_of(name) == "persistent":
            stored = self.store.get(f"setting.{name}")
            if isinstance(stored, list):
                values = tuple(as_value(v) for v in stored)
                if all(v is not None for v in values):
                    return tuple(v for v in values if v is not None)
        return self.default_of(name)

    def store_values(self, name: str, values: tuple[Value, ...], *, in_force: bool = True) -> None:
        """Record a setting as received (what Get* reads back); persistent ones go to the SD card."""
        self.received[name] = values
        if in_force:
            self.in_force[name] = values
        if self.persistence_of(name) == "persistent":
            as_json: list[JsonValue] = list(values)
            self.store.set(f"setting.{name}", as_json)

    def apply(self, name: str, values: tuple[Value, ...]) -> None:
        """A queued setter reached by the queue: its values are now in force."""
        self.in_force[name] = values

    def value(self, name: str) -> tuple[Value, ...]:
        """The setting as last received (DR chapter: queries return the most recently received Set*)."""
        return self.received.get(name) or self.default_of(name)

    def active(self, name: str) -> tuple[Value, ...]:
        """The setting in force for the motion being executed (queued setters apply when dequeued)."""
        return self.in_force.get(name) or self.value(name)

    def number(self, name: str, index: int = 0) -> float:
        return _number(self.value(name), index)

    def active_number(self, name: str, index: int = 0) -> float:
        return _number(self.active(name), index)

    def reset_deactivation_settings(self) -> None:
        """DeactivateRobot (RC p. 195) and §3.1.5: motion-command settings return to their defaults."""
        for name in list(self.received):
            if self.persistence_of(name) == "deactivation":
                self.received[name] = self.default_of(name)
                self.in_force[name] = self.received[name]


def _number(values: tuple[Value, ...], index: int) -> float:
    value = values[index] if index < len(values) else 0.0
    return float(value) if not isinstance(value, str) else float(parse_float(value) or 0.0)
