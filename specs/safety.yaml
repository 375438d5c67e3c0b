# The error and safety-stop sequences of §3.3 (TCP/IP communication chapter, "Management of errors and
# safety stops"), one or more per sub-section 3.3.1-3.3.11. Normative for the suite and the emulator.
#
# Keys (docs/contracts.md "safety.yaml"; specs/schema/safety.schema.json):
#   needs     what the run must offer: stimulus:<name> (the stimulus-port command of docs/contracts.md),
#             motion (the robot really moves), deactivation (the sequence deactivates the robot itself).
#   setup     steps from the normal state to the sequence's starting point.
#   steps     the sequence proper; each step is a `stimulus` (stimulus-port command), a `send` (a command
#             as sent on the control port) or neither (it only waits for what follows the previous
#             step), then:
#     expect    messages that must follow the step (on the control or monitoring port unless `port`
#               names one). `any_order: true` where the manual joins them with "along with" / "and"
#               only; otherwise in the order listed (other messages may be interleaved). A message with
#               `optional: true` is one whose presence the manual leaves open: sent or not, it is only
#               recorded. Payloads are the stop-state values as text (0 reset, 1 active, 2 resettable).
#     status    fields of [2007][as, hs, sm, es, pm, eob, eom] (GetStatusRobot) once the step's messages
#               have arrived. Only fields the manual states (or that follow from a field's definition,
#               e.g. motors without power = not activated) are given.
#     refused   commands sent while the step's condition holds, with the error code that refuses them.
#   recovery  steps back to the normal state; run whatever happened, their expectations are not verdicts.
# The normal state, before setup and after recovery: control and monitoring connections open, robot
# activated, not in error, not paused, no safety stop, operation-mode key on Automatic, factory
# persistent settings (P-Stop 2 "clear motion"), motion queue empty.
# Where the manual leaves a message out (e.g. whether [2004]/[2044] accompany an operation-mode stop),
# it is absent or optional here: the suite never demands what the manual does not say.
# The connection-drop code is [3086] (errata ERRATA-I-1: §3.3.6 prints [3081], which Table 3 reserves
# for the enabling device; an endpoint that uses [3081] there is informational).
spec_version: "1.0.0"
sequences:

  # --------------------------------------------------------------------------------------------------
  # §3.3.1 Errors detected by the robot
  # --------------------------------------------------------------------------------------------------
  - id: SEQ-ERROR-MODE
    section: "3.3.1"
    title: Error mode after a motion error, then ResetError and ResumeMotion
    needs: [stimulus:fault]
    errata: [ERRATA-I-16, ERRATA-I-17, ERRATA-R-5]
    setup:
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
    steps:
      - stimulus: fault 3005
        expect: {messages: [{code: 3005}]}
        status: {as: 1, es: 1, pm: 1}
        refused:
          - {send: "SetJointVel(25)", code: 1011}
          - {send: "MoveJointsRel(0,0,0,0)", code: 1011}
        notes: "§3.3.1: the robot enters error mode (es = 1; RT › GetStatusRobot: pm is also 1 in error mode), the motion queue is cleared, and other commands are answered [1011] until ResetError (queued commands must be refused; whether data requests are, is ERRATA-I-16). Pending checkpoints are discarded with [3040] (position not stated)."
      - send: ResetError
        expect: {messages: [{code: 2005}]}
        status: {es: 0, pm: 1}
        notes: "After the reset the robot executes request commands and accumulates motion commands, which run only after ResumeMotion: it is still paused, so pm stays 1 (ERRATA-R-5, as PROTO-ERROR-MODE-RESUME-NEEDED)."
      - send: ResumeMotion
        expect: {messages: [{code: 2043}]}
        status: {es: 0, pm: 0}
    recovery:
      - send: ResetError
      - send: ResumeMotion

  - id: SEQ-TORQUE-LIMIT-ERROR
    section: "3.3.1"
    title: Error mode after an exceeded torque limit with severity 4
    needs: [stimulus:torque-limit]
    errata: [ERRATA-I-43, ERRATA-R-5]
    setup:
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
      - send: "SetTorqueLimitsCfg(4,2)"
        notes: "Queued: no reply (MC › SetTorqueLimitsCfg p. 173). The checkpoint below proves it has been executed."
      - send: "SetCheckpoint(1)"
        expect: {messages: [{code: 3030, payload: ["1"]}]}
    steps:
      - stimulus: torque-limit 1
        expect:
          any_order: true
          messages: [{code: 3028, payload: ["1"]}, {code: 3029}]
        status: {es: 1, pm: 1}
        refused:
          - {send: "SetJointVel(25)", code: 1011}
        notes: "§3.3.1 names an exceeded torque limit as a hardware cause of error mode; with severity 4 the robot sends the status [3028][1] and the error [3029] (order not stated)."
      - stimulus: torque-limit 0
        expect: {messages: [{code: 3028, payload: ["0"]}]}
        notes: "[3028] is sent on each change while the severity is above 0."
      - send: ResetError
        expect: {messages: [{code: 2005}]}
        status: {es: 0, pm: 1}
        notes: "§3.3.1: motion waits for ResumeMotion after the reset, so pm stays 1 (ERRATA-R-5)."
      - send: ResumeMotion
        expect: {messages: [{code: 2043}]}
        status: {pm: 0}
    recovery:
      - stimulus: torque-limit 0
      - send: ResetError
      - send: ResumeMotion
      - send: "SetTorqueLimitsCfg(0,2)"

  # --------------------------------------------------------------------------------------------------
  # §3.3.2 P-Stop 2 (both configurations of CC › SetPStop2Cfg p. 185; it needs a deactivated robot)
  # --------------------------------------------------------------------------------------------------
  - id: SEQ-PSTOP2-CLEAR
    section: "3.3.2"
    title: P-Stop 2 in the "Clear motion" configuration (SetPStop2Cfg(3), factory)
    needs: [stimulus:pstop2, deactivation]
    errata: [ERRATA-R-8]
    setup:
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
        notes: "Makes the DeactivateRobot below well defined (its reply while deactivated is not stated)."
      - send: DeactivateRobot
        expect: {messages: [{code: 2004}]}
      - send: "SetPStop2Cfg(3)"
        expect: {messages: [{code: 2178}]}
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
      - send: "SetJointVel(1)"
      - send: "MoveJointsRel(4,0,0,0)"
        notes: "A short, very slow joint move (seconds at 1 %): the P-Stop 2 comes while the robot is moving, so the two configurations differ in what is left of it."
    steps:
      - stimulus: pstop2 1
        expect: {messages: [{code: 3032, payload: ["1"]}]}
        status: {as: 1, eob: 1}
        notes: "The robot decelerates to a stop; motors and EOAT stay powered (brakes not applied) but immobilised until the stop is reset. Clear motion (CC › SetPStop2Cfg p. 185, the name of the configuration): the rest of the move is deleted, so nothing is left to run (eob = 1: queue empty, not moving; in Pause motion it is 0)."
      - send: "MoveJointsRel(4,0,0,0)"
        expect: {messages: [{code: 3032, payload: ["1"]}]}
        status: {eob: 1}
        notes: "A motion command while the signal is still active (robot activated) is ignored in Clear-motion mode and [3032][1] is sent again: a real move, so a move queued instead of ignored would show (eob = 0)."
      - send: GetCmdPendingCount
        expect: {messages: [{code: 2080, payload: ["0"]}]}
        notes: "Nothing was queued (DR › GetCmdPendingCount: the number of commands in the motion queue)."
      - stimulus: pstop2 0
        expect: {messages: [{code: 3032, payload: ["2"]}]}
      - send: ResumeMotion
        expect:
          any_order: true
          messages: [{code: 2043}, {code: 3032, payload: ["0"]}]
        status: {eob: 1}
        notes: "'The robot will then respond with the messages [2043][Motion resumed.] and [3032][0].' Nothing runs after the reset: the interrupted move was cleared and the later one ignored."
    recovery:
      - stimulus: pstop2 0
      - send: ResumeMotion
      - send: ClearMotion
      - send: ResumeMotion
      - send: "SetJointVel(25)"

  - id: SEQ-PSTOP2-PAUSE
    section: "3.3.2"
    title: P-Stop 2 in the "Pause motion" configuration (SetPStop2Cfg(2))
    needs: [stimulus:pstop2, deactivation]
    setup:
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
        notes: "Makes the DeactivateRobot below well defined (its reply while deactivated is not stated)."
      - send: DeactivateRobot
        expect: {messages: [{code: 2004}]}
      - send: "SetPStop2Cfg(2)"
        expect: {messages: [{code: 2178}]}
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
      - send: "SetJointVel(1)"
      - send: "MoveJointsRel(4,0,0,0)"
        notes: "A short, very slow joint move (seconds at 1 %): the P-Stop 2 comes while the robot is moving."
    steps:
      - stimulus: pstop2 1
        expect: {messages: [{code: 3032, payload: ["1"]}]}
        status: {as: 1, eob: 0}
        notes: "Pause motion: the robot stops but keeps the rest of the move (eob = 0: not at the end of the block; in Clear motion it is 1)."
      - send: "MoveJointsRel(-4,0,0,0)"
        notes: "In Pause-motion mode commands continue to be accepted (queued) during the stop: no refusal and no repeated [3032][1] (the manual states no message for this step). It takes the robot back where the sequence started."
      - send: "SetCheckpoint(32)"
        notes: "Queued behind the move: reached only once the interrupted move and the queued one have both run."
      - stimulus: pstop2 0
        expect: {messages: [{code: 3032, payload: ["2"]}]}
      - send: ResumeMotion
        expect:
          any_order: true
          messages: [{code: 2043}, {code: 3032, payload: ["0"]}]
      - expect: {messages: [{code: 3030, payload: ["32"]}]}
        status: {eob: 1}
        notes: "'…the trajectory resumes from where it stopped' (§3.3.2, facts 5.3) and the commands queued during the stop run: the checkpoint behind them is reached (MC › SetCheckpoint: [3030][n])."
    recovery:
      - stimulus: pstop2 0
      - send: ResumeMotion
      - send: DeactivateRobot
      - send: "SetPStop2Cfg(3)"
        expect: {messages: [{code: 2178}]}
        notes: "Restores the factory configuration (persistent setting)."
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}

  # --------------------------------------------------------------------------------------------------
  # §3.3.3 E-Stop and P-Stop 1
  # --------------------------------------------------------------------------------------------------
  - id: SEQ-ESTOP
    section: "3.3.3"
    title: E-Stop
    needs: [stimulus:estop, stimulus:reset]
    setup:
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
    steps:
      - stimulus: estop 1
        expect:
          any_order: true
          messages: [{code: 3070, payload: ["1"]}, {code: 2044}, {code: 2004}]
        status: {as: 0}
        refused:
          - {send: "MoveJoints(0,0,-50,0)", code: 1005}
          - {send: "SetJointVel(25)", code: 1005}
        notes: "Full stop, motor power cut, brakes applied, robot deactivated: '[3070][1], along with the messages [2044] and [2004]'. Queued commands need an activated robot ([1005] on their pages); the reply to ActivateRobot while the E-Stop is active is not stated."
      - stimulus: estop 0
        expect: {messages: [{code: 3070, payload: ["2"]}]}
        status: {as: 0}
      - stimulus: reset
        expect: {messages: [{code: 3070, payload: ["0"]}]}
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
        status: {as: 1}
    recovery:
      - stimulus: estop 0
      - stimulus: reset
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}

  - id: SEQ-PSTOP1
    section: "3.3.3"
    title: P-Stop 1 in automatic mode
    needs: [stimulus:pstop1, stimulus:reset]
    setup:
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
    steps:
      - stimulus: pstop1 1
        expect:
          any_order: true
          messages: [{code: 3069, payload: ["1"]}, {code: 2044}, {code: 2004}]
        status: {as: 0}
        refused:
          - {send: "MoveJoints(0,0,-50,0)", code: 1005}
          - {send: "SetJointVel(25)", code: 1005}
        notes: "In automatic mode: full stop, power to the motors and to the MVK01 vacuum generator cut, brakes applied, robot deactivated: '[3069][1], along with the messages [2044] and [2004]'. P-Stop 1 in manual mode is not stated."
      - stimulus: pstop1 0
        expect: {messages: [{code: 3069, payload: ["2"]}]}
      - stimulus: reset
        expect: {messages: [{code: 3069, payload: ["0"]}]}
        notes: "The I/O and vacuum module is powered again."
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
        status: {as: 1}
    recovery:
      - stimulus: pstop1 0
      - stimulus: reset
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}

  # --------------------------------------------------------------------------------------------------
  # §3.3.4 Enabling device (manual mode)
  # --------------------------------------------------------------------------------------------------
  - id: SEQ-ENABLING-DEVICE
    section: "3.3.4"
    title: Enabling device released and pressed again in manual mode
    needs: [stimulus:operation-mode, stimulus:enabling-device, stimulus:reset]
    setup:
      - stimulus: enabling-device 0
        notes: "Released while the key is on Automatic, where §3.3.4 gives it no role (no message expected): the key switch below then finds it released."
      - stimulus: operation-mode manual
        expect:
          any_order: true
          messages: [{code: 3080, payload: ["2"]}, {code: 3081, payload: ["1"]}]
        notes: "§3.3.5: turning the key stops the robot and removes motor power ([3080][2] for Manual). §3.3.4: 'Whenever the enabling device is not pressed halfway, the safety signal [3081][1] is sent' — it is released as the robot enters manual mode."
      - stimulus: reset
        expect: {messages: [{code: 3080, payload: ["0"]}]}
      - stimulus: enabling-device 1
        expect: {messages: [{code: 3081, payload: ["2"]}]}
        notes: "§3.3.5: in manual mode the enabling device must be pressed half-way before activation; §3.3.4: pressed half-way again, [3081][2] (ResumeMotion is then allowed)."
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
      - send: ResumeMotion
        expect:
          any_order: true
          messages: [{code: 2043}, {code: 3081, payload: ["0"], optional: true}]
    steps:
      - stimulus: enabling-device 0
        expect: {messages: [{code: 3081, payload: ["1"]}]}
        status: {pm: 1}
        notes: "'Whenever the enabling device is not pressed halfway, the safety signal [3081][1] is sent, and the robot motion is paused.'"
      - stimulus: enabling-device 1
        expect: {messages: [{code: 3081, payload: ["2"]}]}
        notes: "Pressed half-way again: ResumeMotion is now allowed."
      - send: ResumeMotion
        expect:
          any_order: true
          messages: [{code: 3081, payload: ["0"]}, {code: 2043}]
        status: {pm: 0}
        notes: "'…it will produce the messages [3081][0] and [2043][Motion resumed.]'"
    recovery:
      - stimulus: enabling-device 1
      - stimulus: operation-mode automatic
        expect: {messages: [{code: 3080, payload: ["2"]}]}
      - stimulus: reset
        expect: {messages: [{code: 3080, payload: ["0"]}]}
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
      - send: ResumeMotion

  # --------------------------------------------------------------------------------------------------
  # §3.3.5 Operation mode switch
  # --------------------------------------------------------------------------------------------------
  - id: SEQ-OPERATION-MODE
    section: "3.3.5"
    title: Operation-mode key switched to Locked, then back to Automatic
    needs: [stimulus:operation-mode, stimulus:reset]
    errata: [ERRATA-R-9, ERRATA-R-7]
    setup:
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
    steps:
      - stimulus: operation-mode locked
        expect:
          any_order: true
          messages:
            - {code: 3080, payload: ["1"]}
            - {code: 2044, optional: true}
            - {code: 2004, optional: true}
        status: {as: 0}
        refused:
          - {send: "SetJointVel(25)", code: 1005}
        notes: "Any change of the key position stops the robot and removes power from the motors (so it is no longer activated: it must be activated again, §3.3.5). Locked gives [3080][1]. Whether [2044]/[2004] accompany it is not stated (recorded only)."
      - stimulus: operation-mode automatic
        expect: {messages: [{code: 3080, payload: ["2"]}]}
        notes: "Switching to Automatic (or Manual) gives [3080][2]."
      - stimulus: reset
        expect: {messages: [{code: 3080, payload: ["0"]}]}
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
        status: {as: 1}
    recovery:
      - stimulus: operation-mode automatic
      - stimulus: reset
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}

  - id: SEQ-OPERATION-MODE-MANUAL
    section: "3.3.5"
    title: Operation-mode key switched to Manual, activation with the enabling device, back to Automatic
    needs: [stimulus:operation-mode, stimulus:enabling-device, stimulus:reset]
    errata: [ERRATA-R-9, ERRATA-R-7]
    setup:
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
      - stimulus: enabling-device 0
        notes: "Released while the key is on Automatic (no role there, §3.3.4): the key switch below finds it released."
    steps:
      - stimulus: operation-mode manual
        expect:
          any_order: true
          messages:
            - {code: 3080, payload: ["2"]}
            - {code: 3081, payload: ["1"]}
            - {code: 2044, optional: true}
            - {code: 2004, optional: true}
        status: {as: 0}
        notes: "Automatic or Manual gives [3080][2]; motor power is removed. §3.3.4: 'Whenever the enabling device is not pressed halfway, the safety signal [3081][1] is sent' (it is released). [2044]/[2004] are recorded only."
      - stimulus: reset
        expect: {messages: [{code: 3080, payload: ["0"]}]}
      - stimulus: enabling-device 1
        expect: {messages: [{code: 3081, payload: ["2"]}]}
        notes: "'in addition to pressing the Reset button, the enabling device must be pressed halfway (or released and pressed halfway again)'."
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
        status: {as: 1}
      - stimulus: operation-mode automatic
        expect: {messages: [{code: 3080, payload: ["2"]}]}
        status: {as: 0}
      - stimulus: reset
        expect: {messages: [{code: 3080, payload: ["0"]}]}
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
        status: {as: 1}
    recovery:
      - stimulus: enabling-device 1
      - stimulus: operation-mode automatic
      - stimulus: reset
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
      - send: ResumeMotion

  # --------------------------------------------------------------------------------------------------
  # §3.3.6 Communication drop and connection watchdog (code [3086], ERRATA-I-1)
  # --------------------------------------------------------------------------------------------------
  - id: SEQ-COMMUNICATION-DROP
    section: "3.3.6"
    title: Control connection dropped while the robot moves
    needs: [stimulus:drop-connection, motion]
    errata: [ERRATA-I-1]
    setup:
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
      - send: "SetJointVel(1)"
      - send: "MoveJointsRel(10,0,0,0)"
        notes: "A short, very slow joint move near the current posture (several seconds at 1 %): the drop must happen while the robot is moving."
    steps:
      - stimulus: drop-connection
        expect: {messages: [{code: 3086, payload: ["1"], port: monitoring}]}
        motion: stopped
        notes: "'…it will immediately stop the motion' (motion: stopped: the [2026] joint positions no longer change). The robot supervises the TCP connection: a drop while moving stops the motion at once and raises [3086][1] (§3.3.6 prints [3081][1], ERRATA-I-1). Detection takes from a few ms to several seconds. The control client is gone, so the message is observed on the monitoring port. Without a stimulus port the suite can cause the same drop by closing its control socket."
      - send: GetStatusRobot
        expect:
          any_order: true
          messages: [{code: 3086, payload: ["2"]}, {code: 2007}]
        notes: "Sending reopens the control connection: 'once a new TCP/IP connection is established, the robot will send [3086][2]'."
      - send: ResumeMotion
        expect:
          any_order: true
          messages: [{code: 3086, payload: ["0"]}, {code: 2043, optional: true}]
        notes: "§3.3.6 names only [3086][0] as the answer; the ResumeMotion page lists [2043] (recorded only)."
    recovery:
      - send: ClearMotion
      - send: ResumeMotion
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
      - send: "SetJointVel(25)"

  - id: SEQ-CONNECTION-WATCHDOG
    section: "3.3.6"
    title: Connection watchdog expires without a refresh
    needs: []
    errata: [ERRATA-I-1]
    setup:
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
    steps:
      - send: "ConnectionWatchdog(0.5)"
        expect: {messages: [{code: 2177, payload: ["1"]}]}
        notes: "RC › ConnectionWatchdog (p. 194): [2177][1] when armed for the first time."
      - expect: {messages: [{code: 3086, payload: ["1"], port: monitoring}]}
        connection: closed
        notes: "No ConnectionWatchdog is sent any more (nothing else refreshes it): when 0.5 s pass without a refresh (no ConnectionWatchdog received before the timeout) 'the robot will drop the TCP connection' (connection: closed, the suite waits for the close) and raises [3086][1] whether or not it is moving (§3.3.6; ERRATA-I-1)."
      - send: GetStatusRobot
        expect:
          any_order: true
          messages: [{code: 3086, payload: ["2"]}, {code: 2007}]
        notes: "Sending reopens the control connection; once it is established the robot sends [3086][2]."
      - send: ResumeMotion
        expect:
          any_order: true
          messages: [{code: 3086, payload: ["0"]}, {code: 2043, optional: true}]
    recovery:
      - send: "ConnectionWatchdog(0)"
      - send: ResumeMotion
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}

  # --------------------------------------------------------------------------------------------------
  # §3.3.7 Supply voltage fluctuation
  # --------------------------------------------------------------------------------------------------
  - id: SEQ-VOLTAGE-FLUCTUATION
    section: "3.3.7"
    title: Short supply-voltage fluctuation
    needs: [stimulus:voltage-fluctuation, stimulus:reset]
    errata: [ERRATA-R-9]
    setup:
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
    steps:
      - stimulus: voltage-fluctuation
        expect:
          any_order: true
          messages:
            - {code: 3082, payload: ["1"]}
            - {code: 2044, optional: true}
            - {code: 2004, optional: true}
        notes: "'…it will generate the signal [3082][1], decelerate to a full stop, remove power from its motors, and then send the message [3082][2].' Whether [2044]/[2004] are sent is not stated."
      - expect: {messages: [{code: 3082, payload: ["2"]}]}
        status: {as: 0}
        notes: "[3082][2] follows [3082][1], once the robot has stopped and its motors are unpowered."
      - stimulus: reset
        expect: {messages: [{code: 3082, payload: ["0"]}]}
        notes: "A larger or longer fluctuation makes the robot switch off and reboot (not exercised)."
    recovery:
      - stimulus: reset
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}

  # --------------------------------------------------------------------------------------------------
  # §3.3.8 Robot reboot
  # --------------------------------------------------------------------------------------------------
  - id: SEQ-REBOOT
    section: "3.3.8"
    title: Robot reboot, motors powered by the Reset button
    needs: [stimulus:reboot, stimulus:reset]
    errata: [ERRATA-X-11, ERRATA-R-12]
    setup:
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
    steps:
      - stimulus: reboot
        expect: {messages: [{code: 3083, payload: ["2"]}]}
        notes: "Every connection is closed by the reboot; the suite reconnects once the robot has booted (RebootRobot, RC p. 201, is the command that does the same on a deactivated robot). 'After a reboot … the message [3083][2] is sent': no connection exists while the robot boots, so it is required on the first connection after it (ERRATA-R-12)."
      - send: "GetSafetyStopStatus(3083)"
        expect: {messages: [{code: 3083, payload: ["2"]}]}
        status: {as: 0}
        notes: "The stop state read back (RT › GetSafetyStopStatus p. 287): still 2 until the Reset button; sending reopens the control connection."
      - stimulus: reset
        expect: {messages: [{code: 3083, payload: ["0"]}]}
        notes: "'Once the Reset button is pressed, the message [3083][0] is sent, and the robot motors are powered.'"
    recovery:
      - stimulus: reset
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}

  # --------------------------------------------------------------------------------------------------
  # §3.3.9 Redundancy fault
  # --------------------------------------------------------------------------------------------------
  - id: SEQ-REDUNDANCY-FAULT
    section: "3.3.9"
    title: Redundant safety-signal mismatch
    needs: [stimulus:redundancy-fault, stimulus:reboot, stimulus:reset]
    errata: [ERRATA-R-9]
    setup:
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
    steps:
      - stimulus: redundancy-fault
        expect:
          any_order: true
          messages:
            - {code: 3084, payload: ["1"]}
            - {code: 2044, optional: true}
            - {code: 2004, optional: true}
        status: {as: 0}
        notes: "A mismatch of a redundant safety signal (E-Stop, P-Stop 1, P-Stop 2, enabling device) for more than 1 s: immediate deceleration to a full stop, motor power removed, [3084][1]. Tables 2/3 give only the values 0/1."
    recovery:
      - stimulus: reboot
        notes: "§3.3.9 states no recovery; the cyclic RedundancyFaultResettable is always 0, so a reboot is needed."
      - send: GetStatusRobot
      - stimulus: reset
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}

  # --------------------------------------------------------------------------------------------------
  # §3.3.10 Standstill fault
  # --------------------------------------------------------------------------------------------------
  - id: SEQ-STANDSTILL-FAULT
    section: "3.3.10"
    title: Robot moves while it should stand still in pause mode
    needs: [stimulus:standstill-fault, stimulus:reset]
    errata: [ERRATA-I-24, ERRATA-R-9]
    setup:
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
      - send: PauseMotion
        expect: {messages: [{code: 2042}]}
        notes: "The fault concerns a robot that is supposed to be in pause mode."
    steps:
      - stimulus: standstill-fault
        expect:
          any_order: true
          messages:
            - {code: 3085, payload: ["1"]}
            - {code: 2044, optional: true}
            - {code: 2004, optional: true}
        notes: "'…the message [3085][1] is sent, power to the motors is removed…' (Tables 2/3 list only 0/2: ERRATA-I-24)."
      - expect: {messages: [{code: 3085, payload: ["2"]}]}
        status: {as: 0}
        notes: "'…and once the robot comes to a complete stop, the message [3085][2] is sent.'"
      - stimulus: reset
        expect: {messages: [{code: 3085, payload: ["0"]}]}
    recovery:
      - stimulus: reset
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
      - send: ResumeMotion

  # --------------------------------------------------------------------------------------------------
  # §3.3.11 Minor error
  # --------------------------------------------------------------------------------------------------
  - id: SEQ-MINOR-ERROR
    section: "3.3.11"
    title: Minor error (e.g. reset signal held too long)
    needs: [stimulus:minor-error, stimulus:reset]
    errata: [ERRATA-I-42, ERRATA-R-9]
    setup:
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
    steps:
      - stimulus: minor-error 1
        expect:
          any_order: true
          messages:
            - {code: 3087, payload: ["1"]}
            - {code: 2044, optional: true}
            - {code: 2004, optional: true}
        status: {as: 0}
        refused:
          - {send: "SetJointVel(25)", code: 1005}
        notes: "Power is removed from the motors and [3087][1] is sent; Table 3: 'Motor voltage is removed and robot is deactivated'."
      - stimulus: minor-error 0
        expect: {messages: [{code: 3087, payload: ["2"]}]}
        notes: "Once the error source is resolved, [3087][2] is sent."
      - stimulus: reset
        notes: "'Afterward, following a reset, the message [3087][0] is sent.' Which reset (the Reset button or ResumeMotion, CY Table 21) is ERRATA-I-42: either clears it, so [3087][0] is required after this step or after the ResumeMotion below (step 6)."
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
        status: {as: 1}
      - send: ResumeMotion
        expect: {messages: [{code: 2043}]}
      - expect:
          since_step: 3
          messages: [{code: 3087, payload: ["0"]}]
        notes: "'…following a reset, the message [3087][0] is sent': required once, after the Reset button (step 3) or after ResumeMotion (step 5), whichever reset clears it (ERRATA-I-42)."
      - send: "GetSafetyStopStatus(3087)"
        expect: {messages: [{code: 3087, payload: ["0"]}]}
        notes: "Whichever reset cleared it, the minor error is now reset (RT › GetSafetyStopStatus p. 287)."
    recovery:
      - stimulus: minor-error 0
      - stimulus: reset
      - send: ActivateRobot
        expect: {messages: [{code: 2000}]}
      - send: ResumeMotion
