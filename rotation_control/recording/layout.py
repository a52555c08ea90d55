# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The Foxglove layout of ``config/foxglove/rotation_control.json``.

Built with foxglove-sdk's ``foxglove.layouts`` (so it is a layout Foxglove's own schema accepts).

Left: the 3D scene in ``odom`` (REP-105), the robot of ``/robot_description`` placed by ``/tf``,
the contact-force arrows of ``/contact_markers`` (red: used by the QP, grey: touching only), the
ground as the grid at z = 0. Right, top to bottom: the excursion about the roll axis against its
target, the angular velocity against its target, and the contact timeline (the active set and
the QP status over time). ``python -m rotation_control.recording.layout`` writes the file.
"""
import json

from rotation_control.resources import share_dir

LAYOUT_FILE = 'config/foxglove/rotation_control.json'


def build():
    """The layout as a ``foxglove.layouts.Layout``."""
    import foxglove.layouts as fl

    def series(path, label):
        return fl.PlotSeries(value=path, label=label, timestamp_method='headerStamp')

    scene = fl.ThreeDeePanel(title='scene (odom)', config=fl.ThreeDeeConfig(
        follow_tf='base_link', fixed_frame='odom', follow_mode='follow-position',
        layers={'grid': fl.BaseRendererGridLayerSettings(),
                'robot': fl.BaseRendererUrdfLayerSettings(source_type='topic',
                                                          topic='/robot_description')},
        topics={'/contact_markers': fl.BaseRendererRosMarkerTopicSettings(visible=True)}))
    excursion = fl.PlotPanel(title='excursion phi vs target [rad]', config=fl.PlotConfig(paths=[
        series('/rotation_indices/excursion.vector.y', 'phi_y'),
        series('/rotation_targets/excursion.vector.y', 'phi_y target'),
        series('/rotation_indices/excursion.vector.x', 'phi_x'),
        series('/rotation_indices/excursion.vector.z', 'phi_z')]))
    omega = fl.PlotPanel(title='angular velocity omega vs target [rad/s]', config=fl.PlotConfig(
        paths=[series('/rotation_indices/angular_velocity.vector.y', 'omega_y'),
               series('/rotation_targets/angular_velocity.vector.y', 'omega_y target'),
               series('/rotation_indices/angular_momentum.vector.y', 'H_y [kg m^2/s]'),
               series('/rotation_targets/angular_momentum.vector.y', 'H_y target')]))
    contacts = fl.StateTransitionsPanel(title='contact timeline', config=fl.StateTransitionsConfig(
        paths=[fl.StateTransitionsSeries(value='/active_contacts.data', label='active set'),
               fl.StateTransitionsSeries(value='/wbc_controller/qp_status.level',
                                         label='QP (0 ok, 2 failed)')]))
    right = fl.SplitContainer(direction='column', items=[
        fl.SplitItem(proportion=1, content=excursion), fl.SplitItem(proportion=1, content=omega),
        fl.SplitItem(proportion=1, content=contacts)])
    return fl.Layout(content=fl.SplitContainer(direction='row', items=[
        fl.SplitItem(proportion=3, content=scene), fl.SplitItem(proportion=2, content=right)]))


def text():
    """The layout file's text (JSON, sorted keys, one trailing newline)."""
    return json.dumps(json.loads(build().to_json()), indent=2, sort_keys=True) + '\n'


def topics_used(layout_json):
    """Every topic a layout's panels read (the part of each path before its first field)."""
    out = set()

    def walk(node):
        if isinstance(node, dict):
            for key, value in node.items():
                if key in ('value', 'topic') and isinstance(value, str) and value.startswith('/'):
                    out.add(value.split('.', 1)[0])
                elif key == 'topics' and isinstance(value, dict):
                    out.update(value)
                walk(value)
        elif isinstance(node, list):
            for item in node:
                walk(item)
    walk(layout_json)
    return out


if __name__ == '__main__':
    path = share_dir() / LAYOUT_FILE
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text())
    print(path)
