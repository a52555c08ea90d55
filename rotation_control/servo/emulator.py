# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""An emulated Protocol 2.0 bus: servos answering instruction packets, with fault injection.

:class:`ServoBus` is pure: ``handle(packet)`` returns the replies (each a servo ID and its wire
bytes, to be sent after that servo's return delay);
:class:`~rotation_control.servo.pty_link.PtyLink` serves it on a pseudo-terminal. With a
`physics` object (``apply(joint_torques)`` and ``read() -> {joint: (q, v, tau)}``), each Sync or
Bulk Write of the goal items (the command: the driver sends one per control tick) applies the
servos' torques and advances the physics one control period, after any replies are sent
(:meth:`ServoBus.step_physics`); other writes (torque enable, operating mode) take no simulated
time; each read reports the physics' joint state.
"""
import collections
import threading
from dataclasses import dataclass

from rotation_control.errors import ConfigError
from rotation_control.servo import units
from rotation_control.servo.control_table import (BAUD_INDEX, BAUD_RATES, FAULT_NAMES, TABLE,
                                                  OperatingMode)
from rotation_control.servo.emulated_servo import EmulatedServo
from rotation_control.servo.protocol import (BROADCAST_ID, HEADER, STATUS, Instruction,
                                             StatusError, crc16, from_le, le, status_packet)

LOG_PACKETS = 10_000   # instruction packets kept for received()
STEPS = (Instruction.SYNC_WRITE, Instruction.BULK_WRITE)      # one control tick's command
READS = (Instruction.READ, Instruction.SYNC_READ, Instruction.FAST_SYNC_READ,
         Instruction.BULK_READ, Instruction.FAST_BULK_READ)


GOALS = (TABLE['goal_current'].address,
         TABLE['goal_position'].address + TABLE['goal_position'].size)   # [102, 120)


def _writes_goals(instruction, packet):
    """True if a Sync or Bulk Write touches the goal items (current .. position).

    The command of a control tick. Other writes (torque enable, modes) take no simulated time.
    """
    p = packet.params
    if instruction == Instruction.SYNC_WRITE:
        blocks = [(from_le(p[:2]), from_le(p[2:4]))] if len(p) >= 4 else []
    else:
        blocks, k = [], 0
        while k + 5 <= len(p):
            blocks.append((from_le(p[k + 1:k + 3]), from_le(p[k + 3:k + 5])))
            k += 5 + blocks[-1][1]
    return any(a < GOALS[1] and GOALS[0] < a + n for a, n in blocks)


@dataclass
class Reply:
    """Wire bytes one servo sends back (`servo_id`), after `delay` [s] of return delay.

    A Fast Sync/Bulk Read reply is one packet from a chain of servos, `chain` (IDs).
    """

    servo_id: int
    data: bytes
    delay: float = 0.0
    chain: tuple = ()


class Faults:
    """Pending faults: the next `n` replies (of one servo, or any) corrupted or dropped."""

    def __init__(self):
        self.corrupt = collections.Counter()   # servo ID or None (any) -> replies left
        self.drop = collections.Counter()
        self.injected = collections.Counter()  # kind -> replies affected so far

    def take(self, kind, servo_ids):
        """True if a reply from `servo_ids` is to suffer fault `kind` ('corrupt' or 'drop')."""
        pending = getattr(self, kind)
        for key in (*servo_ids, None):
            if pending[key] > 0:
                pending[key] -= 1
                self.injected[kind] += 1
                return True
        return False


class ServoBus:
    """Emulated servos on one bus, keyed by ID.

    `joints` maps servo ID to a JointServo (name, direction, offset) for the physics coupling.
    Thread-safe: the pty thread calls :meth:`handle`, tests call the fault API.
    """

    def __init__(self, servos, joints=None, physics=None):
        self.servos = dict(servos)
        self.joints = dict(joints or {})
        self.physics = physics
        self.faults = Faults()
        self.refused = collections.Counter()   # StatusError name -> writes a servo refused
        # the last LOG_PACKETS instruction packets received, in order, and how many in all: a
        # list of every one grew by 70 000 objects in 10 minutes, each full collection walking
        # them all (stalls beyond a 20 ms reply timeout)
        self.log = collections.deque(maxlen=LOG_PACKETS)
        self.packets_received = 0
        self.lock = threading.RLock()
        self._on_line = self.servos
        self._step_pending = False

    @classmethod
    def from_config(cls, bus_config, physics=None, firmware=None):
        """Build the bus of a BusConfig: one servo per joint, at the config's baud rate."""
        index = BAUD_INDEX[bus_config.baudrate]
        servos = {}
        for joint in bus_config.joints:
            kwargs = {'firmware': firmware} if firmware else {}
            servos[joint.id] = EmulatedServo(joint.id, joint.model, baud_index=index, **kwargs)
        return cls(servos, {j.id: j for j in bus_config.joints}, physics)

    # ----- fault injection -------------------------------------------------------------------
    def corrupt_replies(self, count=1, servo_id=None):
        """Flip a CRC byte in the next `count` replies (of `servo_id`, or of any servo)."""
        with self.lock:
            self.faults.corrupt[servo_id] += count

    def drop_replies(self, count=1, servo_id=None):
        """Send nothing for the next `count` replies (of `servo_id`, or of any servo)."""
        with self.lock:
            self.faults.drop[servo_id] += count

    def hardware_error(self, servo_id, kind, persistent=False):
        """Make servo `servo_id` report a hardware error: one of :data:`FAULT_NAMES`."""
        if kind not in FAULT_NAMES:
            raise ConfigError(f"unknown hardware error '{kind}'; valid: {', '.join(FAULT_NAMES)}")
        with self.lock:
            self.servos[servo_id].raise_hardware_error(FAULT_NAMES[kind], persistent)

    def clear_persistent_errors(self, servo_id=None):
        """The cause of persistent hardware errors went away (of `servo_id`, or of every servo).

        The next reboot clears them.
        """
        with self.lock:
            for i, servo in self.servos.items():
                if servo_id is None or i == servo_id:
                    servo.clear_persistent_error()

    def received(self, instruction=None):
        """The last LOG_PACKETS instruction packets received (optionally of one instruction)."""
        with self.lock:
            return [p for p in self.log if instruction is None or p.instruction == instruction]

    # ----- packet handling -------------------------------------------------------------------
    def handle(self, packet, line_baud=0):
        """Execute one instruction packet; return the list of :class:`Reply` to send.

        With `line_baud` [bit/s] known, servos whose Baud Rate(8) differs do not hear it.
        """
        with self.lock:
            self.log.append(packet)
            self.packets_received += 1
            self._on_line = {i: s for i, s in self.servos.items()
                             if not line_baud or BAUD_RATES[s.get('baud_rate')] == line_baud}
            try:
                instruction = Instruction(packet.instruction)
            except ValueError:
                instruction = None
            if instruction in READS:
                self._sync_from_physics()
            replies = self._dispatch(instruction, packet)
            self._step_pending = instruction in STEPS and _writes_goals(instruction, packet)
            return [r for r in (self._fault(r) for r in replies) if r is not None]

    def step_physics(self):
        """After the replies to a Sync or Bulk Write went out.

        Apply the servos' torques and advance the physics one control period.
        """
        with self.lock:
            if self._step_pending:
                self._step_pending = False
                self._apply_to_physics()

    def _dispatch(self, instruction, packet):
        handler = {
            Instruction.PING: self._ping, Instruction.READ: self._read,
            Instruction.WRITE: self._write, Instruction.REBOOT: self._reboot,
            Instruction.SYNC_READ: self._sync_read, Instruction.SYNC_WRITE: self._sync_write,
            Instruction.FAST_SYNC_READ: self._fast_sync_read,
            Instruction.BULK_READ: self._bulk_read, Instruction.BULK_WRITE: self._bulk_write,
            Instruction.FAST_BULK_READ: self._fast_bulk_read,
        }.get(instruction)
        if handler is None:
            servo = self._on_line.get(packet.packet_id)
            return [self._status(servo, StatusError.INSTRUCTION)] if servo else []
        return handler(packet)

    def _count_refused(self, error):
        """Count a write a servo refused.

        A goal beyond its limit, a bad value: what no driver should send.
        """
        if error:
            self.refused[StatusError(error).name] += 1

    def _fault(self, reply):
        ids = reply.chain or (reply.servo_id,)
        if self.faults.take('drop', ids):
            return None
        if self.faults.take('corrupt', ids):
            data = bytearray(reply.data)
            data[-1] ^= 0xFF
            reply = Reply(reply.servo_id, bytes(data), reply.delay, reply.chain)
        return reply

    def _delay(self, servo):
        return servo.get('return_delay_time') * 2e-6

    def _status(self, servo, error=StatusError.NONE, params=b''):
        return Reply(servo.id, status_packet(servo.id, servo.status_error(error), params),
                     self._delay(servo))

    def _targets(self, packet_id):
        if packet_id == BROADCAST_ID:
            return list(self._on_line.values())
        return [self._on_line[packet_id]] if packet_id in self._on_line else []

    def _answers(self, servo, instruction):
        level = servo.get('status_return_level')
        return level >= 2 or (level == 1 and instruction == Instruction.READ)

    def _ping(self, packet):
        return [self._status(s, params=le(s.get('model_number'), 2) + bytes([s.firmware]))
                for s in sorted(self._targets(packet.packet_id), key=lambda s: s.id)]

    def _read(self, packet):
        servo = self._on_line.get(packet.packet_id)
        if servo is None or len(packet.params) != 4:
            return []
        error, data = servo.read(from_le(packet.params[:2]), from_le(packet.params[2:4]))
        return [self._status(servo, error, data)] if self._answers(servo, Instruction.READ) else []

    def _write(self, packet):
        replies = []
        for servo in self._targets(packet.packet_id):
            error = servo.write(from_le(packet.params[:2]), packet.params[2:])
            self._count_refused(error)
            if packet.packet_id != BROADCAST_ID and self._answers(servo, Instruction.WRITE):
                replies.append(self._status(servo, error))
        return replies

    def _reboot(self, packet):
        replies = []
        for servo in self._targets(packet.packet_id):
            if packet.packet_id != BROADCAST_ID:
                replies.append(self._status(servo))
            servo.reboot()
        return replies

    def _sync_read(self, packet):
        address, length = from_le(packet.params[:2]), from_le(packet.params[2:4])
        replies = []
        for servo_id in packet.params[4:]:
            servo = self._on_line.get(servo_id)
            if servo is not None:
                error, data = servo.read(address, length)
                replies.append(self._status(servo, error, data))
        return replies

    def _bulk_read(self, packet):
        replies = []
        for k in range(0, len(packet.params) - 4, 5):
            servo = self._on_line.get(packet.params[k])
            if servo is not None:
                chunk = packet.params[k + 1:k + 5]
                error, data = servo.read(from_le(chunk[:2]), from_le(chunk[2:]))
                replies.append(self._status(servo, error, data))
        return replies

    def _fast(self, requests):
        """One combined status packet for (servo, address, length) requests, or none.

        Each servo appends ERR, ID, data and the CRC of the packet so far; the last CRC is the
        packet's. The length field counts the whole chain; there is no byte stuffing.
        """
        servos = [self._on_line.get(sid) for sid, _, _ in requests]
        if not requests or any(s is None or s.firmware < s.model.fast_read_firmware
                               for s in servos):
            return []
        blocks = [(s, s.read(a, n)) for s, (_, a, n) in zip(servos, requests)]
        length = 1 + sum(len(data) + 4 for _, (_, data) in blocks)
        wire = bytearray(HEADER + bytes([BROADCAST_ID, length & 0xFF, length >> 8, STATUS]))
        crc, done = 0, 0      # the CRC of wire[:done], carried on instead of recomputed per servo
        for servo, (error, data) in blocks:
            wire += bytes([servo.status_error(error), servo.id]) + data
            crc, done = crc16(wire[done:], crc), len(wire)
            wire += le(crc, 2)
        return [Reply(servos[-1].id, bytes(wire), sum(self._delay(s) for s in servos),
                      tuple(s.id for s in servos))]

    def _fast_sync_read(self, packet):
        address, length = from_le(packet.params[:2]), from_le(packet.params[2:4])
        return self._fast([(sid, address, length) for sid in packet.params[4:]])

    def _fast_bulk_read(self, packet):
        p = packet.params
        return self._fast([(p[k], from_le(p[k + 1:k + 3]), from_le(p[k + 3:k + 5]))
                           for k in range(0, len(p) - 4, 5)])

    def _sync_write(self, packet):
        address, length = from_le(packet.params[:2]), from_le(packet.params[2:4])
        body = packet.params[4:]
        for k in range(0, len(body) - length, length + 1):
            servo = self._on_line.get(body[k])
            if servo is not None:
                self._count_refused(servo.write(address, body[k + 1:k + 1 + length]))
        return []

    def _bulk_write(self, packet):
        p, k = packet.params, 0
        while k + 5 <= len(p):
            length = from_le(p[k + 3:k + 5])
            servo = self._on_line.get(p[k])
            if servo is not None:
                self._count_refused(servo.write(from_le(p[k + 1:k + 3]), p[k + 5:k + 5 + length]))
            k += 5 + length
        return []

    # ----- physics coupling ------------------------------------------------------------------
    def joint_torques(self, state=None):
        """{joint name: torque [N·m]} the servos apply (0 with torque off).

        Current mode: the Goal Current. Current-based position mode: the position loop
        (:meth:`position_loop`) at the joint state `state`, {joint: (q [rad], v [rad/s])}, or,
        without one, at the Present Position and Present Velocity.
        """
        return self.torque_law()(state)

    def torque_law(self):
        """The servos' torques as a function of the joint state (see :meth:`joint_torques`).

        With the registers read now: they hold still within one control period.
        """
        loops, fixed = [], {}
        for servo_id, joint in self.joints.items():
            servo = self.servos[servo_id]
            if not servo.get('torque_enable'):
                fixed[joint.name] = 0.0
            elif servo.get('operating_mode') == OperatingMode.CURRENT_BASED_POSITION:
                loops.append((joint, servo.get('goal_position'),
                              servo.get('position_p_gain') / units.P_GAIN_SCALE,
                              servo.get('position_d_gain') / units.D_GAIN_SCALE
                              * units.LOOP_TIME_UNIT, abs(servo.get('goal_current')),
                              servo.get('present_position'),
                              units.velocity_to_rad_s(servo.get('present_velocity'))
                              / units.RAD_PER_TICK))
            else:
                fixed[joint.name] = units.current_to_torque(
                    servo.get('goal_current'), servo.model, joint.direction)

        def law(state=None):
            torques = dict(fixed)
            for joint, goal, kp, kd, limit, present, present_rate in loops:
                if state is None or joint.name not in state:
                    ticks, rate = present, present_rate
                else:
                    q, v = state[joint.name]
                    ticks = units.rad_to_ticks(q, joint.direction, joint.offset)
                    rate = joint.direction * v / units.RAD_PER_TICK
                torques[joint.name] = self.position_loop(joint, goal, kp, kd, limit, ticks, rate)
            return torques
        return law

    @staticmethod
    def position_loop(joint, goal, kp, kd, limit, ticks, rate):
        """Torque [N·m] of current-based position mode (our model of the servo's PD loop).

        At encoder angle `ticks` turning at `rate` [ticks/s]: current = kp e - kd rate, e = `goal`
        - ticks, clipped to `limit` (|Goal Current|, the mode's current limit), with kp = P/128
        [counts/tick] and kd = D/16 * 1 ms (the D term acts on the error's rate in ticks per ms).
        Our model of the servo's PD loop, run at every physics substep (the servo's loop is far
        faster than the bus); the Position I Gain is not modelled.
        """
        counts = kp * (goal - ticks) - kd * rate
        counts = max(-limit, min(limit, counts))
        return units.current_to_torque(counts, joint.model, joint.direction)

    def _apply_to_physics(self):
        if self.physics is None or not self.joints:
            return
        position = any(self.servos[i].get('operating_mode') == OperatingMode.CURRENT_BASED_POSITION
                       and self.servos[i].get('torque_enable') for i in self.joints)
        if position and hasattr(self.physics, 'apply_law'):
            self.physics.apply_law(self.torque_law())
        else:
            self.physics.apply(self.joint_torques())

    def _sync_from_physics(self):
        if self.physics is None or not self.joints:
            return
        state = self.physics.read()
        for servo_id, joint in self.joints.items():
            if joint.name not in state:
                continue
            q, v, tau = state[joint.name]
            servo = self.servos[servo_id]
            servo.set('present_position', units.rad_to_ticks(q, joint.direction, joint.offset))
            servo.set('present_velocity', units.rad_s_to_velocity(v, joint.direction))
            servo.set('present_current', units.torque_to_current(tau, servo.model,
                                                                 joint.direction))
