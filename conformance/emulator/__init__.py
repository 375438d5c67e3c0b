"""Reference MCS500 emulator: the TCP/Text API on a control, a monitoring and a stimulus port.

It imports only :mod:`conformance.protocol` (the shared codec) and spec *data* through
:mod:`conformance.spec`; it never imports the checks, the engine or the suite (architecture.md: a wrong
shared model would pass its own emulator).

In-process use::

    with EmulatorThread(EmulatorConfig()) as emu:          # ports bound on 127.0.0.1, port 0 = free
        sock = socket.create_connection(("127.0.0.1", emu.control_port))

The robot is made of parts with one job each, owned by :class:`RobotCore`: ``robot.settings``
(:class:`Settings`: what each Set* last received, what is in force, what persists), ``robot.motion``
(:class:`MotionQueue`: the FIFO of queued commands, pause, clear, checkpoints), ``robot.safety``
(:class:`Safety`: safety stops, error mode, recovery, the stimuli), ``robot.monitoring``
(:class:`MonitoringContent`: what the monitoring port streams) and ``robot.connections``
(:class:`Connections`: the control-port copy, the watchdog, the banner). The spec is the typed
:class:`~conformance.spec.SpecSet` (``robot.spec``, an :class:`EmulatedSpec`); a plain getter or setter
needs no code: :meth:`Robot.plain_command` answers it from its commands.yaml entry.

Hooks for mutants (``tests/mutants``): every behaviour the suite judges is one overridable method, of the
robot or of one of its parts. Subclass and plug the class in through ``EmulatorConfig(robot_class=...,
monitoring_class=..., emulator_class=...)``; a part is replaced by a class attribute of the robot
subclass (``safety_class``, ``motion_class``, ``settings_class``, ``monitoring_class``,
``connections_class``):

=============================================  =====================================================
behaviour                                      override
=============================================  =====================================================
one command's reply / validation               ``Robot.cmd_<Name>(invocation)`` (e.g. ``cmd_SetRecoveryMode``,
                                               ``cmd_SetRealTimeMonitoring``); plain getters and setters
                                               go through ``Robot.plain_command`` and ``reply_code``
what a queued command does when executed       ``Robot.run_<Name>(item, now)`` (``run_MoveJoints`` …)
argument checks (1003), preconditions          ``Robot.validate_arguments``, ``Robot.check_preconditions``
(1005/1011/1024/1026/1043/1044), 6-value forms ``Robot.normalize_arguments``
unknown/syntax/too-long replies                ``Robot.handle_text``, ``handle_malformed``,
                                               ``handle_too_long``
message encoding, number text, texts           ``Robot.format_message``, ``format_value``, ``text_for``
status message [2007]                          ``Robot.status_fields``, ``publish_status``
checkpoint reporting                           ``MotionQueue.checkpoint_reached``, ``checkpoint_discarded``
EOB / EOM                                      ``MotionQueue.update_motion_flags``
settings: defaults, persistence, reset         ``Settings.default_of``, ``stored_or_default``,
                                               ``reset_deactivation_settings``
error-mode entry                               ``Safety.enter_error_mode``
safety stops                                   ``Safety.stimulus_<name>``, ``power_off_stop``,
                                               ``set_safety_state``, ``connection_dropped_stop``,
                                               ``pstop2_clears_motion``, ``activation_blocked``
connection watchdog                            ``Robot.cmd_ConnectionWatchdog``,
                                               ``Connections.watchdog_expired``
banner / state on connection                   ``Connections.banner_text``,
                                               ``MonitoringContent.connection_state_messages``
monitoring cycle: periodic set, period         ``MonitoringContent.periodic_codes``, ``periodic_messages``,
                                               ``period``; ``MonitoringCycle.cycle_bytes``, ``period``,
                                               ``next_deadline``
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

from conformance.emulator._config import DEFAULT_FIRMWARE, EmulatorConfig
from conformance.emulator._connections import Connections
from conformance.emulator._handlers import Robot
from conformance.emulator._kinematics import Kinematics, Pose, ScaraGeometry
from conformance.emulator._main import emulate_main
from conformance.emulator._monitoring import MonitoringCycle
from conformance.emulator._monitoring_content import MonitoringContent
from conformance.emulator._motion_queue import MotionQueue
from conformance.emulator._robot import CommandRefused, Invocation, MotionFault, QueuedCommand, RobotCore
from conformance.emulator._safety import Safety
from conformance.emulator._server import Emulator
from conformance.emulator._settings import Settings
from conformance.emulator._specs import EmulatedSpec, SpecsNotLoaded, load_spec_set
from conformance.emulator._stimulus import StimulusHandler
from conformance.emulator._thread import EmulatorThread

__all__ = [
    "DEFAULT_FIRMWARE",
    "CommandRefused",
    "Connections",
    "EmulatedSpec",
    "Emulator",
    "EmulatorConfig",
    "EmulatorThread",
    "Invocation",
    "Kinematics",
    "MonitoringContent",
    "MonitoringCycle",
    "MotionFault",
    "MotionQueue",
    "Pose",
    "QueuedCommand",
    "Robot",
    "RobotCore",
    "Safety",
    "ScaraGeometry",
    "Settings",
    "SpecsNotLoaded",
    "StimulusHandler",
    "emulate_main",
    "load_spec_set",
]
