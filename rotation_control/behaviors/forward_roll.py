# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`forward_roll`: continuous forward rolls, Sections V and VIII-A.

As in the paper, the rotation is asked for once: a desired angular velocity about the lateral
axis (AV) and a matching CM velocity, held for the whole behavior; the out-of-plane excursion
(AE about the roll and yaw axes) is held at zero by the excursion spring of Eq. 4, whose spring on
the roll axis itself is zero. Style comes from the reference motion: the blend tracker (Eq. 7)
follows poses selected phase-locked from the character's excursion about the roll axis, so the
character's own progress advances the reference. The supervisor picks the contacts (never the head).
"""
import numpy as np
import pinocchio as pin

from rotation_control.behaviors.qp_behavior import QpBehavior
from rotation_control.control.reference_motion import ReferenceMotion
from rotation_control.control.targets import Targets

ROLL_AXIS = 1  # world y: a forward roll turns about the lateral axis


class ForwardRollBehavior(QpBehavior):
    """Rolls forward at `angular_velocity` [rad/s] and `linear_velocity` [m/s]."""

    name = 'forward_roll'

    def __init__(self, robot, config, config_file='<config>', dt=1 / 60):
        super().__init__(robot, config, config_file, dt)
        self.motion = ReferenceMotion.load(robot, config.get('motion', 'forward_roll'))
        self.omega = float(config.get('angular_velocity', 3.0))
        self.speed = float(config.get('linear_velocity', 0.3))
        self.window = float(config.get('blend_window', 0.1))
        self.selection = config.get('selection', 'phase')
        # Eq. 4's reference excursion about the roll axis, phi_hat = sum of omega_hat h, held at
        # most `excursion_lead` [rad] ahead of or behind the body's; None: phi_hat = phi
        # (no roll-axis excursion error, the AV term alone).
        lead = config.get('excursion_lead')
        self.lead = None if lead is None else float(lead)
        self.phi_hat = None
        self.time = 0.0
        self.dt = dt
        self.reference_time = 0.0
        self._all = [k for k, c in enumerate(robot.contacts) if not c.is_head]

    def initial_state(self):
        """The motion's first pose, on the feet, at rest."""
        q = self.robot.configuration(self.motion.pose(self.motion.times[0]))
        q[2] -= self.robot.lowest_point(q)[2]
        return q, np.zeros(self.robot.nv)

    def targets(self, state, centroidal, excursion):
        """Fixed AV and CM velocity; out-of-plane AE to zero; phase-locked blend poses."""
        roll = excursion.vector[ROLL_AXIS]
        if self.selection == 'phase':
            self.reference_time = self.motion.time_at_phase(roll)
        else:
            self.reference_time = self.time
        self.time += self.dt
        axis = np.zeros(3)
        axis[ROLL_AXIS] = 1.0
        if self.lead is None:
            target_roll = roll
        else:
            self.phi_hat = roll if self.phi_hat is None else self.phi_hat + self.omega * self.dt
            self.phi_hat = min(max(self.phi_hat, roll - self.lead), roll + self.lead)
            target_roll = self.phi_hat
        released = self.motion.released(roll)
        candidates = [k for k in self._all if k not in released] if released else None
        return Targets(contact_candidates=candidates, com_velocity=np.array([self.speed, 0.0, 0.0]),
                       excursion=pin.exp3(axis * target_roll), angular_velocity=axis * self.omega,
                       blend=self.motion.blend_poses(self.reference_time, self.window))

    def log_values(self):
        """The base behavior's log values and the reference motion's time [s]."""
        values = super().log_values()
        values['reference_time'] = self.reference_time
        return values
