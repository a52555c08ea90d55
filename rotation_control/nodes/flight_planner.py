# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`flight_planner`: the flight plan of Section VII (Fig. 3) as targets along its timeline.

A thin adapter over :mod:`rotation_control.planner`: the entry ``behavior`` of
``planner_config`` (:class:`FlightSpec`), the robot as the planner sees it
(:mod:`~rotation_control.planner.robot_body`), :func:`plan_flight`, and
:class:`~rotation_control.planner.timeline.PlanTimeline` to sample the plan. It plans once on
start and again on ``~/replan`` (std_srvs/Trigger; where std_srvs is not installed, on any
std_msgs/Empty on ``/flight_plan/replan``), reading the parameters and the config file anew.

The timeline starts at the first tick after a plan is ready (on ``use_sim_time``, the first
once ``/clock`` runs) and, at ``rate`` on the node's clock, publishes
``/flight_plan/centroidal_target`` (nav_msgs/Odometry in ``odom_frame``, stamp = start + t: CM
[m] and R_phi of the excursion; CM velocity [m/s] and omega [rad/s], world frame, so
child_frame_id is ``odom_frame`` as well) and, on every stage change, ``/flight_plan/stage``
(std_msgs/String: takeoff, flight, landing, done; no stage is skipped, however late a tick).
At the start, latched: ``/flight_plan/path`` (nav_msgs/Path, the CM at the plan's knots) and
``/flight_plan/end_effector_targets`` (geometry_msgs/PoseArray, Eq. 11's flat resting sole pose
of each foot on the landing support, in the robot config's ``feet`` order, stamped at
touch-down). After the end: the final state once more, then ``done``, then nothing until a
re-plan.

``/diagnostics`` (every ``diagnostics_period`` of wall time, and after each plan): OK with the
plan's figures; WARN when the plan asks more of the legs than their servos can give (force or
take-off speed); ERROR with the message when there is no plan (a bad config, an unknown
behavior, an infeasible plan). Without a plan the node publishes nothing else and keeps
running.
"""
import sys
import time

from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseArray
from nav_msgs.msg import Odometry, Path
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from std_msgs.msg import String

from rotation_control.errors import RotationControlError
from rotation_control.nodes import conversions as cv
from rotation_control.nodes import qos
from rotation_control.nodes.node_spin import Parameters, diagnostic_array
from rotation_control.sim.backend_interface import DEFAULT_CONTROL_RATE

PARAMETERS = {  # name: (default, description with units); read at each (re-)plan
    'robot': ('humanoid', 'robot: a name (humanoid, hc1) or the path of a robot config YAML'),
    'behavior': ('back_flip', 'entry of the planner config'),
    'planner_config': ('flight_planner.yaml', 'planner config, a config/ name or a path'),
    'solver': ('', "'' (the config's), ipopt or gauss_newton"),
    'rate': (DEFAULT_CONTROL_RATE,
             'rate [Hz] of /flight_plan/centroidal_target along the timeline'),
    'odom_frame': ('odom', 'world frame id (REP-105)'),
    'diagnostics_period': (1.0, 'period of /diagnostics [s], wall time'),
}
STATUS_NAME = 'flight_planner: plan'


def _check(name, value):
    """A problem with parameter `name` = `value`, or ''."""
    from rotation_control.planner.solvers import SOLVERS
    if name in ('rate', 'diagnostics_period') and not value > 0:
        return f'{name} must be positive, got {value}'
    if name == 'solver' and value not in ('', *SOLVERS):
        return f"solver must be '' (the config's) or one of {', '.join(sorted(SOLVERS))}, " \
               f"got '{value}'"
    if name in ('robot', 'behavior', 'planner_config', 'odom_frame') and not value:
        return f'{name} must not be empty'
    return ''


class FlightPlanner(Node):
    """Plans a flight behavior and publishes its targets along the timeline."""

    def __init__(self, **kwargs):
        super().__init__('flight_planner', **kwargs)
        self.p = Parameters(self, PARAMETERS, check=_check)   # self.p(name): floats as floats
        self.target_pub = self.create_publisher(Odometry, '/flight_plan/centroidal_target',
                                                qos.STATE, event_callbacks=qos.quiet_publisher())
        self.path_pub = self.create_publisher(Path, '/flight_plan/path', qos.LATCHED)
        self.stage_pub = self.create_publisher(String, '/flight_plan/stage', qos.LATCHED)
        self.feet_pub = self.create_publisher(PoseArray, '/flight_plan/end_effector_targets',
                                              qos.LATCHED)
        self.diag_pub = self.create_publisher(DiagnosticArray, '/diagnostics', qos.DIAGNOSTICS)
        self.replan_via = self._replan_interface()
        self.robot = self.robot_name = None
        self.timeline = self.tick_timer = self.diag_timer = None
        self.plans = 0
        self.published = 0
        self.plan()

    def _replan_interface(self):
        try:
            from std_srvs.srv import Trigger
        except ImportError:
            from std_msgs.msg import Empty
            self.create_subscription(Empty, '/flight_plan/replan', lambda _: self.plan(),
                                     qos.STATE)
            return 'topic /flight_plan/replan (std_msgs/Empty; std_srvs is not installed)'
        self.create_service(Trigger, '~/replan', self._on_replan)
        return f'service {self.get_fully_qualified_name()}/replan (std_srvs/Trigger)'

    def _on_replan(self, request, response):
        self.plan()
        response.success = self.timeline is not None
        response.message = self.message
        return response

    # -- planning ------------------------------------------------------------------------------
    def plan(self):
        """Plan anew from the parameters and config files; on any failure, ERROR and no plan.

        The node must outlive a bad config or an infeasible plan, so every exception of the
        planning step is caught here and reported (the graph keeps running without targets).
        """
        self.timeline = None
        self.plans += 1
        self._make_timers()
        started = time.perf_counter()
        try:
            problems = [p for p in (_check(n, self.p(n)) for n in PARAMETERS) if p]
            if problems:
                raise RotationControlError(f"flight_planner: {'; '.join(problems)}")
            self._plan_once()
        except Exception as exc:  # noqa: BLE001 - reported, never fatal
            text = str(exc) if isinstance(exc, RotationControlError) else \
                f'{type(exc).__name__}: {exc}'
            self.level, self.message = 'error', f'no plan: {text}'
            self.figures = {'behavior': self.p('behavior'), 'error': text}
            self.get_logger().error(self.message)
        self.figures['plans'] = self.plans
        self.figures['planning_time_s'] = time.perf_counter() - started
        self.publish_diagnostics()
        return self.timeline is not None

    def _plan_once(self):
        from rotation_control.planner.flight_spec import FlightSpec
        from rotation_control.planner.robot_body import (body_from_robot, landing_foot_targets,
                                                         plan_figures)
        from rotation_control.planner.takeoff import plan_flight
        from rotation_control.planner.timeline import PlanTimeline
        if self.robot is None or self.robot_name != self.p('robot'):
            from rotation_control.model import RobotModel
            self.robot, self.robot_name = RobotModel.load(self.p('robot')), self.p('robot')
        spec = FlightSpec.load(self.p('behavior'), self.p('planner_config'))
        body = body_from_robot(self.robot, self.robot.pose_names)
        started = time.perf_counter()
        plan = plan_flight(spec, body, solver=self.p('solver') or None)
        elapsed = time.perf_counter() - started
        figures = plan_figures(plan, self.robot, spec, body.mass)
        self.feet = landing_foot_targets(self.robot, spec)
        self.level, self.message = _assess(figures)
        build = sum(getattr(plan, s).build_time for s in ('takeoff', 'landing'))
        solver = plan.takeoff.solver
        self.figures = {
            'behavior': spec.name, 'config': spec.source, 'solver': solver,
            'boundaries_s': [round(b, 6) for b in plan.boundaries],
            'solve_time_s': elapsed, 'solver_build_time_s': build,
            'takeoff_com_velocity_m_s': figures['takeoff']['com_velocity_m_s'],
            'takeoff_angular_momentum_kg_m2_s': figures['takeoff']['angular_momentum_kg_m2_s'],
            'flight_turned_rad': figures['flight']['turned_rad'],
            'apex_com_height_m': figures['flight']['apex_com_height_m'],
            **figures['ratios'],
            'feet': ', '.join(self.feet),
        }
        self.timeline = PlanTimeline(plan)
        self.start_ns = None
        self.stage_index = -1
        self.get_logger().info(
            f'planned {spec.name} in {elapsed:.2f} s ({solver}, of which {build:.2f} s building '
            f'the solver): stages at t = {self.figures["boundaries_s"]} s; take-off CM velocity '
            f'{self.figures["takeoff_com_velocity_m_s"]} m/s; {self.message}')

    def _make_timers(self):
        """The timeline timer at ``rate`` (node clock) and the diagnostics timer (wall)."""
        for timer in (self.tick_timer, self.diag_timer):
            if timer is not None:
                self.destroy_timer(timer)
        self.tick_timer = self.diag_timer = None
        rate, period = self.p('rate'), self.p('diagnostics_period')
        if rate > 0:
            self.tick_timer = self.create_timer(1.0 / rate, self._on_tick)
        self.diag_timer = self.create_timer(period if period > 0 else 1.0,
                                            self.publish_diagnostics,
                                            clock=Clock(clock_type=ClockType.STEADY_TIME))

    # -- the timeline --------------------------------------------------------------------------
    def _on_tick(self):
        if self.timeline is None:
            return
        now = self.get_clock().now().nanoseconds
        if self.start_ns is None:
            if now == 0:        # use_sim_time and no /clock yet
                return
            self._start(now)
        t = (now - self.start_ns) * 1e-9
        end = self.timeline.duration
        if t > end:            # the final state once more (at the end's stamp), then done
            self._publish_target(end)
            self._publish_stages(end + 1.0)
            self.get_logger().info(f'{self.figures["behavior"]}: timeline done')
            self.timeline = None
            return
        self._publish_target(t)
        self._publish_stages(t)

    def _start(self, now):
        self.start_ns = now
        frame = self.p('odom_frame')
        times = self.timeline.knot_times()
        stamps = [now + cv.seconds_to_ns(t) for t in times]
        self.path_pub.publish(cv.path(stamps, [self.timeline.sample(t) for t in times], frame))
        touchdown = now + cv.seconds_to_ns(self.timeline.boundaries[2])
        self.feet_pub.publish(cv.pose_array(touchdown, list(self.feet.values()), frame))

    def _publish_target(self, t):
        ns = self.start_ns + cv.seconds_to_ns(t)
        self.target_pub.publish(cv.centroidal_target(ns, self.timeline.sample(t),
                                                     self.p('odom_frame')))
        self.published += 1

    def _publish_stages(self, t):
        from rotation_control.planner.timeline import DONE, STAGES
        index = self.timeline.stage_index(t)
        for i in range(self.stage_index + 1, index + 1):   # every stage passed, in order
            self.stage_pub.publish(String(data=STAGES[i] if i < len(STAGES) else DONE))
        if index != self.stage_index:
            self.figures['stage'] = STAGES[index] if index < len(STAGES) else DONE
        self.stage_index = max(self.stage_index, index)

    # -- diagnostics ---------------------------------------------------------------------------
    def publish_diagnostics(self):
        """The plan's status on /diagnostics."""
        values = dict(self.figures, targets_published=self.published, replan=self.replan_via)
        self.diag_pub.publish(diagnostic_array(self.get_clock().now().to_msg(), STATUS_NAME,
                                               self.p('behavior'), self.level, self.message,
                                               values))


def _assess(figures):
    """(level, message) of a plan from its asks-over-available ratios."""
    ratios = figures['ratios']
    over = {k: v for k, v in ratios.items() if v > 1.0}
    if not over:
        return 'ok', 'plan ready, within what the legs can give'
    asks = figures['asks']
    gives = figures['can_give']
    parts = []
    if 'speed_asked_over_available' in over:
        parts.append(f"take-off speed {asks['takeoff_vertical_speed_m_s']:.2f} m/s, "
                     f"{over['speed_asked_over_available']:.1f}x the legs' "
                     f"{gives['leg_extension_speed_m_s']:.2f} m/s")
    if 'grf_asked_over_available' in over:
        parts.append(f"take-off force {asks['peak_takeoff_vertical_grf_N']:.0f} N, "
                     f"{over['grf_asked_over_available']:.1f}x the legs' "
                     f"{gives['legs_vertical_force_N']:.0f} N")
    return 'warn', f"plan ready, beyond the servos: {'; '.join(parts)}"


def main(args=None):
    """Entry point of the ``flight_planner`` executable."""
    from rotation_control.nodes.node_spin import run_node
    sys.exit(run_node(FlightPlanner, args))


if __name__ == '__main__':
    main()
