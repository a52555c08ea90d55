# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Input validation at the edge: every number, name and path a user gives, checked before work.

The CLI (``rotation-control run``, ``demo``, ``servo-emulator``, ``launch``) and the graph
launcher call these checks right after parsing, before any model is loaded, any file written or
any process started. Each check returns the value in its proper type or raises
:class:`BadInput` (a :class:`~rotation_control.errors.ConfigError`, so the CLI prints it as one
paragraph and exits 2) whose message names the input, what was given and what is valid.

Numbers are checked for type, finiteness and range; enumerations list their choices; output
paths are checked writable by creating (and removing) a probe file in their folder, since an
``os.access`` test says nothing for root or for read-only mounts. Robot configs are checked
field by field (:func:`check_robot_config`) before pinocchio sees the URDF, so a missing
``root_link`` or ``friction: slippery`` is named as such.
"""
import math
import os
import tempfile
from pathlib import Path

from rotation_control.errors import ConfigError

SEED_MAX = 2 ** 32 - 1          # numpy's legacy seed range
CONTROL_RATE_MAX = 10_000.0     # Hz: above this the control period is below MuJoCo's timestep


class BadInput(ConfigError):
    """A value given on a command line, a launch argument or a config file is invalid."""


def number(value, name, *, integer=False, minimum=None, maximum=None, above=None, unit='',
           hint=''):
    """`value` (a number or its text) as a float (int if `integer`), finite and in range.

    Args:
        value: what was given (str from a command line, or a parsed YAML value).
        name: how the user knows the input, e.g. ``--duration`` or ``control_rate``.
        integer: require an integer (``3`` or ``3.0``, not ``3.5``).
        minimum, maximum: inclusive bounds; above: exclusive lower bound.
        unit: unit text for the message, e.g. ``s`` or ``Hz``.
        hint: why the range is what it is, appended to the message.

    Raises:
        BadInput: naming `name`, the value and the valid range.
    """
    valid = _range_text(integer, minimum, maximum, above, unit) + (f' ({hint})' if hint else '')
    if isinstance(value, bool):
        raise BadInput(f'{name}: {value!r} is a boolean; expected {valid}')
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise BadInput(f'{name}: {value!r} is not a number; expected {valid}') from None
    if not math.isfinite(x):
        raise BadInput(f'{name}: {value!r} is not finite; expected {valid}')
    if integer:
        if x != int(x):
            raise BadInput(f'{name}: {value!r} is not an integer; expected {valid}')
        x = int(x)
    if ((minimum is not None and x < minimum) or (maximum is not None and x > maximum)
            or (above is not None and not x > above)):
        raise BadInput(f'{name}: {value!r} is out of range; expected {valid}')
    return x


def _range_text(integer, minimum, maximum, above, unit):
    kind = 'an integer' if integer else 'a finite number'
    parts = []
    if above is not None:
        parts.append(f'> {_fmt(above)}')
    if minimum is not None:
        parts.append(f'>= {_fmt(minimum)}')
    if maximum is not None:
        parts.append(f'<= {_fmt(maximum)}')
    text = kind + (' ' + ' and '.join(parts) if parts else '')
    return text + (f' [{unit}]' if unit else '')


def _fmt(x):
    return str(x) if isinstance(x, int) else f'{x:g}'


def choice(value, name, choices, kind='value'):
    """`value` if it is one of `choices`, else BadInput listing them (`kind`: what it names)."""
    if value not in choices:
        valid = ', '.join(str(c) for c in choices)
        raise BadInput(f"{name}: unknown {kind} '{value}'; valid choices: {valid}")
    return value


def boolean(value, name):
    """`value` (a bool or true/false/1/0/yes/no text) as a bool."""
    if isinstance(value, bool):
        return value
    text = str(value).strip().lower()
    if text in ('true', '1', 'yes', 'on'):
        return True
    if text in ('false', '0', 'no', 'off'):
        return False
    raise BadInput(f"{name}: {value!r} is not a boolean; valid: true, false")


def writable_file(path, name):
    """Path `path` can be written.

    Its folder exists or can be made, and a file can be created in it (tried, then removed).
    Returns the Path. Called before a run so a run is not lost for want of a place to save it.
    """
    path = Path(path)
    if path.is_dir():
        raise BadInput(f'{name}: {path} is a directory; give a file path')
    folder = path.parent
    try:
        folder.mkdir(parents=True, exist_ok=True)
        fd, probe = tempfile.mkstemp(prefix=f'.{path.name}.', suffix='.probe', dir=folder)
        os.close(fd)
        os.unlink(probe)
    except OSError as exc:
        raise BadInput(f'{name}: cannot write {path}: {exc.strerror or exc} ({folder}); give a '
                       'path in a writable folder') from None
    return path


def existing_folder(path, name):
    """The folder of `path` exists (for a link or socket made there); returns the Path."""
    path = Path(path)
    if not path.parent.is_dir():
        raise BadInput(f'{name}: the folder {path.parent} of {path} does not exist; create it '
                       'or give a path in an existing folder')
    return path


def config_file(name, label):
    """A config name (under config/) or a path that exists; returns the resolved path."""
    from rotation_control.resources import config_path
    path = Path(config_path(str(name)))
    if not path.is_file():
        folder = path.parent
        known = sorted(p.name for p in folder.glob('*.yaml')) if folder.is_dir() else []
        raise BadInput(f"{label}: no config file '{name}' ({path}); "
                       f"files in {folder}: {', '.join(known) or '(none)'}")
    return path


# -- robot configs --------------------------------------------------------------------------------
ROBOT_REQUIRED = {
    'urdf': 'the URDF file (a path, or a name under urdf/)',
    'root_link': 'the floating-base link of the URDF',
    'feet': 'links of the feet, by side',
}


def check_robot_config(config, where):
    """Check the fields of a parsed robot config (types, finite ranges) before it is built.

    Raises BadInput naming the file, the key and what it must be.
    """
    if not isinstance(config, dict):
        raise BadInput(f'{where}: a robot config is a mapping of keys, got '
                       f'{type(config).__name__}')
    for key, what in ROBOT_REQUIRED.items():
        if key not in config:
            raise BadInput(f"{where}: missing required key '{key}' ({what}); keys present: "
                           f"{', '.join(sorted(config)) or '(none)'}")
    for key in ('urdf', 'root_link'):
        if not isinstance(config[key], str) or not config[key].strip():
            raise BadInput(f"{where}: '{key}' must be a name (text), got {config[key]!r}")
    if 'friction' in config:
        number(config['friction'], f"{where}: friction (Coulomb coefficient mu)", minimum=0.0,
               maximum=10.0)
    feet = config['feet']
    if not isinstance(feet, dict) or not feet or not all(isinstance(v, str)
                                                         for v in feet.values()):
        raise BadInput(f"{where}: 'feet' must map sides to link names, e.g. "
                       f"{{left: l_foot, right: r_foot}}; got {feet!r}")
    for key in ('contacts', 'head_links', 'package_dirs'):
        value = config.get(key, [])
        if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
            raise BadInput(f"{where}: '{key}' must be a list of names, got {value!r}")
    behaviors = config.get('behaviors', {}) or {}
    if not isinstance(behaviors, dict) or not all(isinstance(v, dict) for v in behaviors.values()):
        raise BadInput(f"{where}: 'behaviors' must map behavior names to settings, e.g. "
                       f"{{forward_roll: {{controller: {{...}}}}}}; got {behaviors!r}")
    poses = config.get('poses', {}) or {}
    if not isinstance(poses, dict):
        raise BadInput(f"{where}: 'poses' must map pose names to {{joint: angle}}, got {poses!r}")
    for pose, angles in poses.items():
        if not isinstance(angles, dict):
            raise BadInput(f"{where}: pose '{pose}' must map joint names to angles [rad]")
        for joint, angle in angles.items():
            number(angle, f'{where}: poses.{pose}.{joint}', unit='rad')
    return config


def robot_config(name, label='--robot'):
    """Load and check the robot config `name`.

    A robot name (humanoid, hc1), a file under config/ or a path
    (:func:`rotation_control.resources.robot_config_path`); no URDF parsing yet. Returns (mapping,
    path).
    """
    from rotation_control.config_files import load_yaml
    from rotation_control.errors import ConfigError
    from rotation_control.resources import robot_config_path
    try:
        resolved = robot_config_path(name)
    except ConfigError as exc:
        raise BadInput(f'{label}: {exc}') from None
    data, path = load_yaml(resolved)
    return check_robot_config(data, path), path


# -- commands -----------------------------------------------------------------------------------
def check_run_arguments(args, outputs=()):
    """Check the arguments of ``rotation-control run``/``demo`` in place (typed values).

    `outputs`: (flag, path or None) pairs of files the run writes; each must be writable.
    Raises BadInput for the first bad one.
    """
    from rotation_control.behaviors import BEHAVIORS
    from rotation_control.sim import BACKENDS
    args.sim = choice(args.sim, '--sim', list(BACKENDS), 'simulator')
    args.behavior = choice(args.behavior, 'behavior', list(BEHAVIORS), 'behavior')
    args.control_rate = number(args.control_rate, '--control-rate', above=0.0,
                               maximum=CONTROL_RATE_MAX, unit='Hz')
    args.seed = number(args.seed, '--seed', integer=True, minimum=0, maximum=SEED_MAX)
    period = 1.0 / args.control_rate
    args.duration = number(args.duration, '--duration', minimum=period, maximum=1e6, unit='s',
                           hint=f'at least one control period at --control-rate '
                                f'{args.control_rate:g} Hz')
    robot_config(args.robot)
    for flag, path in outputs:
        if path is not None:
            writable_file(path, flag)
    return args


# -- launch arguments -----------------------------------------------------------------------------
ARGUMENT_KEYS = {'default', 'description', 'choices', 'min', 'max', 'above', 'kind', 'check'}
KINDS = ('number', 'integer', 'boolean', 'text', 'config', 'robot_config', 'path')


def launch_argument(name, value, spec, where):
    """Check launch argument `name` = `value` (YAML-typed) against its declaration `spec`.

    `spec` is the declaration in graph file `where`; return the value in its type.

    A declaration is ``{default, description}`` and optionally ``choices: [...]``, ``min``,
    ``max``, ``above`` (exclusive minimum), ``check`` (a `module:function` the graph calls after
    these checks, see launch_graph) and ``kind``: number, integer, boolean, text, config
    (a file under config/ or a path), robot_config (checked as :func:`check_robot_config`
    does), path (its folder must exist; '' allowed). Without ``kind`` it is the default's type.
    """
    label = f'launch argument {name} ({where})'
    extra = set(spec) - ARGUMENT_KEYS
    if extra:
        raise BadInput(f'{label}: unknown keys {sorted(extra)} in its declaration; keys: '
                       f"{', '.join(sorted(ARGUMENT_KEYS))}")
    kind = spec.get('kind') or _kind_of(spec.get('default'))
    choice(kind, f'{label}: kind', KINDS)
    if 'choices' in spec:
        value = choice(value, label, list(spec['choices']))
    if kind in ('number', 'integer'):
        value = number(value, label, integer=kind == 'integer', minimum=spec.get('min'),
                       maximum=spec.get('max'), above=spec.get('above'),
                       hint=spec.get('description', ''))
        if kind == 'number':
            value = float(value)
    elif kind == 'boolean':
        value = boolean(value, label)
    else:
        value = '' if value is None else value
        if not isinstance(value, str):
            value = str(value)
        if kind == 'config':
            config_file(value, label)
        elif kind == 'robot_config':
            robot_config(value, label)
        elif kind == 'path' and value:
            existing_folder(value, label)
    return value


def _kind_of(default):
    if isinstance(default, bool):
        return 'boolean'
    if isinstance(default, int):
        return 'integer'
    if isinstance(default, float):
        return 'number'
    return 'text'
