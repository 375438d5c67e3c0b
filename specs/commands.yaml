# Every command of the MCS500 TCP/Text API (Programming Manual for the MCS500, firmware 11.3, and its
# "TCP/IP communication" chapter), one entry each. Normative for the whole product.
#
# Keys (docs/contracts.md "commands.yaml"): name, id, section, chapter_section, category, execution, args,
# variadic, default, persistence, replies, errors, requires, readback, robots, other_robot_replies, errata.
# Extensions used here (the loader models them: conformance/spec CommandSpec / ArgSpec):
#   source          absent = the command has a page in the manual; "manual-no-page" = named in the manual
#                   without a page (GetJoints, GetPose, GetStatusGripper); "mecademicpy" = a name the vendor
#                   client 3.0.3 sends that the manual does not document (errata ERRATA-P-6).
#   open            true: the manual does not say how an MCS500 behaves; every check of this entry is
#                   informational (observed behaviour is recorded, never counted as a deviation).
#   open_keys       the keys of this entry whose content the manual does not fully state (checks on those
#                   keys are informational), e.g. [replies] when no success reply is printed.
#   emits           messages the command causes besides its direct reply (checkpoint, EOB/EOM, status
#                   changes on the monitoring port, safety-stop clears). Never demanded by command checks.
#   replies_by_arg  which success code answers which argument value ({arg: {"value": [codes]}}).
#   accepts_arity / arity_reading   other argument counts a robot may accept (errata ERRATA-P-1/P-2).
#   example         one valid invocation (the manual's own example where it gives one).
#   disruptive      true: the command closes or disables the TCP/IP link (never sent casually).
#   notes           the facts a check needs that do not fit a key.
#   arg keys beyond contracts.md: range_error (code for an out-of-range value; default 1003),
#   also_accepts (in-band special values outside min/max, e.g. 0 = cancel), may_accept (a range a robot
#   may accept beyond the manual's, never a deviation), profile_by (range from the profile chosen by
#   another argument), pattern / max_length (strings), depends_on.
#   constraints     relations between arguments, as text.
# Conventions: requires [activated, not-in-error] = the page's "ready for motion" restriction (errors
# [1005], [1011]); [activated] = activated only ([1005]); [deactivated] = DEACT ([1026], Table 1);
# [any] = any robot state. Where an erratum leaves two reply codes (GetWrf, GetPStop2Cfg, GetOperationMode),
# `replies` lists both and the first is the reading errata.yaml chooses. Every command with arguments
# may answer [1003] (Table 1). Queued commands have no success reply (replies: [], §3.2.2). A command
# that lists no error code for an unmet requirement has `requires` in open_keys (the code is not stated).
spec_version: "1.0.0"
commands:

  # ------------------------------------------------------------------------------------------------
  # Motion commands (MC, 34 commands, all queued; settings default-initialised at boot and deactivation)
  # ------------------------------------------------------------------------------------------------
  - name: Delay
    id: CMD-Delay
    section: "MC › Delay (p. 129)"
    chapter_section: "3.1.4"
    category: motion
    execution: queued
    args:
      - {name: t, type: float, unit: s}
    variadic: false
    persistence: none
    replies: []
    errors: [1003, 1005, 1011]
    requires: [activated, not-in-error]
    robots: [mcs500]
    open_keys: [args]
    example: "Delay(0.5)"
    notes: "Waits until the preceding motions finish, then pauses for t (time-scaled by SetTimeScaling). Range of t not stated; no default."

  - name: MoveJoints
    id: CMD-MoveJoints
    section: "MC › MoveJoints (p. 130)"
    chapter_section: "3.1.3"
    category: motion
    execution: queued
    args:
      - {name: theta1, type: float, unit: deg, profile: joints.theta1, range_error: 1007}
      - {name: theta2, type: float, unit: deg, profile: joints.theta2, range_error: 1007}
      - {name: d3, type: float, unit: mm, profile: joints.d3, range_error: 1007}
      - {name: theta4, type: float, unit: deg, profile: joints.theta4, range_error: 1007}
    variadic: false
    persistence: none
    replies: []
    errors: [1003, 1005, 1007, 1011]
    requires: [activated, not-in-error]
    robots: [mcs500]
    example: "MoveJoints(20,-20,-50,45)"
    notes: "Exactly 4 arguments (the vendor client also sends 4). Ignores SetConf/SetConfTurn; may cross singularities. [1007] when a target lies outside the effective (user or factory) joint limits."

  - name: MoveJointsRel
    id: CMD-MoveJointsRel
    section: "MC › MoveJointsRel (p. 132)"
    category: motion
    execution: queued
    args:
      - {name: dtheta1, type: float, unit: deg}
      - {name: dtheta2, type: float, unit: deg}
      - {name: dd3, type: float, unit: mm}
      - {name: dtheta4, type: float, unit: deg}
    variadic: false
    persistence: none
    replies: []
    errors: [1003, 1005, 1007, 1011]
    requires: [activated, not-in-error]
    robots: [mcs500]
    example: "MoveJointsRel(10,0,0,0)"
    notes: "Relative displacements of any sign; [1007] when the resulting position would leave the joint limits."

  - name: MoveJointsVel
    id: CMD-MoveJointsVel
    section: "MC › MoveJointsVel (p. 133)"
    category: motion
    execution: queued
    args:
      - {name: omega1, type: float, unit: deg/s}
      - {name: omega2, type: float, unit: deg/s}
      - {name: v3, type: float, unit: mm/s}
      - {name: omega4, type: float, unit: deg/s}
    variadic: false
    persistence: none
    replies: []
    errors: [1003, 1005, 1011]
    requires: [activated, not-in-error]
    emits: [2051]
    robots: [mcs500]
    open_keys: [args]
    example: "MoveJointsVel(5,0,0,0)"
    notes: "Velocity mode: effective for the SetVelTimeout period, then decelerates. No error at a joint limit (stops just before it). Maximum velocities are in the user manual, not stated here. [2051] possible in recovery mode."

  - name: MoveJump
    id: CMD-MoveJump
    section: "MC › MoveJump (p. 134)"
    category: motion
    execution: queued
    args:
      - {name: x, type: float, unit: mm}
      - {name: y, type: float, unit: mm}
      - {name: z, type: float, unit: mm}
      - {name: gamma, type: float, unit: deg}
    variadic: false
    accepts_arity: [4, 6]
    arity_reading: "a robot may accept 6 (x,y,z,0,0,γ); the suite sends 4"
    persistence: none
    replies: []
    errors: [1003, 1005, 1011, 1016]
    requires: [activated, not-in-error]
    robots: [mcs500]
    errata: [ERRATA-P-1]
    example: "MoveJump(150,100,150,0)"
    notes: "Uses SetJointVel/SetJointAcc, SetMoveJumpHeight and SetMoveJumpApproachVel. Not supported in time-based move mode (SetMoveMode(1)); the error for that case is not stated. Blending must be off between two MoveJump or MoveJump then MovePose."

  - name: MoveLin
    id: CMD-MoveLin
    section: "MC › MoveLin (p. 136)"
    chapter_section: "3.1.3"
    category: motion
    execution: queued
    args:
      - {name: x, type: float, unit: mm}
      - {name: y, type: float, unit: mm}
      - {name: z, type: float, unit: mm}
      - {name: gamma, type: float, unit: deg}
    variadic: false
    accepts_arity: [4, 6]
    arity_reading: "a robot may accept 6 (x,y,z,0,0,γ); the suite sends 4"
    persistence: none
    replies: []
    errors: [1003, 1005, 1010, 1011, 1012, 1016, 1033]
    requires: [activated, not-in-error]
    robots: [mcs500]
    errata: [ERRATA-P-1, ERRATA-I-19, ERRATA-I-39]
    example: "MoveLin(150,100,150,0)"
    notes: "Refused if the reorientation is exactly 180 deg. Executes only if start and end satisfy the desired conf/turn ([1033] otherwise). §3.1.3's silent example -MoveLin(208,50,40,0,0,90) has 6 arguments (ERRATA-I-19)."

  - name: MoveLinRelTrf
    id: CMD-MoveLinRelTrf
    section: "MC › MoveLinRelTrf (p. 138)"
    category: motion
    execution: queued
    args:
      - {name: x, type: float, unit: mm}
      - {name: y, type: float, unit: mm}
      - {name: z, type: float, unit: mm}
      - {name: gamma, type: float, unit: deg}
    variadic: false
    accepts_arity: [4, 6]
    arity_reading: "a robot may accept 6 (x,y,z,0,0,γ); the suite sends 4"
    persistence: none
    replies: []
    errors: [1003, 1005, 1010, 1011, 1012, 1016, 1033]
    requires: [activated, not-in-error]
    robots: [mcs500]
    errata: [ERRATA-P-1, ERRATA-I-39]
    example: "MoveLinRelTrf(10,0,0,0)"
    notes: "Displacement expressed in the current TRF."

  - name: MoveLinRelWrf
    id: CMD-MoveLinRelWrf
    section: "MC › MoveLinRelWrf (p. 139)"
    category: motion
    execution: queued
    args:
      - {name: x, type: float, unit: mm}
      - {name: y, type: float, unit: mm}
      - {name: z, type: float, unit: mm}
      - {name: gamma, type: float, unit: deg}
    variadic: false
    accepts_arity: [4, 6]
    arity_reading: "a robot may accept 6 (x,y,z,0,0,γ); the suite sends 4"
    persistence: none
    replies: []
    errors: [1003, 1005, 1010, 1011, 1012, 1016, 1033]
    requires: [activated, not-in-error]
    robots: [mcs500]
    errata: [ERRATA-P-1, ERRATA-I-39]
    example: "MoveLinRelWrf(10,0,0,0)"
    notes: "Displacement in a frame parallel to the WRF with its origin at the current TCP."

  - name: MoveLinVelTrf
    id: CMD-MoveLinVelTrf
    section: "MC › MoveLinVelTrf (p. 140)"
    category: motion
    execution: queued
    args:
      - {name: xdot, type: float, unit: mm/s}
      - {name: ydot, type: float, unit: mm/s}
      - {name: zdot, type: float, unit: mm/s}
      - {name: omegaz, type: float, unit: deg/s}
    variadic: false
    accepts_arity: [4, 6]
    arity_reading: "a robot may accept 6 (ẋ,ẏ,ż,0,0,ωz); the suite sends 4"
    persistence: none
    replies: []
    errors: [1003, 1005, 1011]
    requires: [activated, not-in-error]
    emits: [2051]
    robots: [mcs500]
    errata: [ERRATA-P-1]
    example: "MoveLinVelTrf(10,0,0,0)"
    notes: "Velocity mode (TRF). Stops without error at joint limits, desired-turn limits or uncrossable singularities; also stopped by PauseMotion. Velocities reduced proportionally to respect SetJointVelLimit."

  - name: MoveLinVelWrf
    id: CMD-MoveLinVelWrf
    section: "MC › MoveLinVelWrf (p. 141)"
    category: motion
    execution: queued
    args:
      - {name: xdot, type: float, unit: mm/s}
      - {name: ydot, type: float, unit: mm/s}
      - {name: zdot, type: float, unit: mm/s}
      - {name: omegaz, type: float, unit: deg/s}
    variadic: false
    accepts_arity: [4, 6]
    arity_reading: "a robot may accept 6 (ẋ,ẏ,ż,0,0,ωz); the suite sends 4"
    persistence: none
    replies: []
    errors: [1003, 1005, 1011]
    requires: [activated, not-in-error]
    emits: [2051]
    robots: [mcs500]
    errata: [ERRATA-P-1]
    example: "MoveLinVelWrf(10,0,0,0)"
    notes: "Velocity mode (WRF); as MoveLinVelTrf."

  - name: MovePose
    id: CMD-MovePose
    section: "MC › MovePose (p. 142)"
    category: motion
    execution: queued
    args:
      - {name: x, type: float, unit: mm}
      - {name: y, type: float, unit: mm}
      - {name: z, type: float, unit: mm}
      - {name: gamma, type: float, unit: deg}
    variadic: false
    accepts_arity: [4, 6]
    arity_reading: "a robot may accept 6 (x,y,z,0,0,γ); the suite sends 4"
    persistence: none
    replies: []
    errors: [1003, 1005, 1011, 1016]
    requires: [activated, not-in-error]
    robots: [mcs500]
    errata: [ERRATA-P-1]
    example: "MovePose(150,100,150,0)"
    notes: "Executed internally as a joint-space move; may start or end at singular postures."

  - name: SetAutoConf
    id: CMD-SetAutoConf
    section: "MC › SetAutoConf (p. 143)"
    category: motion
    execution: queued
    args:
      - {name: e, type: int, values: [0, 1]}
    variadic: false
    default: 1
    persistence: deactivation
    replies: []
    errors: [1003, 1005, 1011]
    requires: [activated, not-in-error]
    readback: GetAutoConf
    robots: [mcs500]
    example: "SetAutoConf(1)"
    notes: "e = 0 makes the posture reached after the preceding motions the desired one. SetConf also disables it."

  - name: SetAutoConfTurn
    id: CMD-SetAutoConfTurn
    section: "MC › SetAutoConfTurn (p. 145)"
    category: motion
    execution: queued
    args:
      - {name: e, type: int, values: [0, 1]}
    variadic: false
    default: 1
    persistence: deactivation
    replies: []
    errors: [1003, 1005, 1011]
    requires: [activated, not-in-error]
    readback: GetAutoConfTurn
    robots: [mcs500]
    example: "SetAutoConfTurn(1)"
    notes: "e = 0 makes the current turn the desired one. SetConfTurn also disables it."

  - name: SetBlending
    id: CMD-SetBlending
    section: "MC › SetBlending (p. 146)"
    chapter_section: "3.1.4"
    category: motion
    execution: queued
    args:
      - {name: p, type: float, unit: "%", profile: settings.blending}
    variadic: false
    default: 100
    persistence: deactivation
    replies: []
    errors: [1003, 1005, 1011]
    requires: [activated, not-in-error]
    readback: GetBlending
    robots: [mcs500]
    errata: [ERRATA-I-44]
    example: "SetBlending(50)"
    notes: "0 disables blending. Blending only between consecutive joint-space moves or consecutive Cartesian moves."

  - name: SetCartAcc
    id: CMD-SetCartAcc
    section: "MC › SetCartAcc (p. 147)"
    category: motion
    execution: queued
    args:
      - {name: p, type: float, unit: "%", profile: settings.cart_acc}
    variadic: false
    default: 50
    persistence: deactivation
    replies: []
    errors: [1003, 1005, 1011]
    requires: [activated, not-in-error]
    readback: GetCartAcc
    emits: [2051]
    robots: [mcs500]
    errata: [ERRATA-I-31]
    example: "SetCartAcc(50)"
    notes: "Above 100 % not recommended. Forces a full stop even with blending."

  - name: SetCartAngVel
    id: CMD-SetCartAngVel
    section: "MC › SetCartAngVel (p. 149)"
    category: motion
    execution: queued
    args:
      - {name: omega, type: float, unit: deg/s, profile: settings.cart_ang_vel}
    variadic: false
    default: 45
    persistence: deactivation
    replies: []
    errors: [1003, 1005, 1011]
    requires: [activated, not-in-error]
    readback: GetCartAngVel
    emits: [2051]
    robots: [mcs500]
    errata: [ERRATA-I-15, ERRATA-I-45]
    example: "SetCartAngVel(45)"
    notes: "The page's syntax line misprints the name as SetCartAngAcc (ERRATA-I-15). Applies to MoveLin/MoveLinRelTrf/MoveLinRelWrf in velocity-based move mode."

  - name: SetCartLinVel
    id: CMD-SetCartLinVel
    section: "MC › SetCartLinVel (p. 150)"
    category: motion
    execution: queued
    args:
      - {name: v, type: float, unit: mm/s, profile: settings.cart_lin_vel}
    variadic: false
    default: 150
    persistence: deactivation
    replies: []
    errors: [1003, 1005, 1011]
    requires: [activated, not-in-error]
    readback: GetCartLinVel
    emits: [2051]
    robots: [mcs500]
    errata: [ERRATA-I-45, ERRATA-I-31]
    example: "SetCartLinVel(150)"
    notes: "Same scope as SetCartAngVel. [2051] possible in recovery mode, like every velocity setter (ERRATA-I-31: Table 2 omits it from the producers of [2051])."

  - name: SetCheckpoint
    id: CMD-SetCheckpoint
    section: "MC › SetCheckpoint (p. 151)"
    chapter_section: "3.2.2"
    category: motion
    execution: queued
    args:
      - {name: n, type: int, profile: checkpoint, may_accept: {min: 8001, max: 8191}}
    variadic: false
    persistence: none
    replies: []
    errors: [1003, 1005, 1011]
    requires: [activated, not-in-error]
    emits: [3030, 3040]
    robots: [mcs500]
    errata: [ERRATA-P-7, ERRATA-I-23]
    example: "SetCheckpoint(7)"
    notes: "[3030][n] when the queue reaches it (sent on both ports per the page; ERRATA-I-23); [3040][n] when it is discarded (ClearMotion, deactivation, error, safety stop). Ids may be reused; repeated ids are released in order. As the last command it fires at standstill together with EOB."

  - name: SetConf
    id: CMD-SetConf
    section: "MC › SetConf (p. 153)"
    category: motion
    execution: queued
    args:
      - {name: ce, type: int, values: [-1, 1]}
    variadic: false
    accepts_arity: [1, 3]
    arity_reading: "a robot may accept 3 (0,ce,0) as the vendor client sends; the suite sends 1"
    default: "*"
    persistence: deactivation
    replies: []
    errors: [1003, 1005, 1011]
    requires: [activated, not-in-error]
    readback: GetConf
    robots: [mcs500]
    errata: [ERRATA-P-2, ERRATA-I-20]
    example: "SetConf(1)"
    notes: "Default: no desired configuration (automatic selection on; GetConf answers [2029][*]). Disables automatic posture selection."

  - name: SetConfTurn
    id: CMD-SetConfTurn
    section: "MC › SetConfTurn (p. 154)"
    category: motion
    execution: queued
    args:
      - {name: ct, type: int, profile: conf.turn}
    variadic: false
    default: "*"
    persistence: deactivation
    replies: []
    errors: [1003, 1005, 1011]
    requires: [activated, not-in-error]
    readback: GetConfTurn
    robots: [mcs500]
    example: "SetConfTurn(0)"
    notes: "-180 + ct*360 < theta4 <= 180 + ct*360. Default: no desired turn (GetConfTurn answers [2036][*]). Disables automatic turn selection."

  - name: SetJointAcc
    id: CMD-SetJointAcc
    section: "MC › SetJointAcc (p. 156)"
    category: motion
    execution: queued
    args:
      - {name: p, type: float, unit: "%", profile: settings.joint_acc}
    variadic: false
    default: 100
    persistence: deactivation
    replies: []
    errors: [1003, 1005, 1011]
    requires: [activated, not-in-error]
    readback: GetJointAcc
    emits: [2051]
    robots: [mcs500]
    example: "SetJointAcc(100)"
    notes: "Forces a stop even with blending."

  - name: SetJointVel
    id: CMD-SetJointVel
    section: "MC › SetJointVel (p. 157)"
    chapter_section: "3.1.3"
    category: motion
    execution: queued
    args:
      - {name: p, type: float, unit: "%", profile: settings.joint_vel}
    variadic: false
    default: 25
    persistence: deactivation
    replies: []
    errors: [1003, 1005, 1011]
    requires: [activated, not-in-error]
    readback: GetJointVel
    emits: [2051]
    robots: [mcs500]
    errata: [ERRATA-I-21]
    example: "SetJointVel(50)"
    notes: "Percent of the top rated joint velocities; affects MovePose, MoveJoints, MoveJointsRel and MoveJump in velocity-based move mode; capped by SetJointVelLimit."

  - name: SetJointVelLimit
    id: CMD-SetJointVelLimit
    section: "MC › SetJointVelLimit (p. 158)"
    category: motion
    execution: queued
    args:
      - {name: p, type: float, unit: "%", profile: settings.joint_vel_limit}
    variadic: false
    default: 100
    persistence: deactivation
    replies: []
    errors: [1003, 1005, 1011]
    requires: [activated, not-in-error]
    readback: GetJointVelLimit
    robots: [mcs500]
    example: "SetJointVelLimit(100)"
    notes: "Upper bound for every Move* including velocity mode."

  - name: SetMoveDuration
    id: CMD-SetMoveDuration
    section: "MC › SetMoveDuration (p. 160)"
    category: motion
    execution: queued
    args:
      - {name: t, type: float, unit: s, min: 0}
    variadic: false
    default: 3
    persistence: deactivation
    replies: []
    errors: [1003, 1005, 1011]
    requires: [activated, not-in-error]
    readback: GetMoveDuration
    robots: [mcs500]
    open_keys: [args]
    example: "SetMoveDuration(3)"
    notes: "Used in time-based move mode (SetMoveMode(1)). t = 0 (as fast as possible) only when the SetMoveDurationCfg severity is 0 or 1. Maximum not stated."

  - name: SetMoveDurationCfg
    id: CMD-SetMoveDurationCfg
    section: "MC › SetMoveDurationCfg (p. 161)"
    category: motion
    execution: queued
    args:
      - {name: s, type: int, values: [0, 1, 4]}
    variadic: false
    default: 4
    persistence: deactivation
    replies: []
    errors: [1003, 1005, 1011]
    requires: [activated, not-in-error]
    readback: GetMoveDurationCfg
    robots: [mcs500]
    example: "SetMoveDurationCfg(4)"
    notes: "0 silent, 1 log warning, 4 error [3051] when a time-based move cannot meet the requested duration."

  - name: SetMoveJumpApproachVel
    id: CMD-SetMoveJumpApproachVel
    section: "MC › SetMoveJumpApproachVel (p. 163)"
    category: motion
    execution: queued
    args:
      - {name: vstart, type: float, unit: mm/s, profile: settings.move_jump_approach_vel.vel, also_accepts: [0]}
      - {name: pstart, type: float, unit: mm, profile: settings.move_jump_approach_vel.portion}
      - {name: vend, type: float, unit: mm/s, profile: settings.move_jump_approach_vel.vel, also_accepts: [0]}
      - {name: pend, type: float, unit: mm, profile: settings.move_jump_approach_vel.portion}
    variadic: false
    default: {vstart: 10, pstart: 1, vend: 10, pend: 1}
    persistence: deactivation
    replies: []
    errors: [1003, 1005, 1011]
    requires: [activated, not-in-error]
    readback: GetMoveJumpApproachVel
    robots: [mcs500]
    errata: [ERRATA-I-46, ERRATA-P-4]
    example: "SetMoveJumpApproachVel(10,1,10,1)"
    notes: "v = 0 means unlimited (Set page only; ERRATA-I-46). A v larger than the SetJointVel speed is ignored."

  - name: SetMoveJumpHeight
    id: CMD-SetMoveJumpHeight
    section: "MC › SetMoveJumpHeight (p. 165)"
    category: motion
    execution: queued
    args:
      - {name: hstart, type: float, unit: mm, profile: settings.move_jump_height}
      - {name: hend, type: float, unit: mm, profile: settings.move_jump_height}
      - {name: hmin, type: float, unit: mm, profile: settings.move_jump_height}
      - {name: hmax, type: float, unit: mm, profile: settings.move_jump_height}
    variadic: false
    default: {hstart: 10, hend: 10, hmin: 0, hmax: 102}
    persistence: deactivation
    replies: []
    errors: [1003, 1005, 1011]
    requires: [activated, not-in-error]
    readback: GetMoveJumpHeight
    robots: [mcs500]
    example: "SetMoveJumpHeight(10,10,0,102)"
    notes: "Signs are with respect to the BRF z axis."

  - name: SetMoveMode
    id: CMD-SetMoveMode
    section: "MC › SetMoveMode (p. 167)"
    category: motion
    execution: queued
    args:
      - {name: m, type: int, values: [0, 1]}
    variadic: false
    default: 0
    persistence: deactivation
    replies: []
    errors: [1003, 1005, 1011]
    requires: [activated, not-in-error]
    readback: GetMoveMode
    emits: [2189]
    robots: [mcs500]
    example: "SetMoveMode(0)"
    notes: "0 velocity-based, 1 time-based (SetMoveDuration governs every position-mode move except MoveJump)."

  - name: SetPayload
    id: CMD-SetPayload
    section: "MC › SetPayload (p. 169)"
    category: motion
    execution: queued
    args:
      - {name: m, type: float, unit: kg}
      - {name: cx, type: float, unit: mm}
      - {name: cy, type: float, unit: mm}
      - {name: cz, type: float, unit: mm}
    variadic: false
    default: {m: 0}
    persistence: deactivation
    replies: []
    errors: [1003, 1005, 1011]
    requires: [activated, not-in-error]
    readback: GetPayload
    robots: [mcs500]
    open_keys: [args, default]
    example: "SetPayload(0,0,0,0)"
    notes: "Centre of mass in the FRF. Ranges and the default centre of mass are not stated."

  - name: SetTorqueLimits
    id: CMD-SetTorqueLimits
    section: "MC › SetTorqueLimits (p. 171)"
    category: motion
    execution: queued
    args:
      - {name: tau1, type: float, unit: "%", profile: settings.torque_limits}
      - {name: tau2, type: float, unit: "%", profile: settings.torque_limits}
      - {name: tau3, type: float, unit: "%", profile: settings.torque_limits}
      - {name: tau4, type: float, unit: "%", profile: settings.torque_limits}
    variadic: false
    default: {tau1: 100, tau2: 100, tau3: 100, tau4: 100}
    persistence: deactivation
    replies: []
    errors: [1003, 1005, 1011]
    requires: [activated, not-in-error]
    readback: GetTorqueLimits
    robots: [mcs500]
    example: "SetTorqueLimits(100,100,100,100)"
    notes: "Percent of the maximum motor torque of each joint."

  - name: SetTorqueLimitsCfg
    id: CMD-SetTorqueLimitsCfg
    section: "MC › SetTorqueLimitsCfg (p. 173)"
    category: motion
    execution: queued
    args:
      - {name: s, type: int, values: [0, 1, 2, 4]}
      - {name: m, type: int, values: [0, 1, 2]}
    variadic: false
    default: {s: 0, m: 2}
    persistence: deactivation
    replies: []
    errors: [1003, 1005, 1011]
    requires: [activated, not-in-error]
    readback: GetTorqueLimitsCfg
    emits: [3028, 3029]
    robots: [mcs500]
    errata: [ERRATA-I-43, ERRATA-P-4]
    example: "SetTorqueLimitsCfg(0,2)"
    notes: "Severity 0 none, 1 status event [3028], 2 pause + [3028], 4 [3028] + error [3029]. Mode 0 absolute, 1 absolute ignoring accel/decel phases, 2 deviation from computed torque. [3028] is sent on change when severity > 0. The page's argument list calls the first argument l (ERRATA-I-43)."

  - name: SetTrf
    id: CMD-SetTrf
    section: "MC › SetTrf (p. 175)"
    chapter_section: "3.1.4"
    category: motion
    execution: queued
    args:
      - {name: x, type: float, unit: mm}
      - {name: y, type: float, unit: mm}
      - {name: z, type: float, unit: mm}
      - {name: gamma, type: float, unit: deg}
    variadic: false
    accepts_arity: [4, 6]
    arity_reading: "a robot may accept 6 (x,y,z,0,0,γ); the suite sends 4"
    default: {x: 0, y: 0, z: 0, gamma: 0}
    persistence: deactivation
    replies: []
    errors: [1003, 1005, 1011]
    requires: [activated, not-in-error]
    readback: GetTrf
    emits: [2229]
    robots: [mcs500]
    errata: [ERRATA-P-1, ERRATA-I-48, ERRATA-S-4]
    example: "SetTrf(0,0,10,0)"
    notes: "TRF with respect to the FRF; default TRF = FRF. Forces a full stop even with blending. The printed manual's §3.1.4 spells it SetTRF."

  - name: SetVelTimeout
    id: CMD-SetVelTimeout
    section: "MC › SetVelTimeout (p. 176)"
    category: motion
    execution: queued
    args:
      - {name: t, type: float, unit: s, profile: settings.vel_timeout}
    variadic: false
    default: 0.05
    persistence: deactivation
    replies: []
    errors: [1003, 1005, 1011]
    requires: [activated, not-in-error]
    readback: GetVelTimeout
    robots: [mcs500]
    example: "SetVelTimeout(0.05)"
    notes: "Affected by SetTimeScaling; deceleration starts after the timeout."

  - name: SetWrf
    id: CMD-SetWrf
    section: "MC › SetWrf (p. 177)"
    category: motion
    execution: queued
    args:
      - {name: x, type: float, unit: mm}
      - {name: y, type: float, unit: mm}
      - {name: z, type: float, unit: mm}
      - {name: gamma, type: float, unit: deg}
    variadic: false
    accepts_arity: [4, 6]
    arity_reading: "a robot may accept 6 (x,y,z,0,0,γ); the suite sends 4"
    default: {x: 0, y: 0, z: 0, gamma: 0}
    persistence: deactivation
    replies: []
    errors: [1003, 1005, 1011]
    requires: [activated, not-in-error]
    readback: GetWrf
    emits: [2228]
    robots: [mcs500]
    errata: [ERRATA-P-1]
    example: "SetWrf(0,0,0,0)"
    notes: "WRF with respect to the BRF; default WRF = BRF. Forces a full stop even with blending."

  # ------------------------------------------------------------------------------------------------
  # Configuration commands (CC, 10 commands; instantaneous, persistent). The chapter introduction: each
  # returns its own reply, the generic [2085][Command successful: '…'.], or an error.
  # ------------------------------------------------------------------------------------------------
  - name: EnableEtherNetIp
    id: CMD-EnableEtherNetIp
    section: "CC › EnableEtherNetIp (p. 179)"
    category: configuration
    execution: instantaneous
    args:
      - {name: e, type: int, values: [0, 1, 2]}
    variadic: false
    default: 0
    persistence: persistent
    replies: [2085]
    open_keys: [replies]
    errors: [1003]
    requires: [any]
    readback: GetEthernetIpEnabled
    robots: [mcs500]
    errata: [ERRATA-I-18, ERRATA-I-34, ERRATA-R-1]
    example: "EnableEtherNetIp(0)"
    notes: "0 disabled, 1 enabled, 2 enabled in monitoring-only mode. No unique reply printed: the generic [2085]. Control is exclusive among TCP/IP, EtherNet/IP and PROFINET."

  - name: EnableProfinet
    id: CMD-EnableProfinet
    section: "CC › EnableProfinet (p. 180)"
    category: configuration
    execution: instantaneous
    args:
      - {name: e, type: int, values: [0, 1, 2]}
    variadic: false
    default: 0
    persistence: persistent
    replies: [2085]
    open_keys: [replies]
    errors: [1003]
    requires: [any]
    readback: GetProfinetEnabled
    robots: [mcs500]
    errata: [ERRATA-I-18, ERRATA-I-34, ERRATA-R-1]
    example: "EnableProfinet(0)"
    notes: "0 disabled, 1 enabled, 2 monitoring only; when enabled also forwards LLDP between the two Ethernet ports. No unique reply printed: the generic [2085]."

  - name: SetCalibrationCfg
    id: CMD-SetCalibrationCfg
    section: "CC › SetCalibrationCfg (p. 181)"
    category: configuration
    execution: instantaneous
    args:
      - {name: e, type: int, values: [0, 1]}
    variadic: false
    default: 1
    persistence: persistent
    replies: [2170]
    errors: [1003, 1026]
    requires: [deactivated]
    readback: GetCalibrationCfg
    robots: [mcs500]
    errata: [ERRATA-I-33]
    example: "SetCalibrationCfg(1)"
    notes: "0 nominal parameters, 1 use calibration (factory value 1 even if never calibrated)."

  - name: SetJointLimits
    id: CMD-SetJointLimits
    section: "CC › SetJointLimits (p. 182)"
    category: configuration
    execution: instantaneous
    args:
      - {name: n, type: int, min: 1, max: 4}
      - name: qmin
        type: float
        unit: "deg|mm"
        depends_on: n
        profile_by: {arg: n, keys: {"1": joints.theta1, "2": joints.theta2, "3": joints.d3, "4": joints.theta4}}
        also_accepts: [0]
      - name: qmax
        type: float
        unit: "deg|mm"
        depends_on: n
        profile_by: {arg: n, keys: {"1": joints.theta1, "2": joints.theta2, "3": joints.d3, "4": joints.theta4}}
        also_accepts: [0]
    variadic: false
    default: "factory limits (profile joints)"
    persistence: persistent
    replies: [2092]
    errors: [1003, 1026]
    requires: [deactivated]
    readback: GetJointLimits
    robots: [mcs500]
    constraints:
      - "qmin and qmax lie inside the factory limits of joint n (GetModelJointLimits(n))"
      - "(n,0,0) restores the factory limits of joint n"
    example: "SetJointLimits(1,-100,100)"
    notes: "Degrees for joints 1, 2, 4; millimetres for joint 3. Takes effect with SetJointLimitsCfg(1). [2092][n] names the joint."

  - name: SetJointLimitsCfg
    id: CMD-SetJointLimitsCfg
    section: "CC › SetJointLimitsCfg (p. 183)"
    category: configuration
    execution: instantaneous
    args:
      - {name: e, type: int, values: [0, 1]}
    variadic: false
    default: 0
    persistence: persistent
    replies: [2093]
    errors: [1003, 1026]
    requires: [deactivated]
    readback: GetJointLimitsCfg
    robots: [mcs500]
    example: "SetJointLimitsCfg(0)"
    notes: "0 factory limits, 1 user-defined limits. [2093][User-defined joint limits enabled.] / [2093][User-defined joint limits disabled.]. A robot whose joints lie outside the active limits will not activate (use recovery mode)."

  - name: SetNetworkOptions
    id: CMD-SetNetworkOptions
    section: "CC › SetNetworkOptions (p. 184)"
    chapter_section: "3.1.4"
    # 3.1.4 names it among the robot control commands; its page is in the CC chapter (ERRATA-R-4).
    category: configuration
    execution: instantaneous
    args:
      - {name: n, type: int, unit: s, profile: settings.network_keepalive}
    variadic: false
    default: 3
    persistence: persistent
    replies: [2085]
    open_keys: [replies]
    errors: [1003, 1026]
    requires: [deactivated]
    readback: GetNetworkOptions
    robots: [mcs500]
    errata: [ERRATA-R-1, ERRATA-R-4]
    example: "SetNetworkOptions(3)"
    notes: "TCP keep-alive timeout in s; 0 disables keep-alive. The new value is used after a reboot. No unique reply printed: the generic [2085]."

  - name: SetPStop2Cfg
    id: CMD-SetPStop2Cfg
    section: "CC › SetPStop2Cfg (p. 185)"
    chapter_section: "3.3.2"
    category: configuration
    execution: instantaneous
    args:
      - {name: l, type: int, values: [2, 3]}
    variadic: false
    default: 3
    persistence: persistent
    replies: [2178]
    errors: [1003, 1026]
    requires: [deactivated]
    readback: GetPStop2Cfg
    robots: [mcs500]
    errata: [ERRATA-I-3]
    example: "SetPStop2Cfg(3)"
    notes: "2 = PauseMotion behaviour, 3 = ClearMotion behaviour (factory); applies in automatic mode. [2178][PStop2 configuration set successfully]."

  - name: SetRobotName
    id: CMD-SetRobotName
    section: "CC › SetRobotName (p. 186)"
    category: configuration
    execution: instantaneous
    args:
      - {name: s, type: string, max_length: 63, pattern: "^[A-Za-z0-9][A-Za-z0-9-]{0,62}$"}
    variadic: false
    default: mcs500
    persistence: persistent
    replies: [2085]
    open_keys: [replies]
    errors: [1003, 1026]
    requires: [deactivated]
    readback: GetRobotName
    emits: [2095]
    robots: [mcs500]
    errata: [ERRATA-R-1]
    example: "SetRobotName(mcs500)"
    notes: "Letters, digits and hyphens, not starting with a hyphen; also the DHCP host name. Shown unquoted; quoting rules not stated. No unique reply printed: the generic [2085]."

  - name: SetSimModeCfg
    id: CMD-SetSimModeCfg
    section: "CC › SetSimModeCfg (p. 187)"
    category: configuration
    execution: instantaneous
    args:
      - {name: m, type: int, values: [1, 2]}
    variadic: false
    default: 1
    persistence: persistent
    replies: [2188]
    errors: [1003, 1026]
    requires: [deactivated]
    readback: GetSimModeCfg
    robots: [mcs500]
    errata: [ERRATA-I-33]
    example: "SetSimModeCfg(1)"
    notes: "Simulation type used by ActivateSim without argument: 1 normal (real-time), 2 fast."

  - name: SwitchToEtherCat
    id: CMD-SwitchToEtherCat
    section: "CC › SwitchToEtherCat (p. 188)"
    category: configuration
    execution: instantaneous
    args: []
    variadic: false
    persistence: persistent
    replies: [2085]
    errors: []
    requires: [any]
    robots: [mcs500]
    open_keys: [replies]
    disruptive: true
    errata: [ERRATA-I-48, ERRATA-R-1]
    example: "SwitchToEtherCat()"
    notes: "Disables TCP/IP, EtherNet/IP and PROFINET; EtherCAT mode survives reboot (leave it with the DisableEtherCAT cyclic bit or a network configuration reset). The suite never sends it. Other chapters spell it SwitchToEtherCAT (ERRATA-I-48)."

  # ------------------------------------------------------------------------------------------------
  # Robot control commands (RC, 28 commands; all instantaneous). The chapter introduction: each returns
  # its own reply, the generic [2085][Command successful: '…'.], or an error.
  # ------------------------------------------------------------------------------------------------
  - name: ActivateRobot
    id: CMD-ActivateRobot
    section: "RC › ActivateRobot (p. 191)"
    chapter_section: "3.1.3"
    category: control
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2000]
    errors: [1013, 3039]
    requires: [any]
    readback: GetStatusRobot
    emits: [2007]
    robots: [mcs500]
    errata: [ERRATA-I-52]
    example: "ActivateRobot()"
    notes: "Releases the brakes. If already activated the reply is sent and nothing is done. [1013] e.g. while the SWStop is active; [3039] when the EOAT firmware is older than the robot's. The MCS500 needs no homing (value of hs not stated; the vendor client expects hs = 1 after activation)."

  - name: ActivateSim
    id: CMD-ActivateSim
    section: "RC › ActivateSim (p. 192)"
    category: control
    execution: instantaneous
    args:
      - {name: m, type: int, values: [0, 1, 2], optional: true}
    variadic: false
    persistence: none
    replies: [2045, 2046]
    replies_by_arg: {m: {"0": [2046], "1": [2045], "2": [2045]}}
    errors: [1003, 1027]
    requires: [deactivated]
    readback: GetStatusRobot
    emits: [2007]
    robots: [mcs500]
    open_keys: [persistence]
    errata: [ERRATA-P-8, ERRATA-I-41]
    example: "ActivateSim()"
    notes: "Without argument: the type set by SetSimModeCfg. m = 0 disables (= DeactivateSim, [2046]); 1 normal real-time, 2 fast ([2045]). Sets sm of [2007]. Whether the simulation state survives a reboot is not stated."

  - name: ClearMotion
    id: CMD-ClearMotion
    section: "RC › ClearMotion (p. 193)"
    category: control
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2044]
    errors: [1005]
    requires: [activated]
    emits: [3040, 3004, 2007]
    robots: [mcs500]
    example: "ClearMotion()"
    notes: "Decelerates like PauseMotion and deletes the rest of the queue; pm becomes 1 and ResumeMotion is needed before new motion. Each pending checkpoint is discarded with [3040][n]; [3004] possible when EOM is enabled."

  - name: ConnectionWatchdog
    id: CMD-ConnectionWatchdog
    section: "RC › ConnectionWatchdog (p. 194)"
    chapter_section: "3.3.6"
    category: control
    execution: instantaneous
    args:
      - {name: t, type: float, unit: s, profile: settings.connection_watchdog, also_accepts: [0]}
    variadic: false
    persistence: none
    replies: [2177]
    errors: [1003]
    requires: [any]
    emits: [3086]
    robots: [mcs500]
    open_keys: [replies]
    errata: [ERRATA-I-1]
    example: "ConnectionWatchdog(1)"
    notes: "[2177][1] when armed for the first time; [2177][0] when cancelled with 0; the reply to a refresh is not stated. Must be refreshed by another ConnectionWatchdog within t; on expiry the robot stops, raises the connection-drop safety stop [3086][1] (ERRATA-I-1) and closes the TCP connection (§3.3.6). Off by default (the connection is supervised only while moving)."

  - name: DeactivateRobot
    id: CMD-DeactivateRobot
    section: "RC › DeactivateRobot (p. 195)"
    category: control
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2004]
    errors: []
    requires: [activated]
    readback: GetStatusRobot
    emits: [3040, 2007]
    robots: [mcs500]
    open_keys: [requires, errors]
    example: "DeactivateRobot()"
    notes: "Engages the brakes; all non-persistent settings are lost (defaults reloaded); pending checkpoints discarded with [3040][n]. The reply when the robot is not activated is not stated. The MVK01 stays usable with the *_Immediate commands."

  - name: DeactivateSim
    id: CMD-DeactivateSim
    section: "RC › DeactivateSim (p. 196)"
    category: control
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2046]
    errors: [1027]
    requires: [deactivated]
    readback: GetStatusRobot
    emits: [2007]
    robots: [mcs500]
    open_keys: [errors]
    errata: [ERRATA-I-41]
    example: "DeactivateSim()"
    notes: "The page lists no error; [1027] is Table 1's code for a simulation-mode change while activated."

  - name: Home
    id: CMD-Home
    section: "RC › Home (p. 197)"
    category: control
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2002]
    errors: [1014]
    requires: [any]
    robots: [meca500]
    other_robot_replies: [2002]
    open: true
    errata: [ERRATA-I-52]
    example: "Home()"
    notes: "Effective only on the Meca500 (the MCS500 has absolute encoders and needs no homing). The vendor client sends Home to every model and an MCS500 accepts it with [2002][Homing done.] (interop), so other_robot_replies is [2002]."

  - name: LogTrace
    id: CMD-LogTrace
    section: "RC › LogTrace (p. 198)"
    category: control
    execution: instantaneous
    args:
      - {name: s, type: string}
    variadic: false
    persistence: none
    replies: [2085]
    open_keys: [replies]
    errors: []
    requires: [any]
    robots: [mcs500]
    errata: [ERRATA-R-1]
    example: "LogTrace(conformance-suite)"
    notes: "Writes s in the user and robot logs. No unique reply printed: the generic [2085]. Quoting rules for s not stated."

  - name: LogUserCommands
    id: CMD-LogUserCommands
    section: "RC › LogUserCommands (p. 199)"
    category: control
    execution: instantaneous
    args:
      - {name: e1, type: int, values: [0, 1]}
      - {name: e2, type: int, values: [0, 1]}
    variadic: false
    default: {e1: 0, e2: 0}
    persistence: boot
    replies: [2085]
    errors: [1003]
    requires: [any]
    robots: [mcs500]
    errata: [ERRATA-R-1]
    open_keys: [replies, persistence]
    example: "LogUserCommands(0,0)"
    notes: "e1: log received commands and sent responses; e2: log the start of motion-command execution. No unique reply printed: the generic [2085]. Persistence not stated (boot default per §3.1.5)."

  - name: PauseMotion
    id: CMD-PauseMotion
    section: "RC › PauseMotion (p. 200)"
    chapter_section: "3.1.4"
    category: control
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2042]
    errors: [1005]
    requires: [activated]
    emits: [3004, 2007]
    robots: [mcs500]
    example: "PauseMotion()"
    notes: "[2042] always, plus [3004] only if the robot was moving. Decelerates without brakes; the queue is kept; pm = 1. Executed within about 5 ms. A motion error while paused clears the paused trajectory."

  - name: RebootRobot
    id: CMD-RebootRobot
    section: "RC › RebootRobot (p. 201)"
    category: control
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2085]
    errors: [1026]
    requires: [deactivated]
    robots: [mcs500]
    errata: [ERRATA-R-1]
    open_keys: [replies, errors]
    disruptive: true
    example: "RebootRobot()"
    notes: "Reply not stated (the chapter's generic [2085] at most); every connection is closed by the reboot, after which [3083][2] is reported (§3.3.8)."

  - name: ResetError
    id: CMD-ResetError
    section: "RC › ResetError (p. 202)"
    chapter_section: "3.3.1"
    category: control
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2005, 2006]
    errors: [1025]
    requires: [activated]
    readback: GetStatusRobot
    emits: [2007]
    robots: [mcs500]
    open_keys: [requires]
    errata: [ERRATA-I-16, ERRATA-I-40]
    example: "ResetError()"
    notes: "[2005] if the robot was in error (es becomes 0; pm stays 1 until ResumeMotion), [2006] otherwise. [1025] when the error cannot be reset; [3006] needs a reboot. Errors occurring while deactivated are reported but do not put the robot in error. The page restricts it to an activated robot without naming the code."

  - name: ResumeMotion
    id: CMD-ResumeMotion
    section: "RC › ResumeMotion (p. 203)"
    chapter_section: "3.3.1"
    category: control
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2043]
    errors: [1005]
    requires: [activated]
    readback: GetStatusRobot
    emits: [2007, 3032, 3081, 3086, 3087]
    robots: [mcs500]
    example: "ResumeMotion()"
    notes: "Resumes after PauseMotion, a torque-limit pause, a released P-Stop 2 ([3032][0]), a re-pressed enabling device ([3081][0]) or a restored connection ([3086][0]); required after ClearMotion and after ResetError. pm becomes 0. Motion sent while paused is appended to the queue."

  - name: SetCtrlPortMonitoring
    id: CMD-SetCtrlPortMonitoring
    section: "RC › SetCtrlPortMonitoring (p. 204)"
    chapter_section: "3.1.2"
    category: control
    execution: instantaneous
    args:
      - {name: e, type: int, values: [0, 1]}
    variadic: false
    default: 0
    persistence: boot
    replies: [2096]
    errors: [1003]
    requires: [any]
    emits: [2007]
    robots: [mcs500]
    open_keys: [persistence]
    errata: [ERRATA-P-5]
    example: "SetCtrlPortMonitoring(1)"
    notes: "1 copies the monitoring-port data onto the control port. [2096][Monitoring on control port enabled] / [2096][Monitoring on control port disabled]. The vendor client waits for a [2007] after enabling it (interop); whether the setting is per connection is not stated."

  - name: SetEob
    id: CMD-SetEob
    section: "RC › SetEob (p. 205)"
    category: control
    execution: instantaneous
    args:
      - {name: e, type: int, values: [0, 1]}
    variadic: false
    default: 1
    persistence: boot
    replies: [2054, 2055]
    replies_by_arg: {e: {"0": [2055], "1": [2054]}}
    errors: [1003]
    requires: [any]
    emits: [3012]
    robots: [mcs500]
    errata: [ERRATA-P-4, ERRATA-I-7, ERRATA-I-38]
    example: "SetEob(1)"
    notes: "Enables [3012][End of block.] (no motion command queued and joints still). Enabled at boot; kept until reboot (not reset by deactivation)."

  - name: SetEom
    id: CMD-SetEom
    section: "RC › SetEom (p. 206)"
    category: control
    execution: instantaneous
    args:
      - {name: e, type: int, values: [0, 1]}
    variadic: false
    default: 0
    persistence: boot
    replies: [2052, 2053]
    replies_by_arg: {e: {"0": [2053], "1": [2052]}}
    errors: [1003]
    requires: [any]
    emits: [3004]
    robots: [mcs500]
    errata: [ERRATA-P-4, ERRATA-I-38]
    example: "SetEom(1)"
    notes: "Enables [3004][End of movement.] (robot still for at least 1 ms, whatever the queue). Disabled at boot; kept until reboot."

  - name: SetMonitoringInterval
    id: CMD-SetMonitoringInterval
    section: "RC › SetMonitoringInterval (p. 207)"
    chapter_section: "3.1.2"
    category: control
    execution: instantaneous
    args:
      - {name: t, type: float, unit: s, profile: monitoring.interval}
    variadic: false
    default: 0.015
    persistence: boot
    replies: [2085]
    open_keys: [replies]
    errors: [1003]
    requires: [any]
    readback: GetMonitoringInterval
    robots: [mcs500]
    errata: [ERRATA-R-1]
    example: "SetMonitoringInterval(0.015)"
    notes: "Period of the periodic monitoring messages. No unique reply printed: the generic [2085]. Not settable by cyclic protocols."

  - name: SetOfflineProgramLoop
    id: CMD-SetOfflineProgramLoop
    section: "RC › SetOfflineProgramLoop (p. 208)"
    category: control
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: []
    errors: []
    requires: [any]
    robots: [meca500]
    other_robot_replies: [1001]
    open: true
    errata: [ERRATA-I-51]
    notes: "Used only for the Meca500; arguments and replies not stated in the MCS500 manual (Table 2 pairs [2064]/[2065] with StopSaving). What an MCS500 answers is not stated."

  - name: SetRealTimeMonitoring
    id: CMD-SetRealTimeMonitoring
    section: "RC › SetRealTimeMonitoring (p. 209)"
    chapter_section: "3.1.2"
    category: control
    execution: instantaneous
    args:
      - {name: n, type: code, values: [2200, 2201, 2202, 2203, 2204, 2210, 2211, 2212, 2213, 2214, 2218, 2219, 2343], also_accepts: [All, TargetCartPos]}
    variadic: true
    default: []
    persistence: boot
    replies: [2117]
    errors: [1003]
    requires: [any]
    readback: GetRealTimeMonitoring
    robots: [mcs500]
    example: "SetRealTimeMonitoring(2200,2201)"
    notes: "Not cumulative: each call replaces the enabled set; [2117][n1,n2,…] lists the enabled codes. Codes or names (TargetCartPos = 2201; All = every listed code; the full name list is not stated; the vendor client sends lower-case 'all'). 2218/2219 are sent only on change. Nothing enabled after power-up. Allowed when not activated."

  - name: SetRecoveryMode
    id: CMD-SetRecoveryMode
    section: "RC › SetRecoveryMode (p. 211)"
    category: control
    execution: instantaneous
    args:
      - {name: e, type: int, values: [0, 1]}
    variadic: false
    default: 0
    persistence: boot
    replies: [2049, 2050]
    replies_by_arg: {e: {"0": [2050], "1": [2049]}}
    errors: [1003]
    requires: [any]
    readback: GetRecoveryMode
    emits: [2051]
    robots: [mcs500]
    open_keys: [persistence]
    errata: [ERRATA-I-13]
    example: "SetRecoveryMode(0)"
    notes: "Allows motion outside user joint limits, outside the work zone, in self-collision or with torque overload, at strongly reduced velocities/accelerations (values not stated; limitations reported with [2051]). Page texts [2049][Recovery mode enabled] / [2050][Recovery mode disabled] differ from Tables 2/3 (ERRATA-I-13)."

  - name: SetRtc
    id: CMD-SetRtc
    section: "RC › SetRtc (p. 212)"
    category: control
    execution: instantaneous
    args:
      - {name: t, type: int, unit: s, min: 0}
    variadic: false
    persistence: none
    replies: [2085]
    errors: [1003]
    requires: [any]
    readback: GetRtc
    robots: [mcs500]
    open_keys: [replies, args]
    errata: [ERRATA-I-14, ERRATA-R-1]
    example: "SetRtc(1700000000)"
    notes: "Unix epoch time in s (the vendor client sends an integer and awaits no reply). The page repeats SetRecoveryMode's replies [2049]/[2050] (ERRATA-I-14): the true reply is not stated. Does not affect the microsecond timestamps of port data."

  - name: SetTimeScaling
    id: CMD-SetTimeScaling
    section: "RC › SetTimeScaling (p. 213)"
    category: control
    execution: instantaneous
    args:
      - {name: p, type: float, unit: "%", profile: settings.time_scaling}
    variadic: false
    default: 100
    persistence: boot
    replies: [2015]
    errors: [1003]
    requires: [any]
    readback: GetTimeScaling
    emits: [2015]
    robots: [mcs500]
    open_keys: [persistence]
    errata: [ERRATA-I-7]
    example: "SetTimeScaling(100)"
    notes: "Slows velocities, accelerations, Delay and the velocity timeout without changing paths. Page typesets the reply '[2015] [p]' (ERRATA-I-7)."

  - name: StartProgram
    id: CMD-StartProgram
    section: "RC › StartProgram (p. 214)"
    category: control
    execution: instantaneous
    args:
      - {name: s, type: string, max_length: 63, pattern: "^[A-Za-z0-9_-]{1,63}$"}
    variadic: false
    persistence: none
    replies: [2063]
    errors: [1003, 1005, 3017, 3020]
    requires: [activated]
    emits: [3013]
    robots: [mcs500]
    errata: [ERRATA-I-36]
    example: "StartProgram(1)"
    notes: "s: program name (integers from cyclic protocols). [3017] no offline program saved; [3020] program invalid; [3013] at the end of the program."

  - name: StartSaving
    id: CMD-StartSaving
    section: "RC › StartSaving (p. 215)"
    category: control
    execution: instantaneous
    args:
      - {name: n, type: int, max: 500}
    variadic: false
    persistence: persistent
    replies: [2060]
    errors: [1003, 1029, 1030, 1031]
    requires: [any]
    robots: [mcs500]
    open_keys: [args]
    example: "StartSaving(1)"
    notes: "n: program number, n <= 500 (minimum not stated). Records the following commands (at most 13,000: [1029]); state-change commands abort saving ([1031]); Get* are executed, not recorded. If deactivated, commands are stored without being executed. The saved program persists."

  - name: StopSaving
    id: CMD-StopSaving
    section: "RC › StopSaving (p. 217)"
    category: control
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2061, 2064, 2065]
    errors: [1022]
    requires: [any]
    robots: [mcs500]
    errata: [ERRATA-I-51]
    example: "StopSaving()"
    notes: "[2061][n commands saved.] followed by [2064] (looping enabled) or [2065] (looping disabled). [1022] when not saving."

  - name: SyncCmdQueue
    id: CMD-SyncCmdQueue
    section: "RC › SyncCmdQueue (p. 218)"
    category: control
    execution: instantaneous
    args:
      - {name: n, type: int, profile: settings.sync_cmd_queue}
    variadic: false
    persistence: none
    replies: [2097]
    errors: [1003]
    requires: [any]
    robots: [mcs500]
    errata: [ERRATA-I-34]
    example: "SyncCmdQueue(1)"
    notes: "[2097][n] echoes n: replies after it are newer than the request (the suite's barrier). Does not wait for the motion queue."

  - name: TcpDump
    id: CMD-TcpDump
    section: "RC › TcpDump (p. 219)"
    category: control
    execution: instantaneous
    args:
      - {name: n, type: float, unit: s}
    variadic: false
    persistence: none
    replies: [3035]
    errors: [1003]
    requires: [any]
    emits: [3036]
    robots: [mcs500]
    open_keys: [args]
    errata: [ERRATA-I-34, ERRATA-I-35]
    example: "TcpDump(5)"
    notes: "Capture duration in s (range not stated); [3035] when started, [3036] when it ends. The PCAP is stored in the logs archive."

  - name: TcpDumpStop
    id: CMD-TcpDumpStop
    section: "RC › TcpDumpStop (p. 220)"
    category: control
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [3036]
    errors: []
    requires: [any]
    robots: [mcs500]
    open_keys: [replies]
    errata: [ERRATA-I-35]
    example: "TcpDumpStop()"
    notes: "[3036][TCP dump capture stopped.]; does nothing if no capture runs (whether a reply is then sent is not stated)."

  # ------------------------------------------------------------------------------------------------
  # Data request commands (DR, 42 commands; instantaneous, no arguments unless shown). Queries of
  # motion-queue settings return the value of the most recently received Set* (not the executing one).
  # ------------------------------------------------------------------------------------------------
  - name: GetAutoConf
    id: CMD-GetAutoConf
    section: "DR › GetAutoConf (p. 223)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2028]
    errors: [1005]
    requires: [activated]
    robots: [mcs500]
    example: "GetAutoConf()"
    notes: "[2028][e]: 1 automatic posture selection enabled, 0 disabled."

  - name: GetAutoConfTurn
    id: CMD-GetAutoConfTurn
    section: "DR › GetAutoConfTurn (p. 224)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2031]
    errors: [1005]
    requires: [activated]
    robots: [mcs500]
    example: "GetAutoConfTurn()"
    notes: "[2031][e]: 1 automatic turn selection enabled, 0 disabled."

  - name: GetBlending
    id: CMD-GetBlending
    section: "DR › GetBlending (p. 225)"
    chapter_section: "3.1.4"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2150]
    errors: [1005]
    requires: [activated]
    robots: [mcs500]
    example: "GetBlending()"
    notes: "[2150][p]: blending, %, 0-100."

  - name: GetCalibrationCfg
    id: CMD-GetCalibrationCfg
    section: "DR › GetCalibrationCfg (p. 226)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2171]
    errors: []
    requires: [any]
    robots: [mcs500]
    errata: [ERRATA-I-33]
    example: "GetCalibrationCfg()"
    notes: "[2171][e]: 1 calibration used, 0 nominal parameters."

  - name: GetCartAcc
    id: CMD-GetCartAcc
    section: "DR › GetCartAcc (p. 227)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2156]
    errors: [1005]
    requires: [activated]
    robots: [mcs500]
    errata: [ERRATA-I-28]
    example: "GetCartAcc()"
    notes: "[2156][p]: Cartesian acceleration, %, 0.001-600 (Table 2 names the field n)."

  - name: GetCartAngVel
    id: CMD-GetCartAngVel
    section: "DR › GetCartAngVel (p. 228)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2155]
    errors: [1005]
    requires: [activated]
    robots: [mcs500]
    example: "GetCartAngVel()"
    notes: "[2155][omega]: deg/s, 0.001-5000."

  - name: GetCartLinVel
    id: CMD-GetCartLinVel
    section: "DR › GetCartLinVel (p. 229)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2154]
    errors: [1005]
    requires: [activated]
    robots: [mcs500]
    example: "GetCartLinVel()"
    notes: "[2154][v]: mm/s, 0.001-5000."

  - name: GetCheckpoint
    id: CMD-GetCheckpoint
    section: "DR › GetCheckpoint (p. 230)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2157]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetCheckpoint()"
    notes: "[2157][n]: last reached checkpoint, 1-8000."

  - name: GetCheckpointDiscarded
    id: CMD-GetCheckpointDiscarded
    section: "DR › GetCheckpointDiscarded (p. 231)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2149]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetCheckpointDiscarded()"
    notes: "[2149][n]: most recently discarded checkpoint, 1-8000."

  - name: GetConf
    id: CMD-GetConf
    section: "DR › GetConf (p. 232)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2029]
    errors: [1005]
    requires: [activated]
    robots: [mcs500]
    example: "GetConf()"
    notes: "[2029][ce]: -1 or 1, or [2029][*] while automatic posture selection is on."

  - name: GetConfTurn
    id: CMD-GetConfTurn
    section: "DR › GetConfTurn (p. 233)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2036]
    errors: [1005]
    requires: [activated]
    robots: [mcs500]
    example: "GetConfTurn()"
    notes: "[2036][ct]: integer, or [2036][*] while automatic turn selection is on."

  - name: GetEthernetIpEnabled
    id: CMD-GetEthernetIpEnabled
    section: "DR › GetEthernetIpEnabled (p. 234)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2073]
    errors: []
    requires: [any]
    robots: [mcs500]
    errata: [ERRATA-I-33]
    example: "GetEthernetIpEnabled()"
    notes: "[2073][e]: 0 disabled, 1 enabled, 2 monitoring only (code only on the page, not in Table 2)."

  - name: GetFwVersion
    id: CMD-GetFwVersion
    section: "DR › GetFwVersion (p. 235)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2081]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetFwVersion()"
    notes: "[2081][vx.x.x]: firmware version."

  - name: GetJointAcc
    id: CMD-GetJointAcc
    section: "DR › GetJointAcc (p. 236)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2153]
    errors: [1005]
    requires: [activated]
    robots: [mcs500]
    example: "GetJointAcc()"
    notes: "[2153][p]: %, 0.001-100."

  - name: GetJointLimits
    id: CMD-GetJointLimits
    section: "DR › GetJointLimits (p. 237)"
    category: data
    execution: instantaneous
    args:
      - {name: n, type: int, min: 1, max: 4}
    variadic: false
    persistence: none
    replies: [2090]
    errors: [1003]
    requires: [any]
    robots: [mcs500]
    errata: [ERRATA-I-50]
    example: "GetJointLimits(1)"
    notes: "[2090][n, qmin, qmax]: effective limits of joint n (user limits if enabled, else factory); deg (joints 1, 2, 4) or mm (joint 3)."

  - name: GetJointLimitsCfg
    id: CMD-GetJointLimitsCfg
    section: "DR › GetJointLimitsCfg (p. 238)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2094]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetJointLimitsCfg()"
    notes: "[2094][e]: 1 user-defined limits enabled, 0 factory limits."

  - name: GetJointVel
    id: CMD-GetJointVel
    section: "DR › GetJointVel (p. 239)"
    chapter_section: "3.1.4"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2152]
    errors: [1005]
    requires: [activated]
    robots: [mcs500]
    errata: [ERRATA-I-21]
    example: "GetJointVel()"
    notes: "[2152][p]: %, 0.001-100. Reports the value of the most recently received SetJointVel (default 25; the DR introduction says 50, ERRATA-I-21)."

  - name: GetJointVelLimit
    id: CMD-GetJointVelLimit
    section: "DR › GetJointVelLimit (p. 240)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2169]
    errors: [1005]
    requires: [activated]
    robots: [mcs500]
    example: "GetJointVelLimit()"
    notes: "[2169][p]: %, 0.001-100."

  - name: GetModelJointLimits
    id: CMD-GetModelJointLimits
    section: "DR › GetModelJointLimits (p. 241)"
    category: data
    execution: instantaneous
    args:
      - {name: n, type: int, min: 1, max: 4}
    variadic: false
    persistence: none
    replies: [2113]
    errors: [1003, 1005]
    requires: [activated]
    robots: [mcs500]
    errata: [ERRATA-I-27, ERRATA-I-50]
    example: "GetModelJointLimits(1)"
    notes: "[2113][n, qmin, qmax]: factory limits of joint n (Table 2 prints [2113][q1, q2, q3 …], ERRATA-I-27). Needs an activated robot, unlike GetJointLimits (ERRATA-I-50)."

  - name: GetMonitoringInterval
    id: CMD-GetMonitoringInterval
    section: "DR › GetMonitoringInterval (p. 242)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2116]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetMonitoringInterval()"
    notes: "[2116][t]: s, 0.001-1."

  - name: GetMoveDuration
    id: CMD-GetMoveDuration
    section: "DR › GetMoveDuration (p. 243)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2191]
    errors: [1005]
    requires: [activated]
    robots: [mcs500]
    example: "GetMoveDuration()"
    notes: "[2191][t]: s."

  - name: GetMoveDurationCfg
    id: CMD-GetMoveDurationCfg
    section: "DR › GetMoveDurationCfg (p. 244)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2190]
    errors: [1005]
    requires: [activated]
    robots: [mcs500]
    example: "GetMoveDurationCfg()"
    notes: "[2190][s]: severity 0, 1 or 4."

  - name: GetMoveJumpApproachVel
    id: CMD-GetMoveJumpApproachVel
    section: "DR › GetMoveJumpApproachVel (p. 245)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2175]
    errors: [1005]
    requires: [activated]
    robots: [mcs500]
    errata: [ERRATA-I-46]
    example: "GetMoveJumpApproachVel()"
    notes: "[2175][vstart, pstart, vend, pend]: mm/s, mm."

  - name: GetMoveJumpHeight
    id: CMD-GetMoveJumpHeight
    section: "DR › GetMoveJumpHeight (p. 246)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2174]
    errors: [1005]
    requires: [activated]
    robots: [mcs500]
    example: "GetMoveJumpHeight()"
    notes: "[2174][hstart, hend, hmin, hmax]: mm."

  - name: GetMoveMode
    id: CMD-GetMoveMode
    section: "DR › GetMoveMode (p. 247)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2189]
    errors: [1005]
    requires: [activated]
    robots: [mcs500]
    example: "GetMoveMode()"
    notes: "[2189][m]: 0 velocity-based, 1 time-based."

  - name: GetNetworkOptions
    id: CMD-GetNetworkOptions
    section: "DR › GetNetworkOptions (p. 248)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2119]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetNetworkOptions()"
    notes: "[2119][n1, n2, n3, n4, n5, n6]: n1 = keep-alive timeout in s (0-60); n2-n6 unused."

  - name: GetPStop2Cfg
    id: CMD-GetPStop2Cfg
    section: "DR › GetPStop2Cfg (p. 249)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2179, 2178]
    errors: []
    requires: [any]
    robots: [mcs500]
    errata: [ERRATA-I-3, ERRATA-P-5]
    example: "GetPStop2Cfg()"
    notes: "Table 2: [2179][l]; the page: [2178][l], also SetPStop2Cfg's reply (ERRATA-I-3); the vendor client expects 2179. l is 2 or 3."

  - name: GetPayload
    id: CMD-GetPayload
    section: "DR › GetPayload (p. 250)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2192]
    errors: [1005]
    requires: [activated]
    robots: [mcs500]
    errata: [ERRATA-I-26]
    example: "GetPayload()"
    notes: "[2192][m, cx, cy, cz]: kg, mm in the FRF (Table 2 prints [2192][t], ERRATA-I-26)."

  - name: GetProductType
    id: CMD-GetProductType
    section: "DR › GetProductType (p. 251)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2084]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetProductType()"
    notes: "[2084][MCS500]."

  - name: GetProfinetEnabled
    id: CMD-GetProfinetEnabled
    section: "DR › GetProfinetEnabled (p. 252)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2077]
    errors: []
    requires: [any]
    robots: [mcs500]
    errata: [ERRATA-I-33, ERRATA-P-5]
    example: "GetProfinetEnabled()"
    notes: "[2077][e]: 0, 1, 2 (monitoring only). The vendor client expects 2074 (ERRATA-P-5)."

  - name: GetRealTimeMonitoring
    id: CMD-GetRealTimeMonitoring
    section: "DR › GetRealTimeMonitoring (p. 253)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2117]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetRealTimeMonitoring()"
    notes: "[2117][n1, n2, …]: the enabled real-time codes (possibly none)."

  - name: GetRecoveryMode
    id: CMD-GetRecoveryMode
    section: "DR › GetRecoveryMode (p. 254)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2122]
    errors: []
    requires: [any]
    robots: [mcs500]
    errata: [ERRATA-I-5, ERRATA-P-5]
    example: "GetRecoveryMode()"
    notes: "[2122][e]: 1 enabled, 0 disabled. GetRobotCalibrated uses the same code (ERRATA-I-5); the vendor client expects 2049/2050 (ERRATA-P-5)."

  - name: GetRobotCalibrated
    id: CMD-GetRobotCalibrated
    section: "DR › GetRobotCalibrated (p. 255)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2122]
    errors: []
    requires: [any]
    robots: [mcs500]
    errata: [ERRATA-I-5]
    example: "GetRobotCalibrated()"
    notes: "[2122][s]: 1 calibrated, 0 not (same code as GetRecoveryMode, ERRATA-I-5)."

  - name: GetRobotName
    id: CMD-GetRobotName
    section: "DR › GetRobotName (p. 256)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2095]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetRobotName()"
    notes: "[2095][s]: the robot name (factory mcs500)."

  - name: GetRobotSerial
    id: CMD-GetRobotSerial
    section: "DR › GetRobotSerial (p. 257)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2083]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetRobotSerial()"
    notes: "[2083][serial]. Sent by the vendor client on every connection."

  - name: GetSimModeCfg
    id: CMD-GetSimModeCfg
    section: "DR › GetSimModeCfg (p. 258)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2187]
    errors: []
    requires: [any]
    robots: [mcs500]
    errata: [ERRATA-I-33]
    example: "GetSimModeCfg()"
    notes: "[2187][m]: 1 normal, 2 fast."

  - name: GetTimeScaling
    id: CMD-GetTimeScaling
    section: "DR › GetTimeScaling (p. 259)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2015]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetTimeScaling()"
    notes: "[2015][p]: %, 0.001-100."

  - name: GetTorqueLimits
    id: CMD-GetTorqueLimits
    section: "DR › GetTorqueLimits (p. 260)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2161]
    errors: [1005]
    requires: [activated]
    robots: [mcs500]
    example: "GetTorqueLimits()"
    notes: "[2161][tau1, tau2, tau3, tau4]: %, 0.001-100."

  - name: GetTorqueLimitsCfg
    id: CMD-GetTorqueLimitsCfg
    section: "DR › GetTorqueLimitsCfg (p. 261)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2160]
    errors: [1005]
    requires: [activated]
    robots: [mcs500]
    example: "GetTorqueLimitsCfg()"
    notes: "[2160][l, m]: severity 0/1/2/4, mode 0/1/2."

  - name: GetTrf
    id: CMD-GetTrf
    section: "DR › GetTrf (p. 262)"
    chapter_section: "3.1.4"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2014]
    errors: [1005]
    requires: [activated]
    robots: [mcs500]
    errata: [ERRATA-I-48, ERRATA-S-4]
    example: "GetTrf()"
    notes: "[2014][x, y, z, gamma]: TRF with respect to the FRF. §3.1.4 spells it GetTRF (ERRATA-I-48)."

  - name: GetVelTimeout
    id: CMD-GetVelTimeout
    section: "DR › GetVelTimeout (p. 263)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2151]
    errors: [1005]
    requires: [activated]
    robots: [mcs500]
    example: "GetVelTimeout()"
    notes: "[2151][t]: s, 0.001-1."

  - name: GetWrf
    id: CMD-GetWrf
    section: "DR › GetWrf (p. 264)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2013, 2014]
    errors: [1005]
    requires: [activated]
    robots: [mcs500]
    errata: [ERRATA-I-2, ERRATA-P-5]
    example: "GetWrf()"
    notes: "Table 2: [2013][x, y, z, gamma]; the page: [2014] (the code of GetTrf) (ERRATA-I-2). WRF with respect to the BRF."

  # ------------------------------------------------------------------------------------------------
  # Real-time data request commands (RT, 23 commands; instantaneous). Every GetRt* reply starts with a
  # timestamp t in microseconds (chapter introduction; ERRATA-I-11 for templates that omit it).
  # ------------------------------------------------------------------------------------------------
  - name: GetCmdPendingCount
    id: CMD-GetCmdPendingCount
    section: "RT › GetCmdPendingCount (p. 267)"
    category: realtime
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2080]
    errors: [1005]
    requires: [activated]
    robots: [mcs500]
    example: "GetCmdPendingCount()"
    notes: "[2080][n]: commands in the motion queue (the about 25 commands already compiled ahead are not counted)."

  - name: GetOperationMode
    id: CMD-GetOperationMode
    section: "RT › GetOperationMode (p. 268)"
    category: realtime
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2176, 2076]
    errors: []
    requires: [any]
    robots: [mcs500]
    errata: [ERRATA-I-4, ERRATA-P-5]
    example: "GetOperationMode()"
    notes: "Table 2: [2176][m]; the page: [2076][m] (ERRATA-I-4); the vendor client expects 2176. m: 0 locked, 1 automatic, 2 manual (key switch on the power supply)."

  - name: GetRtAccelerometer
    id: CMD-GetRtAccelerometer
    section: "RT › GetRtAccelerometer (p. 269)"
    category: realtime
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2220]
    errors: []
    requires: [any]
    robots: [meca500]
    other_robot_replies: [1001]
    open: true
    notes: "Meca500 only: [2220][t, n, ax, ay, az]. What an MCS500 answers is not stated."

  - name: GetRtCartPos
    id: CMD-GetRtCartPos
    section: "RT › GetRtCartPos (p. 270)"
    chapter_section: "3.1.4"
    category: realtime
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2211]
    errors: []
    requires: [any]
    robots: [mcs500]
    errata: [ERRATA-I-8, ERRATA-I-11]
    example: "GetRtCartPos()"
    notes: "[2211][t, x, y, z, gamma]: TRF with respect to the WRF from the encoders (page template omits t, ERRATA-I-11; Table 3 shows an empty field, ERRATA-I-8)."

  - name: GetRtCartVel
    id: CMD-GetRtCartVel
    section: "RT › GetRtCartVel (p. 271)"
    category: realtime
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2214]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetRtCartVel()"
    notes: "[2214][t, xdot, ydot, zdot, omegaz]: TCP velocity with respect to the WRF, mm/s and deg/s."

  - name: GetRtConf
    id: CMD-GetRtConf
    section: "RT › GetRtConf (p. 272)"
    category: realtime
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2218]
    errors: []
    requires: [any]
    robots: [mcs500]
    errata: [ERRATA-I-11]
    example: "GetRtConf()"
    notes: "[2218][t, ce]: -1, 1, or 0 at the singularity (page template omits t, ERRATA-I-11)."

  - name: GetRtConfTurn
    id: CMD-GetRtConfTurn
    section: "RT › GetRtConfTurn (p. 273)"
    category: realtime
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2219]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetRtConfTurn()"
    notes: "[2219][t, ct]: integer."

  - name: GetRtJointPos
    id: CMD-GetRtJointPos
    section: "RT › GetRtJointPos (p. 274)"
    category: realtime
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2210]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetRtJointPos()"
    notes: "[2210][t, theta1, theta2, d3, theta4]: measured, deg and mm."

  - name: GetRtJointTorq
    id: CMD-GetRtJointTorq
    section: "RT › GetRtJointTorq (p. 275)"
    category: realtime
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2213]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetRtJointTorq()"
    notes: "[2213][t, tau1, tau2, tau3, tau4]: signed % of the maximum motor torque."

  - name: GetRtJointVel
    id: CMD-GetRtJointVel
    section: "RT › GetRtJointVel (p. 276)"
    category: realtime
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2212]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetRtJointVel()"
    notes: "[2212][t, omega1, omega2, v3, omega4]: v3 mm/s; omega in deg/s (unit per CY Table 12, not printed on the page)."

  - name: GetRtTargetCartPos
    id: CMD-GetRtTargetCartPos
    section: "RT › GetRtTargetCartPos (p. 277)"
    category: realtime
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2201]
    errors: []
    requires: [any]
    robots: [mcs500]
    errata: [ERRATA-I-11]
    example: "GetRtTargetCartPos()"
    notes: "[2201][t, x, y, z, gamma]: target pose (page template omits t, ERRATA-I-11). The legacy GetPose gives the same data without t as [2027]."

  - name: GetRtTargetCartVel
    id: CMD-GetRtTargetCartVel
    section: "RT › GetRtTargetCartVel (p. 278)"
    category: realtime
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2204]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetRtTargetCartVel()"
    notes: "[2204][t, xdot, ydot, zdot, omegaz]: target Cartesian velocity."

  - name: GetRtTargetConf
    id: CMD-GetRtTargetConf
    section: "RT › GetRtTargetConf (p. 279)"
    category: realtime
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2208]
    errors: []
    requires: [any]
    robots: [mcs500]
    errata: [ERRATA-I-11, ERRATA-I-12]
    example: "GetRtTargetConf()"
    notes: "[2208][t, ce]: -1, 1, or 0 at the singularity (the page also shows [2208][cs, ce, cw] and [2208][ce], ERRATA-I-12)."

  - name: GetRtTargetConfTurn
    id: CMD-GetRtTargetConfTurn
    section: "RT › GetRtTargetConfTurn (p. 280)"
    category: realtime
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2209]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetRtTargetConfTurn()"
    notes: "[2209][t, ct]."

  - name: GetRtTargetJointPos
    id: CMD-GetRtTargetJointPos
    section: "RT › GetRtTargetJointPos (p. 281)"
    category: realtime
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2200]
    errors: []
    requires: [any]
    robots: [mcs500]
    errata: [ERRATA-I-9]
    example: "GetRtTargetJointPos()"
    notes: "[2200][t, theta1, theta2, d3, theta4]: target joint set. The legacy GetJoints gives the same data without t as [2026]. The vendor client reads it after SyncCmdQueue (interop)."

  - name: GetRtTargetJointTorq
    id: CMD-GetRtTargetJointTorq
    section: "RT › GetRtTargetJointTorq (p. 282)"
    category: realtime
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2203]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetRtTargetJointTorq()"
    notes: "[2203][t, tau1, tau2, tau3, tau4]: computed torques, signed %."

  - name: GetRtTargetJointVel
    id: CMD-GetRtTargetJointVel
    section: "RT › GetRtTargetJointVel (p. 283)"
    category: realtime
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2202]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetRtTargetJointVel()"
    notes: "[2202][t, omega1, omega2, v3, omega4]: target joint velocities."

  - name: GetRtTrf
    id: CMD-GetRtTrf
    section: "RT › GetRtTrf (p. 284)"
    chapter_section: "3.1.4"
    category: realtime
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2229]
    errors: []
    requires: [any]
    robots: [mcs500]
    errata: [ERRATA-I-11]
    example: "GetRtTrf()"
    notes: "[2229][t, x, y, z, gamma]: the same pose as GetTrf (page template omits t, ERRATA-I-11)."

  - name: GetRtWrf
    id: CMD-GetRtWrf
    section: "RT › GetRtWrf (p. 285)"
    category: realtime
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2228]
    errors: []
    requires: [any]
    robots: [mcs500]
    errata: [ERRATA-I-11]
    example: "GetRtWrf()"
    notes: "[2228][t, x, y, z, gamma]: the same pose as GetWrf (page template omits t, ERRATA-I-11)."

  - name: GetRtc
    id: CMD-GetRtc
    section: "RT › GetRtc (p. 286)"
    category: realtime
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2140]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetRtc()"
    notes: "[2140][t]: Unix epoch seconds (zero and unit differ from the microsecond timestamps)."

  - name: GetSafetyStopStatus
    id: CMD-GetSafetyStopStatus
    section: "RT › GetSafetyStopStatus (p. 287)"
    category: realtime
    execution: instantaneous
    args:
      - {name: n, type: code, values: [3032, 3069, 3070, 3080, 3081, 3082, 3083, 3084, 3085, 3086, 3087]}
    variadic: false
    persistence: none
    replies: [3032, 3069, 3070, 3080, 3081, 3082, 3083, 3084, 3085, 3086, 3087]
    errors: [1003]
    requires: [any]
    robots: [mcs500]
    replies_by_arg: {n: {"3032": [3032], "3069": [3069], "3070": [3070], "3080": [3080], "3081": [3081], "3082": [3082], "3083": [3083], "3084": [3084], "3085": [3085], "3086": [3086], "3087": [3087]}}
    errata: [ERRATA-I-53, ERRATA-I-1]
    example: "GetSafetyStopStatus(3070)"
    notes: "Answers [n][s] with the code n it was asked about and the stop state s (0 reset, 1 active, 2 resettable), e.g. [3032][s]."

  - name: GetStatusRobot
    id: CMD-GetStatusRobot
    section: "RT › GetStatusRobot (p. 288)"
    chapter_section: "3.1.4"
    category: realtime
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2007]
    errors: []
    requires: [any]
    robots: [mcs500]
    errata: [ERRATA-I-16]
    example: "GetStatusRobot()"
    notes: "[2007][as, hs, sm, es, pm, eob, eom]: seven integers (protocol.yaml status_fields). Answered in every robot state."

  - name: GetTorqueLimitsStatus
    id: CMD-GetTorqueLimitsStatus
    section: "RT › GetTorqueLimitsStatus (p. 289)"
    category: realtime
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [3028]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetTorqueLimitsStatus()"
    notes: "[3028][s]: 1 a torque limit is exceeded, 0 none."

  # ------------------------------------------------------------------------------------------------
  # Work zone supervision and collision prevention commands (WZ, 10 commands; instantaneous). The
  # setters are persistent (factory values below) and need a deactivated robot ([1026], Table 1).
  # ------------------------------------------------------------------------------------------------
  - name: GetCollisionCfg
    id: CMD-GetCollisionCfg
    section: "WZ › GetCollisionCfg (p. 292)"
    category: workzone
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2181]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetCollisionCfg()"
    notes: "[2181][l]: collision severity 0, 1 or 4."

  - name: GetCollisionStatus
    id: CMD-GetCollisionStatus
    section: "WZ › GetCollisionStatus (p. 293)"
    category: workzone
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2182]
    errors: []
    requires: [any]
    robots: [mcs500]
    errata: [ERRATA-I-34]
    example: "GetCollisionStatus()"
    notes: "[2182][v, g1, oid1, g2, oid2]: v 1 imminent collision / 0; g 0 links, 1 FCP, 2 tool; oid: links 0 base, 1 link 1, 2 link 2; FCP 0; tool 0 tool sphere, 20000 MVK01. v = 0 gives all fields 0. Syntax printed without ()."

  - name: GetToolSphere
    id: CMD-GetToolSphere
    section: "WZ › GetToolSphere (p. 294)"
    category: workzone
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2167]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetToolSphere()"
    notes: "[2167][x, y, z, r]: centre in the FRF and radius, mm."

  - name: GetWorkZoneCfg
    id: CMD-GetWorkZoneCfg
    section: "WZ › GetWorkZoneCfg (p. 295)"
    category: workzone
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2163]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetWorkZoneCfg()"
    notes: "[2163][l, m]: severity 0/1/4, mode 1/2/3."

  - name: GetWorkZoneLimits
    id: CMD-GetWorkZoneLimits
    section: "WZ › GetWorkZoneLimits (p. 296)"
    category: workzone
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2165]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetWorkZoneLimits()"
    notes: "[2165][xmin, ymin, zmin, xmax, ymax, zmax]: mm in the BRF."

  - name: GetWorkZoneStatus
    id: CMD-GetWorkZoneStatus
    section: "WZ › GetWorkZoneStatus (p. 297)"
    category: workzone
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2183]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetWorkZoneStatus()"
    notes: "[2183][v, g, oid]: same group/ID coding as [2182]; v = 0 gives g = oid = 0."

  - name: SetCollisionCfg
    id: CMD-SetCollisionCfg
    section: "WZ › SetCollisionCfg (p. 298)"
    category: workzone
    execution: instantaneous
    args:
      - {name: l, type: int, values: [0, 1, 4]}
    variadic: false
    default: 4
    persistence: persistent
    replies: [2180]
    errors: [1003, 1026]
    requires: [deactivated]
    readback: GetCollisionCfg
    emits: [2181]
    robots: [mcs500]
    errata: [ERRATA-I-7, ERRATA-I-33, ERRATA-I-49, ERRATA-I-25]
    example: "SetCollisionCfg(4)"
    notes: "0 silent (log only), 1 warning [2182] per new imminent collision, 4 warning [2182] + motion error [3041]. [2180][Collision configuration set successfully.] (page typesets a blank between the brackets, ERRATA-I-7)."

  - name: SetToolSphere
    id: CMD-SetToolSphere
    section: "WZ › SetToolSphere (p. 299)"
    category: workzone
    execution: instantaneous
    args:
      - {name: x, type: float, unit: mm}
      - {name: y, type: float, unit: mm}
      - {name: z, type: float, unit: mm}
      - {name: r, type: float, unit: mm}
    variadic: false
    default: {x: 0, y: 0, z: 0, r: 0}
    persistence: persistent
    replies: [2168]
    errors: [1003, 1026]
    requires: [deactivated]
    readback: GetToolSphere
    emits: [2167]
    robots: [mcs500]
    errata: [ERRATA-I-7]
    example: "SetToolSphere(0,0,0,0)"
    notes: "Centre in the FRF and radius; all zero disables; r = 0 with a non-zero centre is a point. The spline shaft is not checked against the tool sphere."

  - name: SetWorkZoneCfg
    id: CMD-SetWorkZoneCfg
    section: "WZ › SetWorkZoneCfg (p. 300)"
    category: workzone
    execution: instantaneous
    args:
      - {name: l, type: int, values: [0, 1, 4]}
      - {name: m, type: int, values: [1, 2, 3]}
    variadic: false
    default: {l: 4, m: 1}
    persistence: persistent
    replies: [2164]
    errors: [1003, 1026]
    requires: [deactivated]
    readback: GetWorkZoneCfg
    emits: [2163]
    robots: [mcs500]
    errata: [ERRATA-I-37, ERRATA-I-7]
    example: "SetWorkZoneCfg(4,1)"
    notes: "Severity 0 silent, 1 warning [2183], 4 warning [2183] + motion error [3049]; mode 1 FCP inside, 2 tool sphere fully inside, 3 tool and all links fully inside."

  - name: SetWorkZoneLimits
    id: CMD-SetWorkZoneLimits
    section: "WZ › SetWorkZoneLimits (p. 301)"
    category: workzone
    execution: instantaneous
    args:
      - {name: xmin, type: float, unit: mm}
      - {name: ymin, type: float, unit: mm}
      - {name: zmin, type: float, unit: mm}
      - {name: xmax, type: float, unit: mm}
      - {name: ymax, type: float, unit: mm}
      - {name: zmax, type: float, unit: mm}
    variadic: false
    default: {xmin: -10000, ymin: -10000, zmin: -10000, xmax: 10000, ymax: 10000, zmax: 10000}
    persistence: persistent
    replies: [2166]
    errors: [1003, 1026]
    requires: [deactivated]
    readback: GetWorkZoneLimits
    emits: [2165]
    robots: [mcs500]
    constraints:
      - "xmin < xmax, ymin < ymax, zmin < zmax"
      - "(0,0,0,0,0,0) restores the factory values"
    errata: [ERRATA-I-7]
    example: "SetWorkZoneLimits(-10000,-10000,-10000,10000,10000,10000)"
    notes: "Box corners in the BRF. Factory box +-10,000 mm (profile work_zone.limits). Not safety-rated."

  # ------------------------------------------------------------------------------------------------
  # Commands for optional accessories (OA, 37 commands: 19 for the MVK01 vacuum and I/O module, 18
  # Meca500-only). MVK01: bank ID bid must be 1 ([1043] otherwise); [1044] when no MVK01 is present or
  # simulated (SetIoSim). Queued ones need a robot ready for motion; *_Immediate and Get* work in any
  # activation state. Setter replies are not printed: state changes appear as [2340]/[2342] (chg).
  # ------------------------------------------------------------------------------------------------
  - name: GetIoSim
    id: CMD-GetIoSim
    section: "OA › GetIoSim (p. 308)"
    category: accessory
    execution: instantaneous
    args:
      - {name: bid, type: int, values: [1], range_error: 1043}
    variadic: false
    persistence: none
    replies: [2056]
    errors: [1003, 1043]
    requires: [any]
    robots: [mcs500]
    errata: [ERRATA-I-6]
    example: "GetIoSim(1)"
    notes: "[2056][bid, e]: e 1 simulation on, 0 off."

  - name: GetRtInputState
    id: CMD-GetRtInputState
    section: "OA › GetRtInputState (p. 313)"
    category: accessory
    execution: instantaneous
    args:
      - {name: bid, type: int, values: [1], range_error: 1043}
    variadic: false
    persistence: none
    replies: [2341]
    errors: [1003, 1043]
    requires: [any]
    robots: [mcs500]
    example: "GetRtInputState(1)"
    notes: "[2341][t, bid, p1, …, p8]: 1 high, 0 low. Without an MVK01: no pin values and no error."

  - name: GetRtIoStatus
    id: CMD-GetRtIoStatus
    section: "OA › GetRtIoStatus (p. 314)"
    category: accessory
    execution: instantaneous
    args:
      - {name: bid, type: int, values: [1], range_error: 1043}
    variadic: false
    persistence: none
    replies: [2330]
    errors: [1003, 1043]
    requires: [any]
    robots: [mcs500]
    example: "GetRtIoStatus(1)"
    notes: "[2330][t, bid, present, simMode, errorCode]: present 1/0, simMode 1/0, errorCode 0 = none (not used yet)."

  - name: GetRtOutputState
    id: CMD-GetRtOutputState
    section: "OA › GetRtOutputState (p. 315)"
    category: accessory
    execution: instantaneous
    args:
      - {name: bid, type: int, values: [1], range_error: 1043}
    variadic: false
    persistence: none
    replies: [2340]
    errors: [1003, 1043]
    requires: [any]
    robots: [mcs500]
    example: "GetRtOutputState(1)"
    notes: "[2340][t, bid, p1, …, p8]: 1/0. Without an MVK01: no pin values and no error."

  - name: GetRtVacuumPressure
    id: CMD-GetRtVacuumPressure
    section: "OA › GetRtVacuumPressure (p. 316)"
    category: accessory
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2343]
    errors: [1044]
    requires: [module-present]
    robots: [mcs500]
    open_keys: [requires, errors]
    example: "GetRtVacuumPressure()"
    notes: "[2343][t, p]: kPa, usually <= 0 (positive while purging). Whether it answers [1044] without a module is not stated (Table 1 names VacuumGrip as the example)."

  - name: GetRtVacuumState
    id: CMD-GetRtVacuumState
    section: "OA › GetRtVacuumState (p. 317)"
    category: accessory
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2342]
    errors: [1044]
    requires: [module-present]
    robots: [mcs500]
    open_keys: [requires, errors]
    errata: [ERRATA-I-47]
    example: "GetRtVacuumState()"
    notes: "[2342][t, v, h, p]: vacuum generated 1/0, part held 1/0, purging 1/0 (field order ambiguity ERRATA-I-47)."

  - name: GetVacuumPurgeDuration
    id: CMD-GetVacuumPurgeDuration
    section: "OA › GetVacuumPurgeDuration (p. 319)"
    category: accessory
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2173]
    errors: [1044]
    requires: [module-present]
    robots: [mcs500]
    open_keys: [requires, errors]
    example: "GetVacuumPurgeDuration()"
    notes: "[2173][tp]: s."

  - name: GetVacuumThreshold
    id: CMD-GetVacuumThreshold
    section: "OA › GetVacuumThreshold (p. 320)"
    category: accessory
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2172]
    errors: [1044]
    requires: [module-present]
    robots: [mcs500]
    open_keys: [requires, errors]
    example: "GetVacuumThreshold()"
    notes: "[2172][ph, pr]: kPa."

  - name: SetIoSim
    id: CMD-SetIoSim
    section: "OA › SetIoSim (p. 328)"
    category: accessory
    execution: instantaneous
    args:
      - {name: bid, type: int, values: [1], range_error: 1043}
      - {name: e, type: int, values: [0, 1]}
    variadic: false
    default: {e: 0}
    persistence: boot
    replies: [2056]
    errors: [1003, 1043]
    requires: [any]
    readback: GetIoSim
    emits: [2330]
    robots: [mcs500]
    open_keys: [persistence]
    errata: [ERRATA-I-6]
    example: "SetIoSim(1,1)"
    notes: "[2056][bid, e]. Simulates an MVK01 when none is present (then [1044] no longer applies). Persistence not stated."

  - name: SetOutputState
    id: CMD-SetOutputState
    section: "OA › SetOutputState (p. 329)"
    category: accessory
    execution: queued
    args:
      - {name: bid, type: int, values: [1], range_error: 1043}
      - {name: p1, type: int, values: [-1, 0, 1], also_accepts: ["*"]}
      - {name: p2, type: int, values: [-1, 0, 1], also_accepts: ["*"]}
      - {name: p3, type: int, values: [-1, 0, 1], also_accepts: ["*"]}
      - {name: p4, type: int, values: [-1, 0, 1], also_accepts: ["*"]}
      - {name: p5, type: int, values: [-1, 0, 1], also_accepts: ["*"]}
      - {name: p6, type: int, values: [-1, 0, 1], also_accepts: ["*"]}
      - {name: p7, type: int, values: [-1, 0, 1], also_accepts: ["*"]}
      - {name: p8, type: int, values: [-1, 0, 1], also_accepts: ["*"]}
    variadic: false
    persistence: none
    replies: []
    errors: [1003, 1005, 1011, 1043, 1044]
    requires: [activated, not-in-error, module-present]
    readback: GetRtOutputState
    emits: [2340]
    robots: [mcs500]
    open_keys: [persistence]
    example: "SetOutputState(1,1,0,-1,*,-1,-1,-1,-1)"
    notes: "pi: 1 set, 0 reset, -1 or * unchanged. Default output states not stated."

  - name: SetOutputState_Immediate
    id: CMD-SetOutputState_Immediate
    section: "OA › SetOutputState_Immediate (p. 330)"
    category: accessory
    execution: instantaneous
    args:
      - {name: bid, type: int, values: [1], range_error: 1043}
      - {name: p1, type: int, values: [-1, 0, 1], also_accepts: ["*"]}
      - {name: p2, type: int, values: [-1, 0, 1], also_accepts: ["*"]}
      - {name: p3, type: int, values: [-1, 0, 1], also_accepts: ["*"]}
      - {name: p4, type: int, values: [-1, 0, 1], also_accepts: ["*"]}
      - {name: p5, type: int, values: [-1, 0, 1], also_accepts: ["*"]}
      - {name: p6, type: int, values: [-1, 0, 1], also_accepts: ["*"]}
      - {name: p7, type: int, values: [-1, 0, 1], also_accepts: ["*"]}
      - {name: p8, type: int, values: [-1, 0, 1], also_accepts: ["*"]}
    variadic: false
    persistence: none
    replies: []
    errors: [1003, 1043, 1044]
    requires: [module-present]
    readback: GetRtOutputState
    emits: [2340]
    robots: [mcs500]
    open_keys: [replies, persistence]
    example: "SetOutputState_Immediate(1,0,0,0,0,0,0,0,0)"
    notes: "As SetOutputState, executed on receipt (also while deactivated). Success reply not stated: the change appears as [2340] (chg)."

  - name: SetVacuumPurgeDuration
    id: CMD-SetVacuumPurgeDuration
    section: "OA › SetVacuumPurgeDuration (p. 331)"
    category: accessory
    execution: queued
    args:
      - {name: tp, type: float, unit: s, also_accepts: [-1]}
    variadic: false
    default: 0.1
    persistence: boot
    replies: []
    errors: [1003, 1005, 1011, 1044]
    requires: [activated, not-in-error, module-present]
    readback: GetVacuumPurgeDuration
    robots: [mcs500]
    open_keys: [args]
    example: "SetVacuumPurgeDuration(0.1)"
    notes: "-1 restores the default (0.1 s); a reboot restores the default. Range not stated."

  - name: SetVacuumPurgeDuration_Immediate
    id: CMD-SetVacuumPurgeDuration_Immediate
    section: "OA › SetVacuumPurgeDuration_Immediate (p. 332)"
    category: accessory
    execution: instantaneous
    args:
      - {name: tp, type: float, unit: s, also_accepts: [-1]}
    variadic: false
    default: 0.1
    persistence: boot
    replies: []
    errors: [1003, 1044]
    requires: [module-present]
    readback: GetVacuumPurgeDuration
    robots: [mcs500]
    open_keys: [replies, args]
    example: "SetVacuumPurgeDuration_Immediate(0.1)"
    notes: "As SetVacuumPurgeDuration, executed on receipt. Success reply not stated."

  - name: SetVacuumThreshold
    id: CMD-SetVacuumThreshold
    section: "OA › SetVacuumThreshold (p. 333)"
    category: accessory
    execution: queued
    args:
      - {name: ph, type: float, unit: kPa, profile: settings.vacuum_threshold.hold, also_accepts: [0]}
      - {name: pr, type: float, unit: kPa, profile: settings.vacuum_threshold.release}
    variadic: false
    default: {ph: -40, pr: -30}
    persistence: boot
    replies: []
    errors: [1003, 1005, 1011, 1044]
    requires: [activated, not-in-error, module-present]
    readback: GetVacuumThreshold
    robots: [mcs500]
    constraints:
      - "pr >= ph + 5"
      - "(0,0) restores the defaults"
    example: "SetVacuumThreshold(-40,-30)"
    notes: "Part considered held below ph, released above pr. A reboot restores the defaults."

  - name: SetVacuumThreshold_Immediate
    id: CMD-SetVacuumThreshold_Immediate
    section: "OA › SetVacuumThreshold_Immediate (p. 334)"
    category: accessory
    execution: instantaneous
    args:
      - {name: ph, type: float, unit: kPa, profile: settings.vacuum_threshold.hold, also_accepts: [0]}
      - {name: pr, type: float, unit: kPa, profile: settings.vacuum_threshold.release}
    variadic: false
    default: {ph: -40, pr: -30}
    persistence: boot
    replies: []
    errors: [1003, 1044]
    requires: [module-present]
    readback: GetVacuumThreshold
    robots: [mcs500]
    open_keys: [replies]
    constraints:
      - "pr >= ph + 5"
      - "(0,0) restores the defaults"
    example: "SetVacuumThreshold_Immediate(-40,-30)"
    notes: "As SetVacuumThreshold, executed on receipt. Success reply not stated."

  - name: VacuumGrip
    id: CMD-VacuumGrip
    section: "OA › VacuumGrip (p. 336)"
    category: accessory
    execution: queued
    args: []
    variadic: false
    persistence: none
    replies: []
    errors: [1005, 1011, 1044]
    requires: [activated, not-in-error, module-present]
    readback: GetRtVacuumState
    emits: [2342]
    robots: [mcs500]
    example: "VacuumGrip()"
    notes: "Starts generating vacuum."

  - name: VacuumGrip_Immediate
    id: CMD-VacuumGrip_Immediate
    section: "OA › VacuumGrip_Immediate (p. 337)"
    category: accessory
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: []
    errors: [1044]
    requires: [module-present]
    readback: GetRtVacuumState
    emits: [2342]
    robots: [mcs500]
    open_keys: [replies]
    example: "VacuumGrip_Immediate()"
    notes: "As VacuumGrip, executed on receipt. Success reply not stated: the change appears as [2342] (chg)."

  - name: VacuumRelease
    id: CMD-VacuumRelease
    section: "OA › VacuumRelease (p. 338)"
    category: accessory
    execution: queued
    args: []
    variadic: false
    persistence: none
    replies: []
    errors: [1005, 1011, 1044]
    requires: [activated, not-in-error, module-present]
    readback: GetRtVacuumState
    emits: [2342]
    robots: [mcs500]
    example: "VacuumRelease()"
    notes: "Stops the vacuum and purges for the SetVacuumPurgeDuration time."

  - name: VacuumRelease_Immediate
    id: CMD-VacuumRelease_Immediate
    section: "OA › VacuumRelease_Immediate (p. 339)"
    category: accessory
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: []
    errors: [1044]
    requires: [module-present]
    readback: GetRtVacuumState
    emits: [2342]
    robots: [mcs500]
    open_keys: [replies]
    example: "VacuumRelease_Immediate()"
    notes: "As VacuumRelease, executed on receipt. Success reply not stated: the change appears as [2342] (chg)."

  # Meca500-only accessory commands (18): each page only says the command exists on the Meca500;
  # arguments, defaults and what an MCS500 answers are not stated (open). Codes are those Table 2/3 tie
  # to them; Table 1 marks [1038], [1041] and [3025] "only on the Meca500".

  - name: GetExtToolFwVersion
    id: CMD-GetExtToolFwVersion
    section: "OA › GetExtToolFwVersion (p. 303)"
    category: accessory
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2086, 2088]
    errors: []
    requires: [any]
    robots: [meca500]
    other_robot_replies: [1001]
    open: true
    errata: [ERRATA-I-29]
    notes: "Meca500 only; arguments not stated in the MCS500 manual. Table 2 ties both [2086][vx.x.x] and [2088][vx.x.x] to it (ERRATA-I-29)."

  - name: GetExtToolSim
    id: CMD-GetExtToolSim
    section: "OA › GetExtToolSim (p. 304)"
    category: accessory
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: []
    errors: []
    requires: [any]
    robots: [meca500]
    other_robot_replies: [1001]
    open: true
    notes: "Meca500 only; arguments not stated in the MCS500 manual. No code tied to it in Table 2/3."

  - name: GetGripperForce
    id: CMD-GetGripperForce
    section: "OA › GetGripperForce (p. 305)"
    category: accessory
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2158]
    errors: [1038]
    requires: [any]
    robots: [meca500]
    other_robot_replies: [1001]
    open: true
    errata: [ERRATA-I-30]
    notes: "Meca500 only; arguments not stated in the MCS500 manual. [2158][p]; Table 2 also attributes [2162][dclosed, dopen] to it (ERRATA-I-30)."

  - name: GetGripperRange
    id: CMD-GetGripperRange
    section: "OA › GetGripperRange (p. 306)"
    category: accessory
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2162]
    errors: [1038]
    requires: [any]
    robots: [meca500]
    other_robot_replies: [1001]
    open: true
    errata: [ERRATA-I-30]
    notes: "Meca500 only; arguments not stated in the MCS500 manual. No code tied to it in Table 2; [2162][dclosed, dopen] is a gripper range (ERRATA-I-30)."

  - name: GetGripperVel
    id: CMD-GetGripperVel
    section: "OA › GetGripperVel (p. 307)"
    category: accessory
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2159]
    errors: [1038]
    requires: [any]
    robots: [meca500]
    other_robot_replies: [1001]
    open: true
    notes: "Meca500 only; arguments not stated in the MCS500 manual. [2159][p]."

  - name: GetRtExtToolStatus
    id: CMD-GetRtExtToolStatus
    section: "OA › GetRtExtToolStatus (p. 309)"
    category: accessory
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2300]
    errors: []
    requires: [any]
    robots: [meca500]
    other_robot_replies: [1001]
    open: true
    notes: "Meca500 only; arguments not stated in the MCS500 manual. [2300][t, simType, phyType, hs, es, oh]."

  - name: GetRtGripperForce
    id: CMD-GetRtGripperForce
    section: "OA › GetRtGripperForce (p. 310)"
    category: accessory
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2321]
    errors: [1038]
    requires: [any]
    robots: [meca500]
    other_robot_replies: [1001]
    open: true
    notes: "Meca500 only; arguments not stated in the MCS500 manual. [2321][t, p]."

  - name: GetRtGripperPos
    id: CMD-GetRtGripperPos
    section: "OA › GetRtGripperPos (p. 311)"
    category: accessory
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2322]
    errors: [1038]
    requires: [any]
    robots: [meca500]
    other_robot_replies: [1001]
    open: true
    errata: [ERRATA-I-10]
    notes: "Meca500 only; arguments not stated in the MCS500 manual. [2322][t, d] (Table 2) / [2322][t, p] (Table 3) (ERRATA-I-10)."

  - name: GetRtGripperState
    id: CMD-GetRtGripperState
    section: "OA › GetRtGripperState (p. 312)"
    category: accessory
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2320]
    errors: [1038]
    requires: [any]
    robots: [meca500]
    other_robot_replies: [1001]
    open: true
    notes: "Meca500 only; arguments not stated in the MCS500 manual. [2320][t, hp, dr, gc, go]."

  - name: GetRtValveState
    id: CMD-GetRtValveState
    section: "OA › GetRtValveState (p. 318)"
    category: accessory
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2310]
    errors: [1041]
    requires: [any]
    robots: [meca500]
    other_robot_replies: [1001]
    open: true
    notes: "Meca500 only; arguments not stated in the MCS500 manual. [2310][t, v1, v2]."

  - name: GripperClose
    id: CMD-GripperClose
    section: "OA › GripperClose (p. 321)"
    category: accessory
    execution: queued
    args: []
    variadic: false
    persistence: none
    replies: []
    errors: [1038, 3025]
    requires: [any]
    robots: [meca500]
    other_robot_replies: [1001]
    open: true
    notes: "Meca500 only; arguments not stated in the MCS500 manual. Cyclic MotionCommandID 18 (argument 0), 'not available on this robot'."

  - name: GripperOpen
    id: CMD-GripperOpen
    section: "OA › GripperOpen (p. 322)"
    category: accessory
    execution: queued
    args: []
    variadic: false
    persistence: none
    replies: []
    errors: [1038, 3025]
    requires: [any]
    robots: [meca500]
    other_robot_replies: [1001]
    open: true
    notes: "Meca500 only; arguments not stated in the MCS500 manual. Cyclic MotionCommandID 18 (argument 1), 'not available on this robot'."

  - name: MoveGripper
    id: CMD-MoveGripper
    section: "OA › MoveGripper (p. 323)"
    category: accessory
    execution: queued
    args: []
    variadic: false
    persistence: none
    replies: []
    errors: [1038, 3025]
    requires: [any]
    robots: [meca500]
    other_robot_replies: [1001]
    open: true
    notes: "Meca500 only; arguments not stated in the MCS500 manual. Cyclic MotionCommandID 32, 'not available on this robot'."

  - name: SetExtToolSim
    id: CMD-SetExtToolSim
    section: "OA › SetExtToolSim (p. 324)"
    category: accessory
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2047]
    errors: [1042]
    requires: [any]
    robots: [meca500]
    other_robot_replies: [1001]
    open: true
    notes: "Meca500 only; arguments not stated in the MCS500 manual. [2047][External tool simulation mode has changed.]; [1042] unless deactivated."

  - name: SetGripperForce
    id: CMD-SetGripperForce
    section: "OA › SetGripperForce (p. 325)"
    category: accessory
    execution: queued
    args: []
    variadic: false
    persistence: none
    replies: []
    errors: [1038]
    requires: [any]
    robots: [meca500]
    other_robot_replies: [1001]
    open: true
    notes: "Meca500 only; arguments not stated in the MCS500 manual. Cyclic MotionCommandID 20, 'not available on this robot'."

  - name: SetGripperRange
    id: CMD-SetGripperRange
    section: "OA › SetGripperRange (p. 326)"
    category: accessory
    execution: queued
    args: []
    variadic: false
    persistence: none
    replies: []
    errors: [1038]
    requires: [any]
    robots: [meca500]
    other_robot_replies: [1001]
    open: true
    notes: "Meca500 only; arguments not stated in the MCS500 manual. Cyclic MotionCommandID 31, 'not available on this robot'."

  - name: SetGripperVel
    id: CMD-SetGripperVel
    section: "OA › SetGripperVel (p. 327)"
    category: accessory
    execution: queued
    args: []
    variadic: false
    persistence: none
    replies: []
    errors: [1038]
    requires: [any]
    robots: [meca500]
    other_robot_replies: [1001]
    open: true
    notes: "Meca500 only; arguments not stated in the MCS500 manual. Cyclic MotionCommandID 19, 'not available on this robot'."

  - name: SetValveState
    id: CMD-SetValveState
    section: "OA › SetValveState (p. 335)"
    category: accessory
    execution: queued
    args: []
    variadic: false
    persistence: none
    replies: []
    errors: [1041]
    requires: [any]
    robots: [meca500]
    other_robot_replies: [1001]
    open: true
    notes: "Meca500 only; arguments not stated in the MCS500 manual. Cyclic MotionCommandID 30, 'not available on this robot'."

  # ------------------------------------------------------------------------------------------------
  # Commands for managing variables (VAR, beta, 5 commands; instantaneous, any state). Variables persist
  # across reboots (removed by a factory reset). Names are case-sensitive, may carry dotted group
  # prefixes (myGroup.mySub.var); values are JSON (boolean, number, string or array, not object); the
  # type is fixed at creation. Variables may be used as arguments: vars.name or *vars.name (unrolled).
  # ------------------------------------------------------------------------------------------------
  - name: CreateVariable
    id: CMD-CreateVariable
    section: "VAR › CreateVariable (p. 347)"
    category: variables
    execution: instantaneous
    args:
      - {name: name, type: string}
      - {name: value, type: json}
      - {name: cyclicId, type: int, min: 10000, max: 19999, also_accepts: [0], optional: true}
      - {name: override, type: int, values: [0, 1], optional: true}
    variadic: false
    default: {cyclicId: 0, override: 0}
    persistence: persistent
    replies: [2552]
    errors: [1552]
    requires: [any]
    readback: GetVariable
    robots: [mcs500]
    errata: [ERRATA-I-7]
    example: "CreateVariable(conformance.v1, 1)"
    notes: "[2552][name, value, cyclicId, override]; failures [1552][errorMsg]. cyclicId 0 = none, otherwise 10000-19999 and the value must be a number or number array (taken cyclic IDs fail). override 0: [1552] if an existing variable of that name differs in type or cyclic ID, else it is left unchanged; 1: replace value and cyclic ID."

  - name: DeleteVariable
    id: CMD-DeleteVariable
    section: "VAR › DeleteVariable (p. 348)"
    category: variables
    execution: instantaneous
    args:
      - {name: name, type: string}
    variadic: false
    persistence: persistent
    replies: [2553]
    errors: [1553]
    requires: [any]
    robots: [mcs500]
    errata: [ERRATA-I-7]
    example: "DeleteVariable(conformance.v1)"
    notes: "[2553][name]; failures [1553][errorMsg]."

  - name: GetVariable
    id: CMD-GetVariable
    section: "VAR › GetVariable (p. 349)"
    category: variables
    execution: instantaneous
    args:
      - {name: name, type: string}
    variadic: false
    persistence: none
    replies: [2551]
    errors: [1551]
    requires: [any]
    robots: [mcs500]
    errata: [ERRATA-I-7]
    example: "GetVariable(conformance.v1)"
    notes: "[2551][name, value, cyclicId]; failures [1551][errorMsg]."

  - name: ListVariables
    id: CMD-ListVariables
    section: "VAR › ListVariables (p. 350)"
    category: variables
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2550]
    errors: [1550]
    requires: [any]
    robots: [mcs500]
    errata: [ERRATA-I-7]
    example: "ListVariables()"
    notes: "[2550][var1, var2, …]; failures [1550][errorMsg]."

  - name: SetVariable
    id: CMD-SetVariable
    section: "VAR › SetVariable (p. 350)"
    category: variables
    execution: instantaneous
    args:
      - {name: name, type: string}
      - {name: value, type: json}
    variadic: false
    persistence: persistent
    replies: [2554]
    errors: [1554]
    requires: [any]
    readback: GetVariable
    robots: [mcs500]
    errata: [ERRATA-I-7]
    example: "SetVariable(conformance.v1, 2)"
    notes: "[2554][name, value]; failures [1554][errorMsg] (also when the type or the array length would change)."

  # ------------------------------------------------------------------------------------------------
  # Names the manual mentions without a page of their own (facts §2.9).
  # ------------------------------------------------------------------------------------------------
  - name: GetJoints
    id: CMD-GetJoints
    section: "RT › GetRtTargetJointPos (p. 281)"
    source: manual-no-page
    category: realtime
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2026]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetJoints()"
    notes: "Deprecated, still supported: the data of GetRtTargetJointPos without the timestamp, [2026][theta1, theta2, d3, theta4] (also periodic on the monitoring port, Table 3)."

  - name: GetPose
    id: CMD-GetPose
    section: "RT › GetRtTargetCartPos (p. 277)"
    source: manual-no-page
    category: realtime
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2027]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetPose()"
    notes: "Deprecated, still supported: the data of GetRtTargetCartPos without the timestamp, [2027][x, y, z, gamma] (also periodic on the monitoring port, Table 3)."

  - name: GetStatusGripper
    id: CMD-GetStatusGripper
    section: "3.2.3"
    source: manual-no-page
    category: accessory
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2079]
    errors: []
    requires: [any]
    robots: [meca500]
    other_robot_replies: [1001]
    open: true
    notes: "Legacy gripper status [2079][ge, hs, hp, lr, es, oh] (Table 3: 'same as response to legacy GetStatusGripper'). The gripper is a Meca500 accessory; what an MCS500 answers is not stated."

  # ------------------------------------------------------------------------------------------------
  # Names the vendor client mecademicpy 3.0.3 sends that the manual does not document (ERRATA-P-6).
  # The reference emulator answers them so that the vendor client works against it.
  # ------------------------------------------------------------------------------------------------
  - name: GetFwVersionFull
    id: CMD-GetFwVersionFull
    section: "3.2.3"
    source: mecademicpy
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2082]
    errors: []
    requires: [any]
    robots: [mcs500]
    open: true
    errata: [ERRATA-P-6]
    example: "GetFwVersionFull()"
    notes: "Required: the vendor client sends it on every connection (after GetRobotSerial) and waits up to 10 s for [2082][vx.x.x.xxxxx], the complete firmware version that Table 3 lists with no command (keep it consistent with the banner; profile firmware.full_version)."

  - name: GetRtTemperature
    id: CMD-GetRtTemperature
    section: "3.2.2"
    source: mecademicpy
    category: realtime
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2250]
    errors: []
    requires: [any]
    robots: [mcs500]
    open: true
    errata: [ERRATA-P-6, ERRATA-S-2]
    example: "GetRtTemperature()"
    notes: "[2250][t, tbaseboard, tpsu, tsafe-mcu, tau1, tau2, tau3, tau4]: the online chapter lists 2250 with its command name lost (ERRATA-S-2); the vendor client names it GetRtTemperature."

  - name: GetRtI2t
    id: CMD-GetRtI2t
    section: "3.2.2"
    source: mecademicpy
    category: realtime
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2251]
    errors: []
    requires: [any]
    robots: [mcs500]
    open: true
    errata: [ERRATA-P-6, ERRATA-S-2]
    example: "GetRtI2t()"
    notes: "[2251][t, I2t1, I2t2, I2t3, I2t4]: the online chapter lists 2251 with its command name lost (ERRATA-S-2); the vendor client names it GetRtI2t."

  - name: ResetPStop2
    id: CMD-ResetPStop2
    section: "3.3.2"
    source: mecademicpy
    category: control
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2043]
    errors: [1005]
    requires: [activated]
    emits: [3032]
    robots: [mcs500]
    open: true
    errata: [ERRATA-P-6]
    example: "ResetPStop2()"
    notes: "Deprecated vendor-client name (ResetPStop before firmware 9.2) for resetting a released P-Stop 2; the client then waits for [2043]. The manual resets a P-Stop 2 with ResumeMotion (§3.3.2)."
