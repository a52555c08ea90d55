# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The `rotation-control` command: one process running the core for demos, runs and benchmarks.

Each subcommand is a module of this package with a ``register(subparsers)`` function that adds its
parser and sets ``func``; they are found by name, so adding a command is adding a file.
"""
import argparse
import importlib
import pkgutil
import sys

from rotation_control.errors import RotationControlError

EXIT_BAD_INPUT = 2


class Parser(argparse.ArgumentParser):
    """argparse with its errors as one paragraph (no usage block), exit 2 (subparsers too)."""

    def error(self, message):
        """Exit 2 with `message` on one line and a pointer to --help."""
        message = ' '.join(message.split())
        self.exit(EXIT_BAD_INPUT, f'{self.prog}: error: {message}; see {self.prog} --help\n')


def build_parser():
    """Return the argument parser with every subcommand registered."""
    parser = Parser(
        prog='rotation-control',
        description='Rotation-index control of a Dynamixel humanoid: demos, runs, benchmarks.')
    sub = parser.add_subparsers(dest='command', metavar='COMMAND', required=True)
    for info in sorted(pkgutil.iter_modules(__path__), key=lambda i: i.name):
        if info.name.startswith('_'):
            continue
        module = importlib.import_module(f'{__name__}.{info.name}')
        module.register(sub)
    return parser


def main(argv=None):
    """Entry point; returns the process exit code (2 for bad input, with a one-paragraph error)."""
    from rotation_control.ros_env import apply_local_defaults
    apply_local_defaults()
    args = build_parser().parse_args(argv)
    try:
        return args.func(args) or 0
    except RotationControlError as exc:
        message = ' '.join(str(exc).split())  # one paragraph, whatever the cause embedded
        print(f'rotation-control {args.command}: error: {message}', file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt as exc:   # rotation_control.interrupts.Interrupted names the signal
        print(f"rotation-control {args.command}: interrupted ({getattr(exc, 'signame', 'SIGINT')})",
              file=sys.stderr)
        return getattr(exc, 'exit_code', 130)


if __name__ == '__main__':
    sys.exit(main())
