# Servo bus of the humanoid: one entry per actuated joint, by joint name.
#   id: bus ID (Protocol 2.0); model: a key of dynamixel_models.yaml;
#   direction: +1 if the servo turns with the URDF joint axis, -1 if mirrored;
#   offset: joint angle [rad] at the servo's centre position (2048 ticks);
#   operating_mode: current (torque control) or current_based_position.
port: /dev/ttyUSB0
baudrate: 4000000        # bit/s
protocol: 2.0
joints:
  neck_yaw: {id: 1, model: XM430-W350, direction: 1, offset: 0.0, operating_mode: current}
  neck_pitch: {id: 2, model: XM430-W350, direction: 1, offset: 0.0, operating_mode: current}
  waist_pitch: {id: 3, model: XM540-W270, direction: 1, offset: 0.0, operating_mode: current}
  l_shoulder_pitch: {id: 4, model: XM430-W350, direction: 1, offset: 0.0, operating_mode: current}
  l_shoulder_roll: {id: 5, model: XM430-W350, direction: 1, offset: 0.0, operating_mode: current}
  l_elbow: {id: 6, model: XM430-W350, direction: 1, offset: 0.0, operating_mode: current}
  r_shoulder_pitch: {id: 7, model: XM430-W350, direction: 1, offset: 0.0, operating_mode: current}
  r_shoulder_roll: {id: 8, model: XM430-W350, direction: -1, offset: 0.0, operating_mode: current}
  r_elbow: {id: 9, model: XM430-W350, direction: 1, offset: 0.0, operating_mode: current}
  l_hip_yaw: {id: 10, model: XM430-W350, direction: 1, offset: 0.0, operating_mode: current}
  l_hip_roll: {id: 11, model: XM430-W350, direction: 1, offset: 0.0, operating_mode: current}
  l_hip_pitch: {id: 12, model: XM540-W270, direction: 1, offset: 0.0, operating_mode: current}
  l_knee: {id: 13, model: XM540-W270, direction: 1, offset: 0.0, operating_mode: current}
  l_ankle_pitch: {id: 14, model: XM540-W270, direction: 1, offset: 0.0, operating_mode: current}
  l_ankle_roll: {id: 15, model: XM430-W350, direction: 1, offset: 0.0, operating_mode: current}
  r_hip_yaw: {id: 16, model: XM430-W350, direction: -1, offset: 0.0, operating_mode: current}
  r_hip_roll: {id: 17, model: XM430-W350, direction: -1, offset: 0.0, operating_mode: current}
  r_hip_pitch: {id: 18, model: XM540-W270, direction: 1, offset: 0.0, operating_mode: current}
  r_knee: {id: 19, model: XM540-W270, direction: 1, offset: 0.0, operating_mode: current}
  r_ankle_pitch: {id: 20, model: XM540-W270, direction: 1, offset: 0.0, operating_mode: current}
  r_ankle_roll: {id: 21, model: XM430-W350, direction: -1, offset: 0.0, operating_mode: current}
# Fault handling of the servo driver (rotation_control/servo/driver.py); all optional.
driver:
  retries: 2                 # extra attempts of a failed transfer within one tick
  fault_ticks: 5             # failed ticks (or refused commands) in a row before the safe state
  safe_state: torque_off     # torque_off, or hold: current-based position at the last positions
  hardware_error_period: 10  # ticks between reads of Hardware Error Status(70)
  timeout: 0.04              # s, reply timeout of one transfer (plus the bytes' wire time); see
                             # docs/design/servo_bus.md, "Reply timeout"
  latency_timer_max: 1.0     # ms, warn if the USB adapter's latency timer is above this
  reconnect_period: 50       # ticks between attempts to reopen a lost port or reboot a servo
  warn_window: 10.0          # s: WARN this long after a failed tick or a refused command, ...
  warn_retries: 3            # ... and while more retried transfers than this fall within it
