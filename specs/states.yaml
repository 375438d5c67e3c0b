# The robot's state machine as data: the state as variables, and for every command of commands.yaml and
# every stimulus of the emulator's stimulus port its precondition (guards, each with the code that
# answers it when unmet) and its effect on the variables. One table for the suite, the emulator and a
# stateful model (conformance.spec StateModel); the prose it comes from is cited beside each entry.
#
# Keys (docs/states.md; specs/schema/states.schema.json):
#   variables   name, documented_by ({code, field}: a payload field of codes.yaml; {code}: the condition
#               a code reports; {command, arg}: the argument of the command that sets it), values (the
#               values it takes; absent: any number), boot (its value after power-up), kind (value |
#               names: a set of names), slow (a change moves brakes and power stages: seconds), section.
#   guards      id, when (the condition that must hold), only_when (the guard applies only then),
#               args ({arg: [allowed values]}: checked only for commands that have that argument), code
#               (the reply when unmet), requires (the commands.yaml `requires` word the guard states, if
#               any), setup / release (commands that make the guard hold / undo that; `{arg}` is filled
#               from the command's arguments), section.
#   commands    groups (id, commands, guards, effect, section) and entries (name, guards, effect, undo,
#               section). Every command of commands.yaml is named exactly once, by a group or an entry.
#               A guard is named by id, or as {guard: id, code: N} where the command answers another code.
#   stimuli     stimulus (the first word of a stimulus-port line), args (the argument values this entry
#               covers; absent: the stimulus has none), effect, section.
#   effect      clauses, each applied when its `when` holds in the state before: set ({variable: value}:
#               a constant, {arg: name} the command's argument, optionally {arg: name, else_setting:
#               SetX} when the argument may be left out), add / remove ({variable: {arg: name}} for a set
#               of names), boot: true (every variable back to its boot value), open: true (the manual does
#               not state it: the model and the emulator follow it, the suite never judges it).
#   undo        commands that bring back what an accepted command changed (settings with a readback are
#               restored by reading them back instead; `{arg}` is filled from the command's arguments).
#   events      messages the robot sends on its own (never the reply to a command): code, reports (the
#               variable whose change it announces, if any), section.
# Conditions (`when`, `only_when`) map variables to a value or a list of values (one of them).
# The [2007] fields are RT › GetStatusRobot's as, hs, sm, es, pm, eob, eom (p. 288); the safety-stop
# states are the Table 3 codes 3032-3087 (0 reset, 1 present, 2 gone but not reset; RT ›
# GetSafetyStopStatus). Where commands.yaml and this file could disagree, `spec lint` proves they do not.
spec_version: "1.0.0"

variables:
  # ---------------------------------------------------------------------------- [2007] (RT › GetStatusRobot)
  - {name: as, documented_by: {code: 2007, field: as}, values: [0, 1], boot: 0, slow: true,
     section: "RT › GetStatusRobot (p. 288)", notes: "Activation state: motors powered."}
  - {name: hs, documented_by: {code: 2007, field: hs}, values: [0, 1], boot: 0,
     section: "RT › GetStatusRobot (p. 288)", notes: "Homing state; the MCS500 needs no homing, so hs follows as (interop notes)."}
  - {name: sm, documented_by: {code: 2007, field: sm}, values: [0, 1, 2], boot: 0, slow: true,
     section: "RT › GetStatusRobot (p. 288); RC › ActivateSim (p. 192)", notes: "Simulation mode: 0 off, 1 normal, 2 fast."}
  - {name: es, documented_by: {code: 2007, field: es}, values: [0, 1], boot: 0,
     section: "RT › GetStatusRobot (p. 288); §3.3.1", notes: "Error mode."}
  - {name: pm, documented_by: {code: 2007, field: pm}, values: [0, 1], boot: 0,
     section: "RT › GetStatusRobot (p. 288); RC › PauseMotion (p. 200)", notes: "Motion paused (also 1 in error mode and after ClearMotion)."}
  - {name: eob, documented_by: {code: 2007, field: eob}, values: [0, 1], boot: 1,
     section: "RT › GetStatusRobot (p. 288); RC › SetEob (p. 205)", notes: "End of block: no motion and the queue empty."}
  - {name: eom, documented_by: {code: 2007, field: eom}, values: [0, 1], boot: 1,
     section: "RT › GetStatusRobot (p. 288); RC › SetEom (p. 206)", notes: "End of movement: the robot stands still."}
  # ---------------------------------------------------------------------------- motion queue (§3.1.4)
  - {name: queue, documented_by: {code: 2080, field: n}, values: [0, 1], boot: 0,
     section: "3.1.4; RT › GetCmdPendingCount (p. 267)", notes: "Abstracted: 0 no command pending, 1 commands pending (they wait while pm = 1)."}
  # ---------------------------------------------------------------------------- safety stops (§3.3.2-§3.3.11)
  - {name: pstop2, documented_by: {code: 3032, field: state}, values: [0, 1, 2], boot: 0, section: "3.3.2"}
  - {name: pstop1, documented_by: {code: 3069, field: state}, values: [0, 1, 2], boot: 0, section: "3.3.3"}
  - {name: estop, documented_by: {code: 3070, field: state}, values: [0, 1, 2], boot: 0, section: "3.3.3"}
  - {name: operation_mode_stop, documented_by: {code: 3080, field: state}, values: [0, 1, 2], boot: 0, section: "3.3.5"}
  - {name: enabling_device_stop, documented_by: {code: 3081, field: state}, values: [0, 1, 2], boot: 0, section: "3.3.4"}
  - {name: voltage_stop, documented_by: {code: 3082, field: state}, values: [0, 1, 2], boot: 0, section: "3.3.7"}
  - {name: reboot_stop, documented_by: {code: 3083, field: state}, values: [0, 1, 2], boot: 0, section: "3.3.8"}
  - {name: redundancy_fault, documented_by: {code: 3084, field: state}, values: [0, 1, 2], boot: 0, section: "3.3.9"}
  - {name: standstill_fault, documented_by: {code: 3085, field: state}, values: [0, 1, 2], boot: 0, section: "3.3.10"}
  - {name: connection_drop_stop, documented_by: {code: 3086, field: state}, values: [0, 1, 2], boot: 0,
     section: "3.3.6", errata: [ERRATA-I-1]}
  - {name: minor_error, documented_by: {code: 3087, field: state}, values: [0, 1, 2], boot: 0, section: "3.3.11"}
  # ---------------------------------------------------------------------------- inputs of the safety stops
  - {name: operation_mode, documented_by: {code: 2176, field: m}, values: [0, 1, 2], boot: 1,
     section: "3.3.5; RT › GetOperationMode (p. 268)", notes: "The key switch: 0 locked, 1 automatic, 2 manual."}
  - {name: enabling_device, documented_by: {code: 3081}, values: [0, 1], boot: 0, section: "3.3.4",
     notes: "The enabling device pressed half-way (1); in manual mode its release is the [3081] stop."}
  - {name: pstop2_cfg, documented_by: {command: SetPStop2Cfg, arg: l}, values: [2, 3], boot: 3,
     section: "3.3.2; CC › SetPStop2Cfg (p. 185)", notes: "What P-Stop 2 does to the queue: 2 pause motion (kept), 3 clear motion (deleted)."}
  # ---------------------------------------------------------------------------- faults raised by the robot
  - {name: fault_unresettable, documented_by: {code: 1025}, values: [0, 1], boot: 0,
     section: "3.3.1; Table 1 [1025]", notes: "An error ResetError cannot clear: activation fails until a reboot."}
  - {name: torque_limit, documented_by: {code: 3028, field: s}, values: [0, 1], boot: 0, section: "MC › SetTorqueLimitsCfg (p. 173)"}
  - {name: torque_severity, documented_by: {command: SetTorqueLimitsCfg, arg: s}, values: [0, 1, 2, 4], boot: 0,
     section: "MC › SetTorqueLimitsCfg (p. 173)", notes: "1 status only, 2 also pauses motion, 4 also error mode [3029]."}
  - {name: drive_overload, documented_by: {code: 3048, field: overload}, values: [0, 1], boot: 0, section: "Table 3 [3048]"}
  - {name: mastering_lost, documented_by: {code: 1024}, values: [0, 1], boot: 0, section: "Table 1 [1024]"}
  - {name: tool_firmware_outdated, documented_by: {code: 3039}, values: [0, 1], boot: 0, section: "Table 1 [3039]"}
  - {name: variable_store_failed, documented_by: {code: 1550}, values: [0, 1], boot: 0, section: "Table 1 [1550]; VAR › ListVariables (p. 350)"}
  - {name: firmware_upgrade, documented_by: {code: 3002}, values: [0, 1], boot: 0, section: "Table 1 [3002]"}
  # ---------------------------------------------------------------------------- modes set by commands
  - {name: recovery, documented_by: {code: 2122, field: e}, values: [0, 1], boot: 0,
     section: "RC › SetRecoveryMode (p. 211); DR › GetRecoveryMode (p. 254)"}
  - {name: io_module, documented_by: {code: 2056, field: e}, values: [0, 1], boot: 0,
     section: "OA › SetIoSim (p. 328)", notes: "An MVK01 vacuum and I/O module is present or simulated (the bench may have one: then 1 at boot)."}
  - {name: vacuum, documented_by: {code: 2342, field: v}, values: [0, 1], boot: 0, section: "OA › GetRtVacuumState (p. 317)"}
  - {name: watchdog, documented_by: {command: ConnectionWatchdog, arg: t}, boot: 0,
     section: "3.3.6; RC › ConnectionWatchdog (p. 194)", notes: "Seconds before the connection-drop stop; 0 disarmed."}
  - {name: ctrl_port_monitoring, documented_by: {command: SetCtrlPortMonitoring, arg: e}, values: [0, 1], boot: 0,
     section: "RC › SetCtrlPortMonitoring (p. 204)"}
  - {name: eob_messages, documented_by: {command: SetEob, arg: e}, values: [0, 1], boot: 1, section: "RC › SetEob (p. 205)"}
  - {name: eom_messages, documented_by: {command: SetEom, arg: e}, values: [0, 1], boot: 0, section: "RC › SetEom (p. 206)"}
  - {name: saving, documented_by: {code: 2060}, values: [0, 1], boot: 0, section: "RC › StartSaving (p. 215)"}
  - {name: tcpdump, documented_by: {code: 3035}, values: [0, 1], boot: 0, section: "RC › TcpDump (p. 219)"}
  - {name: user_variables, documented_by: {code: 2552, field: name}, kind: names, boot: [],
     section: "VAR › CreateVariable (p. 347)"}

guards:
  - {id: activated, requires: activated, when: {as: 1}, code: 1005, section: "Table 1 [1005]; §3.1.4"}
  - {id: not-in-error, requires: not-in-error, when: {es: 0}, code: 1011, section: "3.3.1; Table 1 [1011]",
     errata: [ERRATA-I-16]}
  - {id: deactivated, requires: deactivated, when: {as: 0}, code: 1026, section: "Table 1 [1026]"}
  - {id: deactivated-for-simulation, requires: deactivated, when: {as: 0}, code: 1027,
     section: "Table 1 [1027]; RC › ActivateSim (p. 192), DeactivateSim (p. 196)"}
  - {id: module-present, requires: module-present, when: {io_module: 1}, code: 1044, section: "Table 1 [1044]"}
  - {id: io-bank-exists, requires: module-present, args: {bid: [1]}, code: 1043,
     section: "Table 1 [1043]; OA › SetOutputState (p. 331)",
     notes: "Part of the module restriction: the MVK01 has one I/O bank, bid 1 (checked before its presence)."}
  - {id: no-power-removing-stop, only_when: {as: 0}, code: 1013, section: "Table 1 [1013]; §3.3.3, §3.3.5, §3.3.7-§3.3.11",
     when: {pstop1: 0, estop: 0, operation_mode_stop: 0, voltage_stop: 0, reboot_stop: 0, redundancy_fault: 0,
            standstill_fault: 0, minor_error: 0},
     notes: "A stop that removes motor power keeps the robot from activating until it is reset."}
  - {id: key-not-locked, only_when: {as: 0}, when: {operation_mode: [1, 2]}, code: 1013, section: "3.3.5"}
  - {id: enabling-device-held, only_when: {as: 0, operation_mode: 2}, when: {enabling_device: 1}, code: 1013,
     section: "3.3.5", notes: "In manual mode activation needs the enabling device pressed half-way."}
  - {id: no-unresettable-fault, only_when: {as: 0}, when: {fault_unresettable: 0}, code: 1013,
     section: "3.3.1; Table 1 [1025]"}
  - {id: tool-firmware-current, only_when: {as: 0}, when: {tool_firmware_outdated: 0}, code: 3039,
     section: "Table 1 [3039]"}
  - {id: error-resettable, only_when: {es: 1}, when: {fault_unresettable: 0}, code: 1025,
     section: "RC › ResetError (p. 202); Table 1 [1025]"}
  # ResumeMotion cannot clear a stop that is still present: the robot repeats the stop's state instead of
  # [2043] (CY: "no active safety stop signal"); the code is the state message, not a Table 1 error.
  - {id: pstop2-gone, when: {pstop2: [0, 2]}, code: 3032, section: "3.3.2"}
  - {id: enabling-device-not-released, when: {enabling_device_stop: [0, 2]}, code: 3081, section: "3.3.4"}
  - {id: connection-not-dropped, when: {connection_drop_stop: [0, 2]}, code: 3086, section: "3.3.6"}
  - {id: minor-error-resolved, when: {minor_error: [0, 2]}, code: 3087, section: "3.3.11", errata: [ERRATA-I-42]}
  - {id: variable-store-readable, when: {variable_store_failed: 0}, code: 1550,
     section: "VAR › ListVariables (p. 350); Table 1 [1550]",
     notes: "The page names no cause of the failure; the variable-store-fault stimulus stands in for one."}
  - {id: variable-exists, when: {user_variables: {contains: {arg: name}}}, code: 1551,
     setup: ["CreateVariable({name},1)"], release: ["DeleteVariable({name})"],
     section: "VAR › GetVariable (p. 349), SetVariable (p. 350), DeleteVariable (p. 348)"}

commands:
  groups:
    - id: ready-for-motion
      section: "3.1.4; MC chapter (\"ready for motion\"); §3.3.1"
      notes: "Queued: accepted into the FIFO queue, which runs while as = 1, es = 0, pm = 0 and no stop is present; while paused the commands accumulate."
      guards: [activated, not-in-error]
      effect:
        - {when: {pm: 1}, set: {queue: 1}}
      commands: [Delay, MoveJoints, MoveJointsRel, MoveJointsVel, MoveJump, MoveLin, MoveLinRelTrf,
                 MoveLinRelWrf, MoveLinVelTrf, MoveLinVelWrf, MovePose, SetAutoConf, SetAutoConfTurn,
                 SetBlending, SetCartAcc, SetCartAngVel, SetCartLinVel, SetCheckpoint, SetConf, SetConfTurn,
                 SetJointAcc, SetJointVel, SetJointVelLimit, SetMoveDuration, SetMoveDurationCfg,
                 SetMoveJumpApproachVel, SetMoveJumpHeight, SetMoveMode, SetPayload, SetTorqueLimits, SetTrf,
                 SetVelTimeout, SetWrf]
    - id: module-motion
      section: "3.1.4; OA chapter (MVK01 vacuum and I/O module)"
      guards: [activated, not-in-error, io-bank-exists, module-present]
      effect:
        - {when: {pm: 1}, set: {queue: 1}}
      commands: [SetOutputState, SetVacuumPurgeDuration, SetVacuumThreshold]
    - id: activated-only
      section: "Table 1 [1005]; DR chapter (motion settings are read while activated)"
      guards: [activated]
      effect: []
      commands: [StartProgram, GetAutoConf, GetAutoConfTurn, GetBlending, GetCartAcc, GetCartAngVel,
                 GetCartLinVel, GetConf, GetConfTurn, GetJointAcc, GetJointVel, GetJointVelLimit,
                 GetModelJointLimits, GetMoveDuration, GetMoveDurationCfg, GetMoveJumpApproachVel,
                 GetMoveJumpHeight, GetMoveMode, GetPayload, GetTorqueLimits, GetTorqueLimitsCfg, GetTrf,
                 GetVelTimeout, GetWrf, GetCmdPendingCount]
    - id: deactivated-only
      section: "Table 1 [1026]; CC chapter (persistent configuration)"
      guards: [deactivated]
      effect: []
      commands: [SetCalibrationCfg, SetJointLimits, SetJointLimitsCfg, SetNetworkOptions, SetRobotName,
                 SetSimModeCfg, SetCollisionCfg, SetToolSphere, SetWorkZoneCfg, SetWorkZoneLimits]
    - id: module-instantaneous
      section: "Table 1 [1044]; OA chapter"
      guards: [io-bank-exists, module-present]
      effect: []
      commands: [GetRtVacuumPressure, GetRtVacuumState, GetVacuumPurgeDuration, GetVacuumThreshold,
                 SetOutputState_Immediate, SetVacuumPurgeDuration_Immediate, SetVacuumThreshold_Immediate]
    - id: any-state
      section: "Table 1 (no usage restriction: commands.yaml requires [any]; answered in every state)"
      guards: []
      effect: []
      commands: [EnableEtherNetIp, EnableProfinet, SwitchToEtherCat, LogTrace, LogUserCommands,
                 SetMonitoringInterval, SetRealTimeMonitoring, SetRtc, SetTimeScaling, SyncCmdQueue,
                 GetCalibrationCfg, GetCheckpoint, GetCheckpointDiscarded, GetEthernetIpEnabled, GetFwVersion,
                 GetJointLimits, GetJointLimitsCfg, GetMonitoringInterval, GetNetworkOptions, GetPStop2Cfg,
                 GetProductType, GetProfinetEnabled, GetRealTimeMonitoring, GetRecoveryMode,
                 GetRobotCalibrated, GetRobotName, GetRobotSerial, GetSimModeCfg, GetTimeScaling,
                 GetOperationMode, GetRtCartPos, GetRtCartVel, GetRtConf, GetRtConfTurn, GetRtJointPos,
                 GetRtJointTorq, GetRtJointVel, GetRtTargetCartPos, GetRtTargetCartVel, GetRtTargetConf,
                 GetRtTargetConfTurn, GetRtTargetJointPos, GetRtTargetJointTorq, GetRtTargetJointVel, GetRtTrf,
                 GetRtWrf, GetRtc, GetSafetyStopStatus, GetStatusRobot, GetTorqueLimitsStatus, GetCollisionCfg,
                 GetCollisionStatus, GetToolSphere, GetWorkZoneCfg, GetWorkZoneLimits, GetWorkZoneStatus,
                 GetRtInputState, GetRtIoStatus, GetRtOutputState, GetJoints, GetPose,
                 GetFwVersionFull, GetRtTemperature, GetRtI2t]
    - id: other-robot
      section: "Table 1 (Meca500 only, commands.yaml robots [meca500]: an MCS500 answers other_robot_replies)"
      guards: []
      effect: []
      commands: [Home, SetOfflineProgramLoop, GetRtAccelerometer, GetExtToolFwVersion, GetExtToolSim,
                 GetGripperForce, GetGripperRange, GetGripperVel, GetRtExtToolStatus, GetRtGripperForce,
                 GetRtGripperPos, GetRtGripperState, GetRtValveState, GripperClose, GripperOpen, MoveGripper,
                 SetExtToolSim, SetGripperForce, SetGripperRange, SetGripperVel, SetValveState,
                 GetStatusGripper]

  entries:
    # ------------------------------------------------------------------------------ activation (RC chapter)
    - name: ActivateRobot
      section: "RC › ActivateRobot (p. 191); Table 1 [1013], [3039]"
      notes: "Already activated: [2000] again, nothing done (the guards apply only while deactivated)."
      guards: [no-power-removing-stop, key-not-locked, enabling-device-held, no-unresettable-fault, tool-firmware-current]
      effect:
        - {set: {as: 1, es: 0}}
        - {set: {hs: 1, pm: 0}, open: true}
    - name: DeactivateRobot
      section: "RC › DeactivateRobot (p. 195); §3.1.5"
      notes: "Pending commands are discarded ([3040] for each checkpoint) and the deactivation settings reset."
      errata: [ERRATA-X-15]
      guards: [activated]
      effect:
        - {set: {as: 0, queue: 0}}
        - {set: {hs: 0, es: 0, pm: 0}, open: true}
    - name: ActivateSim
      section: "RC › ActivateSim (p. 192); CC › SetSimModeCfg (p. 187)"
      guards: [deactivated-for-simulation]
      effect:
        - {set: {sm: {arg: m, else_setting: SetSimModeCfg}}}
      undo: ["DeactivateSim()"]
    - name: DeactivateSim
      section: "RC › DeactivateSim (p. 196)"
      guards: [deactivated-for-simulation]
      effect:
        - {set: {sm: 0}}
    - name: RebootRobot
      section: "RC › RebootRobot (p. 201); §3.3.8"
      guards: [deactivated]
      effect:
        - {boot: true}
        - {set: {reboot_stop: 2}}
    # ------------------------------------------------------------------------------ error mode and the queue
    - name: ResetError
      section: "RC › ResetError (p. 202); §3.3.1"
      notes: "[2005] in error mode, [2006] otherwise; motion stays paused until ResumeMotion (pm stays 1)."
      errata: [ERRATA-R-5, ERRATA-X-15]
      guards: [activated, error-resettable]
      effect:
        - {set: {es: 0}}
    - name: PauseMotion
      section: "RC › PauseMotion (p. 200)"
      guards: [activated]
      effect:
        - {set: {pm: 1}}
      undo: ["ResumeMotion()"]
    - name: ResumeMotion
      section: "RC › ResumeMotion (p. 203); §3.3.2, §3.3.4, §3.3.6, §3.3.11"
      notes: "Also resets the stops that await it (state 2 → 0)."
      guards: [activated, pstop2-gone, enabling-device-not-released, connection-not-dropped, minor-error-resolved]
      effect:
        - {set: {pm: 0, queue: 0}}
        - {when: {pstop2: 2}, set: {pstop2: 0}}
        - {when: {enabling_device_stop: 2}, set: {enabling_device_stop: 0}}
        - {when: {connection_drop_stop: 2}, set: {connection_drop_stop: 0}}
        - {when: {minor_error: 2}, set: {minor_error: 0}}
    - name: ResetPStop2
      section: "3.3.2 (the vendor client's deprecated name of the P-Stop 2 reset, errata ERRATA-P-6)"
      notes: "No manual page: its effect is ResumeMotion's, as the vendor client uses it, and never judged."
      errata: [ERRATA-P-6]
      guards: [activated, pstop2-gone, enabling-device-not-released, connection-not-dropped, minor-error-resolved]
      effect:
        - {set: {pm: 0, queue: 0}, open: true}
        - {when: {pstop2: 2}, set: {pstop2: 0}, open: true}
        - {when: {enabling_device_stop: 2}, set: {enabling_device_stop: 0}, open: true}
        - {when: {connection_drop_stop: 2}, set: {connection_drop_stop: 0}, open: true}
        - {when: {minor_error: 2}, set: {minor_error: 0}, open: true}
    - name: ClearMotion
      section: "RC › ClearMotion (p. 193)"
      notes: "Stops, deletes every pending command ([3040] for each checkpoint) and pauses."
      guards: [activated]
      effect:
        - {set: {pm: 1, queue: 0}}
      undo: ["ResumeMotion()"]
    - name: SetTorqueLimitsCfg
      section: "MC › SetTorqueLimitsCfg (p. 173); §3.1.4"
      guards: [activated, not-in-error]
      effect:
        - {when: {pm: 0}, set: {torque_severity: {arg: s}}}
        - {when: {pm: 1}, set: {queue: 1}}
    - name: SetPStop2Cfg
      section: "CC › SetPStop2Cfg (p. 185); §3.3.2"
      guards: [deactivated]
      effect:
        - {set: {pstop2_cfg: {arg: l}}}
    # ------------------------------------------------------------------------------ connection and messages
    - name: ConnectionWatchdog
      section: "RC › ConnectionWatchdog (p. 194); §3.3.6"
      guards: []
      effect:
        - {set: {watchdog: {arg: t}}}
      undo: ["ConnectionWatchdog(0)"]
    - name: SetCtrlPortMonitoring
      section: "RC › SetCtrlPortMonitoring (p. 204)"
      guards: []
      effect:
        - {set: {ctrl_port_monitoring: {arg: e}}}
      undo: ["SetCtrlPortMonitoring(0)"]
    - name: SetEob
      section: "RC › SetEob (p. 205)"
      notes: "No readback: the undo sets the boot value."
      guards: []
      effect:
        - {set: {eob_messages: {arg: e}}}
      undo: ["SetEob(1)"]
    - name: SetEom
      section: "RC › SetEom (p. 206)"
      notes: "No readback: the undo sets the boot value."
      guards: []
      effect:
        - {set: {eom_messages: {arg: e}}}
      undo: ["SetEom(0)"]
    - name: SetRecoveryMode
      section: "RC › SetRecoveryMode (p. 211)"
      guards: []
      effect:
        - {set: {recovery: {arg: e}}}
    - name: StartSaving
      section: "RC › StartSaving (p. 215)"
      guards: []
      effect:
        - {set: {saving: 1}}
      undo: ["StopSaving()"]
    - name: StopSaving
      section: "RC › StopSaving (p. 217)"
      guards: []
      effect:
        - {set: {saving: 0}}
    - name: TcpDump
      section: "RC › TcpDump (p. 219)"
      guards: []
      effect:
        - {set: {tcpdump: 1}}
      undo: ["TcpDumpStop()"]
    - name: TcpDumpStop
      section: "RC › TcpDumpStop (p. 220)"
      guards: []
      effect:
        - {set: {tcpdump: 0}}
    # ------------------------------------------------------------------------------ vacuum and I/O module (OA)
    - name: SetIoSim
      section: "OA › SetIoSim (p. 328)"
      notes: "Any bank other than 1 is an argument error (commands.yaml bid values [1]: [1003] or [1043])."
      guards: []
      effect:
        - {set: {io_module: {arg: e}}, open: true}
    - name: GetIoSim
      section: "OA › GetIoSim (p. 308)"
      guards: []
      effect: []
    - name: VacuumGrip
      section: "OA › VacuumGrip (p. 336); §3.1.4"
      guards: [activated, not-in-error, module-present]
      effect:
        - {when: {pm: 0}, set: {vacuum: 1}}
        - {when: {pm: 1}, set: {queue: 1}}
      undo: ["VacuumRelease()"]
    - name: VacuumRelease
      section: "OA › VacuumRelease (p. 338); §3.1.4"
      guards: [activated, not-in-error, module-present]
      effect:
        - {when: {pm: 0}, set: {vacuum: 0}}
        - {when: {pm: 1}, set: {queue: 1}}
    - name: VacuumGrip_Immediate
      section: "OA › VacuumGrip_Immediate (p. 337)"
      guards: [module-present]
      effect:
        - {set: {vacuum: 1}}
      undo: ["VacuumRelease_Immediate()"]
    - name: VacuumRelease_Immediate
      section: "OA › VacuumRelease_Immediate (p. 339)"
      guards: [module-present]
      effect:
        - {set: {vacuum: 0}}
    # ------------------------------------------------------------------------------ variables (VAR chapter)
    - name: CreateVariable
      section: "VAR › CreateVariable (p. 347)"
      guards: []
      effect:
        - {add: {user_variables: {arg: name}}}
      undo: ["DeleteVariable({name})"]
    - name: DeleteVariable
      section: "VAR › DeleteVariable (p. 348)"
      guards: [{guard: variable-exists, code: 1553}]
      effect:
        - {remove: {user_variables: {arg: name}}}
    - name: ListVariables
      section: "VAR › ListVariables (p. 350)"
      guards: [{guard: variable-store-readable}]
      effect: []
    - name: GetVariable
      section: "VAR › GetVariable (p. 349)"
      guards: [{guard: variable-exists, code: 1551}]
      effect: []
    - name: SetVariable
      section: "VAR › SetVariable (p. 350)"
      guards: [{guard: variable-exists, code: 1554}]
      effect: []

stimuli:
  - stimulus: estop
    args: ["1"]
    section: "3.3.3"
    notes: "Full stop, motor power cut, brakes applied, deactivated: [3070][1] with [2044] and [2004]."
    effect:
      - {set: {estop: 1}}
      - &power_removed {when: {as: 1}, set: {as: 0, hs: 0, es: 0, pm: 0, queue: 0}}
  - {stimulus: estop, args: ["0"], section: "3.3.3", effect: [{when: {estop: 1}, set: {estop: 2}}]}
  - stimulus: pstop1
    args: ["1"]
    section: "3.3.3"
    effect:
      - {set: {pstop1: 1}}
      - *power_removed
  - {stimulus: pstop1, args: ["0"], section: "3.3.3", effect: [{when: {pstop1: 1}, set: {pstop1: 2}}]}
  - stimulus: pstop2
    args: ["1"]
    section: "3.3.2; CC › SetPStop2Cfg (p. 185)"
    notes: "Stop without brakes; the queue is kept (2, pause motion) or deleted (3, clear motion)."
    effect:
      - {set: {pstop2: 1}}
      - {when: {as: 1}, set: {pm: 1}}
      - {when: {as: 1, pstop2_cfg: 3}, set: {queue: 0}}
  - {stimulus: pstop2, args: ["0"], section: "3.3.2", effect: [{when: {pstop2: 1}, set: {pstop2: 2}}]}
  - stimulus: reset
    section: "3.3.3, 3.3.5, 3.3.7, 3.3.8, 3.3.10, 3.3.11"
    notes: "The Reset button of the power supply: every stop awaiting it goes from 2 to 0."
    errata: [ERRATA-I-42]
    effect:
      - {when: {pstop1: 2}, set: {pstop1: 0}}
      - {when: {estop: 2}, set: {estop: 0}}
      - {when: {operation_mode_stop: 2}, set: {operation_mode_stop: 0}}
      - {when: {voltage_stop: 2}, set: {voltage_stop: 0}}
      - {when: {reboot_stop: 2}, set: {reboot_stop: 0}}
      - {when: {standstill_fault: 2}, set: {standstill_fault: 0}}
      - {when: {minor_error: 2}, set: {minor_error: 0}}
  - stimulus: enabling-device
    args: ["0"]
    section: "3.3.4"
    effect:
      - {set: {enabling_device: 0}}
      - {when: {operation_mode: 2}, set: {enabling_device_stop: 1}}
      - {when: {operation_mode: 2, as: 1}, set: {pm: 1}}
  - stimulus: enabling-device
    args: ["1"]
    section: "3.3.4"
    effect:
      - {set: {enabling_device: 1}}
      - {when: {operation_mode: 2, enabling_device_stop: 1}, set: {enabling_device_stop: 2}}
  - stimulus: operation-mode
    args: [locked]
    section: "3.3.5"
    notes: "Any change of the key: full stop, motor power removed, [3080][1] (locked) or [3080][2]."
    effect:
      - {when: {operation_mode: [1, 2]}, set: {operation_mode: 0, operation_mode_stop: 1}}
      - {when: {operation_mode: [1, 2], as: 1}, set: {as: 0, hs: 0, es: 0, pm: 0, queue: 0}}
      - {when: {operation_mode: [1, 2], enabling_device_stop: [1, 2]}, set: {enabling_device_stop: 0}}
  - stimulus: operation-mode
    args: [automatic]
    section: "3.3.5"
    effect:
      - {when: {operation_mode: [0, 2]}, set: {operation_mode: 1, operation_mode_stop: 2}}
      - {when: {operation_mode: [0, 2], as: 1}, set: {as: 0, hs: 0, es: 0, pm: 0, queue: 0}}
      - {when: {operation_mode: [0, 2], enabling_device_stop: [1, 2]}, set: {enabling_device_stop: 0}}
  - stimulus: operation-mode
    args: [manual]
    section: "3.3.5; 3.3.4"
    effect:
      - {when: {operation_mode: [0, 1]}, set: {operation_mode: 2, operation_mode_stop: 2}}
      - {when: {operation_mode: [0, 1], as: 1}, set: {as: 0, hs: 0, es: 0, pm: 0, queue: 0}}
      - {when: {operation_mode: [0, 1], enabling_device: 0}, set: {enabling_device_stop: 1}}
  - stimulus: voltage-fluctuation
    section: "3.3.7"
    notes: "[3082][1], full stop, motor power removed, then [3082][2]."
    effect:
      - {set: {voltage_stop: 2}}
      - *power_removed
  - stimulus: reboot
    section: "3.3.8"
    notes: "Every connection is closed; after the restart [3083][2] until the Reset button."
    effect:
      - {boot: true}
      - {set: {reboot_stop: 2}}
  - stimulus: redundancy-fault
    section: "3.3.9"
    notes: "Only a reboot clears it."
    effect:
      - {set: {redundancy_fault: 1}}
      - *power_removed
  - stimulus: standstill-fault
    section: "3.3.10"
    notes: "[3085][1], motor power removed; [3085][2] once the robot has stopped (a moment later)."
    effect:
      - {set: {standstill_fault: 1}}
      - *power_removed
  - stimulus: minor-error
    args: ["1"]
    section: "3.3.11"
    effect:
      - {set: {minor_error: 1}}
      - *power_removed
  - {stimulus: minor-error, args: ["0"], section: "3.3.11", effect: [{when: {minor_error: 1}, set: {minor_error: 2}}]}
  - stimulus: fault
    args: ["3005", "3026", "3027", "3029", "3037", "3041", "3043", "3044", "3045", "3049"]
    section: "3.3.1; Table 1"
    notes: "Error mode when activated (stop, queue cleared, es = 1, pm = 1); deactivated: reported only."
    effect:
      - &error_mode {when: {as: 1}, set: {es: 1, pm: 1, queue: 0}}
  - stimulus: fault
    args: ["3006", "3046", "3009", "3047", "3050"]
    section: "3.3.1; Table 1 [1025]"
    notes: "An error ResetError cannot clear ([1025]); activation fails until a reboot. 3009, 3047 and 3050 are the emulator's reading (not stated)."
    errata: [ERRATA-X-5]
    effect:
      - {set: {fault_unresettable: 1}}
      - *error_mode
  - {stimulus: fault, args: ["3014", "3042"], section: "Table 1", notes: "Reported only, no error mode (not stated).", effect: []}
  - stimulus: torque-limit
    args: ["1"]
    section: "MC › SetTorqueLimitsCfg (p. 173); §3.3.1"
    effect:
      - {set: {torque_limit: 1}}
      - {when: {torque_limit: 0, torque_severity: 2, as: 1}, set: {pm: 1}}
      - {when: {torque_limit: 0, torque_severity: 4, as: 1}, set: {es: 1, pm: 1, queue: 0}}
  - {stimulus: torque-limit, args: ["0"], section: "MC › SetTorqueLimitsCfg (p. 173)", effect: [{set: {torque_limit: 0}}]}
  - {stimulus: drive-overload, args: ["1"], section: "Table 3 [3048]", effect: [{set: {drive_overload: 1}}]}
  - {stimulus: drive-overload, args: ["0"], section: "Table 3 [3048]", effect: [{set: {drive_overload: 0}}]}
  - {stimulus: hard-deceleration, section: "Table 3 [2226]", effect: [{set: {queue: 0}}]}
  - {stimulus: firmware-upgrade, args: ["1"], section: "Table 1 [3002]", effect: [{set: {firmware_upgrade: 1}}]}
  - {stimulus: firmware-upgrade, args: ["0"], section: "Table 1 [3002]", effect: [{set: {firmware_upgrade: 0}}]}
  - {stimulus: mastering-lost, args: ["1"], section: "Table 1 [1024]", effect: [{set: {mastering_lost: 1}}]}
  - {stimulus: mastering-lost, args: ["0"], section: "Table 1 [1024]", effect: [{set: {mastering_lost: 0}}]}
  - {stimulus: tool-firmware-outdated, args: ["1"], section: "Table 1 [3039]", effect: [{set: {tool_firmware_outdated: 1}}]}
  - {stimulus: tool-firmware-outdated, args: ["0"], section: "Table 1 [3039]", effect: [{set: {tool_firmware_outdated: 0}}]}
  - {stimulus: variable-store-fault, args: ["1"], section: "Table 1 [1550]", effect: [{set: {variable_store_failed: 1}}]}
  - {stimulus: variable-store-fault, args: ["0"], section: "Table 1 [1550]", effect: [{set: {variable_store_failed: 0}}]}
  - stimulus: drop-connection
    section: "3.3.6"
    errata: [ERRATA-I-1]
    notes: "A drop while the robot moves (and no watchdog is armed) is the connection-drop stop; at rest nothing happens."
    effect:
      - {when: {eom: 0, watchdog: 0}, set: {connection_drop_stop: 1, pm: 1, queue: 0}}
  - {stimulus: status, section: "3.3 (the stimulus port of docs/contracts.md)", notes: "A query: one line with the state.", effect: []}

events:
  - {code: 3004, reports: eom, section: "RC › SetEom (p. 206)", notes: "Sent when eom rises while eom_messages = 1 (and by PauseMotion / ClearMotion)."}
  - {code: 3012, reports: eob, section: "RC › SetEob (p. 205)", notes: "Sent when eob rises while eob_messages = 1."}
  - {code: 3030, section: "MC › SetCheckpoint (p. 151)", notes: "A checkpoint reached by the queue."}
  - {code: 3040, section: "MC › SetCheckpoint (p. 151); DR › GetCheckpointDiscarded", notes: "A pending checkpoint discarded."}
  - {code: 2227, section: "Table 3 [2227]"}
  - {code: 2226, section: "Table 3 [2226]"}
  - {code: 2230, section: "3.1.2; Table 3 [2230]", notes: "End of each monitoring cycle."}
  - {code: 3028, reports: torque_limit, section: "MC › SetTorqueLimitsCfg (p. 173)"}
  - {code: 3048, reports: drive_overload, section: "Table 3 [3048]"}
  - {code: 2182, section: "Table 3 [2182]"}
  - {code: 2183, section: "Table 3 [2183]"}
  - {code: 3032, reports: pstop2, section: "3.3.2"}
  - {code: 3069, reports: pstop1, section: "3.3.3"}
  - {code: 3070, reports: estop, section: "3.3.3"}
  - {code: 3080, reports: operation_mode_stop, section: "3.3.5"}
  - {code: 3081, reports: enabling_device_stop, section: "3.3.4"}
  - {code: 3082, reports: voltage_stop, section: "3.3.7"}
  - {code: 3083, reports: reboot_stop, section: "3.3.8"}
  - {code: 3084, reports: redundancy_fault, section: "3.3.9"}
  - {code: 3085, reports: standstill_fault, section: "3.3.10"}
  - {code: 3086, reports: connection_drop_stop, section: "3.3.6", errata: [ERRATA-I-1]}
  - {code: 3087, reports: minor_error, section: "3.3.11"}
