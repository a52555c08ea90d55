# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`rotation-control servo-emulator`: a Protocol 2.0 servo bus on a pseudo-terminal.

Serves the servos of a servo config (IDs, models, the X-series control table) on a pty linked at
``--link``, so the driver (or any dynamixel-sdk program) opens it like ``/dev/ttyUSB0``. With
``--physics mujoco`` the servos drive the simulated humanoid: goal currents become joint torques
and present position, velocity and current come from the simulation, one control period per bus
write of the goals (the driver's per-tick command). The simulated robot starts at rest in
``--pose`` (default ``stand``) on the ground; ``--stats PATH`` records it (CM, base pose,
contacts, torques, servos with torque on) after every step, as JSON lines. ``--fault`` injects
faults after ``--fault-after`` seconds, e.g. ``drop:5``, ``corrupt:3@12``, ``overload@4``,
``overheating@4:persistent``, ``vanish:2.0``.
"""
import re
import time

from rotation_control.errors import ConfigError
from rotation_control.servo.config import load_bus_config
from rotation_control.servo.control_table import FAULT_NAMES
from rotation_control.servo.emulator import ServoBus
from rotation_control.servo.emulator_stats import RecordingPhysics
from rotation_control.servo.physics import make_physics
from rotation_control.servo.pty_link import PtyLink
from rotation_control.sim.backend_interface import DEFAULT_CONTROL_DT

FAULT_SPEC = re.compile(r'^(?P<kind>[a-z_]+)(:(?P<arg>[0-9.]+))?(@(?P<id>[0-9]+))?'
                        r'(:(?P<option>persistent))?$')
FAULT_HELP = ('drop:N[@ID], corrupt:N[@ID], KIND@ID[:persistent] with KIND one of '
              + ', '.join(FAULT_NAMES) + ', vanish:SECONDS, clear[@ID] (the persistent errors '
              'go away: the next reboot clears them)')


def register(sub):
    """Add the `servo-emulator` subcommand."""
    parser = sub.add_parser('servo-emulator', help='emulate the Dynamixel servo bus on a pty')
    parser.add_argument('--config', default='servos.yaml',
                        help='servo config (default: %(default)s)')
    parser.add_argument('--link', required=True, help='path to link the pty at, e.g. /tmp/ttyDXL')
    parser.add_argument('--physics', choices=['static', 'mujoco', 'lcp'], default='static',
                        help='what moves the joints (default: static, joints held still)')
    parser.add_argument('--control-dt', type=float, default=DEFAULT_CONTROL_DT,
                        help='simulated time per command write, the controller period [s] '
                             '(default: %(default).4g)')
    parser.add_argument('--robot', default='humanoid.yaml',
                        help='robot config the physics simulates (config/ name or path)')
    parser.add_argument('--pose', default='stand',
                        help='pose of the robot config the simulated robot starts in, standing '
                             'at rest on the ground (default: %(default)s)')
    parser.add_argument('--stats', default=None, metavar='PATH',
                        help='with a simulator: append the simulated state (CM, base pose, '
                             'contacts, torques, servos with torque on) after every step to this '
                             'JSON-lines file')
    parser.add_argument('--fault', action='append', default=[], metavar='SPEC', help=FAULT_HELP)
    parser.add_argument('--fault-file', default=None, metavar='PATH',
                        help='also inject the fault of every line appended to this file while '
                             'serving (a test drives faults one after another so)')
    parser.add_argument('--fault-after', type=float, default=0.0, metavar='SECONDS',
                        help='inject the faults this long after start (default: 0)')
    parser.add_argument('--pace', action='store_true',
                        help='hold replies for the wire time at the line baud rate')
    parser.add_argument('--realtime-priority', type=int, default=0, metavar='N',
                        help='serve at SCHED_FIFO priority N (1-99), as servos whose own '
                             'microcontrollers no host load slows; 0 (default): normal')
    parser.add_argument('--firmware', type=int, default=None, help='firmware version to report')
    parser.add_argument('--duration', type=float, default=None,
                        help='stop after this many seconds (default: until Ctrl-C)')
    parser.set_defaults(func=run)


def parse_fault(spec, ids=None):
    """Return a function(bus, link) injecting the fault `spec` (see FAULT_HELP).

    `ids`: the configured servo IDs; a spec naming another ID is refused here, at parse time,
    not when it is injected. Raises ConfigError naming the spec, the problem and the forms.
    """
    from rotation_control.validation import number
    match = FAULT_SPEC.match(spec)
    if match:
        kind, arg, where, option = match.group('kind', 'arg', 'id', 'option')
        servo_id = int(where) if where else None
        if servo_id is not None and ids is not None and servo_id not in ids:
            raise ConfigError(f"--fault '{spec}' names servo {servo_id}, which is not on the bus; "
                              f"configured IDs: {', '.join(str(i) for i in sorted(ids))}")
        if kind in ('drop', 'corrupt') and not option:
            count = number(arg or 1, f"--fault '{spec}': count", integer=True, minimum=1,
                           maximum=10 ** 6)
            method = 'drop_replies' if kind == 'drop' else 'corrupt_replies'
            return lambda bus, link: getattr(bus, method)(count, servo_id)
        if kind == 'vanish' and servo_id is None and not option:
            seconds = number(arg or 1.0, f"--fault '{spec}': seconds", above=0.0, maximum=3600,
                             unit='s')
            return lambda bus, link: (link.vanish(), time.sleep(seconds), link.restore())
        if kind in FAULT_NAMES and servo_id is not None and arg is None:
            return lambda bus, link: bus.hardware_error(servo_id, kind, bool(option))
        if kind == 'clear' and arg is None and not option:
            return lambda bus, link: bus.clear_persistent_errors(servo_id)
    raise ConfigError(f"bad --fault '{spec}'; use {FAULT_HELP}")


def check_arguments(args):
    """Check numbers and paths before the bus is built (one-paragraph errors, exit 2)."""
    from rotation_control.validation import existing_folder, number, writable_file
    args.control_dt = number(args.control_dt, '--control-dt', above=0.0, maximum=1.0, unit='s')
    args.fault_after = number(args.fault_after, '--fault-after', minimum=0.0, maximum=1e6,
                              unit='s')
    if args.duration is not None:
        args.duration = number(args.duration, '--duration', above=0.0, unit='s')
    args.realtime_priority = number(args.realtime_priority, '--realtime-priority', integer=True,
                                    minimum=0, maximum=99)
    if args.firmware is not None:
        args.firmware = number(args.firmware, '--firmware', integer=True, minimum=0, maximum=255)
    existing_folder(args.link, '--link')
    if args.stats:
        writable_file(args.stats, '--stats')
    if args.fault_file:
        existing_folder(args.fault_file, '--fault-file')


def run(args):
    """Serve until Ctrl-C (or --duration); return the exit code (0 after Ctrl-C too).

    SIGINT and SIGTERM stop it even when its parent left them ignored or blocked (a child
    inherits both; the bring-up test's emulator once hung at exit so). SIGUSR1 prints every
    thread's stack to stderr (faulthandler), where stderr is a file.
    """
    import faulthandler
    import io
    import signal
    check_arguments(args)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT, signal.SIGTERM})
    signal.signal(signal.SIGINT, signal.default_int_handler)
    signal.signal(signal.SIGTERM, signal.default_int_handler)
    signal.signal(signal.SIGHUP, signal.default_int_handler)   # a closed terminal: stop cleanly
    try:
        faulthandler.register(signal.SIGUSR1, all_threads=True)
    except (AttributeError, ValueError, io.UnsupportedOperation):   # stderr is not a file
        pass
    config = load_bus_config(args.config)
    ids = {j.id for j in config.joints}
    faults = [parse_fault(spec, ids) for spec in args.fault]
    physics = make_physics(args.physics, config.joint_names, args.control_dt,
                           robot_config=args.robot, pose=args.pose)
    bus = ServoBus.from_config(config, physics, args.firmware)
    if args.stats:
        if not hasattr(physics, 'snapshot'):
            raise ConfigError('--stats needs a simulator: --physics mujoco or lcp')
        bus.physics = RecordingPhysics(physics, args.stats, lambda: sum(
            s.get('torque_enable') for s in bus.servos.values()))
    # before the serving thread starts, so that it and every other thread inherit it: a thread at
    # normal priority that a load preempts while it holds the GIL would stall the serving one
    from rotation_control.realtime_priority import set_fifo
    problem = set_fifo(args.realtime_priority)
    if problem:
        print(f'servo-emulator: {problem}', flush=True)
    with PtyLink(bus, args.link, pace=args.pace) as link:
        fifo = f', SCHED_FIFO {args.realtime_priority}' if args.realtime_priority and not problem \
            else ''
        print(f'servo-emulator: {len(bus.servos)} servos (IDs {min(bus.servos)}-'
              f'{max(bus.servos)}) at {config.baudrate} bit/s on {link.path}, physics '
              f'{args.physics}{fifo}; Ctrl-C to stop', flush=True)
        try:
            _serve(args, faults, bus, link)
        except KeyboardInterrupt:   # Ctrl-C is how it is meant to stop
            pass
        print(f'servo-emulator: served {bus.packets_received} packets, '
              f'{link.parser.corrupt} corrupt requests, {sum(bus.refused.values())} writes '
              f'refused {dict(bus.refused)}', flush=True)
    if args.stats:
        bus.physics.close()
    return 0


def _serve(args, faults, bus, link):
    from rotation_control.heap_freeze import HeapFreeze
    frozen = HeapFreeze()   # a full collection would hold a reply back for tens of ms
    start = time.monotonic()
    injected = not faults
    fault_file = FaultFile(args.fault_file, set(bus.servos)) if args.fault_file else None
    while args.duration is None or time.monotonic() - start < args.duration:
        if not injected and time.monotonic() - start >= args.fault_after:
            for fault in faults:
                fault(bus, link)
            injected = True
            print(f'servo-emulator: injected {", ".join(args.fault)}', flush=True)
        if fault_file is not None:
            fault_file.poll(bus, link)
        frozen.poll()
        time.sleep(0.05)


class FaultFile:
    """Fault specs appended to a file while the emulator serves, injected as they come.

    A bad line is reported (one line on stdout) and skipped; the emulator keeps serving.
    """

    def __init__(self, path, ids):
        self.path, self.ids, self.offset = path, ids, 0

    def poll(self, bus, link):
        """Inject the faults of the complete lines added since the last call."""
        try:
            with open(self.path, 'rb') as f:
                f.seek(self.offset)
                text = f.read()
        except FileNotFoundError:
            return
        complete = text[:text.rfind(b'\n') + 1]
        self.offset += len(complete)
        for line in complete.decode(errors='replace').splitlines():
            spec = line.strip()
            if not spec:
                continue
            try:
                fault = parse_fault(spec, self.ids)
            except ConfigError as exc:
                print(f'servo-emulator: fault file: {exc}', flush=True)
                continue
            print(f'servo-emulator: injecting {spec}', flush=True)
            fault(bus, link)
            print(f'servo-emulator: injected {spec}', flush=True)
