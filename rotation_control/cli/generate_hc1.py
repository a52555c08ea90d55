# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`rotation-control generate-hc1 [--height M] [--mass KG] [--out PATH]`: write HC-1's URDF.

HC-1, the human-scale character, is generated from a stature and a body mass by
:mod:`rotation_control.model.hc1_generator` (de Leva 1996 segment parameters, AAOS joint ranges,
DeepMimic torque limits; config/hc1_body.yaml). The committed urdf/hc1.urdf is the output for
the defaults; a different size is a new URDF and a robot config naming it (docs/robots.md).
"""
from pathlib import Path

from rotation_control.errors import ConfigError


def register(sub):
    """Add the `generate-hc1` subcommand."""
    from rotation_control.model.hc1_generator import DEFAULT_HEIGHT, DEFAULT_MASS
    parser = sub.add_parser('generate-hc1', help="write HC-1's URDF for a height and a mass")
    parser.add_argument('--height', type=float, default=DEFAULT_HEIGHT, help='standing height [m]')
    parser.add_argument('--mass', type=float, default=DEFAULT_MASS, help='body mass [kg]')
    parser.add_argument('--out', type=Path, default=None,
                        help="URDF to write (default: the package's urdf/hc1.urdf)")
    parser.set_defaults(func=main)


def main(args):
    """Validate the size, generate and write the URDF; print where it went."""
    from rotation_control.model.hc1_generator import generate_urdf
    from rotation_control.resources import share_dir
    if not (0.5 <= args.height <= 2.5):
        raise ConfigError(f'--height {args.height} m is outside 0.5-2.5 m, the range of statures '
                          'the anthropometric proportions (de Leva 1996, adults) stand for')
    if not (10.0 <= args.mass <= 300.0):
        raise ConfigError(f'--mass {args.mass} kg is outside 10-300 kg; give the body mass in kg')
    out = args.out if args.out is not None else share_dir() / 'urdf' / 'hc1.urdf'
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(generate_urdf(args.height, args.mass))
    print(f'HC-1 URDF ({args.height:g} m, {args.mass:g} kg): {out.resolve()}')
    return 0
