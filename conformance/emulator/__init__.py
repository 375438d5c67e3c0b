"""Reference MCS500 emulator: the TCP/Text API on a control, a monitoring and a stimulus port.

It imports only :mod:`conformance.protocol` (the shared codec) and spec *data* through
:mod:`conformance.spec`; it never imports the checks, the engine or the suite (architecture.md: a wrong
shared model would pass its own emulator).

In-process use::

    with EmulatorThread(EmulatorConfig()) as emu:          # ports bound on 127.0.0.1, port 0 = free
        sock = socket.create_connection(("127.0.0.1", emu.control_port))

Hooks for mutants (``tests/mutants``): every behaviour the suite judges is one overridable method.
Subclass and plug the class in through ``EmulatorConfig(robot_class=..., monitoring_class=...,
emulator_class=...)``:

=============================================  =====================================================
behaviour                                      override
=============================================  =====================================================
one command's reply / validation               ``Robot.cmd_<Name>(invocation)`` (e.g. ``cmd_GetJointVel``,
                                               ``cmd_SetCheckpoint``); data requests of stored settings
                                               go through ``Robot.setting_request``
what a queued command does when executed       ``Robot.run_<Name>(item, now)`` (``run_MoveJoints`` …)
argument checks (1003), preconditions          ``Robot.validate_arguments``, ``Robot.check_preconditions``
(1005/1011/1026/1043/1044), 6-value forms      ``Robot.normalize_arguments``
unknown/syntax/too-long replies                ``Robot.handle_text``, ``handle_malformed``,
                                               ``handle_too_long``
message encoding, number text, texts           ``Robot.format_message``, ``format_value``, ``text_for``
status message [2007]                          ``Robot.status_fields``, ``publish_status``
checkpoint reporting                           ``Robot.checkpoint_reached``, ``checkpoint_discarded``
EOB / EOM                                      ``Robot.update_motion_flags``
error-mode entry                               ``Robot.enter_error_mode``
safety stops                                   ``Robot.stimulus_<name>``, ``power_off_stop``,
                                               ``set_safety_state``, ``connection_dropped_stop``
connection watchdog                            ``Robot.cmd_ConnectionWatchdog``, ``watchdog_expired``
banner / state on connection                   ``Robot.banner_text``, ``connection_state_messages``
monitoring cycle: periodic set, period         ``Robot.periodic_codes``, ``periodic_messages``,
                                               ``monitoring_period``; ``MonitoringCycle.cycle_bytes``,
                                               ``period``, ``next_deadline``
second control connection                      ``Emulator.admit_control_connection``,
                                               ``refuse_control_connection``
=============================================  =====================================================

Emulator choices where the sources are silent (each noted at its code): the power-on state has no
pending reboot stop (3083 = 0; the ``reboot`` stimulus leaves it at 2); blending is not modelled; a
stop decelerates instantly; ``hs`` follows ``as``; commands on the monitoring port are ignored.

The specs are the single source of every command fact (execution, persistence, preconditions, arguments,
defaults, replies): when they do not load, ``Emulator``/``EmulatorThread`` raise :class:`SpecsNotLoaded`
and ``meca-conformance emulate`` prints one line and exits 2; there is no built-in copy to fall back on.
"""

from conformance.emulator._catalog import Catalog, CommandRule, SpecsNotLoaded, load_catalog
from conformance.emulator._config import DEFAULT_FIRMWARE, EmulatorConfig
from conformance.emulator._handlers import Robot
from conformance.emulator._kinematics import Kinematics, Pose, ScaraGeometry
from conformance.emulator._main import emulate_main
from conformance.emulator._monitoring import MonitoringCycle
from conformance.emulator._robot import CommandRefused, Invocation, MotionFault, QueuedCommand, RobotCore
from conformance.emulator._server import Emulator
from conformance.emulator._stimulus import StimulusHandler
from conformance.emulator._thread import EmulatorThread

__all__ = [
    "DEFAULT_FIRMWARE",
    "Catalog",
    "CommandRefused",
    "CommandRule",
    "Emulator",
    "EmulatorConfig",
    "EmulatorThread",
    "Invocation",
    "Kinematics",
    "MonitoringCycle",
    "MotionFault",
    "Pose",
    "QueuedCommand",
    "Robot",
    "RobotCore",
    "ScaraGeometry",
    "SpecsNotLoaded",
    "StimulusHandler",
    "emulate_main",
    "load_catalog",
]
