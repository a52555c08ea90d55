# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`rotation-control bench sim` runs both backends on a scene and reports comparable figures."""
import argparse

from rotation_control.benchmarks import sim


def test_bench_sim_reports_both_backends():
    """A short run gives steps/s and real-time factors for LCP and MuJoCo on the same scene."""
    parser = argparse.ArgumentParser()
    sim.add_arguments(parser)
    figures = sim.run(parser.parse_args(['--steps', '5', '--scenes', 'hold_crouch']))
    scene = figures['hold_crouch']
    for backend in ('lcp', 'mujoco'):
        assert scene[backend]['steps_per_s'] > 0 and scene[backend]['real_time_factor'] > 0
        assert scene[backend]['step']['n'] == 5
    assert scene['lcp']['mean_contacts'] >= 4  # both feet flat: multi-point contact
