# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`rotation-control selftest --faults`: the fault and bad-input cases, and the tests showing them.

Prints the table of :mod:`rotation_control.fault_table` (the same as docs/reliability.md):
each case, what the stack does, and the automated test that checks it.
"""


def register(sub):
    """Add the `selftest` subcommand."""
    parser = sub.add_parser('selftest', help='list the fault and bad-input cases and their tests')
    parser.add_argument('--faults', action='store_true',
                        help='print the table of fault and bad-input cases (case, expected '
                             'outcome, test)')
    parser.set_defaults(func=main)


def main(args):
    """Print the table; without --faults, say what there is."""
    from rotation_control.fault_table import CASES, table
    if not args.faults:
        print(f'selftest: {len(CASES)} fault and bad-input cases; print them with --faults')
        return 0
    print(table())
    return 0
