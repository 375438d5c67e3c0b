# Protocol rules of the MCS500 TCP/Text API (normative data for meca-conformance).
# Primary source: the manual chapter "TCP/IP communication" (online numbering 3.x.y, see ERRATA-S-1).
# kind: must = breaking it is a deviation; open = the sources leave it open (informational only).
spec_version: "1.0.0"

ports:
  control: 10000
  monitoring: 10001

framing:
  charset: ascii
  # Client -> robot: each command ends with a NUL; an end-of-line may replace it (chapter intro, ERRATA-X-4).
  client_terminators: [NUL, LF, CRLF]
  # Robot -> client: every message ends with one NUL (chapter intro; note after Table 3).
  robot_terminator: NUL
  terminator_bytes: {NUL: "00", LF: "0a", CRLF: "0d0a"}
  # The manual gives no number (Table 1, [3003]). Implementation choice of the reference emulator:
  # a command of more than 4096 bytes before its terminator is answered [3003] once and discarded
  # up to the next terminator. Against other endpoints the limit is informational (ERRATA-X-1).
  max_command_length: 4096
  max_command_length_stated: false
  max_command_length_kind: open
  max_command_length_errata: [ERRATA-X-1]
  # A frame with nothing before its terminator (e.g. the lone NUL mecademicpy sends after connect):
  # the emulator ignores it without a reply; the suite accepts no reply or [1001] (ERRATA-X-2).
  empty_frame: ignore
  empty_frame_accepted: [ignore, "1001"]
  empty_frame_errata: [ERRATA-X-2]

number_format:
  max_decimals: 9
  # Return values are integers or IEEE-754 floats printed with at most nine decimals (3.2).
  # Non-numeric values that the tables document anyway: strings, '*' (conf), JSON (ERRATA-X-13).

status_fields:
  - {name: as, section: "3.2.2", meaning: activation state, values: [0, 1], value_meanings: {0: not activated, 1: activated}}
  - {name: hs, section: "3.2.2", meaning: homing state, values: [0, 1], value_meanings: {0: not homed, 1: homed (an MCS500 reports 1 once activated, ERRATA-I-52)}}
  - {name: sm, section: "3.2.2", meaning: simulation mode, values: [0, 1, 2], value_meanings: {0: disabled, 1: real-time simulation, 2: fast simulation}}
  - {name: es, section: "3.3.1", meaning: error status, values: [0, 1], value_meanings: {0: not in error, 1: in error mode}}
  - {name: pm, section: "3.2.2", meaning: pause-motion status, values: [0, 1], value_meanings: {0: not paused, 1: paused (also after ClearMotion and in error mode)}}
  - {name: eob, section: "3.2.2", meaning: end of block, values: [0, 1], value_meanings: {0: moving or queue not empty, 1: not moving and motion queue empty}}
  - {name: eom, section: "3.2.2", meaning: end of movement, values: [0, 1], value_meanings: {0: moving, 1: not moving}}

# 3.1.4 names seven categories; the configuration chapter is an eighth group (ERRATA-X-12).
categories:
  - {id: motion, section: "3.1.4", title: Motion commands, execution: queued, examples: [Delay, MoveJoints, SetTrf, SetBlending]}
  - {id: control, section: "3.1.4", title: Robot control commands, execution: instantaneous, examples: [ActivateRobot, PauseMotion, SetNetworkOptions]}
  - {id: data, section: "3.1.4", title: Data request commands, execution: instantaneous, examples: [GetTrf, GetBlending, GetJointVel]}
  - {id: realtime, section: "3.1.4", title: Real-time data request commands, execution: instantaneous, examples: [GetRtTrf, GetRtCartPos, GetStatusRobot]}
  - {id: workzone, section: "3.1.4", title: Work zone supervision and collision prevention commands, execution: instantaneous, examples: []}
  - {id: accessory, section: "3.1.4", title: Optional accessories commands, execution: mixed, examples: [VacuumGrip, VacuumGrip_Immediate], note: "some are queued; the *_Immediate ones and the Get* ones are instantaneous"}
  - {id: variables, section: "3.1.4", title: Commands for managing variables, execution: instantaneous, examples: [CreateVariable, GetVariable], note: "3.1.4 does not say; every VAR page is instantaneous"}
  - {id: configuration, section: "CC (chapter introduction)", title: Configuration commands, execution: instantaneous, examples: [SetRobotName, SetJointLimits], note: "not one of the seven categories of 3.1.4 (ERRATA-X-12)"}

# Every command name the chapter mentions (the linter proves each has a commands.yaml entry).
chapter_commands:
  - {name: ActivateRobot, command: ActivateRobot, section: "3.1.3"}
  - {name: SetJointVel, command: SetJointVel, section: "3.1.3"}
  - {name: MoveJoints, command: MoveJoints, section: "3.1.3"}
  - {name: MoveLin, command: MoveLin, section: "3.1.3"}
  - {name: SetMonitoringInterval, command: SetMonitoringInterval, section: "3.1.2"}
  - {name: SetRealTimeMonitoring, command: SetRealTimeMonitoring, section: "3.1.2"}
  - {name: SetCtrlPortMonitoring, command: SetCtrlPortMonitoring, section: "3.1.2"}
  - {name: Delay, command: Delay, section: "3.1.4"}
  - {name: SetTrf, command: SetTrf, section: "3.1.4"}
  - {name: SetBlending, command: SetBlending, section: "3.1.4"}
  - {name: PauseMotion, command: PauseMotion, section: "3.1.4"}
  - {name: SetNetworkOptions, command: SetNetworkOptions, section: "3.1.4"}
  - {name: GetTRF, command: GetTrf, section: "3.1.4", errata: ERRATA-I-48}
  - {name: GetBlending, command: GetBlending, section: "3.1.4"}
  - {name: GetJointVel, command: GetJointVel, section: "3.1.4"}
  - {name: GetRtTrf, command: GetRtTrf, section: "3.1.4"}
  - {name: GetRtCartPos, command: GetRtCartPos, section: "3.1.4"}
  - {name: GetStatusRobot, command: GetStatusRobot, section: "3.1.4"}
  - {name: SetCheckpoint, command: SetCheckpoint, section: "3.2.2"}
  - {name: ResetError, command: ResetError, section: "3.3.1"}
  - {name: ResumeMotion, command: ResumeMotion, section: "3.3.1"}
  - {name: SetPStop2Cfg, command: SetPStop2Cfg, section: "3.3.2"}
  - {name: ConnectionWatchdog, command: ConnectionWatchdog, section: "3.3.6"}

rules:
  # ---------------------------------------------------------------- connections
  - id: PROTO-CONTROL-PORT
    section: "3.1.1"
    title: Control port is TCP 10000
    text: The robot accepts TCP connections on port 10000 (control port); commands and their responses are exchanged over it.
    kind: must
  - id: PROTO-MONITOR-PORT
    section: "3.1.2"
    title: Monitoring port is TCP 10001
    text: The robot sends its state, state changes and periodic real-time data on TCP port 10001 (monitoring port).
    kind: must
  - id: PROTO-CONTROL-SINGLE
    section: "3.1.1"
    title: One control connection at a time
    text: Only one control connection is allowed at a time; the first connection stays usable while another one is attempted.
    kind: must
  - id: PROTO-CONTROL-SECOND-REFUSED
    section: "3.2.1"
    title: Second control connection is refused with 3001 and closed
    text: A control connection attempted while another one is open receives [3001][Another user is already connected, closing connection.] and the robot then closes it immediately.
    kind: must
  - id: PROTO-CONTROL-UPGRADE-REFUSED
    section: "3.2.1"
    title: Connections refused during a firmware upgrade
    text: "While a firmware upgrade is in progress the robot refuses control connections with [3002] (Table 1: 'A firmware upgrade is in progress (connection refused).') and closes them. Reproduced through the stimulus port (firmware-upgrade 1); a real robot is never upgraded by the suite."
    kind: must
  - id: PROTO-MONITOR-MULTIPLE
    section: "3.1.2"
    title: Several monitoring connections
    text: Several monitoring connections are allowed at the same time; each one receives the full monitoring stream.
    kind: must
  - id: PROTO-MONITOR-COMMANDS
    section: "3.1.2"
    title: Commands sent on the monitoring port
    text: Whether commands sent on port 10001 are processed is not stated; whatever the robot does is recorded only.
    kind: open
    errata: [ERRATA-X-7]
  - id: PROTO-BANNER
    section: "3.2.2"
    title: Banner 3000 on connection, on both ports
    text: On every accepted connection, control and monitoring, the robot sends [3000][Connected to … x_x_x.x.x.] once, at connection time, and not again on that connection.
    kind: must
    errata: [ERRATA-I-32, ERRATA-X-8]
  - id: PROTO-BANNER-FIRST
    section: "3.2.2"
    title: Banner is the first message
    text: The banner is expected to be the first message of a connection (the vendor client fails otherwise); the chapter does not say so explicitly.
    kind: open
    errata: [ERRATA-X-8]
  - id: PROTO-BANNER-TEXT
    section: "3.2.2"
    title: Banner text names model and version
    text: The model and version after "Connected to" are elided in the chapter; the text observed is recorded and compared with the robot profile's banner pattern for information.
    kind: open
    errata: [ERRATA-X-8]

  # ---------------------------------------------------------------- framing
  - id: PROTO-TERMINATOR-NUL
    section: "3"
    title: Commands are NUL-terminated
    text: A command is an ASCII string terminated by a NUL (0x00); the robot processes each NUL-terminated command.
    kind: must
  - id: PROTO-TERMINATOR-EOL
    section: "3"
    title: End-of-line may replace NUL
    text: "An end-of-line may replace the NUL terminator in the TCP stream ('an end-line character may replace the null terminator'): LF (0x0A), the end-line character, terminates a command exactly like NUL."
    kind: must
    errata: [ERRATA-X-4, ERRATA-R-10]
  - id: PROTO-TERMINATOR-CRLF
    section: "3"
    title: CR LF as a terminator
    text: Whether the two-character end-of-line CR LF (0x0D 0x0A) terminates a command like NUL, with the CR not part of the command, is not stated (the chapter speaks of one end-line character); the reply is recorded only.
    kind: open
    errata: [ERRATA-X-4, ERRATA-R-10]
  - id: PROTO-EMPTY-FRAME
    section: "3"
    title: Empty frame from the client
    text: A terminator with nothing before it (a lone NUL, as mecademicpy sends right after connecting) is ignored without reply by the emulator; no reply or [1001] are both acceptable.
    kind: open
    errata: [ERRATA-X-2]
  - id: PROTO-MESSAGE-NUL
    section: "3.2.3"
    title: Robot messages are NUL-terminated and NUL-separated
    text: Every message from the robot, on either port, ends with one NUL; consecutive messages are separated by a single NUL (no empty messages, no end-of-line instead).
    kind: must
  - id: PROTO-MESSAGE-FORMAT
    section: "3.2"
    title: Message grammar [dddd][body]
    text: Every robot message is "[" four decimal digits "]" "[" body "]" with nothing before, between or after the two bracketed parts; the body is either a descriptive text or comma-separated return values.
    kind: must
    errata: [ERRATA-I-7]
  - id: PROTO-ASCII
    section: "3.2"
    title: ASCII only
    text: Responses and messages are ASCII strings; no byte above 0x7F and no control character other than the NUL terminator.
    kind: must
  - id: PROTO-NUMBER-FORMAT
    section: "3.2"
    title: Numbers are integers or floats with at most nine decimals
    text: Numeric return values are integers or IEEE-754 floating-point numbers printed with at most nine decimal places.
    kind: must
    errata: [ERRATA-X-13]
  - id: PROTO-CODE-ONLY
    section: "3.2"
    title: Only the code is stable
    text: Descriptive texts may change without notice; a different descriptive text is never a deviation (recorded for information). The four-digit code and the format of return values are normative.
    kind: open
    errata: [ERRATA-I-13, ERRATA-I-17, ERRATA-I-18, ERRATA-X-3]
  - id: PROTO-MONITOR-NO-BLANKS
    section: "3.2.3"
    title: No blanks in monitoring messages
    text: Messages sent on the monitoring port contain no blank space (fields are separated by a comma only).
    kind: must
    errata: [ERRATA-I-7]
  - id: PROTO-CONTROL-BLANKS
    section: "3.2.2"
    title: Blanks in control-port messages
    text: The tables typeset ", " between fields and some pages a blank between the brackets; whether control-port messages contain blanks is not stated. The emulator sends none; blanks on the control port are informational.
    kind: open
    errata: [ERRATA-I-7, ERRATA-X-9]

  # ---------------------------------------------------------------- command syntax
  - id: PROTO-COMMAND-SYNTAX
    section: "3.1.3"
    title: Command syntax Name(a,b)
    text: A command is its name followed by its arguments in parentheses, separated by commas; Name() for no arguments; a blank after a comma is optional (MC chapter introduction). Such commands are accepted.
    kind: must
  - id: PROTO-COMMAND-NO-PARENS
    section: "3.1.3"
    title: Command without parentheses
    text: A command without arguments may be sent without parentheses (Name); it is handled exactly like Name().
    kind: must
    errata: [ERRATA-P-3, ERRATA-R-10]
  - id: PROTO-COMMAND-CASE
    section: "3.1.3"
    title: Case of command names
    text: Names are sent as spelled on the command pages; whether other casings (SetTRF, GetTRF) are accepted is not stated and only recorded.
    kind: open
    errata: [ERRATA-I-48, ERRATA-X-6]
  - id: PROTO-ARGUMENT-NUMBERS
    section: "3.1.3"
    title: Argument number spellings
    text: Plain decimal numbers (20, -20, 20.5) are accepted as arguments; exponent forms (1e-05), a leading '+' or more than nine decimals are not documented and only recorded.
    kind: open
    errata: [ERRATA-X-10]
  - id: PROTO-SILENT-PREFIX
    section: "3.1.3"
    title: Silent prefix '-'
    text: "A dash before the command name asks the robot to handle the command silently, 'i.e., without logging it': the command is handled, not refused as unknown ([1001]) or malformed ([1002])."
    kind: must
    errata: [ERRATA-R-10]
  - id: PROTO-SILENT-PREFIX-REPLIES
    section: "3.1.3"
    title: Replies to a silent command
    text: Whether a command with the silent prefix gets exactly the replies of the command without it is not stated ('silently' is defined as without logging, but replies are not mentioned); the replies are compared and recorded only.
    kind: open
    errata: [ERRATA-R-10]
  - id: PROTO-MAX-LENGTH
    section: "3.2.1"
    title: Over-long command gives 3003
    text: A command with too many characters before its terminator is answered [3003][Command has reached the maximum length.]. The limit is not stated (emulator 4096 bytes); results are informational.
    kind: open
    errata: [ERRATA-X-1]
  - id: PROTO-UNKNOWN-COMMAND
    section: "3.2.1"
    title: Unknown command gives 1001
    text: >-
      A command whose name the robot does not know is answered [1001][Empty command or command unrecognized. - Command: '…'] and has no effect.
    kind: must
    errata: [ERRATA-P-6]
  - id: PROTO-SYNTAX-ERROR
    section: "3.2.1"
    title: Syntax error gives 1002
    text: >-
      A command with a missing parenthesis or comma is answered [1002][Syntax error, symbol missing. - Command: '…'] and has no effect.
    kind: must
  - id: PROTO-ARGUMENT-ERROR
    section: "3.2.1"
    title: Argument error gives 1003
    text: >-
      A command with the wrong number of arguments or an invalid or out-of-range argument is answered [1003][Argument error. - Command: '…'] and has no effect.
    kind: must
  - id: PROTO-QUEUE-FULL
    section: "3.2.1"
    title: Full motion queue gives 1000
    text: When the maximum number of queued commands is reached a further queued command is answered [1000][Command buffer is full.]; the capacity is not stated in the chapter (13,000 per the cyclic FifoSpace).
    kind: open

  # ---------------------------------------------------------------- monitoring copy on the control port
  - id: PROTO-CTRL-PORT-MONITORING
    section: "3.1.2"
    title: SetCtrlPortMonitoring copies the monitoring stream
    text: After SetCtrlPortMonitoring(1) ([2096]) the control connection also carries the monitoring-port data (state changes and periodic data, same messages as on port 10001); SetCtrlPortMonitoring(0) stops the copy; off by default.
    kind: must
    errata: [ERRATA-P-5]

  # ---------------------------------------------------------------- error mode (3.3.1)
  - id: PROTO-ERROR-MODE-ENTER
    section: "3.3.1"
    title: Errors while executing and hardware faults enter error mode
    text: An error raised while executing a queued command (e.g. 1007, 1016) or a hardware fault (e.g. 3005, 3029, 3041, 3049) while activated puts the robot in error mode; [2007] then reports es = 1.
    kind: must
    errata: [ERRATA-X-5]
  - id: PROTO-ERROR-MODE-REFUSE-1011
    section: "3.3.1"
    title: Queued commands are refused with 1011 in error mode
    text: While the robot is in error mode every queued (motion) command is refused with [1011][The robot is in error.] and is not queued.
    kind: must
    errata: [ERRATA-I-16, ERRATA-I-17]
  - id: PROTO-ERROR-MODE-DATA-REQUESTS
    section: "3.3.1"
    title: Data requests in error mode
    text: 3.3.1 says all other commands get [1011] until ResetError; the command pages allow Get* and many control commands in any state. Either answer is accepted (the emulator answers them).
    kind: open
    errata: [ERRATA-I-16]
  - id: PROTO-ERROR-MODE-CLEARS-QUEUE
    section: "3.3.1"
    title: Error mode clears the motion queue
    text: Entering error mode cancels all pending motion commands (the motion queue is cleared) and the robot stops; pending checkpoints are discarded with [3040].
    kind: must
  - id: PROTO-ERROR-MODE-RESET
    section: "3.3.1"
    title: ResetError leaves error mode
    text: ResetError in error mode gives [2005][The error was reset.] and es = 0; outside error mode it gives [2006][There was no error to reset.].
    kind: must
  - id: PROTO-ERROR-MODE-RESUME-NEEDED
    section: "3.3.1"
    title: Motion waits for ResumeMotion after a reset
    text: After ResetError the robot accepts motion commands into its queue but executes them only after ResumeMotion (pm stays 1 until then).
    kind: must
  - id: PROTO-ERROR-MODE-NOT-RESETTABLE
    section: "3.2.1"
    title: Errors that ResetError cannot clear
    text: Some errors cannot be reset ([3006] needs a reboot; [1025] answers a reset that is impossible); the exact replies are not stated.
    kind: open
    errata: [ERRATA-I-40]
  - id: PROTO-ERROR-MODE-NOT-WHEN-DEACTIVATED
    section: "RC › ResetError (p. 202)"
    title: No error mode while deactivated
    text: An error that occurs while the robot is deactivated is reported but does not put the robot in error mode (es stays 0).
    kind: must
  - id: PROTO-ERROR-MODE-REJECTED-ON-RECEIPT-NO-ERROR
    section: "3.2.1"
    title: Commands rejected on receipt do not enter error mode
    text: A command rejected on receipt (1001, 1002, 1003, 1005, 1026, 1027, 1043, 1044, 3003 …) is answered with its error code only; the robot does not enter error mode (es stays 0) and the motion queue is kept.
    kind: must
    errata: [ERRATA-X-5]

  # ---------------------------------------------------------------- execution (3.1.4, 3.2.2)
  - id: PROTO-QUEUED
    section: "3.1.4"
    title: Queued commands run in FIFO order
    text: Queued commands (all motion commands, some accessory commands) are placed in the motion queue on receipt and executed one after the other in the order received.
    kind: must
  - id: PROTO-INSTANTANEOUS
    section: "3.1.4"
    title: Instantaneous commands run on receipt
    text: Instantaneous commands (all Get*, all robot-control, work-zone and *_Immediate commands) are executed and answered as soon as received, without waiting for the motion queue.
    kind: must
  - id: PROTO-MOTION-NO-SUCCESS-REPLY
    section: "3.2.2"
    title: Motion commands give no success reply
    text: Motion commands produce no non-error response, apart from the optional EOB [3012] and EOM [3004] and the checkpoint messages of SetCheckpoint ([3030], [3040]); errors are still reported.
    kind: must

  # ---------------------------------------------------------------- default values (3.1.5)
  - id: PROTO-DEFAULTS-BOOT
    section: "3.1.5"
    title: Defaults are loaded at boot
    text: Settings with a default value are initialised every time the robot boots.
    kind: must
  - id: PROTO-DEFAULTS-DEACTIVATION
    section: "3.1.5"
    title: Motion settings are reset at deactivation
    text: Default values that belong to motion commands are also re-initialised every time the robot is deactivated (DeactivateRobot, E-Stop, P-Stop 1 …).
    kind: must
  - id: PROTO-PERSISTENT
    section: "3.1.5"
    title: Persistent parameters survive power-off
    text: Persistent parameters keep the value last set across deactivation, reboot and power-off (until changed or a factory reset).
    kind: must

  # ---------------------------------------------------------------- monitoring (3.1.2, 3.2.3)
  - id: MON-STATE-ON-CONNECT
    section: "3.1.2"
    title: Initial state on connection
    text: A new monitoring connection receives the banner and the robot's initial state, at least the status [2007], before the first [2230] of the connection.
    kind: must
    errata: [ERRATA-X-11]
  - id: MON-STATE-ON-CONNECT-SET
    section: "3.2.3"
    title: Which state messages come on connection
    text: >-
      "Most" chg messages are sent on connection; the exact set is not stated and is only recorded.
    kind: open
    errata: [ERRATA-X-11]
  - id: MON-STATE-ON-CHANGE
    section: "3.2.3"
    title: State messages on change
    text: A message marked chg in Table 3 is sent as soon as the state it reports changes (2218/2219 only while enabled by SetRealTimeMonitoring).
    kind: must
  - id: MON-EVENTS
    section: "3.2.3"
    title: Event messages on the monitoring port
    text: The unticked Table 3 messages ([2044] motion cleared, [2051] recovery-mode limitation) are sent on the monitoring port when the event occurs.
    kind: must
  - id: MON-DEFAULT-PERIODIC
    section: "3.2.3"
    title: Default periodic messages
    text: Without any SetRealTimeMonitoring, every monitoring cycle contains [2026] (target joint set), [2027] (target pose) and ends with [2230].
    kind: must
    errata: [ERRATA-I-22, ERRATA-I-19]
  - id: MON-DEFAULT-PERIODIC-FRAMES
    section: "3.2.3"
    title: WRF and TRF in every cycle
    text: Table 3 ticks [2228] (WRF) and [2229] (TRF) as chg and prd (not opt), i.e. periodic by default; the example interval and 3.1.2 do not confirm it. The emulator sends both every cycle; their presence per cycle is informational (on change they are required by MON-STATE-ON-CHANGE).
    kind: open
    errata: [ERRATA-I-22]
  - id: MON-INTERVAL
    section: "3.2.3"
    title: Monitoring interval
    text: Periodic messages are sent every monitoring interval, 0.015 s by default, or the interval set by SetMonitoringInterval (0.001 to 1 s) and read by GetMonitoringInterval [2116].
    kind: must
  - id: MON-OPTIONAL-OFF-BY-DEFAULT
    section: "3.2.3"
    title: Optional messages are off by default
    text: Messages marked opt in Table 3 are not sent unless enabled with SetRealTimeMonitoring; none is enabled after power-up.
    kind: must
  - id: MON-OPTIONAL-ENABLED
    section: "RC › SetRealTimeMonitoring (p. 209)"
    title: Enabled optional messages
    text: Each optional code enabled by SetRealTimeMonitoring is sent in every cycle (opt+prd) or on change only (2218, 2219), with the same payload as the matching GetRt* reply, timestamp first.
    kind: must
  - id: MON-REALTIME-REPLACE
    section: "RC › SetRealTimeMonitoring (p. 209)"
    title: SetRealTimeMonitoring replaces the set
    text: SetRealTimeMonitoring is not cumulative; each call replaces the enabled set and is answered [2117] with the enabled codes.
    kind: must
  - id: MON-REALTIME-ALL
    section: "RC › SetRealTimeMonitoring (p. 209)"
    title: SetRealTimeMonitoring(All)
    text: SetRealTimeMonitoring(All) enables every accepted optional code (2200, 2201, 2202, 2203, 2204, 2210, 2211, 2212, 2213, 2214, 2218, 2219, 2343 on an MCS500).
    kind: must
  - id: MON-END-OF-CYCLE
    section: "3.2.3"
    title: 2230 ends each cycle
    text: >-
      [2230][t] is sent once per monitoring cycle, after all other periodic data of that cycle.
    kind: must
  - id: MON-TIMESTAMP-MONOTONIC
    section: "RC › SetRtc (p. 212)"
    title: Timestamps are monotonic microseconds
    text: Timestamps t of real-time messages are integers in microseconds from an internal monotonic timer that cannot be reset and is not affected by SetRtc; they never decrease.
    kind: must
  - id: MON-CHECKPOINT-3030
    section: "MC › SetCheckpoint (p. 151)"
    title: 3030 on the monitoring port
    text: SetCheckpoint says [3030] is sent on both ports, Table 3 does not list it; its presence on the monitoring port is informational.
    kind: open
    errata: [ERRATA-I-23]
