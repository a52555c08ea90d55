# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The servo bus configuration (``config/servos.yaml``): port, baud rate and one entry per joint.

Joints are keyed by name; each has `id`, `model` (a key of dynamixel_models.yaml),
`direction` (+1/-1), `offset` [rad] and `operating_mode` (current or current_based_position),
and optionally `position_limits: [min, max]` [rad]. The optional `driver:` map tunes fault
handling (see :class:`DriverSettings`).
"""
import math
from dataclasses import dataclass, field

from rotation_control.config_files import load_yaml
from rotation_control.errors import ConfigError, unknown_choice
from rotation_control.servo.control_table import (BAUD_RATES, DEFAULT_BAUDRATE, OperatingMode,
                                                  load_models, model)

MODES = {'current': OperatingMode.CURRENT,
         'current_based_position': OperatingMode.CURRENT_BASED_POSITION}
SAFE_STATES = ('torque_off', 'hold')
MIN_ID, MAX_ID = 0, 252          # Protocol 2.0: 253 is reserved, 254 broadcast
DEFAULT_PORT = '/dev/ttyUSB0'    # where the servo config names no `port`


@dataclass(frozen=True)
class JointServo:
    """One joint's servo: bus `id`, `model` (ServoModel), `direction`, `offset` [rad], `mode`."""

    name: str
    id: int
    model: object
    direction: int
    offset: float
    mode: OperatingMode
    position_limits: tuple = (-math.inf, math.inf)

    @property
    def max_torque(self):
        """Largest joint torque a command may ask for [N·m]: the stall torque (URDF effort)."""
        return self.model.stall_torque


@dataclass(frozen=True)
class DriverSettings:
    """Fault handling of the driver.

    `retries`: extra attempts of a failed transfer within one tick; `fault_ticks`: consecutive
    failed ticks before the safe state; `safe_state`: 'torque_off' or 'hold' (current-based
    position at the last good position); `hardware_error_period`: ticks between Hardware Error
    Status reads; `timeout` [s]: reply timeout of one transfer; `latency_timer_max` [ms];
    `warn_window` [s] and `warn_retries`: the driver's level is WARN for `warn_window` after a
    failed tick or a refused command, and while more than `warn_retries` transfers needed a
    retry within the last `warn_window` (a single retried transfer is counted, not a warning).
    """

    retries: int = 2
    fault_ticks: int = 5
    safe_state: str = 'torque_off'
    hardware_error_period: int = 10
    timeout: float = 0.04   # s: docs/design/servo_bus.md says how it was chosen
    latency_timer_max: float = 1.0
    reconnect_period: int = 50
    warn_window: float = 10.0
    warn_retries: int = 3


@dataclass(frozen=True)
class BusConfig:
    """The whole bus: `port`, `baudrate` [bit/s], joints in file order, driver settings."""

    port: str
    baudrate: int
    joints: tuple
    driver: DriverSettings = field(default_factory=DriverSettings)

    @property
    def joint_names(self):
        """Joint names in configuration order."""
        return tuple(j.name for j in self.joints)

    def by_id(self):
        """{bus ID: JointServo}."""
        return {j.id: j for j in self.joints}


def _joint(name, entry, models, where):
    try:
        mode_name = entry.get('operating_mode', 'current')
        if mode_name not in MODES:
            raise unknown_choice('operating_mode', mode_name, MODES, where)
        direction = int(entry.get('direction', 1))
        if direction not in (1, -1):
            raise ConfigError(f"joint '{name}' in {where}: direction must be 1 or -1")
        limits = tuple(float(x) for x in entry.get('position_limits', (-math.inf, math.inf)))
        from rotation_control.validation import number
        servo_id = number(entry['id'], f"joint '{name}' in {where}: id", integer=True,
                          minimum=MIN_ID, maximum=MAX_ID, hint='Protocol 2.0: 253 is reserved, 254 '
                          'is broadcast')
        return JointServo(name, servo_id, model(entry['model'], models), direction,
                          float(entry.get('offset', 0.0)), MODES[mode_name], limits)
    except KeyError as exc:
        raise ConfigError(f"joint '{name}' in {where} lacks the field {exc}") from exc


def load_bus_config(path='servos.yaml', models=None, port=None, baudrate=None):
    """Read and validate the servo config; return a :class:`BusConfig`.

    `port` and `baudrate` [bit/s], when given, override the file's (e.g. from a launch
    parameter, or to point the driver at the emulator's link).
    """
    data, where = load_yaml(path)
    data = dict(data, **{k: v for k, v in (('port', port), ('baudrate', baudrate)) if v})
    where = str(where)
    models = models or load_models()
    joints = tuple(_joint(n, e, models, where) for n, e in data.get('joints', {}).items())
    ids = [j.id for j in joints]
    if len(set(ids)) != len(ids):
        twice = sorted({i for i in ids if ids.count(i) > 1})
        raise ConfigError(f'duplicate servo IDs in {where}: {twice} are each given to more than '
                          f'one joint; every joint needs its own ID in {MIN_ID}..{MAX_ID}')
    baud = int(data.get('baudrate', DEFAULT_BAUDRATE))
    if baud not in BAUD_RATES.values():
        raise unknown_choice('baudrate', baud, BAUD_RATES.values(), where)
    settings = dict(data.get('driver') or {})
    if settings.get('safe_state', 'torque_off') not in SAFE_STATES:
        raise unknown_choice('driver.safe_state', settings['safe_state'], SAFE_STATES, where)
    try:
        driver = DriverSettings(**settings)
    except TypeError as exc:
        raise ConfigError(f'bad driver settings in {where}: {exc}') from exc
    return BusConfig(str(data.get('port', DEFAULT_PORT)), baud, joints, driver)
