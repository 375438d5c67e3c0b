# Every inconsistency and gap in the sources, with the reading meca-conformance adopts.
# IDs: ERRATA-I-n (inside the manual), ERRATA-S-n (manual vs online chapter), ERRATA-P-n (manual vs
# mecademicpy 3.0.3) are those of §8 of /work/shared/reference/mcs500-api-facts.md; ERRATA-X-n are gaps
# that needed a choice; ERRATA-R-n are contradictions and inferences found when the spec was reviewed
# against its sources (issue 9, "Spec fidelity"), which §8 does not list.
# Policy applied throughout: the reading chosen is what the reference emulator does and what the suite
# expects. An endpoint that follows another *documented* reading (codes.yaml readings with
# accepted: true) is reported as informational, never as a deviation; a misprint (accepted: false)
# gives no licence. Where the sources leave a behaviour open the suite records it as informational.
spec_version: "1.0.0"
errata:
  # ====================================================================== 8.1 inside the manual
  - id: ERRATA-I-1
    topic: Code of the connection-drop safety stop
    sources:
      - {where: "3.3.6 Communication drop", says: "[3081][1] on a connection drop or watchdog expiry, [3081][2] on the new connection, [3081][0] after ResumeMotion"}
      - {where: "RC › ConnectionWatchdog (p. 194)", says: "[3086][1] on loss of the connection or expiry of the watchdog"}
      - {where: "Table 3 (3.2.3)", says: "3081 = Enabling Device Released safety signal; 3086 = connection drop safety signal"}
      - {where: "RT › GetSafetyStopStatus (p. 287)", says: "3086 = connection drop"}
    reading: The connection-drop safety stop is [3086] (1 on the drop, 2 once a new connection is established, 0 after ResumeMotion). [3081] is only the enabling device. An endpoint that reports a connection drop with [3081] as in 3.3.6 is informational.
    reason: Three sources (Table 3, the ConnectionWatchdog page, GetSafetyStopStatus) and the vendor client (P-9) agree on 3086; 3.3.6 reuses 3081, the enabling-device code of 3.3.4 (3.3.5, the operation mode switch, comes in between and uses 3080), a copy error.
    affects: [CODE-3081, CODE-3086, CMD-ConnectionWatchdog, CMD-GetSafetyStopStatus]
  - id: ERRATA-I-2
    topic: Reply code of GetWrf
    sources:
      - {where: "Table 2 (3.2.2)", says: "[2013][x, y, z, γ] for GetWrf; [2014][x, y, z, γ] for GetTrf"}
      - {where: "DR › GetWrf (p. 264)", says: "[2014][x, y, z, γ], the same code as GetTrf"}
    reading: GetWrf answers [2013]; GetTrf answers [2014]. A GetWrf answered with [2014] is informational.
    reason: Table 2 gives each frame its own code, which the vendor client's constants confirm (2013 = WRF, 2014 = TRF); one code for two different frames would make the replies ambiguous, so the page is taken as a copy of the GetTrf page.
    affects: [CODE-2013, CODE-2014, CMD-GetWrf, CMD-GetTrf]
  - id: ERRATA-I-3
    topic: Reply code of GetPStop2Cfg
    sources:
      - {where: "Table 2 (3.2.2)", says: "[2179][l] for GetPStop2Cfg; [2178][PStop2 configuration set successfully] for SetPStop2Cfg"}
      - {where: "DR › GetPStop2Cfg (p. 249)", says: "[2178][l]"}
    reading: GetPStop2Cfg answers [2179][l] with l in {2, 3}; SetPStop2Cfg answers [2178]. A GetPStop2Cfg answered [2178][l] is informational.
    reason: Table 2 keeps a descriptive 2178 and a value-carrying 2179 apart; the vendor client expects 2179 (P-5).
    affects: [CODE-2178, CODE-2179, CMD-GetPStop2Cfg, CMD-SetPStop2Cfg]
  - id: ERRATA-I-4
    topic: Reply code of GetOperationMode
    sources:
      - {where: "Table 2 (3.2.2)", says: "[2176][m]"}
      - {where: "RT › GetOperationMode (p. 268)", says: "[2076][m]"}
    reading: GetOperationMode answers [2176][m] (m 0 locked, 1 automatic, 2 manual). [2076][m] is kept as a page-only code; an endpoint using it is informational.
    reason: 2176 sits among the other 21xx configuration replies in Table 2 and is what the vendor client expects (P-5); 2076 looks like a dropped digit.
    affects: [CODE-2176, CODE-2076, CMD-GetOperationMode]
  - id: ERRATA-I-5
    topic: Code 2122 used by two commands
    sources:
      - {where: "Table 2 (3.2.2); DR › GetRecoveryMode (p. 254)", says: "GetRecoveryMode answers [2122][e]"}
      - {where: "DR › GetRobotCalibrated (p. 255)", says: "GetRobotCalibrated answers [2122][s]"}
    reading: Both commands answer [2122] with one integer 0/1; the suite tells the two replies apart by order (one request at a time, SyncCmdQueue barrier), never by code.
    reason: Both pages state it and nothing contradicts either; the shared code is a design weakness, not a contradiction that needs a choice.
    affects: [CODE-2122, CMD-GetRecoveryMode, CMD-GetRobotCalibrated]
  - id: ERRATA-I-6
    topic: Duplicated 2056 rows in Table 2
    sources:
      - {where: "Table 2 (3.2.2)", says: "two identical rows [2056][bid, e] (the Command column is lost)"}
      - {where: "OA › GetIoSim (p. 308); OA › SetIoSim (p. 328)", says: "both answer [2056][bid, e]"}
    reading: One code 2056 with payload [bid, e], reply of both GetIoSim and SetIoSim.
    reason: The two pages confirm that the rows belong to the two commands.
    affects: [CODE-2056, CMD-GetIoSim, CMD-SetIoSim]
  - id: ERRATA-I-7
    topic: Blank between the two bracketed parts
    sources:
      - {where: "Table 2; WZ › SetWorkZoneLimits (p. 301)", says: "[2166] [Workspace limits set successfully.]"}
      - {where: "RC › SetTimeScaling (p. 213); WZ pp. 298-300; RC › SetEob (p. 205); VAR pages", says: "[2015] [p], [2164] […], [2168] […], [2180] […], [3012] [End of block.], [255x] […], [155x] […]"}
      - {where: "3.2 reply structure; note after Table 3", says: "[code][…]; no blank spaces in any monitoring message"}
    reading: A message is [dddd][body] with nothing between "]" and "["; the emulator never sends a blank there. A blank between the brackets on the monitoring port is a deviation (PROTO-MONITOR-NO-BLANKS); on the control port it is informational (PROTO-CONTROL-BLANKS).
    reason: Every other template, the reply-structure line and the monitoring note have no blank; the blanks occur only on a few pages and look typographic, but the pages are a documented source for control-port replies.
    affects: [PROTO-MESSAGE-FORMAT, PROTO-MONITOR-NO-BLANKS, PROTO-CONTROL-BLANKS, CODE-2015, CODE-2164, CODE-2166, CODE-2168, CODE-2180, CODE-3012, CODE-1550, CODE-1551, CODE-1552, CODE-1553, CODE-1554, CODE-2550, CODE-2551, CODE-2552, CODE-2553, CODE-2554]
  - id: ERRATA-I-8
    topic: Empty field in the 2211 template of Table 3
    sources:
      - {where: "Table 3 (3.2.3)", says: "[2211][t, x, y, z, , γ]"}
      - {where: "Table 2 (3.2.2)", says: "[2211][t, x, y, z, γ]"}
      - {where: "RT › GetRtCartPos (p. 270)", says: "[2211][x, y, z, γ] with t listed among the fields"}
    reading: >-
      [2211] carries five values t, x, y, z, γ on both ports; an empty sixth field is a deviation.
    reason: Table 2 and the page agree on the fields; the doubled comma is a typesetting slip, and monitoring optional data is identical to the GetRt* reply (RC › SetRealTimeMonitoring).
    affects: [CODE-2211]
  - id: ERRATA-I-9
    topic: Missing comma in the 2200 template of Table 3
    sources:
      - {where: "Table 3 (3.2.3)", says: "[2200][t, θ1, θ2, d3 θ4]"}
      - {where: "Table 2 (3.2.2); RT › GetRtTargetJointPos (p. 281)", says: "[2200][t, θ1, θ2, d3, θ4]"}
    reading: >-
      [2200] carries five comma-separated values t, θ1, θ2, d3, θ4.
    reason: Table 2 and the page agree; four joints plus a timestamp.
    affects: [CODE-2200]
  - id: ERRATA-I-10
    topic: Field name of 2322
    sources:
      - {where: "Table 2 (3.2.2)", says: "[2322][t, d]"}
      - {where: "Table 3 (3.2.3)", says: "[2322][t, p]"}
    reading: Two values, a timestamp and one float (gripper position); the field name does not matter on the wire. Meca500-only.
    reason: Both templates have the same arity and types; only the symbol differs.
    affects: [CODE-2322]
  - id: ERRATA-I-11
    topic: Timestamp missing from some GetRt* page templates
    sources:
      - {where: "RT chapter introduction; Tables 2 and 3", says: "every GetRt* reply starts with a timestamp t in microseconds"}
      - {where: "RT pp. 270, 272, 277, 279, 284, 285", says: "[2211][x, y, z, γ], [2218][ce], [2201][x, y, z, γ], [2208][ce], [2229][x, y, z, γ], [2228][x, y, z, γ] while listing t among the fields"}
    reading: Every GetRt* reply and every real-time monitoring message starts with t; a reply without it is a deviation.
    reason: The chapter introduction and both tables agree and the pages themselves describe t among the returned values.
    affects: [CODE-2201, CODE-2208, CODE-2211, CODE-2218, CODE-2228, CODE-2229, MON-OPTIONAL-ENABLED]
  - id: ERRATA-I-12
    topic: Arity of 2208
    sources:
      - {where: "Tables 2 and 3", says: "[2208][t, ce]"}
      - {where: "RT › GetRtTargetConf (p. 279)", says: "also [2208][cs, ce, cw] (three configuration parameters)"}
    reading: >-
      [2208][t, ce] with ce in {-1, 0, 1}; the three-value form belongs to the six-axis Meca500.
    reason: The MCS500 has only the elbow configuration (BT); cs and cw do not exist on it.
    affects: [CODE-2208, CMD-GetRtTargetConf]
  - id: ERRATA-I-13
    topic: Recovery-mode reply texts
    sources:
      - {where: "Tables 2 and 3", says: "[2049][Robot is in recovery mode] / [2050][Robot is not in recovery mode]"}
      - {where: "RC › SetRecoveryMode (p. 211)", says: "[2049][Recovery mode enabled] / [2050][Recovery mode disabled]"}
    reading: Codes 2049 (on) and 2050 (off) are normative; either text is accepted (descriptive text is not normative, 3.2).
    reason: Only the code is stable (3.2, PROTO-CODE-ONLY).
    affects: [CODE-2049, CODE-2050, CMD-SetRecoveryMode, PROTO-CODE-ONLY]
  - id: ERRATA-I-14
    topic: Reply of SetRtc
    sources:
      - {where: "RC › SetRtc (p. 212)", says: "default 'recovery mode is deactivated'; responses [2049]/[2050] (text copied from SetRecoveryMode)"}
    reading: 2049/2050 are not replies of SetRtc. The true reply is not stated; the reference emulator answers the generic [2085] of the robot-control chapter; the suite accepts any non-error reply, or none, as informational.
    reason: The copied text cannot describe a clock setter; the RC chapter introduction says each command returns its own reply, the generic 2085 or an error.
    affects: [CMD-SetRtc, CODE-2049, CODE-2050, CODE-2085]
  - id: ERRATA-I-15
    topic: Syntax line of SetCartAngVel
    sources:
      - {where: "MC › SetCartAngVel (p. 149) heading; cyclic ID", says: "SetCartAngVel"}
      - {where: "MC › SetCartAngVel (p. 149) syntax line", says: "SetCartAngAcc(ω)"}
    reading: The command is SetCartAngVel(ω); SetCartAngAcc is not a command.
    reason: Heading, cyclic ID, GetCartAngVel and the argument (an angular velocity) agree.
    affects: [CMD-SetCartAngVel]
  - id: ERRATA-I-16
    topic: What error mode refuses
    sources:
      - {where: "3.3.1", says: "other commands sent in error mode are answered [1011]; requests are executed again after the error is reset"}
      - {where: "Command pages (GetStatusRobot, GetRt*, most Get*, many control commands)", says: "can be executed in any robot state; only the queued commands list [1011]"}
    reading: In error mode every queued (motion) command is refused with [1011] (must). Whether data requests and other instantaneous commands are refused too is left open; the suite accepts an answer or [1011]; the emulator answers them. ResetError, GetStatusRobot and the safety/monitoring machinery always work.
    reason: The two sources conflict for instantaneous commands only; for queued commands both agree.
    affects: [PROTO-ERROR-MODE-REFUSE-1011, PROTO-ERROR-MODE-DATA-REQUESTS, CODE-1011]
  - id: ERRATA-I-17
    topic: Text of 1011
    sources:
      - {where: "Table 1; 3.3.1", says: "[1011][The robot is in error.]"}
      - {where: "every queued command's page", says: "[1011][The robot is already in error.]"}
    reading: Code 1011 is normative; either text is accepted.
    reason: Descriptive text is not normative (3.2).
    affects: [CODE-1011, PROTO-CODE-ONLY]
  - id: ERRATA-I-18
    topic: Text of 2085
    sources:
      - {where: "Table 2", says: "[2085][Command successful. …]"}
      - {where: "CC and RC chapter introductions", says: "[2085][Command successful: ‘…’.]"}
    reading: >-
      Code 2085 is normative; either text is accepted. The emulator sends "Command successful: '<command>'." (ASCII quotes).
    reason: Descriptive text is not normative; messages must be ASCII (PROTO-ASCII), so typographic quotes are not sent.
    affects: [CODE-2085, PROTO-ASCII]
  - id: ERRATA-I-19
    topic: Six-value examples in an MCS500 manual
    sources:
      - {where: "3.2.3 one-interval example (printed manual)", says: "[2026] and [2027] with six values each"}
      - {where: "3.1.3 silent-prefix example", says: "-MoveLin(208,50,40,0,0,90) (six arguments)"}
      - {where: "Table 3; MC › MoveLin (p. 136)", says: "[2026][θ1, θ2, d3, θ4], [2027][x, y, z, γ]; MoveLin(x,y,z,γ)"}
    reading: On an MCS500 [2026] and [2027] carry four values and Cartesian commands take four arguments; the examples are Meca500 leftovers. (Whether the six-argument form is also accepted is ERRATA-P-1.)
    reason: The templates and command pages are specific to the MCS500; the examples are illustrative.
    affects: [CODE-2026, CODE-2027, MON-DEFAULT-PERIODIC, PROTO-SILENT-PREFIX, CMD-MoveLin]
  - id: ERRATA-I-20
    topic: Joint named in the elbow-configuration definition
    sources:
      - {where: "BT › Configurations; MC › SetAutoConf (p. 143)", says: "ce = 1 if θ3 > 0°, −1 if θ3 < 0°; singular at θ3 = 0°"}
      - {where: "BT › Joint numbering", says: "on the MCS500 joint 3 is the linear d3; the elbow is joint 2"}
    reading: On an MCS500 ce = 1 when θ2 > 0°, ce = −1 when θ2 < 0°, and the real-time replies report ce = 0 at θ2 = 0° (elbow singularity).
    reason: A linear axis cannot define a posture; θ3 is a Meca500 leftover for the elbow joint.
    affects: [CODE-2029, CODE-2208, CODE-2218, CMD-SetConf, CMD-GetConf]
  - id: ERRATA-I-21
    topic: Default joint velocity
    sources:
      - {where: "DR chapter introduction", says: "50 in the case of the joint velocity"}
      - {where: "MC › SetJointVel (p. 157)", says: "default p = 25"}
    reading: The default of SetJointVel is 25 %; GetJointVel after boot or deactivation answers [2152][25].
    reason: The command page is the specific source; the introduction gives an example only.
    affects: [CMD-SetJointVel, CMD-GetJointVel, CODE-2152, PROTO-DEFAULTS-DEACTIVATION]
  - id: ERRATA-I-22
    topic: Messages periodic by default
    sources:
      - {where: "Table 3 (tick columns of the printed manual)", says: "2026 prd, 2027 prd, 2228 chg+prd, 2229 chg+prd, 2230 prd (no opt)"}
      - {where: "3.2.3 one-interval example", says: "only 2026, 2027 and 2230"}
      - {where: "3.1.2", says: "by default the periodic data include joint and Cartesian positions"}
    reading: >-
      Every cycle must contain [2026], [2027] and end with [2230] (MON-DEFAULT-PERIODIC). [2228] and [2229] keep Table 3's flags (chg, prd): the emulator sends them in every cycle and on change; the suite requires them on change and records their per-cycle presence as informational (MON-DEFAULT-PERIODIC-FRAMES).
    reason: All sources agree on 2026, 2027 and 2230. For 2228/2229 the table ticks prd, but the example and 3.1.2 do not show them, and the example is not MCS500-accurate (ERRATA-I-19); neither source settles it.
    affects: [MON-DEFAULT-PERIODIC, MON-DEFAULT-PERIODIC-FRAMES, CODE-2026, CODE-2027, CODE-2228, CODE-2229, CODE-2230]
  - id: ERRATA-I-23
    topic: 3030 on the monitoring port
    sources:
      - {where: "MC › SetCheckpoint (p. 151)", says: "[3030][n] is sent on both ports"}
      - {where: "Table 3 (3.2.3)", says: "does not list 3030; lists [2227][t,n] 'when latest checkpoint reached changes'"}
    reading: >-
      [3030] is required on the control port; on the monitoring port it is allowed (the emulator sends it on both) but not required (MON-CHECKPOINT-3030, informational). [2227] is a chg message of its own.
    reason: The page states both ports explicitly; an omission from Table 3 is not a statement of absence, but it leaves the requirement uncertain.
    affects: [CODE-3030, CODE-2227, MON-CHECKPOINT-3030, CMD-SetCheckpoint]
  - id: ERRATA-I-24
    topic: Values of 3085
    sources:
      - {where: "3.3.10 Standstill fault", says: "[3085][1] is sent, power is removed, [3085][2] once stopped, [3085][0] after the Reset button"}
      - {where: "Tables 2 and 3", says: "[3085][0/2]"}
    reading: "One reading everywhere: 3085 takes the values {0, 1, 2} (codes.yaml payload), as 3.3.10 sends them (1 fault present, 2 stopped and resettable, 0 reset); SEQ-STANDSTILL-FAULT requires [3085][1], [3085][2], [3085][0] in that order. The tables' {0, 2} is kept as a narrower reading (it never blames a value that the chosen one allows). The emulator follows the 3.3.10 sequence 1 → 2 → 0."
    reason: 3.3.10 describes the sequence explicitly and the shared safety-stop meaning (1 present, 2 gone but not reset, 0 reset) fits it; the tables may list only the values a later status request can return.
    affects: [CODE-3085, SEQ-STANDSTILL-FAULT]
  - id: ERRATA-I-25
    topic: Trigger of 3045
    sources:
      - {where: "Table 1 (3.2.1)", says: "[3045] sent when the robot is in error due to an imminent collision while the severity is Pause or Clear Motion"}
      - {where: "WZ › SetCollisionCfg (p. 298)", says: "severities 0 (silent), 1 (warning), 4 (warning + error 3041) only"}
    reading: An MCS500 configured through SetCollisionCfg cannot produce [3045]; the suite never expects it and records it as informational if observed. Its error-mode effect is not stated.
    reason: No documented configuration yields a Pause/Clear-Motion collision severity.
    affects: [CODE-3045, CODE-3041, CMD-SetCollisionCfg]
  - id: ERRATA-I-26
    topic: Reply of GetPayload
    sources:
      - {where: "Table 2 (3.2.2)", says: "[2192][t]"}
      - {where: "DR › GetPayload (p. 250)", says: "[2192][m, cx, cy, cz]"}
    reading: >-
      [2192][m, cx, cy, cz] (kg, mm in FRF), the arguments of SetPayload.
    reason: The page is specific and matches SetPayload(m,cx,cy,cz); a single t makes no sense for a payload.
    affects: [CODE-2192, CMD-GetPayload]
  - id: ERRATA-I-27
    topic: Reply of GetModelJointLimits
    sources:
      - {where: "Table 2 (3.2.2)", says: "[2113][q1, q2, q3…]"}
      - {where: "DR › GetModelJointLimits (p. 241)", says: "[2113][n, qn,min, qn,max]"}
    reading: >-
      [2113][n, qn_min, qn_max], the same shape as [2090] of GetJointLimits(n).
    reason: The command takes the joint number n, so its reply is per joint; the page is specific.
    affects: [CODE-2113, CMD-GetModelJointLimits]
  - id: ERRATA-I-28
    topic: Field symbol of 2156
    sources:
      - {where: "Table 2 (3.2.2)", says: "[2156][n]"}
      - {where: "DR › GetCartAcc (p. 227)", says: "[2156][p], a percentage 0.001-600"}
    reading: One float p (percentage).
    reason: Only the symbol differs; the page gives the meaning and range.
    affects: [CODE-2156, CMD-GetCartAcc]
  - id: ERRATA-I-29
    topic: Two external-tool version codes
    sources:
      - {where: "Table 2 (3.2.2)", says: "[2086][vx.x.x] and [2088][vx.x.x], both for GetExtToolFwVersion"}
      - {where: "Table 3 (3.2.3)", says: "[2086][vx.x.x] = external firmware version (chg)"}
      - {where: "mecademicpy 3.0.3", says: "2088 = external-tool communication errors"}
    reading: 2086 is the external-tool firmware version; 2088 is kept as printed. Both are Meca500-only; an MCS500 sends neither.
    reason: Table 3 names 2086's meaning; nothing else explains 2088; GetExtToolFwVersion is Meca500-only.
    affects: [CODE-2086, CODE-2088, CMD-GetExtToolFwVersion]
  - id: ERRATA-I-30
    topic: 2162 attributed to GetGripperForce
    sources:
      - {where: "Table 2 (3.2.2)", says: "[2162][dclosed, dopen] for GetGripperForce"}
      - {where: "OA › GetGripperRange (p. 306)", says: "a command that reads the gripper range exists"}
    reading: 2162 is the gripper range, presumably the reply of GetGripperRange; Meca500-only, no MCS500 test depends on it.
    reason: The payload is a range, not a force; GetGripperForce has its own 2158.
    affects: [CODE-2162, CODE-2158, CMD-GetGripperForce, CMD-GetGripperRange]
  - id: ERRATA-I-31
    topic: Producers of 2051
    sources:
      - {where: "Table 2 (3.2.2)", says: "MoveJointsVel, MoveLinVelTrf, MoveLinVelWrf, SetCartAcc (twice), SetCartAngVel, SetJointAcc, SetJointVel"}
      - {where: "MC › SetCartLinVel (p. 150)", says: "a velocity setter like the others, not listed"}
    reading: In recovery mode any velocity or acceleration setter and any velocity-mode move, SetCartLinVel included, may produce [2051]. Applied in the data - codes.yaml names SetCartLinVel among the producers of 2051 and commands.yaml gives it emits [2051], like the other velocity setters; Table 2's list is kept as a reading.
    reason: The duplicate SetCartAcc most likely replaced SetCartLinVel.
    affects: [CODE-2051, CMD-SetCartLinVel]
  - id: ERRATA-I-32
    topic: Two 3000 rows
    sources:
      - {where: "Table 2 (3.2.2)", says: "[3000][Connected to … x_x_x.x.x.] 'Confirms connection to robot' and a second row '… Sent only at initial connection.'"}
      - {where: "Table 3 (3.2.3)", says: "one 3000 row (chg)"}
    reading: >-
      [3000] is sent exactly once on every accepted connection, control and monitoring, at connection time, and never again on that connection (PROTO-BANNER).
    reason: >-
      "Sent only at initial connection" rules out repeats; the two rows differ only in that remark.
    affects: [CODE-3000, PROTO-BANNER]
  - id: ERRATA-I-33
    topic: Completeness of Table 2
    sources:
      - {where: "3.2.2", says: "Table 2 summarises all possible non-error responses"}
      - {where: "command pages", says: "2073, 2076, 2077, 2170, 2171, 2180, 2187, 2188, 2550-2554 appear only on their pages"}
    reading: These codes are part of the spec with tables [] and the page as section; they are genuine replies of their commands.
    reason: The pages are the specific source; the table's claim of completeness is simply not true.
    affects: [CODE-2073, CODE-2076, CODE-2077, CODE-2170, CODE-2171, CODE-2180, CODE-2187, CODE-2188, CODE-2550, CODE-2551, CODE-2552, CODE-2553, CODE-2554]
  - id: ERRATA-I-34
    topic: Syntax lines that drop the arguments
    sources:
      - {where: "RC › SyncCmdQueue (p. 218); RC › TcpDump (p. 219)", says: "syntax SyncCmdQueue(), TcpDump(), but arguments n documented"}
      - {where: "WZ › GetCollisionStatus (p. 293)", says: "syntax printed without ()"}
      - {where: "EtherNet/IP and PROFINET chapters", says: "EnableEtherNetIp(), EnableProfinet(), but argument e documented"}
    reading: >-
      The documented arguments win: SyncCmdQueue(n), TcpDump(n), EnableEtherNetIp(e), EnableProfinet(e), GetCollisionStatus().
    reason: The argument lists are the detailed source; the syntax lines are abbreviated.
    affects: [CMD-SyncCmdQueue, CMD-TcpDump, CMD-GetCollisionStatus, CMD-EnableEtherNetIp, CMD-EnableProfinet]
  - id: ERRATA-I-35
    topic: TCP dump texts
    sources:
      - {where: "Table 2", says: "[3035][TCP dump capture started for x seconds], [3036][TCP dump capture stopped]"}
      - {where: "RC pp. 219-220", says: "[3035][TCP dump capture started for n seconds.], [3036][TCP dump capture stopped.]"}
    reading: Codes are normative; either text is accepted.
    reason: Descriptive text is not normative (3.2).
    affects: [CODE-3035, CODE-3036, PROTO-CODE-ONLY]
  - id: ERRATA-I-36
    topic: StartProgram text
    sources:
      - {where: "Table 2", says: "[2063][Offline program n started.]"}
      - {where: "RC › StartProgram (p. 214)", says: "[2063][Offline program s started.]"}
    reading: Code 2063 is normative; either text is accepted.
    reason: Descriptive text is not normative; programs are named by s on the page.
    affects: [CODE-2063]
  - id: ERRATA-I-37
    topic: SetWorkZoneCfg text
    sources:
      - {where: "Table 2", says: "[2164][Workspace configuration set successfully.]"}
      - {where: "WZ › SetWorkZoneCfg (p. 300)", says: "[2164] [Work zone configuration set successfully.]"}
    reading: Code 2164 is normative; either text is accepted (the blank is ERRATA-I-7).
    reason: Descriptive text is not normative.
    affects: [CODE-2164]
  - id: ERRATA-I-38
    topic: EOB and EOM payload
    sources:
      - {where: "Table 2; RC › SetEob (p. 205); RC › SetEom (p. 206)", says: "[3012][End of block.], [3004][End of movement.]"}
      - {where: "TERM › EOB, EOM", says: "[3012][], [3004][]"}
    reading: The emulator sends the texts; an empty body is accepted too.
    reason: Descriptive text is not normative and an empty text is still a well-formed message.
    affects: [CODE-3004, CODE-3012]
  - id: ERRATA-I-39
    topic: 1010 and 1012 wording
    sources:
      - {where: "Table 1, messages", says: "1010: a joint would rotate more than 180°; 1012: a 180° reorientation of the end-effector is required"}
      - {where: "Table 1, explanations", says: "1010: 180° reorientation with two possible paths; 1012: the path crosses an uncrossable singularity (as read in the facts reference)"}
    reading: Both codes mean a linear move that is blocked before it starts; the suite accepts either code for such a move and does not distinguish them.
    reason: Message and explanation texts appear swapped; which geometric case gives which code cannot be settled.
    affects: [CODE-1010, CODE-1012, CMD-MoveLin, CMD-MoveLinRelTrf, CMD-MoveLinRelWrf]
  - id: ERRATA-I-40
    topic: Remedy for 1025
    sources:
      - {where: "Table 1, message", says: "Impossible to reset the error. Please, power-cycle the robot."}
      - {where: "Table 1, explanation", says: "Deactivate and reactivate the robot, in order to reset the error."}
    reading: 1025 answers a ResetError that cannot clear the error (error_mode not-resettable); how the endpoint recovers afterwards is not tested (PROTO-ERROR-MODE-NOT-RESETTABLE, open).
    reason: The two remedies differ and neither is verifiable without a real fault.
    affects: [CODE-1025, PROTO-ERROR-MODE-NOT-RESETTABLE]
  - id: ERRATA-I-41
    topic: Explanation of 1027
    sources:
      - {where: "Table 1", says: "1027 explanation identical to 1026 ('must be deactivated'); the message is about simulation mode"}
    reading: 1027 answers ActivateSim/DeactivateSim while the robot is activated; 1026 answers the other commands that need a deactivated robot.
    reason: The message text is specific to simulation mode.
    affects: [CODE-1026, CODE-1027, CMD-ActivateSim, CMD-DeactivateSim]
  - id: ERRATA-I-42
    topic: Reset of a minor error
    sources:
      - {where: "3.3.11", says: "[3087][1] on a minor error; cleared 'following a reset' (kind unspecified)"}
      - {where: "CY Table 21", says: "MinorErrorResettable: reset with ResumeMotion"}
      - {where: "3.3.3-3.3.10", says: "other stops are reset with the Reset button"}
    reading: After the cause is resolved ([3087][2]) either the Reset button or ResumeMotion clears it ([3087][0]); the emulator accepts both; which one an endpoint needs is informational.
    reason: The two sources name different resets; neither excludes the other.
    affects: [CODE-3087, CMD-ResumeMotion]
  - id: ERRATA-I-43
    topic: First argument of SetTorqueLimitsCfg
    sources:
      - {where: "MC › SetTorqueLimitsCfg (p. 173) syntax", says: "SetTorqueLimitsCfg(s,m)"}
      - {where: "MC › SetTorqueLimitsCfg (p. 173) argument list", says: "first argument called l"}
    reading: Two arguments, severity then mode; the name is immaterial on the wire (named s in the spec).
    reason: Position, not name, matters in the text API.
    affects: [CMD-SetTorqueLimitsCfg, CODE-2160]
  - id: ERRATA-I-44
    topic: SetBlending scope
    sources:
      - {where: "MC › SetBlending (p. 146)", says: "… MoveLinRelTrf and MoveLinRelTrf"}
    reading: Blending applies between consecutive Cartesian moves MoveLin, MoveLinRelTrf and MoveLinRelWrf.
    reason: The duplicated name is a typo for the other member of the Cartesian group.
    affects: [CMD-SetBlending]
  - id: ERRATA-I-45
    topic: SetCartLinVel note
    sources:
      - {where: "MC › SetCartLinVel (p. 150)", says: "linear velocity limit set by SetCartAngVel"}
    reading: SetCartLinVel sets the linear limit; SetCartAngVel the angular one.
    reason: The note names the wrong command.
    affects: [CMD-SetCartLinVel, CMD-SetCartAngVel]
  - id: ERRATA-I-46
    topic: MoveJump approach velocity range
    sources:
      - {where: "MC › SetMoveJumpApproachVel (p. 163)", says: "v 0.001-700 mm/s or 0 = unlimited; pend described with vstart"}
      - {where: "DR › GetMoveJumpApproachVel (p. 245)", says: "v 0.001-700 only"}
    reading: SetMoveJumpApproachVel accepts 0 (unlimited) or 0.001-700 for vstart/vend; GetMoveJumpApproachVel returns what was set, 0 included.
    reason: The setter page is the one that defines the argument; a getter returns the stored value.
    affects: [CMD-SetMoveJumpApproachVel, CMD-GetMoveJumpApproachVel, CODE-2175]
  - id: ERRATA-I-47
    topic: Field order of 2342
    sources:
      - {where: "OA › GetRtVacuumState (p. 317) template; Tables 2 and 3", says: "[2342][t, v, h, p]"}
      - {where: "OA › GetRtVacuumState (p. 317) prose", says: "describes v, then p (purge), then h (holding)"}
      - {where: "CY DDT 73", says: "[vacuumOn, purgeOn, holdingPart, pressure]"}
    reading: The wire order is the template's t, v (vacuum on), h (part held), p (purging).
    reason: The template is the wire format in three places; the prose order is narrative, the cyclic layout a different protocol.
    affects: [CODE-2342, CMD-GetRtVacuumState]
  - id: ERRATA-I-48
    topic: Command-name spelling
    sources:
      - {where: "3.1.4; TERM; EtherCAT/EtherNet-IP/PROFINET chapters", says: "SetTRF, GetTRF, SwitchToEtherCAT"}
      - {where: "command pages", says: "SetTrf, GetTrf, SwitchToEtherCat"}
    reading: The spec and the suite use the command-page spellings; whether other casings are accepted is informational (PROTO-COMMAND-CASE).
    reason: The command pages are the reference for names; case sensitivity is not stated (ERRATA-X-6).
    affects: [PROTO-COMMAND-CASE, CMD-SetTrf, CMD-GetTrf, CMD-SwitchToEtherCat]
  - id: ERRATA-I-49
    topic: Module named by SetCollisionCfg
    sources:
      - {where: "WZ › SetCollisionCfg (p. 298)", says: "MPM500 module"}
      - {where: "elsewhere (OA; GetCollisionStatus)", says: "the MCS500 accessory is the MVK01 (collision object ID 20,000)"}
    reading: The module is the MVK01, object ID 20000 in [2182]/[2183].
    reason: MPM500 appears nowhere else for this robot.
    affects: [CMD-SetCollisionCfg, CODE-2182]
  - id: ERRATA-I-50
    topic: Preconditions of the joint-limit queries
    sources:
      - {where: "DR › GetModelJointLimits (p. 241)", says: "needs an activated robot ([1005])"}
      - {where: "DR › GetJointLimits (p. 237)", says: "any robot state"}
    reading: Each page is followed (the emulator answers GetModelJointLimits with [1005] while deactivated); an endpoint that answers it while deactivated is informational.
    reason: Factory limits do not depend on activation, so the restriction is doubtful, but it is documented.
    affects: [CMD-GetModelJointLimits, CMD-GetJointLimits, CODE-1005]
  - id: ERRATA-I-51
    topic: Looping replies without a looping command
    sources:
      - {where: "RC › StopSaving (p. 217); Table 2", says: "StopSaving answers [2061] followed by [2064] or [2065]"}
      - {where: "RC › SetOfflineProgramLoop (p. 208)", says: "used only on the Meca500"}
    reading: On an MCS500 StopSaving answers [2061] then one of [2064]/[2065]; the emulator, with no way to enable looping, sends [2065]; the suite accepts either.
    reason: The StopSaving page applies to the MCS500; the looping state simply stays at its default.
    affects: [CODE-2064, CODE-2065, CMD-StopSaving]
  - id: ERRATA-I-52
    topic: Homing on a robot without homing
    sources:
      - {where: "Tables 1 and 2; RT › GetStatusRobot (p. 288)", says: "[1006][The robot is not homed.], [1014][Homing failed.], [2002][Homing done.], status field hs"}
      - {where: "BT › Homing; RC › Home (p. 197)", says: "the MCS500 needs no homing; Home is effective only on the Meca500"}
      - {where: "mecademicpy 3.0.3", says: "on an MCS500 activation sets as = 1 and hs = 1; the client sends Home and accepts it"}
    reading: >-
      hs reports 1 whenever the MCS500 is activated (the suite expects it); hs while deactivated is open (the emulator reports 0). Home is accepted without effect and answered [2002][Homing done.] by the emulator (2002 is listed for both robots; the reply to Home is informational). 1006 and 1014 are Meca500-only: an MCS500 is never unhomed and never fails homing; if observed they are informational.
    reason: An MCS500 has absolute encoders; the vendor client waits for hs = 1 after activation, which a real MCS500 therefore sends.
    affects: [CODE-1006, CODE-1014, CODE-2002, CODE-2007, CMD-Home, CMD-GetStatusRobot]
  - id: ERRATA-I-53
    topic: 3032 and GetSafetyStopStatus
    sources:
      - {where: "RT › GetSafetyStopStatus (p. 287)", says: "argument n may be 3032, 3069, 3070, 3080-3087"}
      - {where: "Table 2", says: "only 3069-3087 are marked 'Response to GetSafetyStopStatus'; 3032 has its own row"}
    reading: GetSafetyStopStatus(3032) is valid and answers [3032][s]; 3032 is both a chg message and a GetSafetyStopStatus reply.
    reason: The page lists it explicitly; the table row of 3032 describes the signal, not a restriction.
    affects: [CODE-3032, CMD-GetSafetyStopStatus]

  # ====================================================================== 8.2 manual vs online chapter
  - id: ERRATA-S-1
    topic: Chapter numbering
    sources:
      - {where: "printed manual", says: "chapter 4; cross-references read 'Section 4'"}
      - {where: "online chapter", says: "chapter 3 with sub-sections 3.1.1-3.3.11"}
    reading: Sections are cited with the online numbering 3.x.y everywhere in the spec and in reports.
    reason: The numbered sub-sections exist only in the online numbering; the seed file uses it.
    affects: [PROTO-CONTROL-PORT, PROTO-MONITOR-PORT]
  - id: ERRATA-S-2
    topic: Codes 2250 and 2251 (online chapter only)
    sources:
      - {where: "online chapter Tables 2 and 3", says: "[2250][t, τbaseboard, τpsu, τsafe-mcu, τ1, τ2, τ3, τ4], [2251][t, I2t1, I2t2, I2t3, I2t4]; 'Same as response of …' with the command lost; two ticks each, columns not recoverable"}
      - {where: "printed manual (firmware 11.3)", says: "absent everywhere"}
      - {where: "mecademicpy 3.0.3", says: "GetRtTemperature (2250), GetRtI2t (2251)"}
    reading: Both codes are in codes.yaml with tables [response, monitoring] and flags opt + prd (like every other two-tick 'Same as response of GetRt…' row of measured data). Their producers are the vendor client's names GetRtTemperature (2250) and GetRtI2t (2251), which commands.yaml defines as source mecademicpy, open (ERRATA-P-6), since no manual page names a command. The suite never requires them (every check of those two entries is informational); if observed their payload is checked against the templates.
    reason: The online chapter documents them but lost their command; the vendor client supplies the names; temperatures and I2t are measured data streamed like 2210-2214, the pattern of the other two-tick GetRt* rows.
    affects: [CODE-2250, CODE-2251, CMD-GetRtTemperature, CMD-GetRtI2t]
  - id: ERRATA-S-3
    topic: Content missing from the online chapter
    sources:
      - {where: "online chapter", says: "no reply-structure line, no monitoring example, empty Command/Description cells, single ✓ without its column"}
      - {where: "printed manual", says: "[4-digit code][text message OR comma-separated return values]; 3-line example; tick columns by position"}
    reading: The reply structure and the chg/opt/prd columns are taken from the printed manual (via the facts reference); codes.yaml records the flags exactly as its columns.
    reason: The printed layout keeps the column positions that the online text loses.
    affects: [PROTO-MESSAGE-FORMAT, MON-STATE-ON-CHANGE, MON-OPTIONAL-OFF-BY-DEFAULT]
  - id: ERRATA-S-4
    topic: Wording differences
    sources:
      - {where: "printed manual", says: "3.1.4 example SetTRF; 'TCP API commands … separate part of this manual'"}
      - {where: "online chapter", says: "SetTrf; 'TCP/Text API commands … (see left sidebar)'"}
    reading: No behavioural difference; names follow the command pages (ERRATA-I-48).
    reason: Editorial only.
    affects: [PROTO-COMMAND-CASE]
  - id: ERRATA-S-5
    topic: Everything else identical
    sources:
      - {where: "online chapter vs printed manual", says: "identical codes, texts and sequences; I-1, I-2, I-3, I-6 to I-10, I-13, I-17, I-19, I-22, I-24, I-25, I-29 to I-32, I-39 to I-41 carried unchanged"}
    reading: The errata above apply to both versions; nothing further to choose.
    reason: Recorded for completeness.
    affects: [CODE-3000]

  # ====================================================================== 8.3 manual vs mecademicpy 3.0.3
  - id: ERRATA-P-1
    topic: Cartesian argument count
    sources:
      - {where: "MC pages", says: "MovePose, MoveLin, MoveLinRel*, MoveLinVel*, MoveJump, SetTrf, SetWrf take 4 arguments (x, y, z, γ)"}
      - {where: "mecademicpy 3.0.3", says: "sends 6 on 4-axis robots: (x, y, z, 0, 0, γ)"}
    reading: The 4-argument form is required. The emulator also accepts the 6-argument form when the 4th and 5th values are 0 (read as x, y, z, γ), because the vendor client relies on it; whether an endpoint accepts it is informational.
    reason: The manual is normative; the vendor client shows that real firmware accepts the padded form, so refusing it is not a deviation either.
    affects: [CMD-MovePose, CMD-MoveLin, CMD-MoveLinRelTrf, CMD-MoveLinRelWrf, CMD-MoveLinVelTrf, CMD-MoveLinVelWrf, CMD-MoveJump, CMD-SetTrf, CMD-SetWrf, PROTO-ARGUMENT-ERROR]
  - id: ERRATA-P-2
    topic: SetConf arity
    sources:
      - {where: "MC › SetConf (p. 153)", says: "SetConf(ce)"}
      - {where: "mecademicpy 3.0.3", says: "sends SetConf(0,ce,0)"}
    reading: SetConf(ce) is required; the emulator also accepts SetConf(0,ce,0); acceptance of the 3-argument form is informational.
    reason: As ERRATA-P-1.
    affects: [CMD-SetConf]
  - id: ERRATA-P-3
    topic: Command without parentheses
    sources:
      - {where: "3.1.3", says: "commands are shown as Name() / Name(args); a bare name is not mentioned"}
      - {where: "mecademicpy 3.0.3", says: "sends argument-less commands as a bare name (ActivateRobot, GetStatusRobot)"}
    reading: A bare name is accepted and handled like Name() (PROTO-COMMAND-NO-PARENS, must).
    reason: The vendor's own client works with real robots only if they accept it; the chapter says arguments "may" be included inside parentheses.
    affects: [PROTO-COMMAND-NO-PARENS, PROTO-COMMAND-SYNTAX]
  - id: ERRATA-P-4
    topic: Defaults documented by the client
    sources:
      - {where: "manual", says: "SetMoveJumpApproachVel (10, 1, 10, 1); SetTorqueLimitsCfg (0, 2); EOB on, EOM off at boot"}
      - {where: "mecademicpy 3.0.3 docstrings", says: "(10, 2, 10, 2); (4, 2); EOB and EOM both enabled after reboot"}
    reading: The manual's defaults are normative.
    reason: The manual is the primary source; docstrings are secondary.
    affects: [CMD-SetMoveJumpApproachVel, CMD-SetTorqueLimitsCfg, CMD-SetEob, CMD-SetEom, PROTO-DEFAULTS-BOOT]
  - id: ERRATA-P-5
    topic: Reply codes the client expects
    sources:
      - {where: "manual (with the readings above)", says: "GetProfinetEnabled 2077; GetRecoveryMode 2122; GetOperationMode 2176; GetPStop2Cfg 2179; GetWrf 2013"}
      - {where: "mecademicpy 3.0.3", says: "GetProfinetEnabled 2074; GetRecoveryMode 2049/2050; GetOperationMode 2176; GetPStop2Cfg 2179; after SetCtrlPortMonitoring(1) it waits for a [2007]"}
    reading: The manual's codes are normative and used by the emulator. After SetCtrlPortMonitoring(1) the copied monitoring stream starts like a new monitoring connection, so a [2007] follows [2096] (the emulator does this; the suite does not require it).
    reason: The vendor client is a secondary source; where it agrees (2176, 2179) it confirms the readings of ERRATA-I-3 and ERRATA-I-4.
    affects: [CODE-2077, CODE-2122, CODE-2176, CODE-2179, CODE-2096, PROTO-CTRL-PORT-MONITORING]
  - id: ERRATA-P-6
    topic: Command names absent from the manual
    sources:
      - {where: "mecademicpy 3.0.3", says: "ResetPStop2, BrakesOn/BrakesOff (2010/2008), GetFwVersionFull (2082), GetRtTemperature (2250), GetRtI2t (2251), GetBrakesState (2184), EnableJsonMode, SetVariablesMonitoring, ForceRealTimeMonitoring, SetMecaScriptCfg, GetNetworkConfig (2089)"}
    reading: >-
      GetFwVersionFull, GetRtTemperature, GetRtI2t and ResetPStop2 are in commands.yaml with source mecademicpy and open true (every check of them informational), because the vendor client needs them against the emulator; CODE-2082, CODE-2250, CODE-2251 and CODE-2043 name them as producers. The other names are not in the command set. An endpoint that answers any of them, or refuses it as unknown, is not a deviation, and the suite's unknown-command probes never use them. The emulator answers GetFwVersionFull with [2082] (the vendor client's handshake), GetRtTemperature/GetRtI2t with [2250]/[2251] and ResetPStop2 like ResumeMotion.
    reason: They are real firmware commands of other versions; treating them as unknown would blame an endpoint for being newer than the manual, and demanding them would blame one that follows the manual.
    affects: [PROTO-UNKNOWN-COMMAND, CODE-2082, CODE-2250, CODE-2251, CODE-2043, CMD-GetFwVersionFull, CMD-GetRtTemperature, CMD-GetRtI2t, CMD-ResetPStop2]
  - id: ERRATA-P-7
    topic: Checkpoint ID range
    sources:
      - {where: "MC › SetCheckpoint (p. 151)", says: "n 1-8,000"}
      - {where: "mecademicpy 3.0.3", says: "uses internal IDs 8001-8191 for WaitIdle"}
    reading: 1-8000 is the documented range; the emulator also accepts 8001-8191 for the vendor client; whether an endpoint accepts them is informational, and the suite's out-of-range probes use values above 8191 or below 1.
    reason: Real firmware evidently accepts the client's IDs; the manual does not forbid it explicitly.
    affects: [CMD-SetCheckpoint, CODE-3030, CODE-3040]
  - id: ERRATA-P-8
    topic: Simulation mode values
    sources:
      - {where: "RT › GetStatusRobot (p. 288); RC › ActivateSim (p. 192)", says: "sm 0, 1, 2"}
      - {where: "mecademicpy 3.0.3", says: "also knows 3 (fast-safe)"}
    reading: sm in {0, 1, 2}; an sm of 3 is informational (newer firmware).
    reason: The manual lists three values; the client reveals a fourth in later firmware.
    affects: [CODE-2007, CMD-ActivateSim]
  - id: ERRATA-P-9
    topic: Connection-drop code in the client
    sources:
      - {where: "3.3.6", says: "3081"}
      - {where: "ConnectionWatchdog page; Table 3; mecademicpy 3.0.3", says: "3086 = connection dropped"}
    reading: >-
      [3086], as ERRATA-I-1.
    reason: The client confirms the reading of ERRATA-I-1.
    affects: [CODE-3086, CODE-3081]

  # ====================================================================== X: gaps that needed a choice
  - id: ERRATA-X-1
    topic: Maximum command length
    sources:
      - {where: "Table 1 (3.2.1)", says: "[3003][Command has reached the maximum length.]: too many characters before the NULL character"}
      - {where: "manual", says: "no number"}
    reading: The reference emulator accepts commands of up to 4096 bytes before the terminator; a longer one is answered [3003] once and the rest up to the next terminator is discarded; the connection stays open. Against other endpoints the suite records the observed limit and reply (PROTO-MAX-LENGTH, open) and never sends commands longer than 1024 bytes when testing anything else.
    reason: Implementation choice; 4096 is far above any documented command (the longest are variable commands with JSON values) and small enough to test quickly.
    affects: [PROTO-MAX-LENGTH, CODE-3003]
  - id: ERRATA-X-2
    topic: Empty frame (lone terminator) from the client
    sources:
      - {where: "Table 1 (3.2.1)", says: "[1001][Empty command or command unrecognized. …] for an unknown or empty command"}
      - {where: "mecademicpy 3.0.3", says: "sends a lone NUL right after connecting"}
    reading: >-
      The emulator ignores a frame with nothing before its terminator (no reply, no effect). The suite accepts either no reply or [1001] (PROTO-EMPTY-FRAME, informational). A frame of only blanks is treated the same way (emulator: ignored; suite: either accepted).
    reason: Table 1 suggests [1001] for an empty command, but the vendor client's habit, a NUL that flushes the stream, suggests real robots stay silent; both are defensible.
    affects: [PROTO-EMPTY-FRAME, CODE-1001]
  - id: ERRATA-X-3
    topic: One code, several descriptive texts
    sources:
      - {where: "Table 1", says: "1016 has three texts (any configuration, selected configuration, along the path)"}
      - {where: "Table 2", says: "2093 has an 'enabled' and a 'disabled' row; 2096 reads 'enabled/disabled'"}
      - {where: "RC › SetCtrlPortMonitoring (p. 204)", says: "[2096][Monitoring on control port enabled] / [… disabled]"}
    reading: Each text is a valid body of its code (codes.yaml readings, accepted); the primary text is the first printed.
    reason: The code identifies the event and the text its variant; descriptive text is not normative.
    affects: [CODE-1016, CODE-2093, CODE-2096, PROTO-CODE-ONLY]
  - id: ERRATA-X-4
    topic: End-of-line bytes that replace NUL
    sources:
      - {where: "chapter introduction (3)", says: "an end-line character may replace the null terminator in the TCP stream"}
    reading: LF and CR LF each terminate a command like NUL (PROTO-TERMINATOR-EOL); a CR before the LF is not part of the command. A lone CR is not a terminator (untested). Robot messages always end with NUL.
    reason: LF is the end-line character; CR LF is the common network end-of-line; accepting both is what the statement's purpose (convenience, e.g. terminal clients) needs.
    affects: [PROTO-TERMINATOR-EOL, PROTO-TERMINATOR-NUL]
  - id: ERRATA-X-5
    topic: Which Table 1 errors enter error mode
    sources:
      - {where: "3.2.1; 3.3.1", says: "an error while executing a command, or a hardware problem, puts the robot in error mode"}
      - {where: "RC › ResetError (p. 202)", says: "errors occurring while the robot is deactivated are reported without error mode"}
      - {where: "Table 1", says: "no per-code classification"}
    reading: A command rejected on receipt (1000, 1001, 1002, 1003, 1005, 1022, 1026, 1027, 1029, 1030, 1031, 1043, 1044, 155x, 3003, 3017, 3020 …) does not enter error mode. An error while executing queued motion (1007, 1010, 1012, 1016, 1033, 3051 with severity 4) and hardware faults while activated (3005, 3026, 3027, 3029, 3037, 3041, 3043, 3044, 3049) do; 3006 and 3046 cannot be reset. An error while deactivated never does. Codes with error_mode not-stated are not tested for it.
    reason: A rejected command has not started executing; 3.3.1 ties error mode to execution and hardware problems, and the vendor client expects [1011] only after a fault.
    affects: [PROTO-ERROR-MODE-ENTER, PROTO-ERROR-MODE-REJECTED-ON-RECEIPT-NO-ERROR, PROTO-ERROR-MODE-NOT-WHEN-DEACTIVATED, CODE-1001, CODE-1002, CODE-1003, CODE-1005, CODE-1007, CODE-1016, CODE-3005, CODE-3029, CODE-3041, CODE-3049]
  - id: ERRATA-X-6
    topic: Case sensitivity of command names
    sources:
      - {where: "3.1.3", says: "not stated"}
      - {where: "manual", says: "writes both SetTRF/SetTrf, GetTRF/GetTrf, SwitchToEtherCAT/SwitchToEtherCat"}
    reading: The suite sends names exactly as on the command pages; the reply to another casing is recorded only (PROTO-COMMAND-CASE). The emulator matches names case-insensitively.
    reason: The mixed spellings suggest either case-insensitive firmware or careless editing; nothing decides.
    affects: [PROTO-COMMAND-CASE]
  - id: ERRATA-X-7
    topic: Commands sent on the monitoring port
    sources:
      - {where: "3.1.2", says: "the monitoring port sends data; nothing said about commands received on it"}
    reading: Open (PROTO-MONITOR-COMMANDS); the emulator ignores bytes received on the monitoring port.
    reason: Not stated.
    affects: [PROTO-MONITOR-COMMANDS]
  - id: ERRATA-X-8
    topic: Banner text
    sources:
      - {where: "Tables 2 and 3", says: "[3000][Connected to … x_x_x.x.x.] (model and version elided)"}
      - {where: "mecademicpy 3.0.3", says: "expects [3000][Connected to MCS500 R1 v<maj>.<min>.<patch>] as the first message"}
    reading: Code 3000 once per connection is required (PROTO-BANNER); that it is the first message and its exact text are informational (PROTO-BANNER-FIRST, PROTO-BANNER-TEXT). The emulator sends "Connected to MCS500 R1 v<firmware>" (pattern in robots/mcs500.yaml).
    reason: The chapter elides the text; the vendor client documents the real format.
    affects: [PROTO-BANNER, PROTO-BANNER-FIRST, PROTO-BANNER-TEXT, CODE-3000]
  - id: ERRATA-X-9
    topic: Blanks in control-port messages
    sources:
      - {where: "Tables 1-3", says: "templates typeset with ', ' between fields"}
      - {where: "note after Table 3", says: "no blank spaces in monitoring messages"}
    reading: The emulator never puts a blank between fields on either port. On the control port a blank after a comma is informational (PROTO-CONTROL-BLANKS); the decoder strips it before typing the values.
    reason: The no-blank rule is stated for the monitoring port only; the template spacing is typographic.
    affects: [PROTO-CONTROL-BLANKS, PROTO-MONITOR-NO-BLANKS]
  - id: ERRATA-X-10
    topic: Number spellings in command arguments
    sources:
      - {where: "MC chapter introduction", says: "arguments are mostly IEEE-754 floats, separated by commas and optional spaces"}
      - {where: "mecademicpy 3.0.3", says: "sends Python number text such as 20, 20.5, 45.0 and sometimes 1e-05"}
    reading: Plain decimals are required to work; exponent forms, a leading '+' and more than nine decimals are recorded only (PROTO-ARGUMENT-NUMBERS). The emulator accepts exponent forms.
    reason: Not stated; the vendor client shows exponent forms occur in practice.
    affects: [PROTO-ARGUMENT-NUMBERS, PROTO-ARGUMENT-ERROR]
  - id: ERRATA-X-11
    topic: State sent on a new monitoring connection
    sources:
      - {where: "3.1.2", says: "the connection reports the robot's initial state upon connection"}
      - {where: "3.2.3", says: "most state messages are sent on change or upon connection; some other messages too"}
    reading: >-
      Required: [3000] and [2007] before the first [2230] of the connection (MON-STATE-ON-CONNECT). The rest of the chg set is recorded only (MON-STATE-ON-CONNECT-SET); the emulator sends every applicable chg message of Table 3 on connection.
    reason: >-
      [2007] is the robot state by definition (3.3.1 points to it); 'most' leaves the others open.
    affects: [MON-STATE-ON-CONNECT, MON-STATE-ON-CONNECT-SET, CODE-2007, CODE-3000]
  - id: ERRATA-X-12
    topic: Configuration commands and the categories of 3.1.4
    sources:
      - {where: "3.1.4", says: "seven categories: motion, robot control, data request, real-time data request, work zone, optional accessories, variables"}
      - {where: "CC chapter", says: "a separate chapter of configuration commands, all instantaneous and persistent"}
    reading: protocol.yaml lists the seven categories of 3.1.4 plus 'configuration' (instantaneous), used by commands.yaml for the CC chapter.
    reason: The CC commands must be classified; the chapter introduction says they are instantaneous.
    affects: [PROTO-INSTANTANEOUS]
  - id: ERRATA-X-13
    topic: Non-numeric return values
    sources:
      - {where: "3.2", says: "return values are integers or IEEE-754 floats with up to nine decimals"}
      - {where: "Tables 2 and 3; DR and VAR pages", says: "serial number, robot name, product type and versions are strings; GetConf/GetConfTurn may return '*'; variables return JSON values"}
    reading: The number rule applies to numeric fields; string, conf ('*' or an integer) and json fields are typed as such in codes.yaml. A string field holds printable ASCII without commas or brackets (except json).
    reason: The general statement is contradicted by the tables themselves.
    affects: [PROTO-NUMBER-FORMAT, CODE-2029, CODE-2036, CODE-2081, CODE-2083, CODE-2084, CODE-2095, CODE-2551]
  - id: ERRATA-X-14
    topic: Empty or variable-length lists
    sources:
      - {where: "Table 2; RC › SetRealTimeMonitoring (p. 209)", says: "[2117][n1, n2, …]; nothing is enabled after power-up"}
      - {where: "Table 3", says: "[3048][0/1, 0/1, …] one value per drive"}
      - {where: "VAR › ListVariables (p. 350)", says: "[2550] [var1, var2, …]"}
    reading: >-
      [2117] and [2550] may be empty ([2117][] when nothing is enabled); [3048] has at least one value (the emulator sends four, one per MCS500 drive).
    reason: An empty enabled set is the power-up state; the number of drives is not stated.
    affects: [CODE-2117, CODE-2550, CODE-3048]
  - id: ERRATA-X-15
    topic: The code of a usage restriction whose page prints none (states.yaml guards)
    sources:
      - {where: "RC › DeactivateRobot (p. 195)", says: "needs an activated robot; no error code printed for a deactivated one (commands.yaml open_keys [requires, errors])"}
      - {where: "RC › ResetError (p. 202)", says: "needs an activated robot; only [1025] is printed (commands.yaml open_keys [requires])"}
      - {where: "Table 1", says: "[1005] The robot is not activated."}
    reading: specs/states.yaml gives these commands the `activated` guard with Table 1's [1005]; the emulator answers it. The suite judges no code for them (the key stays open), so another refusal is informational.
    reason: One state model needs one answer in every state; [1005] is the chapter's code for exactly this condition and what every other activated-only command answers.
    affects: [CMD-DeactivateRobot, CMD-ResetError, CODE-1005]

  # ====================================================================== R: found in the spec-fidelity review
  - id: ERRATA-R-1
    topic: Success reply of commands whose page prints none
    sources:
      - {where: "CC and RC chapter introductions", says: "each command returns its own reply, the generic [2085][Command successful: '…'.], or an error"}
      - {where: "CC › EnableEtherNetIp, EnableProfinet, SetNetworkOptions, SetRobotName; RC › SetMonitoringInterval, LogTrace, LogUserCommands, SetRtc, RebootRobot; CC › SwitchToEtherCat", says: "no success reply printed (facts: not stated)"}
    reading: These ten commands are treated alike, replies [2085] (the emulator answers it) with open_keys [replies], so a missing or other success reply is informational, never a deviation; a refusal code that does not fit is still judged.
    reason: The generic reply comes from a chapter introduction, not from the command pages; SetRtc, RebootRobot and SwitchToEtherCat were already open on it, and nothing sets the other seven apart.
    affects: [CODE-2085, CMD-EnableEtherNetIp, CMD-EnableProfinet, CMD-SetNetworkOptions, CMD-SetRobotName, CMD-SetMonitoringInterval, CMD-LogTrace, CMD-LogUserCommands, CMD-SetRtc, CMD-RebootRobot, CMD-SwitchToEtherCat]
  - id: ERRATA-R-2
    topic: State replies of the MVK01 without the module
    sources:
      - {where: "Tables 2 and 3", says: "[2340][t, bid, p1, …, p8] and [2341][t, bid, p1, …, p8]"}
      - {where: "OA › GetRtOutputState (p. 315); OA › GetRtInputState (p. 313)", says: "without an MVK01: no pin values and no error"}
    reading: The ten-field payload is the chosen reading; a reply without pin values ([2340][t, bid], [2341][t, bid]) is an accepted reading (informational), as a module-less MCS500 sends it. The emulator simulates an MVK01 and always sends the pins.
    reason: The pages state the module-less case explicitly; the tables show only the case with a module.
    affects: [CODE-2340, CODE-2341, CMD-GetRtOutputState, CMD-GetRtInputState]
  - id: ERRATA-R-3
    topic: Port of 3031
    sources:
      - {where: "Table 1 (3.2.1)", says: "[3031]: when using EtherNet/IP, this code (received in the input tag assembly only) indicates that the last command sent by TCP/IP was invalid"}
      - {where: "3.2.1", says: "Table 1 errors are sent on the control port"}
    reading: 3031 has no TCP port (codes.yaml ports []); a [3031] on the control or monitoring port is a deviation. The suite cannot stimulate it over TCP (unreachable).
    reason: The row itself restricts the code to the EtherNet/IP input assembly; the general statement of 3.2.1 is about the table as a whole.
    affects: [CODE-3031]
  - id: ERRATA-R-4
    topic: Category of SetNetworkOptions
    sources:
      - {where: "3.1.4", says: "robot control commands (e.g., ActivateRobot, PauseMotion, SetNetworkOptions)"}
      - {where: "CC › SetNetworkOptions (p. 184)", says: "a page of the configuration-commands chapter; persistent; needs a deactivated robot"}
    reading: SetNetworkOptions is category configuration (its page, persistence and [1026] precondition are those of the CC chapter); protocol.yaml keeps the chapter's example list as printed. Both categories are instantaneous, so no verdict depends on the choice.
    reason: The page is the more specific source; 3.1.4 predates the split of the CC chapter from the RC chapter (ERRATA-X-12).
    affects: [CMD-SetNetworkOptions, PROTO-INSTANTANEOUS]
  - id: ERRATA-R-5
    topic: pm after ResetError
    sources:
      - {where: "3.3.1", says: "after the error is reset, the robot … begins accumulating motion commands … executed only once ResumeMotion is received"}
      - {where: "RT › GetStatusRobot (p. 288)", says: "pm: 1 robot paused; also 1 while in error mode"}
      - {where: "RC › ResetError (p. 202)", says: "after a reset, ResumeMotion is required"}
    reading: pm stays 1 after ResetError until ResumeMotion (must, PROTO-ERROR-MODE-RESUME-NEEDED); the error cases and the safety sequences SEQ-ERROR-MODE and SEQ-TORQUE-LIMIT-ERROR both require {es 0, pm 1} after the reset and pm 0 after ResumeMotion.
    reason: Not printed in words, but it follows from the field's definition - pm is 1 in error mode, a reset does not resume motion (queued motion waits for ResumeMotion, which sets pm to 0), so the robot is still paused.
    affects: [PROTO-ERROR-MODE-RESUME-NEEDED, SEQ-ERROR-MODE, SEQ-TORQUE-LIMIT-ERROR, CODE-2007]
  - id: ERRATA-R-6
    topic: Motion commands that produce [2051]
    sources:
      - {where: "3.2.2 note", says: "motion commands do not generate any non-error responses, except for the optional EOB and EOM messages and any messages generated by the SetCheckpoint command"}
      - {where: "Table 2 (3.2.2)", says: "[2051] for MoveJointsVel, MoveLinVelTrf, MoveLinVelWrf and the velocity/acceleration setters (all motion commands)"}
    reading: PROTO-MOTION-NO-SUCCESS-REPLY forbids a success reply to a motion command; [2051] is not a success reply but a limitation notice of recovery mode (a message the command causes, commands.yaml emits), allowed after those commands while recovery mode is on.
    reason: Table 2 is explicit and specific; the note is about replies that confirm a command, and [2051] is only sent in recovery mode.
    affects: [PROTO-MOTION-NO-SUCCESS-REPLY, CODE-2051, CMD-MoveJointsVel, CMD-MoveLinVelTrf, CMD-MoveLinVelWrf, CMD-SetCartAcc, CMD-SetCartAngVel, CMD-SetCartLinVel, CMD-SetJointAcc, CMD-SetJointVel]
  - id: ERRATA-R-7
    topic: Values of 3080
    sources:
      - {where: "3.3.5 Operation mode switch", says: "[3080][1] when the switch is set to Locked; [3080][2] when set to Automatic or Manual; [3080][0] after the Reset button"}
      - {where: "3.3.2-3.3.10; safety.yaml header", says: "stop-state values: 0 reset, 1 active, 2 resettable (signal gone)"}
    reading: SEQ-OPERATION-MODE follows 3.3.5 literally - Locked gives [3080][1], Automatic or Manual [3080][2], the Reset button [3080][0]. The generic meaning does not apply to 3080 (Locked keeps the stop active, with no "signal gone" state until the key leaves Locked).
    reason: 3.3.5 gives the values per position explicitly; the generic meaning is an inference from the other sections.
    affects: [CODE-3080, SEQ-OPERATION-MODE]
  - id: ERRATA-R-8
    topic: SwStop
    sources:
      - {where: "3.3.2 title", says: "P-Stop 2 and SWStop"}
      - {where: "Table 1 [1013]", says: "activation failed (e.g. SWStop active)"}
      - {where: "3.3.2 body; command pages", says: "nothing: SWStop is not described, no command or code sets or reports it"}
    reading: SWStop is not tested; no stimulus exists for it and no sequence expects it. [1013] stays a documented error of ActivateRobot, observed only if an endpoint sends it.
    reason: A behaviour that is only named cannot be demanded; what raises or clears a SWStop is not stated.
    affects: [CODE-1013, SEQ-PSTOP2-CLEAR, CMD-ActivateRobot]
  - id: ERRATA-R-9
    topic: Deactivation after power-removing stops; recovery after a redundancy fault
    sources:
      - {where: "3.3.5, 3.3.7, 3.3.9, 3.3.10", says: "the robot decelerates to a full stop and removes power from its motors (deactivated is not said)"}
      - {where: "3.3.11", says: "minor errors result in the removal of power from the motors"}
      - {where: "3.3.3", says: "E-Stop / P-Stop 1: … the robot is deactivated … [2004]"}
      - {where: "3.3.9", says: "no recovery is described; the cyclic RedundancyFaultResettable bit is always 0"}
    reading: Motors without power are not activated (as = 0, from the field's definition), so the operation-mode, voltage, redundancy, standstill and minor-error sequences require as = 0 but never [2004] or [2044] (optional). A redundancy fault is cleared only by a reboot (the emulator's `reboot` stimulus); SEQ-REDUNDANCY-FAULT recovers that way and demands nothing of the recovery.
    reason: as is defined as the activation state; a robot whose motors have no power cannot be activated. The redundancy fault has no reset in the chapter, and the cyclic bit says it is never resettable.
    affects: [SEQ-OPERATION-MODE, SEQ-VOLTAGE-FLUCTUATION, SEQ-REDUNDANCY-FAULT, SEQ-STANDSTILL-FAULT, SEQ-MINOR-ERROR]
  - id: ERRATA-R-10
    topic: Readings of the syntax and status rules that no source states
    sources:
      - {where: "3 (chapter introduction)", says: "an end-line character may replace the null terminator"}
      - {where: "3.1.3", says: "each command has a defined name and may include arguments inside parentheses"}
      - {where: "3.1.3 note", says: "a dash … to handle the command silently (i.e., without logging it …)"}
      - {where: "mecademicpy 3.0.3", says: "sends argument-less commands as a bare name; on an MCS500 it waits for hs = 1 after activation"}
    reading: >-
      Kept as must where a source says so: LF terminates like NUL (LF is the end-line character; PROTO-TERMINATOR-EOL); a bare name is handled like Name() (the vendor client relies on it with real robots, ERRATA-P-3); the silent prefix does not stop the command being handled (PROTO-SILENT-PREFIX); hs = 1 once activated (the vendor client waits for it, ERRATA-I-52). Informational (kind open) where none does: CR LF as one terminator (PROTO-TERMINATOR-CRLF) and the silent command getting exactly the same replies (PROTO-SILENT-PREFIX-REPLIES: "silently" could also mean without replies).
    reason: The suite demands only what a source states or what the vendor's own client depends on.
    affects: [PROTO-TERMINATOR-EOL, PROTO-TERMINATOR-CRLF, PROTO-COMMAND-NO-PARENS, PROTO-SILENT-PREFIX, PROTO-SILENT-PREFIX-REPLIES, ERRATA-I-52, ERRATA-P-3, ERRATA-X-4]
  - id: ERRATA-R-11
    topic: Checkpoints the robot will never reach after an error
    sources:
      - {where: "MC › SetCheckpoint (p. 151); DR › GetCheckpointDiscarded", says: "pending checkpoints are discarded with [3040][n] on errors, safety stops, deactivation and ClearMotion"}
      - {where: "3.3.1", says: "in error mode the robot ignores subsequent commands and answers [1011]"}
      - {where: "mecademicpy 3.0.3 (interop notes)", says: "on [1011] the client does not drop its own pending checkpoints; WaitIdle waits for a [3040][n] of the SetCheckpoint it sent with the move, and times out otherwise"}
    reading: A SetCheckpoint refused with [1011] in error mode is a checkpoint that will never be reached, and is discarded with [3040][n] right after the [1011] (the emulator does this; the suite case CODE-3040/refused-checkpoint requires it).
    reason: GetCheckpointDiscarded defines [3040] for every checkpoint that will not be reached, and the vendor client, written against real robots, depends on it to fail WaitIdle at once instead of after its timeout.
    affects: [CODE-3040, CMD-SetCheckpoint, PROTO-ERROR-MODE-CLEARS-QUEUE]
  - id: ERRATA-R-12
    topic: Where the [3083][2] sent after a reboot is seen
    sources:
      - {where: "3.3.8", says: "After a reboot, the robot motors are not powered, and the message [3083][2] is sent"}
      - {where: "3.1.2; 3.2.3", says: "a connection reports the robot's state upon connection; most state messages are sent on change or upon connection (ERRATA-X-11: the chg set beyond [3000]/[2007] recorded only)"}
    reading: No connection exists while the robot boots, so the [3083][2] of §3.3.8 can only be seen on the first connection after the boot (control or monitoring port); SEQ-REBOOT requires it there. Other chg messages on connection stay recorded only (ERRATA-X-11).
    reason: §3.3.8 states the message is sent; a robot that only answers GetSafetyStopStatus would never tell a client that its motors need the Reset button.
    affects: [SEQ-REBOOT, CODE-3083, MON-STATE-ON-CONNECT-SET]
