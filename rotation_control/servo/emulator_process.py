# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The emulator in a child process, driven through a pipe: what tests and benchmarks use.

A separate process keeps the emulator's timing free of the caller's GIL (the SDK polls the port in
a busy loop). Every call first lets the emulator finish the bytes already sent to it, so a test
sees the effect of a Sync Write (which has no reply) as soon as the driver returns.
:meth:`EmulatorProcess.call` runs a method of the child's bus, link, physics or one servo and
returns its (picklable) result, e.g. ``emu.call('bus', 'drop_replies', 2)`` or ``emu.call('servo',
'get', 'torque_enable', servo_id=3)``.
"""
import multiprocessing
import traceback

from rotation_control.errors import ServoError


def _serve(conn, options):
    from rotation_control.servo.config import load_bus_config
    from rotation_control.servo.emulator import ServoBus
    from rotation_control.servo.physics import make_physics
    from rotation_control.servo.pty_link import PtyLink
    try:
        config = load_bus_config(options['config'])
        physics = make_physics(options.get('physics'), config.joint_names,
                               options.get('control_dt'),
                               robot_config=options.get('robot', 'humanoid.yaml'),
                               pose=options.get('pose', 'stand'))
        bus = ServoBus.from_config(config, physics, options.get('firmware'))
        for servo in bus.servos.values():
            if options.get('return_delay') is not None:
                servo.set('return_delay_time', options['return_delay'])
        from rotation_control.heap_freeze import HeapFreeze
        HeapFreeze(settle=(), collect=True)   # no full collection holding a reply back
        link = PtyLink(bus, options['link'], pace=options.get('pace', False)).start()
    except Exception as exc:          # report any set-up failure to the parent, then exit
        conn.send(('error', f'{type(exc).__name__}: {exc}'))
        return
    conn.send(('ok', link.path))
    targets = {'bus': bus, 'link': link, 'physics': physics}
    while True:
        try:
            request = conn.recv()
        except EOFError:              # the parent went away
            request = None
        if request is None:
            break
        target, method, args, kwargs = request
        try:
            link.settle()
            obj = bus.servos[kwargs.pop('servo_id')] if target == 'servo' else targets[target]
            with bus.lock:
                attr = getattr(obj, method)
                conn.send(('ok', attr(*args, **kwargs) if callable(attr) else attr))
        except Exception:
            conn.send(('error', traceback.format_exc(limit=3)))
    link.stop()
    try:
        conn.send(('ok', None))
    except (BrokenPipeError, OSError):
        pass


class EmulatorProcess:
    """An emulated bus for `config` (servos.yaml path) served at `link` by a child process.

    `physics`: 'static' (default), 'mujoco' or 'lcp', stepped `control_dt` [s] per Sync Write,
    simulating the robot config `robot` (default humanoid.yaml) from its `pose` (default stand);
    `pace`: emulate wire time at the line's baud;
    `firmware`: firmware version the servos report; `return_delay`: Return Delay Time [2 µs]
    to start with (the servos' default is 250, i.e. 500 µs).
    """

    def __init__(self, config, link, **options):
        self.options = dict(options, config=str(config), link=str(link))
        self.process = None
        self.conn = None
        self.path = None

    def start(self, timeout=60.0):
        """Start the child and wait until its pty is served.

        A JIT-compiled simulator may take a while to warm up.
        """
        ctx = multiprocessing.get_context('fork')
        self.conn, child = ctx.Pipe()
        self.process = ctx.Process(target=_serve, args=(child, self.options), daemon=True)
        self.process.start()
        if not self.conn.poll(timeout):
            self.stop()
            raise ServoError(f'servo emulator did not start within {timeout} s')
        status, value = self.conn.recv()
        if status != 'ok':
            self.stop()
            raise ServoError(f'servo emulator failed to start: {value}')
        self.path = value
        return self

    def call(self, target, method, *args, **kwargs):
        """Run ``target.method(*args, **kwargs)`` in the child.

        `target` is 'bus', 'link', 'physics' or 'servo' (with ``servo_id=``); return its result (or
        the attribute's value, if it is not callable) or raise ServoError with the child's
        traceback.
        """
        self.conn.send((target, method, args, kwargs))
        status, value = self.conn.recv()
        if status != 'ok':
            raise ServoError(f'emulator call {target}.{method} failed:\n{value}')
        return value

    def stop(self):
        """Stop the child (its pty and link go away)."""
        if self.process is None:
            return
        try:
            if self.process.is_alive():
                self.conn.send(None)
                if self.conn.poll(5.0):
                    self.conn.recv()
        except (BrokenPipeError, EOFError, OSError):
            pass
        self.process.join(timeout=5.0)
        if self.process.is_alive():
            self.process.terminate()
            self.process.join()
        self.process = None

    def __enter__(self):
        return self.start()

    def __exit__(self, *exc):
        self.stop()
