# Robot profile of the Mecademic MCS500 (SCARA, 4 axes): every model-specific range, default and constant
# that commands.yaml and safety.yaml refer to with `profile: <dotted key>`.
#
# Sources: Programming Manual for the MCS500 (firmware 11.3), as tabulated in
# shared/reference/mcs500-api-facts.md (cited below as "facts §N"), and mecademicpy 3.0.3 for the
# vendor-client constants (shared/reference/mecademicpy-interop.md, cited as "interop").
# Every range below is a {min, max} mapping (units in `unit`); bounds are inclusive.
# A value the manual does not state is either absent or marked `stated: false` with the reason.
spec_version: "1.0.0"
model: mcs500
product_type: "MCS500"            # DR › GetProductType (p. 251): [2084][MCS500]
cyclic_product_type: 20           # CY Table 12: 20 = MCS500 R1 (3 = Meca500 R3, 4 = Meca500 R4)
revision: 1
joint_count: 4
joint_order: [theta1, theta2, d3, theta4]   # joint n of SetJointLimits/GetJointLimits(n) is joint_order[n-1]

# Cartesian commands take one pose x, y, z, γ (BT › Pose; MC chapter). The vendor client sends the
# 6-value form x, y, z, 0, 0, γ of the six-axis robots (interop "Cartesian arguments"; ERRATA-P-1):
# vendor_form.positions[i] is where pose value i stands in it, and the other values must be 0.
cartesian:
  arity: 4
  commands: [MovePose, MoveLin, MoveLinRelTrf, MoveLinRelWrf, MoveLinVelTrf, MoveLinVelWrf, MoveJump, SetTrf, SetWrf]
  moves: [MovePose, MoveLin, MoveJump, MoveLinRelTrf, MoveLinRelWrf, MoveLinVelTrf, MoveLinVelWrf]   # planned in Cartesian space
  vendor_form: {arity: 6, positions: [0, 1, 2, 5]}

# Mechanical / factory joint limits (BT › Joint positions and last joint turn configuration; facts §7).
# GetModelJointLimits(n) reports these; user limits (SetJointLimits) must lie inside them.
joints:
  theta1: {min: -140, max: 140, unit: deg, kind: revolute}
  theta2: {min: -145, max: 145, unit: deg, kind: revolute}
  d3: {min: -102, max: 0, unit: mm, kind: prismatic}           # 0 = spline shaft fully up
  theta4: {min: -3600, max: 3600, unit: deg, kind: revolute}   # no mechanical stop: software limit ±10 turns

# Configuration parameters (BT › Configurations; MC › SetConf p. 153, SetConfTurn p. 154; facts §7).
conf:
  elbow: {values: [-1, 1], singular_value: 0}   # ce; GetRtConf/GetRtTargetConf report 0 at the elbow singularity
  turn: {min: -10, max: 10}                      # ct: -180 + ct*360 < theta4 <= 180 + ct*360

# Motion-command settings (MC chapter; defaults reloaded at boot and at every deactivation, §3.1.5).
settings:
  joint_vel: {min: 0.001, max: 100, default: 25, unit: "%"}          # MC › SetJointVel (p. 157); ERRATA-I-21 (DR intro says 50)
  joint_vel_limit: {min: 0.001, max: 100, default: 100, unit: "%"}   # MC › SetJointVelLimit (p. 158)
  joint_acc: {min: 0.001, max: 100, default: 100, unit: "%"}         # MC › SetJointAcc (p. 156)
  cart_lin_vel: {min: 0.001, max: 5000, default: 150, unit: mm/s}    # MC › SetCartLinVel (p. 150)
  cart_ang_vel: {min: 0.001, max: 5000, default: 45, unit: deg/s}    # MC › SetCartAngVel (p. 149)
  cart_acc: {min: 0.001, max: 600, default: 50, unit: "%", recommended_max: 100}   # MC › SetCartAcc (p. 147)
  blending: {min: 0, max: 100, default: 100, unit: "%"}              # MC › SetBlending (p. 146); 0 = off
  vel_timeout: {min: 0.001, max: 1, default: 0.05, unit: s}          # MC › SetVelTimeout (p. 176)
  torque_limits: {min: 0.001, max: 100, default: 100, unit: "%"}     # MC › SetTorqueLimits (p. 171), each joint
  torque_limits_cfg:                                                 # MC › SetTorqueLimitsCfg (p. 173)
    severity: {values: [0, 1, 2, 4], default: 0}   # 0 none, 1 status [3028], 2 pause + [3028], 4 [3028] + error [3029]
    mode: {values: [0, 1, 2], default: 2}          # 0 absolute, 1 absolute ignoring accel/decel, 2 deviation
  move_mode: {values: [0, 1], default: 0}          # MC › SetMoveMode (p. 167): 0 velocity-based, 1 time-based
  move_duration: {min: 0, default: 3, unit: s}     # MC › SetMoveDuration (p. 160); maximum not stated; 0 only with severity 0/1
  move_duration_cfg: {values: [0, 1, 4], default: 4}   # MC › SetMoveDurationCfg (p. 161)
  move_jump_height:                                # MC › SetMoveJumpHeight (p. 165): each of the four, sign w.r.t. BRF z
    min: -102
    max: 102
    unit: mm
    default: {hstart: 10, hend: 10, hmin: 0, hmax: 102}
  move_jump_approach_vel:                          # MC › SetMoveJumpApproachVel (p. 163); ERRATA-I-46, ERRATA-P-4
    vel: {min: 0.001, max: 700, unit: mm/s, also_accepts: [0]}   # 0 = unlimited (Set page only)
    portion: {min: 0, max: 102, unit: mm}
    default: {vstart: 10, pstart: 1, vend: 10, pend: 1}
  auto_conf: {values: [0, 1], default: 1}          # MC › SetAutoConf (p. 143)
  auto_conf_turn: {values: [0, 1], default: 1}     # MC › SetAutoConfTurn (p. 145)
  payload:                                         # MC › SetPayload (p. 169): ranges not stated
    default: {m: 0}                                # kg; default centre of mass not stated
    stated: false
  trf_default: {x: 0, y: 0, z: 0, gamma: 0}        # TRF = FRF (MC › SetTrf p. 175)
  wrf_default: {x: 0, y: 0, z: 0, gamma: 0}        # WRF = BRF (MC › SetWrf p. 177)
  # Robot-control settings: defaults reloaded at boot only (§3.1.5).
  time_scaling: {min: 0.001, max: 100, default: 100, unit: "%"}      # RC › SetTimeScaling (p. 213)
  eob: {values: [0, 1], default: 1}                # RC › SetEob (p. 205): enabled at boot; ERRATA-P-4
  eom: {values: [0, 1], default: 0}                # RC › SetEom (p. 206): disabled at boot; ERRATA-P-4
  recovery_mode: {values: [0, 1], default: 0}      # RC › SetRecoveryMode (p. 211)
  ctrl_port_monitoring: {values: [0, 1], default: 0}   # RC › SetCtrlPortMonitoring (p. 204)
  log_user_commands: {values: [0, 1], default: 0}      # RC › LogUserCommands (p. 199), both arguments
  connection_watchdog: {min: 0.001, max: 4294967.294, unit: s, also_accepts: [0]}   # RC p. 194: (2^32 - 2)/1000; 0 cancels
  sync_cmd_queue: {min: 0, max: 4294967295}        # RC › SyncCmdQueue (p. 218): 0 to 2^32 - 1
  # Persistent settings (configuration and work-zone chapters): factory values.
  network_keepalive: {min: 0, max: 60, default: 3, unit: s}          # CC › SetNetworkOptions (p. 184); 0 disables
  pstop2_cfg: {values: [2, 3], default: 3}         # CC › SetPStop2Cfg (p. 185): 2 pause motion, 3 clear motion
  calibration_cfg: {values: [0, 1], default: 1}    # CC › SetCalibrationCfg (p. 181)
  joint_limits_cfg: {values: [0, 1], default: 0}   # CC › SetJointLimitsCfg (p. 183): 0 factory limits
  sim_mode_cfg: {values: [1, 2], default: 1}       # CC › SetSimModeCfg (p. 187): 1 normal, 2 fast
  sim_mode: {values: [0, 1, 2]}                    # ActivateSim(m) (RC p. 192); ERRATA-P-8 (client also knows 3)
  ethernet_ip: {values: [0, 1, 2], default: 0}     # CC › EnableEtherNetIp (p. 179): 2 = monitoring only
  profinet: {values: [0, 1, 2], default: 0}        # CC › EnableProfinet (p. 180)
  robot_name:                                      # CC › SetRobotName (p. 186); also the DHCP host name
    default: mcs500
    max_length: 63
    pattern: "^[A-Za-z0-9][A-Za-z0-9-]{0,62}$"     # letters, digits, hyphens; not starting with a hyphen
  # MVK01 vacuum settings (OA chapter): defaults restored at reboot.
  vacuum_threshold:                                # OA › SetVacuumThreshold (p. 333); (0,0) restores defaults
    hold: {min: -100, max: -5, default: -40, unit: kPa, also_accepts: [0]}      # ph: part held below it
    release: {min: -95, max: 0, default: -30, unit: kPa}                        # pr: part released above it
    min_gap: 5                                     # pr >= ph + 5 kPa
  vacuum_purge_duration:                           # OA › SetVacuumPurgeDuration (p. 331); -1 restores default
    default: 0.1
    unit: s
    also_accepts: [-1]
    stated: false                                  # range not stated

# Checkpoints (MC › SetCheckpoint p. 151; DR › GetCheckpoint p. 230).
checkpoint:
  min: 1
  max: 8000
  # mecademicpy 3.0.3 uses 8001-8191 internally (WaitIdle etc.; ERRATA-P-7): a robot that serves the
  # vendor client accepts them, so the suite never counts their acceptance as a deviation.
  vendor_internal: {min: 8001, max: 8191}

# Motion queue (CY Table 14 FifoSpace; RT › GetCmdPendingCount p. 267; Table 1 [1000]).
queue:
  capacity: 13000
  compiled_ahead: 25        # "about 25" commands already compiled are not counted by GetCmdPendingCount

# Offline programs (RC › StartSaving p. 215, StartProgram p. 214; Table 1 [1029]).
offline_programs:
  max_program_number: 500
  max_commands: 13000
  name_pattern: "^[A-Za-z0-9_-]{1,63}$"

# Monitoring (§3.1.2, §3.2.3; RC › SetMonitoringInterval p. 207; DR › GetMonitoringInterval p. 242).
monitoring:
  interval: {min: 0.001, max: 1, default: 0.015, unit: s}
  realtime_codes: [2200, 2201, 2202, 2203, 2204, 2210, 2211, 2212, 2213, 2214, 2218, 2219, 2343]   # RC › SetRealTimeMonitoring (p. 209)
  realtime_names: {All: all, TargetCartPos: 2201}   # the only names the page gives; the full list is not stated

# Work zone and collision supervision (WZ pp. 290-301): factory values, persistent.
work_zone:
  limits:                       # factory box ±10,000 mm on x, y, z (BRF); the arguments' range is not stated
    unit: mm
    default: {xmin: -10000, ymin: -10000, zmin: -10000, xmax: 10000, ymax: 10000, zmax: 10000}
  cfg:
    severity: {values: [0, 1, 4], default: 4}   # 0 silent, 1 warning [2183], 4 warning + error [3049]
    mode: {values: [1, 2, 3], default: 1}       # 1 FCP inside, 2 tool sphere inside, 3 tool and links inside
  collision_cfg: {values: [0, 1, 4], default: 4}   # 0 silent, 1 warning [2182], 4 warning + error [3041]
  tool_sphere:
    default: {x: 0, y: 0, z: 0, r: 0}            # all zero disables
    unit: mm
  collision_object_ids: {base: 0, link1: 1, link2: 2, fcp: 0, tool_sphere: 0, mvk01: 20000}

# MVK01 vacuum and I/O module (OA chapter).
io_module:
  bank: {values: [1]}           # bid: any other value gives [1043]
  inputs: 8
  outputs: 8
  output_values: {values: [-1, 0, 1], also_accepts: ["*"]}   # -1 or * = unchanged (OA › SetOutputState p. 329)
  io_sim: {values: [0, 1], default: 0}                       # OA › SetIoSim (p. 328)

# Identity and version the reference emulator advertises (interop "Connect handshake").
firmware:
  version: "11.1.4"                  # below 11.1.5: the vendor client stays on the text dialect (no EnableJsonMode)
  full_version: "11.1.4.4242"        # GetFwVersionFull → [2082] (EmulatorConfig.firmware_build 4242). Table 3 prints
                                     # the template [2082][vx.x.x.xxxxx] with a leading "v"; the vendor client parses both
  fw_version_reply: "v11.1.4"        # [2081][vx.x.x] (DR › GetFwVersion p. 235)
  client_min_checkpoint_discarded: "10.2.1"   # from 10.2.1 the vendor client relies on [3040]
  client_json_mode_from: "11.1.5"             # from 11.1.5 the vendor client sends EnableJsonMode / JSON commands
  manual_firmware: "11.3"                     # the manual this spec follows

banner:
  code: 3000
  # Table 2/3: [3000][Connected to … x_x_x.x.x.] - the manual elides model and version, so a robot
  # conforms when the text starts with "Connected to".
  manual_regex: "^Connected to .+"
  # format: the text an MCS500 banner has in the form the vendor client parses (mecademicpy
  # robot_classes.py from_command_response_string: model case-insensitive among Meca500/MCS500/MCA250/
  # MCA1000, one revision digit, optional -virtual/-safe-boot, " v", then major.minor.patch), matched
  # against the whole text (re.fullmatch); a trailing period as in the manual's template is allowed.
  # Whether a robot's banner matches it is informational (ERRATA-X-8, PROTO-BANNER-TEXT).
  format: "Connected to (?P<model>[Mm][Cc][Ss]500) R(?P<revision>[0-9])(?P<virtual>-virtual)?(?P<safe_boot>-safe-boot)? v(?P<major>[0-9]+)\\.(?P<minor>[0-9]+)\\.(?P<patch>[0-9]+)\\.?"
  template: "Connected to MCS500 R1 v{version}"
  emulator_text: "Connected to MCS500 R1 v11.1.4"

serial:
  # GetRobotSerial → [2083][serial] (DR p. 257); format not stated: the suite accepts any such token.
  # Note: the vendor client's deprecated get_serial_digit() does int(serial) for an MCS500 (digits only);
  # its connect handshake only stores the text.
  format: "^[A-Za-z0-9][A-Za-z0-9-]*$"
  emulator_value: "M500-EMU-0001"    # EmulatorConfig.serial

# Kinematics (BT › Joint numbering, Reference frames, Workspace and singularities; facts §7).
geometry:
  # Not printed in the manual: derived from Figure 5 (R225 = L1 + L2; R72 = reach at theta2 = ±145°):
  # sqrt(125² + 100² + 2·125·100·cos 145°) ≈ 71.7 mm. Use until a better source appears.
  link1_mm: 125
  link2_mm: 100
  derived: true
  reach_mm: 225                 # outer circle, elbow singularity (theta2 = 0)
  inner_radius_mm: 71.7         # Figure 5 R72
  d3_range_mm: {min: -102, max: 0}
  # z of the flange (FRF origin) in the BRF at d3 = 0 (shaft fully up): NOT STATED by the manual.
  # Chosen here as 200 mm for the reference emulator's forward kinematics. A suite run against a real
  # robot never judges absolute z against this value.
  flange_z_at_d3_zero_mm: 200
  flange_z_stated: false
  # Forward kinematics used by the emulator (zero position: arm stretched along BRF x, shaft fully up):
  #   x = L1 cos θ1 + L2 cos(θ1 + θ2);  y = L1 sin θ1 + L2 sin(θ1 + θ2);  z = z0 + d3;  γ = θ1 + θ2 + θ4
  # γ = θ1 + θ2 + θ4 (all three axes vertical, same sense) is this spec's choice; the manual gives no formula.
  gamma_formula: "theta1 + theta2 + theta4"
  # Elbow configuration: the manual defines ce with θ3 (ERRATA-I-20); on the MCS500 the elbow is joint 2.
  # This spec reads ce = 1 when θ2 > 0, ce = -1 when θ2 < 0, ce = 0 at θ2 = 0 (singular).
  elbow_joint: theta2
  elbow_sign: "ce = sign(theta2)"
  zero_position: {theta1: 0, theta2: 0, d3: 0, theta4: 0}   # singular (arm stretched)
