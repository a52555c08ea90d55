# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`rotation-control demo [--out DIR]`: the main job — a MuJoCo run with a video and a plot."""
from pathlib import Path

from rotation_control.cli.run import add_common_arguments, execute

DEMO_BEHAVIOR = 'forward_roll'


def register(sub):
    """Add the `demo` subcommand."""
    parser = sub.add_parser('demo', help='simulate the humanoid; write an MP4 and a PNG plot')
    parser.add_argument('--out', type=Path, default=Path('output/demo'), help='output folder')
    parser.add_argument('--duration', type=float, default=10.0, help='simulated time [s]')
    parser.add_argument('--behavior', default=DEMO_BEHAVIOR, help='behavior to show')
    add_common_arguments(parser)
    parser.set_defaults(func=main)


def main(args):
    """Run the demo behavior and print where the video, plot and log are."""
    from rotation_control.validation import check_run_arguments
    out = args.out
    check_run_arguments(args, outputs=(('--out', out / f'{args.behavior}.npz'),))
    out.mkdir(parents=True, exist_ok=True)
    paths = {'video': out / f'{args.behavior}.mp4', 'plot': out / f'{args.behavior}_indices.png',
             'log': out / f'{args.behavior}.npz'}
    _, figures = execute(args, video=paths['video'], log=paths['log'], plot=paths['plot'])
    print(f"demo: {args.behavior} in {args.sim}, {figures['duration_s']:.2f} s simulated")
    for kind, path in paths.items():
        print(f'{kind}: {path.resolve()}')
    return 0
