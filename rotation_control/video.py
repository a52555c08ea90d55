# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Offscreen MP4 of a run: any backend's states rendered through a MuJoCo model of the robot.

Rendering uses MuJoCo's offscreen renderer (``MUJOCO_GL=egl``; with no GPU, Mesa's software
EGL) and imageio-ffmpeg's bundled ffmpeg for H.264.
"""
import mujoco
import numpy as np

from rotation_control.errors import RotationControlError


class VideoRecorder:
    """Writes frames of robot states (pinocchio q) to an MP4 file.

    Args:
        robot: the robot model.
        path: output .mp4 path.
        fps: frames per second of the video [Hz].
        size: (width, height) in pixels.
    """

    def __init__(self, robot, path, fps=30, size=(640, 480)):
        import imageio.v2 as imageio
        from rotation_control.sim.mujoco_backend import MujocoBackend
        self.view = MujocoBackend(robot)
        self.path = str(path)
        self.fps = fps
        try:
            self.renderer = mujoco.Renderer(self.view.model, height=size[1], width=size[0])
        except Exception as exc:  # EGL/OSMesa missing or broken
            raise RotationControlError(
                f'cannot open an offscreen renderer (MUJOCO_GL=egl): {exc}; install libegl1 and '
                'Mesa (libgl1-mesa-dri), or set MUJOCO_GL=osmesa') from exc
        self.writer = imageio.get_writer(self.path, fps=fps, codec='libx264', quality=7,
                                         macro_block_size=8)
        self.frames = 0

    def capture(self, q):
        """Render the robot at configuration q and append the frame."""
        data = self.view.data
        data.qpos[:] = self.view.qpos_from_q(np.asarray(q))
        mujoco.mj_forward(self.view.model, data)
        self.renderer.update_scene(data, camera='track')
        self.writer.append_data(self.renderer.render())
        self.frames += 1

    def close(self):
        """Finish the file."""
        self.writer.close()
        self.renderer.close()


def record_every(recorder, control_dt):
    """Runner callback capturing a frame every control tick that falls on the video's frame rate."""
    stride = max(1, int(round(1.0 / (recorder.fps * control_dt))))

    def callback(runner, state):
        if (len(runner.recorder) - 1) % stride == 0:
            recorder.capture(state.q)
    return callback
