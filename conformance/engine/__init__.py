"""The conformance engine: cases, their context and the runner (``conformance.app`` composes a run).

See docs/contracts.md ("Engine") for the seams with the suite, the transport and the reporting.
"""

from conformance.engine._baseline import Baseline, BaselineError, load_baseline
from conformance.engine._case import (
    CASE_MARKERS,
    VERDICT_OUTCOMES,
    Case,
    CaseBlocked,
    CaseDeadlineExceeded,
    CaseResult,
    DryRunStop,
    MotionNotAllowed,
    Outcome,
    SkipCase,
    SuiteError,
)
from conformance.engine._channels import (
    ChannelFactory,
    DryChannelFactory,
    DryLog,
    TrackingFactory,
    TransportChannelFactory,
    describe_error,
)
from conformance.engine._context import (
    MONITOR_PORT_GOAL,
    MOTION_NOT_ALLOWED,
    NO_STIMULUS_PORT,
    CaseContext,
    ControlSession,
)
from conformance.engine._guard import MotionGuard, motion_command_names
from conformance.engine._memory import BarrierMode, Blocker, RunMemory
from conformance.engine._options import (
    PROFILE_SETTINGS,
    Profile,
    ProfileSettings,
    RunOptions,
    Target,
    velocity_percent,
)
from conformance.engine._runner import (
    EXIT_DEVIATIONS,
    EXIT_ERROR,
    EXIT_OK,
    RunListener,
    Runner,
    RunRecord,
    Terminated,
    interruption,
    signal_name,
)
from conformance.engine._select import SelectionError, compile_selection, select_cases
from conformance.engine._waits import RUN_BOUND_S, WAIT_SECONDS, Wait
from conformance.engine._wording import printable

__all__ = [
    "CASE_MARKERS",
    "EXIT_DEVIATIONS",
    "EXIT_ERROR",
    "EXIT_OK",
    "MONITOR_PORT_GOAL",
    "MOTION_NOT_ALLOWED",
    "NO_STIMULUS_PORT",
    "PROFILE_SETTINGS",
    "RUN_BOUND_S",
    "VERDICT_OUTCOMES",
    "WAIT_SECONDS",
    "BarrierMode",
    "Baseline",
    "BaselineError",
    "Blocker",
    "Case",
    "CaseBlocked",
    "CaseContext",
    "CaseDeadlineExceeded",
    "CaseResult",
    "ChannelFactory",
    "ControlSession",
    "DryChannelFactory",
    "DryLog",
    "DryRunStop",
    "MotionGuard",
    "MotionNotAllowed",
    "Outcome",
    "Profile",
    "ProfileSettings",
    "RunListener",
    "RunMemory",
    "RunOptions",
    "RunRecord",
    "Runner",
    "SelectionError",
    "SkipCase",
    "SuiteError",
    "Target",
    "Terminated",
    "TrackingFactory",
    "TransportChannelFactory",
    "Wait",
    "compile_selection",
    "describe_error",
    "interruption",
    "load_baseline",
    "motion_command_names",
    "printable",
    "select_cases",
    "signal_name",
    "velocity_percent",
]
