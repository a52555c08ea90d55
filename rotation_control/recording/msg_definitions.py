# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Complete ROS 2 message definitions (``ros2msg``), as rosbag2 stores them in an MCAP schema.

A schema's text is the type's own ``.msg`` file followed by every type it uses, recursively,
each after a line of 80 ``=`` and a line ``MSG: pkg/msg/Type`` (rosbag2's
``docs/message_definition_encoding.md``). The ``.msg`` files are read from the installed
message packages (``<prefix>/share/<pkg>/msg/<Type>.msg`` of every prefix on
``AMENT_PREFIX_PATH``, and of this Python's prefix, where the PyPI ROS 2 wheels put them), so a
recording carries the definitions of the messages the graph itself sends.
"""
import os
import re
import sys
from functools import lru_cache
from pathlib import Path

from rotation_control.errors import ConfigError

DELIMITER = '=' * 80
PRIMITIVES = {'bool', 'byte', 'char', 'float32', 'float64', 'int8', 'uint8', 'int16', 'uint16',
              'int32', 'uint32', 'int64', 'uint64', 'string', 'wstring'}
_FIELD = re.compile(r'^\s*([A-Za-z][\w/]*)(?:<=\d+)?(\[[^\]]*\])?\s+\w+')


def _prefixes():
    out = [Path(p) for p in os.environ.get('AMENT_PREFIX_PATH', '').split(os.pathsep) if p]
    out.append(Path(sys.prefix))
    return out


@lru_cache(maxsize=None)
def msg_file(package, name):
    """Path of ``package``'s ``msg/<name>.msg`` among the installed prefixes.

    Raises:
        ConfigError: no installed package has it (naming where it looked).
    """
    looked = []
    for prefix in _prefixes():
        path = prefix / 'share' / package / 'msg' / f'{name}.msg'
        looked.append(str(path))
        if path.is_file():
            return path
    raise ConfigError(f"message definition {package}/msg/{name} not found (looked in "
                      f"{', '.join(looked)}); install the {package} message package")


def split_type(msg_type):
    """('pkg', 'Type') of 'pkg/msg/Type' or 'pkg/Type'."""
    parts = msg_type.split('/')
    if len(parts) == 3 and parts[1] == 'msg':
        return parts[0], parts[2]
    if len(parts) == 2:
        return parts[0], parts[1]
    raise ConfigError(f"'{msg_type}' is not a message type name (pkg/msg/Type)")


def dependencies(package, text):
    """The message types (pkg, Type) the fields of `text` (a .msg of `package`) use, in order.

    Constants (``int32 ARROW=0``) are always of a primitive type, so they add nothing.
    """
    out = []
    for line in text.splitlines():
        line = line.split('#', 1)[0]
        match = _FIELD.match(line)
        if not match:
            continue
        base = match.group(1)
        if base in PRIMITIVES:
            continue
        if base == 'Header':
            dep = ('std_msgs', 'Header')
        elif '/' in base:
            dep = split_type(base)
        else:
            dep = (package, base)
        if dep not in out:
            out.append(dep)
    return out


@lru_cache(maxsize=None)
def full_definition(msg_type):
    """The complete ``ros2msg`` text of `msg_type` ('pkg/msg/Type'), dependencies included."""
    package, name = split_type(msg_type)
    text = msg_file(package, name).read_text()
    parts, seen, queue = [text.rstrip('\n')], {(package, name)}, dependencies(package, text)
    while queue:
        dep = queue.pop(0)
        if dep in seen:
            continue
        seen.add(dep)
        dep_text = msg_file(*dep).read_text()
        parts.append(f'{DELIMITER}\nMSG: {dep[0]}/msg/{dep[1]}\n{dep_text.rstrip(chr(10))}')
        queue.extend(d for d in dependencies(dep[0], dep_text) if d not in seen)
    return '\n'.join(parts) + '\n'
