# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""A still of a recording as the layout shows it.

The robot (MuJoCo, offscreen) with its contact-force arrows beside the excursion against its target
and the contact timeline, all read back from the ``.mcap`` (:func:`load_mcap_run`), not from the
run.

``python -m rotation_control.recording.snapshot REC.mcap OUT.png [--t S]`` (docs/recording.md's
screenshot is made so).
"""
import argparse

import numpy as np


def snapshot(mcap, out, t=None, robot_config='humanoid.yaml', size=(480, 400)):
    """Write a PNG of recording `mcap` at time `t` [s] (default: the middle) to `out`."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    import mujoco

    from rotation_control.model import RobotModel
    from rotation_control.recording.mcap_log import load_mcap_run
    from rotation_control.sim.mujoco_backend import MujocoBackend
    log = load_mcap_run(mcap)
    robot = RobotModel.load(robot_config)
    times = log['t']
    i = int(np.argmin(np.abs(times - (times[len(times) // 2] if t is None else t))))
    view = MujocoBackend(robot)
    view.data.qpos[:] = view.qpos_from_q(log['q'][i])
    mujoco.mj_forward(view.model, view.data)
    renderer = mujoco.Renderer(view.model, height=size[1], width=size[0])
    renderer.update_scene(view.data, camera='track')
    _arrows(renderer.scene, robot, log, i)
    frame = renderer.render()
    renderer.close()

    fig = plt.figure(figsize=(10, 4.2), dpi=80)
    ax_img = fig.add_axes([0.0, 0.0, 0.48, 0.92])
    ax_img.imshow(frame)
    ax_img.set_axis_off()
    ax_img.set_title(f'scene at t = {times[i]:.2f} s (arrows: contact forces)', fontsize=10)
    ax_phi = fig.add_axes([0.55, 0.56, 0.43, 0.36])
    ax_phi.plot(times, log['phi'][:, 1], label='phi_y')
    if 'phi_target' in log:
        ax_phi.plot(times, log['phi_target'][:, 1], '--', label='phi_y target')
    ax_phi.axvline(times[i], color='k', lw=0.8)
    ax_phi.set_ylabel('excursion [rad]')
    ax_phi.legend(fontsize=8, loc='upper left')
    ax_c = fig.add_axes([0.55, 0.1, 0.43, 0.36], sharex=ax_phi)
    active = log.get('contact_active', (np.abs(log['contact_forces']).sum(axis=2) > 0) * 1.0)
    used = np.flatnonzero(active.any(axis=0))
    ax_c.imshow(active[:, used].T, aspect='auto', interpolation='nearest', cmap='Reds',
                extent=[times[0], times[-1], len(used) - 0.5, -0.5])
    ax_c.set_yticks(range(len(used)), [str(log['contact_names'][k]) for k in used], fontsize=7)
    ax_c.axvline(times[i], color='k', lw=0.8)
    ax_c.set_xlabel('t [s]')
    ax_c.set_title('contact timeline (active set)', fontsize=9)
    fig.savefig(out)
    plt.close(fig)
    return out


def _arrows(scene, robot, log, i):
    """Add the recording's contact-force arrows of tick `i` to a MuJoCo scene."""
    import mujoco

    from rotation_control.recording.run_topics import RunTopics
    topics = RunTopics(robot)
    messages = topics.contacts(0, log['q'][i], log['contact_forces'][i],
                               log.get('contact_active', [None])[i]
                               if 'contact_active' in log else None)
    for topic, msg in messages:
        if topic != '/contact_markers':
            continue
        for marker in msg['markers']:
            if marker['action'] != 0 or scene.ngeom >= scene.maxgeom:
                continue
            a, b = (np.array([p['x'], p['y'], p['z']]) for p in marker['points'])
            c = marker['color']
            geom = scene.geoms[scene.ngeom]
            mujoco.mjv_initGeom(geom, mujoco.mjtGeom.mjGEOM_ARROW, np.zeros(3), np.zeros(3),
                                np.zeros(9), np.array([c['r'], c['g'], c['b'], c['a']], float))
            mujoco.mjv_connector(geom, mujoco.mjtGeom.mjGEOM_ARROW, 3 * marker['scale']['x'], a, b)
            scene.ngeom += 1


def main(argv=None):
    """Run the command line `argv` (default: sys.argv[1:])."""
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('mcap')
    parser.add_argument('out')
    parser.add_argument('--t', type=float, default=None, help='time of the scene [s]')
    args = parser.parse_args(argv)
    print(snapshot(args.mcap, args.out, args.t))


if __name__ == '__main__':
    main()
