# Every reply and message code of the MCS500 TCP/Text API (normative data for meca-conformance).
# Sources: the "TCP/IP communication" chapter, Tables 1 (3.2.1), 2 (3.2.2) and 3 (3.2.3), and the
# command pages of the Programming Manual for codes that no table lists (tables: []).
# payload.text is the descriptive text as the chapter prints it (only the code is stable, 3.2).
# chg/opt/prd are given for Table 3 entries only, exactly as the manual's tick columns.
# readings: variants found in other rows or sources; accepted: true = an endpoint following this
# reading is not a deviation (at most informational); false = a misprint, the primary payload rules.
spec_version: "1.0.0"
codes:
  # ======================================================================= Table 1 (3.2.1)
  - code: 1000
    id: CODE-1000
    section: "3.2.1"
    tables: [error]
    title: Motion queue full
    payload: {text: "Command buffer is full."}
    commands: []
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 1001
    id: CODE-1001
    section: "3.2.1"
    tables: [error]
    title: Empty or unknown command
    payload: {text: "Empty command or command unrecognized. - Command: ‘…’"}
    commands: []
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 1002
    id: CODE-1002
    section: "3.2.1"
    tables: [error]
    title: Syntax error (parenthesis or comma missing)
    payload: {text: "Syntax error, symbol missing. - Command: ‘…’"}
    commands: []
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 1003
    id: CODE-1003
    section: "3.2.1"
    tables: [error]
    title: Wrong argument count or invalid argument
    payload: {text: "Argument error. - Command: ‘…’"}
    commands: []
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 1005
    id: CODE-1005
    section: "3.2.1"
    tables: [error]
    title: Robot not activated
    payload: {text: "The robot is not activated."}
    commands: []
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 1006
    id: CODE-1006
    section: "3.2.1"
    tables: [error]
    title: Robot not homed
    payload: {text: "The robot is not homed."}
    commands: []
    ports: [control]
    error_mode: none
    robots: [meca500]
    readings:
      - {source: "Table 1 of the MCS500 manual (listed without a Meca500-only mark)", robots: [mcs500, meca500], accepted: true, errata: ERRATA-I-52}
  - code: 1007
    id: CODE-1007
    section: "3.2.1"
    tables: [error]
    title: Joint over limit
    payload: {text: "Joint over limit (… is not in range […,…] for joint …). - Command: ‘…’."}
    commands: [MoveJoints, MoveJointsRel]
    ports: [control]
    error_mode: enters
    robots: [mcs500]
  - code: 1010
    id: CODE-1010
    section: "3.2.1"
    tables: [error]
    title: Linear move blocked (joint would rotate more than 180 degrees)
    payload: {text: "Linear move is blocked because a joint would rotate by more than 180deg. - Command: ‘…’"}
    commands: [MoveLin, MoveLinRelTrf, MoveLinRelWrf]
    ports: [control]
    error_mode: enters
    robots: [mcs500]
  - code: 1011
    id: CODE-1011
    section: "3.2.1"
    tables: [error]
    title: Robot is in error mode
    payload: {text: "The robot is in error."}
    commands: []
    ports: [control]
    error_mode: reports
    robots: [mcs500]
    readings:
      - {source: "MC command pages (every queued command)", payload: {text: "The robot is already in error."}, accepted: true, errata: ERRATA-I-17}
  - code: 1012
    id: CODE-1012
    section: "3.2.1"
    tables: [error]
    title: Linear move blocked (180-degree reorientation or singularity)
    payload: {text: "Linear move is blocked because it requires a reorientation of 180 degrees of the end- effector - Command: ‘…’."}
    commands: [MoveLin, MoveLinRelTrf, MoveLinRelWrf]
    ports: [control]
    error_mode: enters
    robots: [mcs500]
  - code: 1013
    id: CODE-1013
    section: "3.2.1"
    tables: [error]
    title: Activation failed
    payload: {text: "Activation failed."}
    commands: [ActivateRobot]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 1014
    id: CODE-1014
    section: "3.2.1"
    tables: [error]
    title: Homing failed
    payload: {text: "Homing failed."}
    commands: [Home]
    ports: [control]
    error_mode: not-stated
    robots: [meca500]
    readings:
      - {source: "Table 1 of the MCS500 manual (listed without a Meca500-only mark)", robots: [mcs500, meca500], accepted: true, errata: ERRATA-I-52}
  - code: 1016
    id: CODE-1016
    section: "3.2.1"
    tables: [error]
    title: Destination pose out of reach
    payload: {text: "Destination pose out of reach for any configuration. - Command: ‘…’"}
    commands: [MoveLin, MoveLinRelTrf, MoveLinRelWrf, MovePose, MoveJump]
    ports: [control]
    error_mode: enters
    robots: [mcs500]
    readings:
      - {source: "Table 1 (second text)", payload: {text: "Destination pose out of reach for selected conf(…,…,… turn …). - Command: ‘…’"}, accepted: true, errata: ERRATA-X-3}
      - {source: "Table 1 (third text)", payload: {text: "The requested linear move is not possible due to a pose out of reach along the path. - Command: ‘…’"}, accepted: true, errata: ERRATA-X-3}
  - code: 1022
    id: CODE-1022
    section: "3.2.1"
    tables: [error]
    title: Robot was not saving a program
    payload: {text: "Robot was not saving the program."}
    commands: [StopSaving]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 1023
    id: CODE-1023
    section: "3.2.1"
    tables: [error]
    title: Command not allowed in an offline program
    payload: {text: "Ignoring command for offline mode. - Command: ‘…’"}
    commands: []
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 1024
    id: CODE-1024
    section: "3.2.1"
    tables: [error]
    title: Mastering lost
    payload: {text: "Mastering needed. - Command: ‘…’"}
    commands: []
    ports: [control]
    error_mode: not-stated
    robots: [mcs500]
  - code: 1025
    id: CODE-1025
    section: "3.2.1"
    tables: [error]
    title: Error cannot be reset
    payload: {text: "Impossible to reset the error. Please, power-cycle the robot."}
    commands: [ResetError]
    ports: [control]
    error_mode: not-resettable
    robots: [mcs500]
  - code: 1026
    id: CODE-1026
    section: "3.2.1"
    tables: [error]
    title: Command needs a deactivated robot
    payload: {text: "Deactivation needed to execute the command. - Command: ‘…’"}
    commands: [SetCalibrationCfg, SetJointLimits, SetJointLimitsCfg, SetNetworkOptions, SetPStop2Cfg, SetRobotName, SetSimModeCfg, SetCollisionCfg, SetToolSphere, SetWorkZoneCfg, SetWorkZoneLimits, RebootRobot]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 1027
    id: CODE-1027
    section: "3.2.1"
    tables: [error]
    title: Simulation mode changes only while deactivated
    payload: {text: "Simulation mode can only be enabled/ disabled while the robot is deactivated."}
    commands: [ActivateSim, DeactivateSim]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 1029
    id: CODE-1029
    section: "3.2.1"
    tables: [error]
    title: Offline program full, saving stopped
    payload: {text: "Offline program full. Maximum program size is 13,000 commands. Saving stopped."}
    commands: []
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 1030
    id: CODE-1030
    section: "3.2.1"
    tables: [error]
    title: Already saving a program
    payload: {text: "Already saving."}
    commands: [StartSaving]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 1031
    id: CODE-1031
    section: "3.2.1"
    tables: [error]
    title: Program saving aborted by an illegal command
    payload: {text: "Program saving aborted after receiving illegal command. - Command: ‘…’"}
    commands: []
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 1033
    id: CODE-1033
    section: "3.2.1"
    tables: [error]
    title: Start configuration mismatch
    payload: {text: "Start conf mismatch"}
    commands: [MoveLin, MoveLinRelTrf, MoveLinRelWrf]
    ports: [control]
    error_mode: enters
    robots: [mcs500]
  - code: 1038
    id: CODE-1038
    section: "3.2.1"
    tables: [error]
    title: No gripper connected (Meca500)
    payload: {text: "No gripper connected."}
    commands: []
    ports: [control]
    error_mode: none
    robots: [meca500]
  - code: 1040
    id: CODE-1040
    section: "3.2.1"
    tables: [error]
    title: Command failed (generic)
    payload: {text: "Command failed."}
    commands: []
    ports: [control]
    error_mode: not-stated
    robots: [mcs500]
  - code: 1041
    id: CODE-1041
    section: "3.2.1"
    tables: [error]
    title: No valve box (Meca500)
    payload: {text: "No Vbox"}
    commands: []
    ports: [control]
    error_mode: none
    robots: [meca500]
  - code: 1042
    id: CODE-1042
    section: "3.2.1"
    tables: [error]
    title: External tool simulation needs a deactivated robot (Meca500)
    payload: {text: "Ext tool sim must deactivated"}
    commands: [SetExtToolSim]
    ports: [control]
    error_mode: none
    robots: [meca500]
  - code: 1043
    id: CODE-1043
    section: "3.2.1"
    tables: [error]
    title: I/O bank not present
    payload: {text: "The specified IO bank is not present on this robot"}
    commands: [GetIoSim, GetRtInputState, GetRtIoStatus, GetRtOutputState, SetIoSim, SetOutputState, SetOutputState_Immediate]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 1044
    id: CODE-1044
    section: "3.2.1"
    tables: [error]
    title: No vacuum and I/O module present
    payload: {text: "There is no vacuum module present on this robot."}
    commands: [SetOutputState, SetOutputState_Immediate, SetVacuumPurgeDuration, SetVacuumPurgeDuration_Immediate, SetVacuumThreshold, SetVacuumThreshold_Immediate, VacuumGrip, VacuumGrip_Immediate, VacuumRelease, VacuumRelease_Immediate]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 1550
    id: CODE-1550
    section: "3.2.1"
    tables: [error]
    title: Listing variables failed
    payload: {text: "…"}
    commands: [ListVariables]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "VAR › ListVariables (p. 350) prints [1550] [errorMsg]", accepted: true, errata: ERRATA-I-7}
  - code: 1551
    id: CODE-1551
    section: "3.2.1"
    tables: [error]
    title: Reading a variable failed
    payload: {text: "…"}
    commands: [GetVariable]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "VAR › GetVariable (p. 349) prints [1551] [errorMsg]", accepted: true, errata: ERRATA-I-7}
  - code: 1552
    id: CODE-1552
    section: "3.2.1"
    tables: [error]
    title: Creating a variable failed
    payload: {text: "…"}
    commands: [CreateVariable]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "VAR › CreateVariable (p. 347) prints [1552] [errorMsg]", accepted: true, errata: ERRATA-I-7}
  - code: 1553
    id: CODE-1553
    section: "3.2.1"
    tables: [error]
    title: Deleting a variable failed
    payload: {text: "…"}
    commands: [DeleteVariable]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "VAR › DeleteVariable (p. 348) prints [1553] [errorMsg]", accepted: true, errata: ERRATA-I-7}
  - code: 1554
    id: CODE-1554
    section: "3.2.1"
    tables: [error]
    title: Modifying a variable failed
    payload: {text: "…"}
    commands: [SetVariable]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "VAR › SetVariable (p. 350) prints [1554] [errorMsg]", accepted: true, errata: ERRATA-I-7}
  - code: 3001
    id: CODE-3001
    section: "3.2.1"
    tables: [error]
    title: Another control client is connected; connection closed
    payload: {text: "Another user is already connected, closing connection."}
    commands: []
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 3002
    id: CODE-3002
    section: "3.2.1"
    tables: [error]
    title: Connection refused during a firmware upgrade
    payload: {text: "A firmware upgrade is in progress (connection refused)."}
    commands: []
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 3003
    id: CODE-3003
    section: "3.2.1"
    tables: [error]
    title: Command exceeds the maximum length
    payload: {text: "Command has reached the maximum length."}
    commands: []
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 3005
    id: CODE-3005
    section: "3.2.1"
    tables: [error]
    title: Motion error (collision or overload)
    payload: {text: "Error of motion."}
    commands: []
    ports: [control]
    error_mode: enters
    robots: [mcs500]
  - code: 3006
    id: CODE-3006
    section: "3.2.1"
    tables: [error]
    title: Communication error with the drives (reboot needed)
    payload: {text: "Error of communication with drives"}
    commands: []
    ports: [control]
    error_mode: not-resettable
    robots: [mcs500]
  - code: 3009
    id: CODE-3009
    section: "3.2.1"
    tables: [error]
    title: Robot initialisation failed
    payload: {text: "Robot initialization failed due to an internal error. Restart the robot."}
    commands: []
    ports: [control]
    error_mode: not-stated
    robots: [mcs500]
  - code: 3014
    id: CODE-3014
    section: "3.2.1"
    tables: [error]
    title: Problem with the saved program
    payload: {text: "Problem with saved program, save a new program."}
    commands: []
    ports: [control]
    error_mode: not-stated
    robots: [mcs500]
  - code: 3017
    id: CODE-3017
    section: "3.2.1"
    tables: [error]
    title: No offline program saved
    payload: {text: "No offline program saved."}
    commands: [StartProgram]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 3020
    id: CODE-3020
    section: "3.2.1"
    tables: [error]
    title: Offline program invalid
    payload: {text: "Offline program … is invalid"}
    commands: [StartProgram]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 3025
    id: CODE-3025
    section: "3.2.1"
    tables: [error]
    title: Gripper error (Meca500)
    payload: {text: "Gripper error."}
    commands: []
    ports: [control]
    error_mode: not-stated
    robots: [meca500]
  - code: 3026
    id: CODE-3026
    section: "3.2.1"
    tables: [error]
    title: Maintenance check found a hardware problem
    payload: {text: "Robot’s maintenance check has discovered a problem. Mecademic cannot guarantee correct movements. Please contact Mecademic."}
    commands: []
    ports: [control]
    error_mode: enters
    robots: [mcs500]
  - code: 3027
    id: CODE-3027
    section: "3.2.1"
    tables: [error]
    title: Internal software error
    payload: {text: "Internal error occurred."}
    commands: []
    ports: [control]
    error_mode: enters
    robots: [mcs500]
  - code: 3029
    id: CODE-3029
    section: "3.2.1"
    tables: [error]
    title: Excessive torque error
    payload: {text: "Excessive torque error occurred"}
    commands: []
    ports: [control]
    error_mode: enters
    robots: [mcs500]
  - code: 3031
    id: CODE-3031
    section: "3.2.1"
    tables: [error]
    title: Previous text API command was incorrect (EtherNet/IP only)
    payload: {text: "A previously received text API command was incorrect."}
    commands: []
    # Table 1: "received in the EtherNet/IP input tag assembly only": never a TCP message (ERRATA-R-3).
    ports: []
    error_mode: none
    robots: [mcs500]
  - code: 3037
    id: CODE-3037
    section: "3.2.1"
    tables: [error]
    title: Pneumatic module error
    payload: {text: "Pneumatic module error"}
    commands: []
    ports: [control]
    error_mode: enters
    robots: [mcs500]
  - code: 3039
    id: CODE-3039
    section: "3.2.1"
    tables: [error]
    title: External tool firmware must be updated (activation failed)
    payload: {text: "External tool firmware must be updated."}
    commands: [ActivateRobot]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 3041
    id: CODE-3041
    section: "3.2.1"
    tables: [error]
    title: Error due to imminent collision
    payload: {text: "Robot error due to imminent collision."}
    commands: []
    ports: [control]
    error_mode: enters
    robots: [mcs500]
  - code: 3042
    id: CODE-3042
    section: "3.2.1"
    tables: [error]
    title: Previous firmware update failed
    payload: {text: "Detected failure in previous firmware update. Please re-install the firmware again."}
    commands: []
    ports: [control]
    error_mode: not-stated
    robots: [mcs500]
  - code: 3043
    id: CODE-3043
    section: "3.2.1"
    tables: [error]
    title: Excessive communication errors with the external tool
    payload: {text: "Excessive communication errors with external tool."}
    commands: []
    ports: [control]
    error_mode: enters
    robots: [mcs500]
  - code: 3044
    id: CODE-3044
    section: "3.2.1"
    tables: [error]
    title: Abnormal communication error on the external port
    payload: {text: "Abnormal communication error with external port."}
    commands: []
    ports: [control]
    error_mode: enters
    robots: [mcs500]
  - code: 3045
    id: CODE-3045
    section: "3.2.1"
    tables: [error]
    title: Imminent collision, robot decelerates
    payload: {text: "Imminent collision detected, robot will decelerate now."}
    commands: []
    ports: [control]
    error_mode: not-stated
    robots: [mcs500]
  - code: 3046
    id: CODE-3046
    section: "3.2.1"
    tables: [error]
    title: Non-resettable power error
    payload: {text: "Power-supply detected a non-resettable power error. Please check power connection then power-cycle the robot"}
    commands: []
    ports: [control]
    error_mode: not-resettable
    robots: [mcs500]
  - code: 3047
    id: CODE-3047
    section: "3.2.1"
    tables: [error]
    title: Drive mount failed (booted in safe mode)
    payload: {text: "Robot failed to mount drive. Please try to power-cycle the robot. If the problem persists contact Mecademic support."}
    commands: []
    ports: [control]
    error_mode: not-stated
    robots: [mcs500]
  - code: 3049
    id: CODE-3049
    section: "3.2.1"
    tables: [error]
    title: Error at the work-zone limit
    payload: {text: "Robot error at work zone limit"}
    commands: []
    ports: [control]
    error_mode: enters
    robots: [mcs500]
  - code: 3050
    id: CODE-3050
    section: "3.2.1"
    tables: [error]
    title: Power lost, robot shutting down
    payload: {text: "A power lost error was detected, robot is going to shutdown"}
    commands: []
    ports: [control]
    error_mode: not-stated
    robots: [mcs500]
  # ======================================================================= Tables 2 and 3 (3.2.2, 3.2.3) and command pages
  - code: 2000
    id: CODE-2000
    section: "3.2.2"
    tables: [response]
    title: Motors activated
    payload: {text: "Motors activated."}
    commands: [ActivateRobot]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2002
    id: CODE-2002
    section: "3.2.2"
    tables: [response]
    title: Homing done
    payload: {text: "Homing done."}
    commands: [Home]
    ports: [control]
    error_mode: none
    robots: [mcs500, meca500]
  - code: 2004
    id: CODE-2004
    section: "3.2.2"
    tables: [response]
    title: Motors deactivated
    payload: {text: "Motors deactivated."}
    commands: [DeactivateRobot]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2005
    id: CODE-2005
    section: "3.2.2"
    tables: [response]
    title: Error reset
    payload: {text: "The error was reset."}
    commands: [ResetError]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2006
    id: CODE-2006
    section: "3.2.2"
    tables: [response]
    title: No error to reset
    payload: {text: "There was no error to reset."}
    commands: [ResetError]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2007
    id: CODE-2007
    section: "3.2.2"
    tables: [response, monitoring]
    title: Robot status
    payload:
      fields: [as, hs, sm, es, pm, eob, eom]
      types: [int, int, int, int, int, int, int]
      values: {as: [0, 1], hs: [0, 1], sm: [0, 1, 2], es: [0, 1], pm: [0, 1], eob: [0, 1], eom: [0, 1]}
    commands: [GetStatusRobot]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "mecademicpy 3.0.3 (simulation mode 3, fast-safe)", payload: {fields: [as, hs, sm, es, pm, eob, eom], types: [int, int, int, int, int, int, int], values: {as: [0, 1], hs: [0, 1], sm: [0, 1, 2, 3], es: [0, 1], pm: [0, 1], eob: [0, 1], eom: [0, 1]}}, accepted: true, errata: ERRATA-P-8}
  - code: 2013
    id: CODE-2013
    section: "3.2.2"
    tables: [response]
    title: World reference frame (GetWrf)
    payload: {fields: [x, y, z, gamma], types: [float, float, float, float]}
    commands: [GetWrf]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "DR › GetWrf (p. 264) answers with 2014 instead", commands: [], accepted: true, errata: ERRATA-I-2}
  - code: 2014
    id: CODE-2014
    section: "3.2.2"
    tables: [response]
    title: Tool reference frame (GetTrf)
    payload: {fields: [x, y, z, gamma], types: [float, float, float, float]}
    commands: [GetTrf]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "DR › GetWrf (p. 264)", commands: [GetTrf, GetWrf], accepted: true, errata: ERRATA-I-2}
  - code: 2015
    id: CODE-2015
    section: "3.2.2"
    tables: [response, monitoring]
    title: Time scaling
    payload: {fields: [p], types: [float]}
    commands: [SetTimeScaling, GetTimeScaling]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "RC › SetTimeScaling (p. 213) prints [2015] [p]", accepted: true, errata: ERRATA-I-7}
  - code: 2026
    id: CODE-2026
    section: "3.2.3"
    tables: [monitoring]
    title: Target joint set, legacy form without timestamp
    payload: {fields: [theta1, theta2, d3, theta4], types: [float, float, float, float]}
    commands: [GetJoints]
    ports: [control, monitoring]
    chg: false
    opt: false
    prd: true
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "3.2.3 one-interval example of the printed manual (6 values, Meca500 form)", payload: {fields: [theta1, theta2, theta3, theta4, theta5, theta6], types: [float, float, float, float, float, float]}, accepted: false, errata: ERRATA-I-19}
  - code: 2027
    id: CODE-2027
    section: "3.2.3"
    tables: [monitoring]
    title: Target pose, legacy form without timestamp
    payload: {fields: [x, y, z, gamma], types: [float, float, float, float]}
    commands: [GetPose]
    ports: [control, monitoring]
    chg: false
    opt: false
    prd: true
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "3.2.3 one-interval example of the printed manual (6 values, Meca500 form)", payload: {fields: [x, y, z, alpha, beta, gamma], types: [float, float, float, float, float, float]}, accepted: false, errata: ERRATA-I-19}
  - code: 2028
    id: CODE-2028
    section: "3.2.2"
    tables: [response]
    title: Automatic posture selection enabled
    payload: {fields: [e], types: [int], values: {e: [0, 1]}}
    commands: [GetAutoConf]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2029
    id: CODE-2029
    section: "3.2.2"
    tables: [response]
    title: Desired elbow configuration
    payload: {fields: [ce], types: [conf]}
    commands: [GetConf]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2031
    id: CODE-2031
    section: "3.2.2"
    tables: [response]
    title: Automatic turn selection enabled
    payload: {fields: [e], types: [int], values: {e: [0, 1]}}
    commands: [GetAutoConfTurn]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2036
    id: CODE-2036
    section: "3.2.2"
    tables: [response]
    title: Desired turn configuration
    payload: {fields: [ct], types: [conf]}
    commands: [GetConfTurn]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2042
    id: CODE-2042
    section: "3.2.2"
    tables: [response]
    title: Motion paused
    payload: {text: "Motion paused."}
    commands: [PauseMotion]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2043
    id: CODE-2043
    section: "3.2.2"
    tables: [response]
    title: Motion resumed
    payload: {text: "Motion resumed."}
    commands: [ResumeMotion, ResetPStop2]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2044
    id: CODE-2044
    section: "3.2.2"
    tables: [response, monitoring]
    title: Motion cleared
    payload: {text: "The motion was cleared."}
    commands: [ClearMotion]
    ports: [control, monitoring]
    chg: false
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
  - code: 2045
    id: CODE-2045
    section: "3.2.2"
    tables: [response]
    title: Simulation mode enabled
    payload: {text: "The simulation mode is enabled."}
    commands: [ActivateSim]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2046
    id: CODE-2046
    section: "3.2.2"
    tables: [response]
    title: Simulation mode disabled
    payload: {text: "The simulation mode is disabled."}
    commands: [DeactivateSim, ActivateSim]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2047
    id: CODE-2047
    section: "3.2.2"
    tables: [response]
    title: External tool simulation mode changed (Meca500)
    payload: {text: "External tool simulation mode has changed."}
    commands: [SetExtToolSim]
    ports: [control]
    error_mode: none
    robots: [meca500]
  - code: 2049
    id: CODE-2049
    section: "3.2.2"
    tables: [response, monitoring]
    title: Recovery mode on
    payload: {text: "Robot is in recovery mode"}
    commands: [SetRecoveryMode]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "RC › SetRecoveryMode (p. 211)", payload: {text: "Recovery mode enabled"}, accepted: true, errata: ERRATA-I-13}
      - {source: "RC › SetRtc (p. 212) (text copied from SetRecoveryMode)", commands: [SetRtc], accepted: false, errata: ERRATA-I-14}
  - code: 2050
    id: CODE-2050
    section: "3.2.2"
    tables: [response, monitoring]
    title: Recovery mode off
    payload: {text: "Robot is not in recovery mode"}
    commands: [SetRecoveryMode]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "RC › SetRecoveryMode (p. 211)", payload: {text: "Recovery mode disabled"}, accepted: true, errata: ERRATA-I-13}
      - {source: "RC › SetRtc (p. 212) (text copied from SetRecoveryMode)", commands: [SetRtc], accepted: false, errata: ERRATA-I-14}
  - code: 2051
    id: CODE-2051
    section: "3.2.2"
    tables: [response, monitoring]
    title: Velocity or acceleration limited by recovery mode
    payload: {text: "Joint velocity/acceleration … will be limited to … due to recovery mode"}
    # Table 2 prints SetCartAcc twice and omits SetCartLinVel, a velocity setter like the others (ERRATA-I-31).
    commands: [MoveJointsVel, MoveLinVelTrf, MoveLinVelWrf, SetCartAcc, SetCartAngVel, SetCartLinVel, SetJointAcc, SetJointVel]
    ports: [control, monitoring]
    chg: false
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "Table 2 (SetCartAcc twice, SetCartLinVel missing)", commands: [MoveJointsVel, MoveLinVelTrf, MoveLinVelWrf, SetCartAcc, SetCartAngVel, SetJointAcc, SetJointVel], accepted: true, errata: ERRATA-I-31}
  - code: 2052
    id: CODE-2052
    section: "3.2.2"
    tables: [response]
    title: End-of-movement messages enabled
    payload: {text: "End of movement is enabled."}
    commands: [SetEom]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2053
    id: CODE-2053
    section: "3.2.2"
    tables: [response]
    title: End-of-movement messages disabled
    payload: {text: "End of movement is disabled."}
    commands: [SetEom]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2054
    id: CODE-2054
    section: "3.2.2"
    tables: [response]
    title: End-of-block messages enabled
    payload: {text: "End of block is enabled."}
    commands: [SetEob]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2055
    id: CODE-2055
    section: "3.2.2"
    tables: [response]
    title: End-of-block messages disabled
    payload: {text: "End of block is disabled."}
    commands: [SetEob]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2056
    id: CODE-2056
    section: "3.2.2"
    tables: [response]
    title: I/O module simulation state
    payload: {fields: [bid, e], types: [int, int], values: {bid: [1], e: [0, 1]}}
    commands: [GetIoSim, SetIoSim]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "Table 2 (second, identical row)", payload: {fields: [bid, e], types: [int, int], values: {bid: [1], e: [0, 1]}}, accepted: true, errata: ERRATA-I-6}
  - code: 2060
    id: CODE-2060
    section: "3.2.2"
    tables: [response]
    title: Program saving started
    payload: {text: "Start saving program."}
    commands: [StartSaving]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2061
    id: CODE-2061
    section: "3.2.2"
    tables: [response]
    title: Program saved (number of commands)
    payload: {text: "n commands saved."}
    commands: [StopSaving]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2063
    id: CODE-2063
    section: "3.2.2"
    tables: [response]
    title: Offline program started
    payload: {text: "Offline program n started."}
    commands: [StartProgram]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "RC › StartProgram (p. 214)", payload: {text: "Offline program s started."}, accepted: true, errata: ERRATA-I-36}
  - code: 2064
    id: CODE-2064
    section: "3.2.2"
    tables: [response]
    title: Offline program looping enabled
    payload: {text: "Offline program looping is enabled."}
    commands: [StopSaving]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2065
    id: CODE-2065
    section: "3.2.2"
    tables: [response]
    title: Offline program looping disabled
    payload: {text: "Offline program looping is disabled."}
    commands: [StopSaving]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2073
    id: CODE-2073
    section: "DR › GetEthernetIpEnabled (p. 234)"
    tables: []
    title: EtherNet/IP mode
    payload: {fields: [e], types: [int], values: {e: [0, 1, 2]}}
    commands: [GetEthernetIpEnabled]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2076
    id: CODE-2076
    section: "RT › GetOperationMode (p. 268)"
    tables: []
    title: Operation mode (code printed on the GetOperationMode page)
    payload: {fields: [m], types: [int], values: {m: [0, 1, 2]}}
    commands: [GetOperationMode]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "Table 2 (GetOperationMode answers 2176)", commands: [], accepted: true, errata: ERRATA-I-4}
  - code: 2077
    id: CODE-2077
    section: "DR › GetProfinetEnabled (p. 252)"
    tables: []
    title: PROFINET mode
    payload: {fields: [e], types: [int], values: {e: [0, 1, 2]}}
    commands: [GetProfinetEnabled]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2079
    id: CODE-2079
    section: "3.2.3"
    tables: [monitoring]
    title: Gripper status, legacy (Meca500)
    payload: {fields: [ge, hs, hp, lr, es, oh], types: [int, int, int, int, int, int]}
    commands: [GetStatusGripper]
    ports: [monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [meca500]
  - code: 2080
    id: CODE-2080
    section: "3.2.2"
    tables: [response]
    title: Number of commands in the motion queue
    payload: {fields: [n], types: [int]}
    commands: [GetCmdPendingCount]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2081
    id: CODE-2081
    section: "3.2.2"
    tables: [response]
    title: Firmware version
    payload: {fields: [version], types: [string]}
    commands: [GetFwVersion]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2082
    id: CODE-2082
    section: "3.2.3"
    tables: [monitoring]
    title: Complete firmware version
    payload: {fields: [version], types: [string]}
    commands: []
    ports: [monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "mecademicpy 3.0.3 (GetFwVersionFull on the control port)", commands: [GetFwVersionFull], ports: [control, monitoring], accepted: true, errata: ERRATA-P-6}
  - code: 2083
    id: CODE-2083
    section: "3.2.2"
    tables: [response]
    title: Robot serial number
    payload: {fields: [serial], types: [string]}
    commands: [GetRobotSerial]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2084
    id: CODE-2084
    section: "3.2.2"
    tables: [response]
    title: Product type
    payload: {fields: [product_type], types: [string]}
    commands: [GetProductType]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2085
    id: CODE-2085
    section: "3.2.2"
    tables: [response]
    title: Generic command success
    payload: {text: "Command successful. …"}
    commands: [EnableEtherNetIp, EnableProfinet, LogTrace, LogUserCommands, RebootRobot, SetMonitoringInterval, SetNetworkOptions, SetRobotName, SetRtc, SwitchToEtherCat]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "CC and RC chapter introductions", payload: {text: "Command successful: ‘…’."}, accepted: true, errata: ERRATA-I-18}
  - code: 2086
    id: CODE-2086
    section: "3.2.2"
    tables: [response, monitoring]
    title: External tool firmware version (Meca500)
    payload: {fields: [version], types: [string]}
    commands: [GetExtToolFwVersion]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [meca500]
  - code: 2088
    id: CODE-2088
    section: "3.2.2"
    tables: [response]
    title: External tool firmware version, second code (Meca500)
    payload: {fields: [version], types: [string]}
    commands: [GetExtToolFwVersion]
    ports: [control]
    error_mode: none
    robots: [meca500]
    readings:
      - {source: "mecademicpy 3.0.3 (2088 = external-tool communication errors)", commands: [], accepted: true, errata: ERRATA-I-29}
  - code: 2090
    id: CODE-2090
    section: "3.2.2"
    tables: [response]
    title: Effective joint limits
    payload: {fields: [n, qn_min, qn_max], types: [int, float, float]}
    commands: [GetJointLimits]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2092
    id: CODE-2092
    section: "3.2.2"
    tables: [response]
    title: Joint limits set
    payload: {fields: [n], types: [int]}
    commands: [SetJointLimits]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2093
    id: CODE-2093
    section: "3.2.2"
    tables: [response]
    title: User-defined joint limits enabled or disabled
    payload: {text: "User-defined joint limits enabled."}
    commands: [SetJointLimitsCfg]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "Table 2 (second row, SetJointLimitsCfg(0))", payload: {text: "User-defined joint limits disabled."}, accepted: true, errata: ERRATA-X-3}
  - code: 2094
    id: CODE-2094
    section: "3.2.2"
    tables: [response]
    title: User-defined joint limits in use
    payload: {fields: [e], types: [int], values: {e: [0, 1]}}
    commands: [GetJointLimitsCfg]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2095
    id: CODE-2095
    section: "3.2.2"
    tables: [response, monitoring]
    title: Robot name
    payload: {fields: [s], types: [string]}
    commands: [GetRobotName]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
  - code: 2096
    id: CODE-2096
    section: "3.2.2"
    tables: [response]
    title: Monitoring copy on the control port enabled or disabled
    payload: {text: "Monitoring on control port enabled/disabled"}
    commands: [SetCtrlPortMonitoring]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "RC › SetCtrlPortMonitoring (p. 204), e = 1", payload: {text: "Monitoring on control port enabled"}, accepted: true, errata: ERRATA-X-3}
      - {source: "RC › SetCtrlPortMonitoring (p. 204), e = 0", payload: {text: "Monitoring on control port disabled"}, accepted: true, errata: ERRATA-X-3}
  - code: 2097
    id: CODE-2097
    section: "3.2.2"
    tables: [response]
    title: Command-queue synchronisation marker
    payload: {fields: [n], types: [int]}
    commands: [SyncCmdQueue]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2113
    id: CODE-2113
    section: "3.2.2"
    tables: [response]
    title: Factory (model) joint limits
    payload: {fields: [n, qn_min, qn_max], types: [int, float, float]}
    commands: [GetModelJointLimits]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "Table 2 prints [2113][q1, q2, q3…]", payload: {fields: [q], types: [float], repeat: true, min_count: 1}, accepted: false, errata: ERRATA-I-27}
  - code: 2116
    id: CODE-2116
    section: "3.2.2"
    tables: [response]
    title: Monitoring interval (s)
    payload: {fields: [t], types: [float]}
    commands: [GetMonitoringInterval]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2117
    id: CODE-2117
    section: "3.2.2"
    tables: [response]
    title: Enabled real-time monitoring codes
    payload: {fields: [n], types: [int], repeat: true, min_count: 0}
    commands: [GetRealTimeMonitoring, SetRealTimeMonitoring]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2119
    id: CODE-2119
    section: "3.2.2"
    tables: [response]
    title: Network options
    payload: {fields: [n1, n2, n3, n4, n5, n6], types: [int, int, int, int, int, int]}
    commands: [GetNetworkOptions]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2122
    id: CODE-2122
    section: "3.2.2"
    tables: [response]
    title: Recovery mode state (also robot-calibrated state)
    payload: {fields: [e], types: [int], values: {e: [0, 1]}}
    commands: [GetRecoveryMode, GetRobotCalibrated]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "DR › GetRobotCalibrated (p. 255)", payload: {fields: [s], types: [int], values: {s: [0, 1]}}, commands: [GetRobotCalibrated], accepted: true, errata: ERRATA-I-5}
  - code: 2140
    id: CODE-2140
    section: "3.2.2"
    tables: [response]
    title: Robot real-time clock (Unix epoch, s)
    payload: {fields: [t], types: [float]}
    commands: [GetRtc]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2149
    id: CODE-2149
    section: "3.2.2"
    tables: [response]
    title: Most recently discarded checkpoint
    payload: {fields: [n], types: [int]}
    commands: [GetCheckpointDiscarded]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2150
    id: CODE-2150
    section: "3.2.2"
    tables: [response]
    title: Blending (%)
    payload: {fields: [p], types: [float]}
    commands: [GetBlending]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2151
    id: CODE-2151
    section: "3.2.2"
    tables: [response]
    title: Velocity-mode timeout (s)
    payload: {fields: [t], types: [float]}
    commands: [GetVelTimeout]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2152
    id: CODE-2152
    section: "3.2.2"
    tables: [response]
    title: Joint velocity (%)
    payload: {fields: [p], types: [float]}
    commands: [GetJointVel]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2153
    id: CODE-2153
    section: "3.2.2"
    tables: [response]
    title: Joint acceleration (%)
    payload: {fields: [p], types: [float]}
    commands: [GetJointAcc]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2154
    id: CODE-2154
    section: "3.2.2"
    tables: [response]
    title: Cartesian linear velocity (mm/s)
    payload: {fields: [v], types: [float]}
    commands: [GetCartLinVel]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2155
    id: CODE-2155
    section: "3.2.2"
    tables: [response]
    title: Cartesian angular velocity (deg/s)
    payload: {fields: [omega], types: [float]}
    commands: [GetCartAngVel]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2156
    id: CODE-2156
    section: "3.2.2"
    tables: [response]
    title: Cartesian acceleration (%)
    payload: {fields: [p], types: [float]}
    commands: [GetCartAcc]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "Table 2 prints [2156][n]", payload: {fields: [n], types: [float]}, accepted: true, errata: ERRATA-I-28}
  - code: 2157
    id: CODE-2157
    section: "3.2.2"
    tables: [response]
    title: Most recently reached checkpoint
    payload: {fields: [n], types: [int]}
    commands: [GetCheckpoint]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2158
    id: CODE-2158
    section: "3.2.2"
    tables: [response]
    title: Gripper force (Meca500)
    payload: {fields: [p], types: [float]}
    commands: [GetGripperForce]
    ports: [control]
    error_mode: none
    robots: [meca500]
  - code: 2159
    id: CODE-2159
    section: "3.2.2"
    tables: [response]
    title: Gripper velocity (Meca500)
    payload: {fields: [p], types: [float]}
    commands: [GetGripperVel]
    ports: [control]
    error_mode: none
    robots: [meca500]
  - code: 2160
    id: CODE-2160
    section: "3.2.2"
    tables: [response]
    title: Torque-limit severity and detection mode
    payload: {fields: [l, m], types: [int, int], values: {l: [0, 1, 2, 4], m: [0, 1, 2]}}
    commands: [GetTorqueLimitsCfg]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2161
    id: CODE-2161
    section: "3.2.2"
    tables: [response]
    title: Torque limits (%)
    payload: {fields: [tau1, tau2, tau3, tau4], types: [float, float, float, float]}
    commands: [GetTorqueLimits]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2162
    id: CODE-2162
    section: "3.2.2"
    tables: [response]
    title: Gripper range (Meca500)
    payload: {fields: [d_closed, d_open], types: [float, float]}
    commands: [GetGripperForce]
    ports: [control]
    error_mode: none
    robots: [meca500]
    readings:
      - {source: "OA › GetGripperRange (p. 306) (the payload is a gripper range)", commands: [GetGripperRange], accepted: true, errata: ERRATA-I-30}
  - code: 2163
    id: CODE-2163
    section: "3.2.2"
    tables: [response, monitoring]
    title: Work-zone supervision severity and mode
    payload: {fields: [l, m], types: [int, int], values: {l: [0, 1, 4], m: [1, 2, 3]}}
    commands: [GetWorkZoneCfg]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
  - code: 2164
    id: CODE-2164
    section: "3.2.2"
    tables: [response]
    title: Work-zone configuration set
    payload: {text: "Workspace configuration set successfully."}
    commands: [SetWorkZoneCfg]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "WZ › SetWorkZoneCfg (p. 300) prints [2164] [Work zone configuration set successfully.]", payload: {text: "Work zone configuration set successfully."}, accepted: true, errata: ERRATA-I-37}
  - code: 2165
    id: CODE-2165
    section: "3.2.2"
    tables: [response, monitoring]
    title: Work-zone limits (mm, BRF)
    payload: {fields: [xmin, ymin, zmin, xmax, ymax, zmax], types: [float, float, float, float, float, float]}
    commands: [GetWorkZoneLimits]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
  - code: 2166
    id: CODE-2166
    section: "3.2.2"
    tables: [response]
    title: Work-zone limits set
    payload: {text: "Workspace limits set successfully."}
    commands: [SetWorkZoneLimits]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "Table 2 and WZ › SetWorkZoneLimits (p. 301) print [2166] [Workspace limits set successfully.]", accepted: true, errata: ERRATA-I-7}
  - code: 2167
    id: CODE-2167
    section: "3.2.2"
    tables: [response, monitoring]
    title: Tool sphere (mm, FRF)
    payload: {fields: [x, y, z, r], types: [float, float, float, float]}
    commands: [GetToolSphere]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
  - code: 2168
    id: CODE-2168
    section: "3.2.2"
    tables: [response]
    title: Tool sphere set
    payload: {text: "Tool sphere set successfully."}
    commands: [SetToolSphere]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "WZ › SetToolSphere (p. 299) prints [2168] [Tool sphere set successfully.]", accepted: true, errata: ERRATA-I-7}
  - code: 2169
    id: CODE-2169
    section: "3.2.2"
    tables: [response]
    title: Joint velocity limit (%)
    payload: {fields: [p], types: [float]}
    commands: [GetJointVelLimit]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2170
    id: CODE-2170
    section: "CC › SetCalibrationCfg (p. 181)"
    tables: []
    title: Calibration configuration set
    payload: {fields: [e], types: [int], values: {e: [0, 1]}}
    commands: [SetCalibrationCfg]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2171
    id: CODE-2171
    section: "DR › GetCalibrationCfg (p. 226)"
    tables: []
    title: Calibration configuration
    payload: {fields: [e], types: [int], values: {e: [0, 1]}}
    commands: [GetCalibrationCfg]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2172
    id: CODE-2172
    section: "3.2.2"
    tables: [response]
    title: Vacuum thresholds (kPa)
    payload: {fields: [ph, pr], types: [float, float]}
    commands: [GetVacuumThreshold]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2173
    id: CODE-2173
    section: "3.2.2"
    tables: [response]
    title: Vacuum purge duration (s)
    payload: {fields: [tp], types: [float]}
    commands: [GetVacuumPurgeDuration]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2174
    id: CODE-2174
    section: "3.2.2"
    tables: [response]
    title: MoveJump heights (mm)
    payload: {fields: [hstart, hend, hmin, hmax], types: [float, float, float, float]}
    commands: [GetMoveJumpHeight]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2175
    id: CODE-2175
    section: "3.2.2"
    tables: [response]
    title: MoveJump approach velocities and portions
    payload: {fields: [vstart, pstart, vend, pend], types: [float, float, float, float]}
    commands: [GetMoveJumpApproachVel]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2176
    id: CODE-2176
    section: "3.2.2"
    tables: [response]
    title: Operation mode (key switch)
    payload: {fields: [m], types: [int], values: {m: [0, 1, 2]}}
    commands: [GetOperationMode]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "RT › GetOperationMode (p. 268) answers with 2076", commands: [], accepted: true, errata: ERRATA-I-4}
  - code: 2177
    id: CODE-2177
    section: "3.2.2"
    tables: [response]
    title: Connection watchdog armed or cancelled
    payload: {fields: [l], types: [int], values: {l: [0, 1]}}
    commands: [ConnectionWatchdog]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2178
    id: CODE-2178
    section: "3.2.2"
    tables: [response]
    title: P-Stop 2 configuration set
    payload: {text: "PStop2 configuration set successfully"}
    commands: [SetPStop2Cfg]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "DR › GetPStop2Cfg (p. 249) answers [2178][l]", payload: {fields: [l], types: [int], values: {l: [2, 3]}}, commands: [GetPStop2Cfg], accepted: true, errata: ERRATA-I-3}
  - code: 2179
    id: CODE-2179
    section: "3.2.2"
    tables: [response]
    title: P-Stop 2 configuration
    payload: {fields: [l], types: [int], values: {l: [2, 3]}}
    commands: [GetPStop2Cfg]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "DR › GetPStop2Cfg (p. 249) answers with 2178", commands: [], accepted: true, errata: ERRATA-I-3}
  - code: 2180
    id: CODE-2180
    section: "WZ › SetCollisionCfg (p. 298)"
    tables: []
    title: Collision configuration set
    payload: {text: "Collision configuration set successfully."}
    commands: [SetCollisionCfg]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "WZ › SetCollisionCfg (p. 298) prints [2180] [Collision configuration set successfully.]", accepted: true, errata: ERRATA-I-7}
  - code: 2181
    id: CODE-2181
    section: "3.2.2"
    tables: [response, monitoring]
    title: Collision supervision severity
    payload: {fields: [l], types: [int], values: {l: [0, 1, 4]}}
    commands: [GetCollisionCfg]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
  - code: 2182
    id: CODE-2182
    section: "3.2.2"
    tables: [response, monitoring]
    title: Collision status
    payload: {fields: [v, g1, oid1, g2, oid2], types: [int, int, int, int, int], values: {v: [0, 1], g1: [0, 1, 2], g2: [0, 1, 2]}}
    commands: [GetCollisionStatus]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
  - code: 2183
    id: CODE-2183
    section: "3.2.2"
    tables: [response, monitoring]
    title: Work-zone status
    payload: {fields: [v, g, oid], types: [int, int, int], values: {v: [0, 1], g: [0, 1, 2]}}
    commands: [GetWorkZoneStatus]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
  - code: 2187
    id: CODE-2187
    section: "DR › GetSimModeCfg (p. 258)"
    tables: []
    title: Default simulation type
    payload: {fields: [m], types: [int], values: {m: [1, 2]}}
    commands: [GetSimModeCfg]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2188
    id: CODE-2188
    section: "CC › SetSimModeCfg (p. 187)"
    tables: []
    title: Simulation mode configuration set
    payload: {text: "Simulation mode configuration set successfully."}
    commands: [SetSimModeCfg]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2189
    id: CODE-2189
    section: "3.2.2"
    tables: [response, monitoring]
    title: Move mode (velocity- or time-based)
    payload: {fields: [m], types: [int], values: {m: [0, 1]}}
    commands: [GetMoveMode]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
  - code: 2190
    id: CODE-2190
    section: "3.2.2"
    tables: [response]
    title: Move-duration severity
    payload: {fields: [s], types: [int], values: {s: [0, 1, 4]}}
    commands: [GetMoveDurationCfg]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2191
    id: CODE-2191
    section: "3.2.2"
    tables: [response]
    title: Move duration (s)
    payload: {fields: [t], types: [float]}
    commands: [GetMoveDuration]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2192
    id: CODE-2192
    section: "3.2.2"
    tables: [response]
    title: Payload mass and centre of mass
    payload: {fields: [m, cx, cy, cz], types: [float, float, float, float]}
    commands: [GetPayload]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "Table 2 prints [2192][t]", payload: {fields: [t], types: [float]}, accepted: false, errata: ERRATA-I-26}
  - code: 2200
    id: CODE-2200
    section: "3.2.2"
    tables: [response, monitoring]
    title: Target joint positions
    payload: {fields: [t, theta1, theta2, d3, theta4], types: [timestamp, float, float, float, float]}
    commands: [GetRtTargetJointPos]
    ports: [control, monitoring]
    chg: false
    opt: true
    prd: true
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "Table 3 prints [2200][t, θ1, θ2, d3 θ4] (comma missing)", payload: {fields: [t, theta1, theta2, d3theta4], types: [timestamp, float, float, float]}, accepted: false, errata: ERRATA-I-9}
  - code: 2201
    id: CODE-2201
    section: "3.2.2"
    tables: [response, monitoring]
    title: Target end-effector pose
    payload: {fields: [t, x, y, z, gamma], types: [timestamp, float, float, float, float]}
    commands: [GetRtTargetCartPos]
    ports: [control, monitoring]
    chg: false
    opt: true
    prd: true
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "RT › GetRtTargetCartPos (p. 277) template without t", payload: {fields: [x, y, z, gamma], types: [float, float, float, float]}, accepted: false, errata: ERRATA-I-11}
  - code: 2202
    id: CODE-2202
    section: "3.2.2"
    tables: [response, monitoring]
    title: Target joint velocities
    payload: {fields: [t, omega1, omega2, v3, omega4], types: [timestamp, float, float, float, float]}
    commands: [GetRtTargetJointVel]
    ports: [control, monitoring]
    chg: false
    opt: true
    prd: true
    error_mode: none
    robots: [mcs500]
  - code: 2203
    id: CODE-2203
    section: "3.2.2"
    tables: [response, monitoring]
    title: Target joint torques (%)
    payload: {fields: [t, tau1, tau2, tau3, tau4], types: [timestamp, float, float, float, float]}
    commands: [GetRtTargetJointTorq]
    ports: [control, monitoring]
    chg: false
    opt: true
    prd: true
    error_mode: none
    robots: [mcs500]
  - code: 2204
    id: CODE-2204
    section: "3.2.2"
    tables: [response, monitoring]
    title: Target Cartesian velocity
    payload: {fields: [t, xdot, ydot, zdot, omegaz], types: [timestamp, float, float, float, float]}
    commands: [GetRtTargetCartVel]
    ports: [control, monitoring]
    chg: false
    opt: true
    prd: true
    error_mode: none
    robots: [mcs500]
  - code: 2208
    id: CODE-2208
    section: "3.2.2"
    tables: [response, monitoring]
    title: Target elbow configuration
    payload: {fields: [t, ce], types: [timestamp, int], values: {ce: [-1, 0, 1]}}
    commands: [GetRtTargetConf]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "RT › GetRtTargetConf (p. 279) template [2208][cs, ce, cw] (Meca500 form)", payload: {fields: [cs, ce, cw], types: [int, int, int]}, accepted: false, errata: ERRATA-I-12}
      - {source: "RT › GetRtTargetConf (p. 279) template [2208][ce] without t", payload: {fields: [ce], types: [int]}, accepted: false, errata: ERRATA-I-11}
  - code: 2209
    id: CODE-2209
    section: "3.2.2"
    tables: [response, monitoring]
    title: Target turn configuration
    payload: {fields: [t, ct], types: [timestamp, int]}
    commands: [GetRtTargetConfTurn]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
  - code: 2210
    id: CODE-2210
    section: "3.2.2"
    tables: [response, monitoring]
    title: Measured joint positions
    payload: {fields: [t, theta1, theta2, d3, theta4], types: [timestamp, float, float, float, float]}
    commands: [GetRtJointPos]
    ports: [control, monitoring]
    chg: false
    opt: true
    prd: true
    error_mode: none
    robots: [mcs500]
  - code: 2211
    id: CODE-2211
    section: "3.2.2"
    tables: [response, monitoring]
    title: Measured end-effector pose
    payload: {fields: [t, x, y, z, gamma], types: [timestamp, float, float, float, float]}
    commands: [GetRtCartPos]
    ports: [control, monitoring]
    chg: false
    opt: true
    prd: true
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "Table 3 prints [2211][t, x, y, z, , γ] (empty field)", payload: {fields: [t, x, y, z, blank, gamma], types: [timestamp, float, float, float, text, float]}, accepted: false, errata: ERRATA-I-8}
      - {source: "RT › GetRtCartPos (p. 270) template without t", payload: {fields: [x, y, z, gamma], types: [float, float, float, float]}, accepted: false, errata: ERRATA-I-11}
  - code: 2212
    id: CODE-2212
    section: "3.2.2"
    tables: [response, monitoring]
    title: Measured joint velocities
    payload: {fields: [t, omega1, omega2, v3, omega4], types: [timestamp, float, float, float, float]}
    commands: [GetRtJointVel]
    ports: [control, monitoring]
    chg: false
    opt: true
    prd: true
    error_mode: none
    robots: [mcs500]
  - code: 2213
    id: CODE-2213
    section: "3.2.2"
    tables: [response, monitoring]
    title: Measured joint torques (%)
    payload: {fields: [t, tau1, tau2, tau3, tau4], types: [timestamp, float, float, float, float]}
    commands: [GetRtJointTorq]
    ports: [control, monitoring]
    chg: false
    opt: true
    prd: true
    error_mode: none
    robots: [mcs500]
  - code: 2214
    id: CODE-2214
    section: "3.2.2"
    tables: [response, monitoring]
    title: Measured Cartesian velocity
    payload: {fields: [t, xdot, ydot, zdot, omegaz], types: [timestamp, float, float, float, float]}
    commands: [GetRtCartVel]
    ports: [control, monitoring]
    chg: false
    opt: true
    prd: true
    error_mode: none
    robots: [mcs500]
  - code: 2218
    id: CODE-2218
    section: "3.2.2"
    tables: [response, monitoring]
    title: Measured elbow configuration
    payload: {fields: [t, ce], types: [timestamp, int], values: {ce: [-1, 0, 1]}}
    commands: [GetRtConf]
    ports: [control, monitoring]
    chg: true
    opt: true
    prd: false
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "RT › GetRtConf (p. 272) template [2218][ce] without t", payload: {fields: [ce], types: [int]}, accepted: false, errata: ERRATA-I-11}
  - code: 2219
    id: CODE-2219
    section: "3.2.2"
    tables: [response, monitoring]
    title: Measured turn configuration
    payload: {fields: [t, ct], types: [timestamp, int]}
    commands: [GetRtConfTurn]
    ports: [control, monitoring]
    chg: true
    opt: true
    prd: false
    error_mode: none
    robots: [mcs500]
  - code: 2220
    id: CODE-2220
    section: "3.2.2"
    tables: [response, monitoring]
    title: Accelerometer (Meca500)
    payload: {fields: [t, n, ax, ay, az], types: [timestamp, int, float, float, float]}
    commands: [GetRtAccelerometer]
    ports: [control, monitoring]
    chg: false
    opt: true
    prd: true
    error_mode: none
    robots: [meca500]
  - code: 2226
    id: CODE-2226
    section: "3.2.3"
    tables: [monitoring]
    title: Hard deceleration started or finished
    payload: {fields: [t, hardDecel, linDistance, angDistance], types: [timestamp, int, float, float]}
    commands: []
    ports: [monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
  - code: 2227
    id: CODE-2227
    section: "3.2.3"
    tables: [monitoring]
    title: Latest reached checkpoint changed
    payload: {fields: [t, n], types: [timestamp, int]}
    commands: []
    ports: [monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
  - code: 2228
    id: CODE-2228
    section: "3.2.2"
    tables: [response, monitoring]
    title: World reference frame with timestamp
    payload: {fields: [t, x, y, z, gamma], types: [timestamp, float, float, float, float]}
    commands: [GetRtWrf]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: true
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "RT › GetRtWrf (p. 285) template without t", payload: {fields: [x, y, z, gamma], types: [float, float, float, float]}, accepted: false, errata: ERRATA-I-11}
  - code: 2229
    id: CODE-2229
    section: "3.2.2"
    tables: [response, monitoring]
    title: Tool reference frame with timestamp
    payload: {fields: [t, x, y, z, gamma], types: [timestamp, float, float, float, float]}
    commands: [GetRtTrf]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: true
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "RT › GetRtTrf (p. 284) template without t", payload: {fields: [x, y, z, gamma], types: [float, float, float, float]}, accepted: false, errata: ERRATA-I-11}
  - code: 2230
    id: CODE-2230
    section: "3.2.3"
    tables: [monitoring]
    title: End of monitoring cycle
    payload: {fields: [t], types: [timestamp]}
    commands: []
    ports: [monitoring]
    chg: false
    opt: false
    prd: true
    error_mode: none
    robots: [mcs500]
  - code: 2250
    id: CODE-2250
    section: "3.2.2"
    tables: [response, monitoring]
    title: Temperatures (online chapter only)
    payload: {fields: [t, tau_baseboard, tau_psu, tau_safe_mcu, tau1, tau2, tau3, tau4], types: [timestamp, float, float, float, float, float, float, float]}
    commands: [GetRtTemperature]
    ports: [control, monitoring]
    chg: false
    opt: true
    prd: true
    error_mode: none
    robots: [mcs500]
  - code: 2251
    id: CODE-2251
    section: "3.2.2"
    tables: [response, monitoring]
    title: Motor I2t values (online chapter only)
    payload: {fields: [t, i2t1, i2t2, i2t3, i2t4], types: [timestamp, float, float, float, float]}
    commands: [GetRtI2t]
    ports: [control, monitoring]
    chg: false
    opt: true
    prd: true
    error_mode: none
    robots: [mcs500]
  - code: 2300
    id: CODE-2300
    section: "3.2.2"
    tables: [response, monitoring]
    title: External tool status (Meca500)
    payload: {fields: [t, simType, phyType, hs, es, oh], types: [timestamp, int, int, int, int, int]}
    commands: [GetRtExtToolStatus]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [meca500]
  - code: 2310
    id: CODE-2310
    section: "3.2.2"
    tables: [response, monitoring]
    title: Valve states (Meca500)
    payload: {fields: [t, v1, v2], types: [timestamp, int, int]}
    commands: [GetRtValveState]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [meca500]
  - code: 2320
    id: CODE-2320
    section: "3.2.2"
    tables: [response, monitoring]
    title: Gripper state (Meca500)
    payload: {fields: [t, hp, dr, gc, go], types: [timestamp, int, int, int, int]}
    commands: [GetRtGripperState]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [meca500]
  - code: 2321
    id: CODE-2321
    section: "3.2.2"
    tables: [response, monitoring]
    title: Gripper force (Meca500)
    payload: {fields: [t, p], types: [timestamp, float]}
    commands: [GetRtGripperForce]
    ports: [control, monitoring]
    chg: false
    opt: true
    prd: true
    error_mode: none
    robots: [meca500]
  - code: 2322
    id: CODE-2322
    section: "3.2.2"
    tables: [response, monitoring]
    title: Gripper position (Meca500)
    payload: {fields: [t, d], types: [timestamp, float]}
    commands: [GetRtGripperPos]
    ports: [control, monitoring]
    chg: false
    opt: true
    prd: true
    error_mode: none
    robots: [meca500]
    readings:
      - {source: "Table 3 prints [2322][t, p]", payload: {fields: [t, p], types: [timestamp, float]}, accepted: true, errata: ERRATA-I-10}
  - code: 2330
    id: CODE-2330
    section: "3.2.2"
    tables: [response, monitoring]
    title: I/O module status
    payload: {fields: [t, bid, present, simMode, errorCode], types: [timestamp, int, int, int, int], values: {bid: [1], present: [0, 1], simMode: [0, 1]}}
    commands: [GetRtIoStatus]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
  - code: 2340
    id: CODE-2340
    section: "3.2.2"
    tables: [response, monitoring]
    title: Digital output states
    payload: {fields: [t, bid, p1, p2, p3, p4, p5, p6, p7, p8], types: [timestamp, int, int, int, int, int, int, int, int, int], values: {bid: [1], p1: [0, 1], p2: [0, 1], p3: [0, 1], p4: [0, 1], p5: [0, 1], p6: [0, 1], p7: [0, 1], p8: [0, 1]}}
    commands: [GetRtOutputState]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
    readings:
      # OA › GetRtOutputState (p. 315): "without an MVK01 … no pin values and no error" (ERRATA-R-2).
      - {source: "OA › GetRtOutputState (p. 315), no MVK01 present or simulated: [2340][t, bid] without pin values", payload: {fields: [t, bid], types: [timestamp, int], values: {bid: [1]}}, accepted: true, errata: ERRATA-R-2}
  - code: 2341
    id: CODE-2341
    section: "3.2.2"
    tables: [response, monitoring]
    title: Digital input states
    payload: {fields: [t, bid, p1, p2, p3, p4, p5, p6, p7, p8], types: [timestamp, int, int, int, int, int, int, int, int, int], values: {bid: [1], p1: [0, 1], p2: [0, 1], p3: [0, 1], p4: [0, 1], p5: [0, 1], p6: [0, 1], p7: [0, 1], p8: [0, 1]}}
    commands: [GetRtInputState]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
    readings:
      # OA › GetRtInputState (p. 313): "without an MVK01 … no pin values and no error" (ERRATA-R-2).
      - {source: "OA › GetRtInputState (p. 313), no MVK01 present or simulated: [2341][t, bid] without pin values", payload: {fields: [t, bid], types: [timestamp, int], values: {bid: [1]}}, accepted: true, errata: ERRATA-R-2}
  - code: 2342
    id: CODE-2342
    section: "3.2.2"
    tables: [response, monitoring]
    title: Vacuum state (generated, part held, purging)
    payload: {fields: [t, v, h, p], types: [timestamp, int, int, int], values: {v: [0, 1], h: [0, 1], p: [0, 1]}}
    commands: [GetRtVacuumState]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
  - code: 2343
    id: CODE-2343
    section: "3.2.2"
    tables: [response, monitoring]
    title: Vacuum pressure (kPa)
    payload: {fields: [t, p], types: [timestamp, float]}
    commands: [GetRtVacuumPressure]
    ports: [control, monitoring]
    chg: false
    opt: true
    prd: true
    error_mode: none
    robots: [mcs500]
  - code: 2550
    id: CODE-2550
    section: "VAR › ListVariables (p. 350)"
    tables: []
    title: Variable names
    payload: {fields: [name], types: [string], repeat: true, min_count: 0}
    commands: [ListVariables]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "VAR › ListVariables (p. 350) prints [2550] [var1, var2, …]", accepted: true, errata: ERRATA-I-7}
  - code: 2551
    id: CODE-2551
    section: "VAR › GetVariable (p. 349)"
    tables: []
    title: Variable value
    payload: {fields: [name, value, cyclicId], types: [string, json, int]}
    commands: [GetVariable]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "VAR › GetVariable (p. 349) prints [2551] [name, value, cyclicId]", accepted: true, errata: ERRATA-I-7}
  - code: 2552
    id: CODE-2552
    section: "VAR › CreateVariable (p. 347)"
    tables: []
    title: Variable created
    payload: {fields: [name, value, cyclicId, override], types: [string, json, int, int], values: {override: [0, 1]}}
    commands: [CreateVariable]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "VAR › CreateVariable (p. 347) prints [2552] [name, value, cyclicId, override]", accepted: true, errata: ERRATA-I-7}
  - code: 2553
    id: CODE-2553
    section: "VAR › DeleteVariable (p. 348)"
    tables: []
    title: Variable deleted
    payload: {fields: [name], types: [string]}
    commands: [DeleteVariable]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "VAR › DeleteVariable (p. 348) prints [2553] [name]", accepted: true, errata: ERRATA-I-7}
  - code: 2554
    id: CODE-2554
    section: "VAR › SetVariable (p. 350)"
    tables: []
    title: Variable modified
    payload: {fields: [name, value], types: [string, json]}
    commands: [SetVariable]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "VAR › SetVariable (p. 350) prints [2554] [name, value]", accepted: true, errata: ERRATA-I-7}
  - code: 3000
    id: CODE-3000
    section: "3.2.2"
    tables: [response, monitoring]
    title: Connection banner
    payload: {text: "Connected to … x_x_x.x.x."}
    commands: []
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "Table 2 (second row, 'Sent only at initial connection.')", payload: {text: "Connected to … x_x_x.x.x."}, accepted: true, errata: ERRATA-I-32}
  - code: 3004
    id: CODE-3004
    section: "3.2.2"
    tables: [response]
    title: End of movement (EOM)
    payload: {text: "End of movement."}
    commands: [PauseMotion, ClearMotion]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "TERM › EOM prints [3004][]", payload: {text: ""}, accepted: true, errata: ERRATA-I-38}
  - code: 3012
    id: CODE-3012
    section: "3.2.2"
    tables: [response]
    title: End of block (EOB)
    payload: {text: "End of block."}
    commands: []
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "TERM › EOB prints [3012][]", payload: {text: ""}, accepted: true, errata: ERRATA-I-38}
      - {source: "RC › SetEob (p. 205) prints [3012] [End of block.]", accepted: true, errata: ERRATA-I-7}
  - code: 3013
    id: CODE-3013
    section: "3.2.2"
    tables: [response]
    title: End of offline program
    payload: {text: "End of offline program."}
    commands: []
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 3028
    id: CODE-3028
    section: "3.2.2"
    tables: [response, monitoring]
    title: Torque limit exceeded status
    payload: {fields: [s], types: [int], values: {s: [0, 1]}}
    commands: [GetTorqueLimitsStatus]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
  - code: 3030
    id: CODE-3030
    section: "3.2.2"
    tables: [response]
    title: Checkpoint reached
    payload: {fields: [n], types: [int]}
    commands: [SetCheckpoint]
    ports: [control, monitoring]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "Table 3 (does not list 3030)", ports: [control], accepted: true, errata: ERRATA-I-23}
  - code: 3032
    id: CODE-3032
    section: "3.2.2"
    tables: [response, monitoring]
    title: P-Stop 2 state
    payload: {fields: [state], types: [int], values: {state: [0, 1, 2]}}
    commands: [GetSafetyStopStatus]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
  - code: 3035
    id: CODE-3035
    section: "3.2.2"
    tables: [response]
    title: TCP dump capture started
    payload: {text: "TCP dump capture started for x seconds"}
    commands: [TcpDump]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "RC › TcpDump (p. 219)", payload: {text: "TCP dump capture started for n seconds."}, accepted: true, errata: ERRATA-I-35}
  - code: 3036
    id: CODE-3036
    section: "3.2.2"
    tables: [response]
    title: TCP dump capture stopped
    payload: {text: "TCP dump capture stopped"}
    commands: [TcpDump, TcpDumpStop]
    ports: [control]
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "RC › TcpDump (p. 219) and TcpDumpStop (p. 220)", payload: {text: "TCP dump capture stopped."}, accepted: true, errata: ERRATA-I-35}
  - code: 3040
    id: CODE-3040
    section: "3.2.2"
    tables: [response]
    title: Checkpoint discarded
    payload: {fields: [n], types: [int]}
    commands: [SetCheckpoint]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 3048
    id: CODE-3048
    section: "3.2.3"
    tables: [monitoring]
    title: Drive overload flags
    payload: {fields: [overload], types: [int], repeat: true, min_count: 1, values: {overload: [0, 1]}}
    commands: []
    ports: [monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
  - code: 3051
    id: CODE-3051
    section: "3.2.2"
    tables: [response]
    title: Move duration too short
    payload: {text: "Move duration too short: … is too short. Fastest possible … Command: …"}
    commands: [MoveJoints, MoveJointsRel, MovePose, MoveLin, MoveLinRelTrf, MoveLinRelWrf]
    ports: [control]
    error_mode: enters
    robots: [mcs500]
  - code: 3069
    id: CODE-3069
    section: "3.2.2"
    tables: [response, monitoring]
    title: P-Stop 1 state
    payload: {fields: [state], types: [int], values: {state: [0, 1, 2]}}
    commands: [GetSafetyStopStatus]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
  - code: 3070
    id: CODE-3070
    section: "3.2.2"
    tables: [response, monitoring]
    title: E-Stop state
    payload: {fields: [state], types: [int], values: {state: [0, 1, 2]}}
    commands: [GetSafetyStopStatus]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
  - code: 3080
    id: CODE-3080
    section: "3.2.2"
    tables: [response, monitoring]
    title: Operation-mode safety stop state
    payload: {fields: [state], types: [int], values: {state: [0, 1, 2]}}
    commands: [GetSafetyStopStatus]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
  - code: 3081
    id: CODE-3081
    section: "3.2.2"
    tables: [response, monitoring]
    title: Enabling-device-released safety stop state
    payload: {fields: [state], types: [int], values: {state: [0, 1, 2]}}
    commands: [GetSafetyStopStatus]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "3.3.6 Communication drop (uses 3081 for the connection drop)", accepted: true, errata: ERRATA-I-1}
  - code: 3082
    id: CODE-3082
    section: "3.2.2"
    tables: [response, monitoring]
    title: Supply-voltage-fluctuation safety stop state
    payload: {fields: [state], types: [int], values: {state: [0, 1, 2]}}
    commands: [GetSafetyStopStatus]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
  - code: 3083
    id: CODE-3083
    section: "3.2.2"
    tables: [response, monitoring]
    title: Reboot safety stop state
    payload: {fields: [state], types: [int], values: {state: [0, 2]}}
    commands: [GetSafetyStopStatus]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
  - code: 3084
    id: CODE-3084
    section: "3.2.2"
    tables: [response, monitoring]
    title: Redundancy fault state
    payload: {fields: [state], types: [int], values: {state: [0, 1]}}
    commands: [GetSafetyStopStatus]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
  - code: 3085
    id: CODE-3085
    section: "3.2.2"
    tables: [response, monitoring]
    title: Standstill fault state
    # §3.3.10: "[3085][1] is sent …, [3085][2] … once the robot comes to a complete stop …, [3085][0]"
    # after the Reset button; the tables print only 0/2 (ERRATA-I-24). One reading: {0, 1, 2}.
    payload: {fields: [state], types: [int], values: {state: [0, 1, 2]}}
    commands: [GetSafetyStopStatus]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
    readings:
      - {source: "Tables 2 and 3 print [3085][0/2] (no value 1)", payload: {fields: [state], types: [int], values: {state: [0, 2]}}, accepted: true, errata: ERRATA-I-24}
  - code: 3086
    id: CODE-3086
    section: "3.2.2"
    tables: [response, monitoring]
    title: Connection-drop safety stop state
    payload: {fields: [state], types: [int], values: {state: [0, 1, 2]}}
    commands: [GetSafetyStopStatus, ConnectionWatchdog]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
  - code: 3087
    id: CODE-3087
    section: "3.2.2"
    tables: [response, monitoring]
    title: Minor error state
    payload: {fields: [state], types: [int], values: {state: [0, 1, 2]}}
    commands: [GetSafetyStopStatus]
    ports: [control, monitoring]
    chg: true
    opt: false
    prd: false
    error_mode: none
    robots: [mcs500]
