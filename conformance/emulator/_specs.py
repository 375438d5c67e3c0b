"""What the emulator reads from the typed spec: data, never behaviour (architecture.md).

The emulator works on the :class:`~conformance.spec.SpecSet` that ``conformance.spec.load_specs()``
builds: commands are :class:`~conformance.spec.CommandSpec` entries, arguments
:class:`~conformance.spec.ArgSpec`, codes :class:`~conformance.spec.CodeSpec`, the robot profile a
:class:`~conformance.spec.RobotProfile`. :class:`EmulatedSpec` only adds what a robot needs to look
things up quickly (a command name in any letter case, the setter a Get* reads back) and turns profile
values into the kinematics types; it copies no spec entry. A spec directory that does not load stops
the emulator (:class:`SpecsNotLoaded`): there is no built-in copy of the specs to fall back on.
"""

from __future__ import annotations

from pathlib import Path

from conformance.emulator._kinematics import JointLimits, ScaraGeometry
from conformance.spec import CommandSpec, Range, RobotProfile, SpecError, SpecSet, load_specs, select_robot

#: Used when specs/protocol.yaml gives no framing.max_command_length (Table 1, 3003: not stated).
DEFAULT_MAX_COMMAND_LENGTH = 4096
#: Motion-queue capacity when the robot profile gives none (CY Table 14 FifoSpace: 13,000 commands).
DEFAULT_QUEUE_CAPACITY = 13000
#: Factory joint limits (facts §7, BT › Joint positions): θ1 ±140°, θ2 ±145°, d3 −102…0 mm, θ4 ±3600°.
DEFAULT_JOINT_LIMITS = JointLimits((-140.0, -145.0, -102.0, -3600.0), (140.0, 145.0, 0.0, 3600.0))
#: The joints of the emulated kinematics (_kinematics.py): a 4-axis SCARA θ1, θ2, d3, θ4. A profile
#: with another joint count cannot be emulated by it (SpecsNotLoaded says so).
EMULATED_JOINT_COUNT = 4
#: The monitoring interval when the profile gives none (RC › SetMonitoringInterval p. 207).
DEFAULT_MONITORING_INTERVAL = Range(min=0.001, max=1.0, default=0.015)
#: [2230] ends every monitoring cycle (Table 3): it is sent last, never as one of the periodic set.
END_OF_CYCLE = 2230


class SpecsNotLoaded(Exception):
    """The spec directory does not load; the emulator has no built-in copy of it to fall back on.

    ``str()`` is the one line the CLI prints after ``meca-conformance: error: ``:
    ``the specs do not load: <file>: <entry>: <rule>: <message>`` (the first problem found).
    """

    def __init__(self, detail: str, problems: tuple[object, ...] = ()) -> None:
        self.detail = detail
        self.problems = problems
        super().__init__(f"the specs do not load: {detail}")


def load_spec_set(specs_dir: Path | None, robot: str | None = None) -> SpecSet:
    """Load the specs through ``conformance.spec`` about the robot ``robot`` names (a model of
    ``specs/robots/`` or a profile file, ``--robot``; ``None``: the primary model); raise
    :class:`SpecsNotLoaded` when they do not load or the profile cannot be emulated."""
    try:
        specs = select_robot(load_specs(specs_dir), robot)
        if specs.robot.joint_count != EMULATED_JOINT_COUNT:
            raise SpecsNotLoaded(
                f"{specs.robot.source_file}: joint_order: robot-joints: the emulator's kinematics has "
                f"{EMULATED_JOINT_COUNT} joints (a SCARA θ1, θ2, d3, θ4), the profile "
                f"{specs.robot.joint_count}"
            )
        return specs
    except SpecError as error:
        raise SpecsNotLoaded(str(error), error.problems) from error
    except OSError as error:  # e.g. an unreadable file: no Problem to name, so name the path
        where = error.filename if error.filename is not None else specs_dir
        raise SpecsNotLoaded(f"{where}: -: file-missing: {error.strerror or error}") from error


class EmulatedSpec:
    """The loaded :class:`SpecSet` with the look-ups a robot makes on every command."""

    def __init__(self, specs: SpecSet) -> None:
        self.specs = specs
        self.profile: RobotProfile = specs.robot
        self._folded = {name.lower(): command for name, command in specs.commands.items()}
        setters: dict[str, CommandSpec] = {}
        for command in specs.commands.values():
            if command.readback is not None:
                setters.setdefault(command.readback.lower(), command)  # the first setter, in spec order
        self._setter_read_by = setters

    # -- commands.yaml -------------------------------------------------------------------------------
    def command(self, name: str) -> CommandSpec | None:
        """The entry of a command name; exact spelling first, then case-insensitively (errata I-48)."""
        command = self.specs.commands.get(name)
        return command if command is not None else self._folded.get(name.lower())

    def setter_read_by(self, getter: str) -> CommandSpec | None:
        """The setter whose ``readback`` is ``getter`` (the first one in commands.yaml)."""
        return self._setter_read_by.get(getter.lower())

    # -- codes.yaml ----------------------------------------------------------------------------------
    def code_text(self, code: int) -> str | None:
        """The descriptive text of a code (``payload.text``), or None when it has fields."""
        spec = self.specs.codes.get(code)
        return spec.payload.text if spec is not None and spec.payload.text else None

    def code_fields(self, code: int) -> tuple[str, ...]:
        """The payload fields of a code (``payload.fields``); () for a text payload or an unknown code."""
        spec = self.specs.codes.get(code)
        return spec.payload.fields if spec is not None else ()

    def default_periodic_codes(self) -> tuple[int, ...]:
        """The monitoring port's default periodic set: Table 3's rows ticked prd and not opt, [2230]
        aside (§3.1.2; MON-DEFAULT-PERIODIC; errata I-22 keeps 2228/2229 in it)."""
        return tuple(
            sorted(
                spec.code
                for spec in self.specs.codes.values()
                if spec.prd and not spec.opt and spec.code != END_OF_CYCLE
            )
        )

    # -- protocol.yaml -------------------------------------------------------------------------------
    def max_command_length(self) -> int:
        length = self.specs.protocol.framing.get("max_command_length")
        return length if isinstance(length, int) and length > 0 else DEFAULT_MAX_COMMAND_LENGTH

    # -- robots/<model>.yaml -------------------------------------------------------------------------
    def product_type(self) -> str:
        """GetProductType's answer (DR p. 251): the profile's ``product_type``, else its model name."""
        return self.profile.product_type or self.profile.model.upper()

    def banner_text(self, firmware: str) -> str:
        """The [3000] text (Table 2/3): the profile's ``banner.template`` with the firmware version,
        else the form the vendor client parses (model, one-digit revision, ' v' version)."""
        template = self.profile.node("banner.template")
        if isinstance(template, str) and "{version}" in template:
            return template.format(version=firmware)
        revision = self.profile.node("revision")
        return (
            f"Connected to {self.product_type()} R{revision if isinstance(revision, int) else 1} v{firmware}"
        )

    def joint_number_valid(self, joint: int) -> bool:
        """True for a joint number n of the joint-limit commands: 1 to the profile's joint count."""
        return 1 <= joint <= self.profile.joint_count

    def cartesian_commands(self) -> frozenset[str]:
        """The commands whose arguments are one pose (profile ``cartesian.commands``)."""
        form = self.profile.cartesian
        return form.commands if form is not None else frozenset()

    def joint_limits(self) -> JointLimits:
        """The factory joint limits of the profile (``joints``), the built-in ones where it is silent."""
        lower, upper = list(DEFAULT_JOINT_LIMITS.lower), list(DEFAULT_JOINT_LIMITS.upper)
        for index, key in enumerate(self.profile.joint_order[:EMULATED_JOINT_COUNT]):
            limits = self.profile.joints.get(key)
            if limits is not None and limits.min is not None:
                lower[index] = limits.min
            if limits is not None and limits.max is not None:
                upper[index] = limits.max
        return JointLimits((lower[0], lower[1], lower[2], lower[3]), (upper[0], upper[1], upper[2], upper[3]))

    def geometry(self) -> ScaraGeometry:
        base = ScaraGeometry()
        node = self.profile.geometry
        z0 = node.get("flange_z_at_d3_zero_mm", node.get("flange_z_at_zero_mm"))
        return ScaraGeometry(
            _number(node.get("link1_mm"), base.link1_mm),
            _number(node.get("link2_mm"), base.link2_mm),
            _number(z0, base.flange_z_at_zero_mm),
        )

    def monitoring_interval(self) -> Range:
        return self.profile.monitoring.get("interval") or DEFAULT_MONITORING_INTERVAL

    def queue_capacity(self) -> int:
        """Motion-queue capacity (profile ``queue.capacity``; CY Table 14 FifoSpace; Table 1 [1000])."""
        return _capacity(self.profile.node("queue.capacity"))

    def program_capacity(self) -> int:
        """Commands in one offline program (profile ``offline_programs.max_commands``; Table 1 [1029])."""
        return _capacity(self.profile.node("offline_programs.max_commands"))


def _number(value: object, fallback: float) -> float:
    return float(value) if isinstance(value, int | float) and not isinstance(value, bool) else fallback


def _capacity(value: object) -> int:
    return int(value) if isinstance(value, int | float) and value > 0 else DEFAULT_QUEUE_CAPACITY
