# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""The X-series (XM430/XM540, Protocol 2.0) control table as data, and the servo models.

Addresses, sizes, access and units are the ROBOTIS e-Manual's control tables of XM430-W350 and
XM540-W270 (identical for the items listed). Model facts (model number, torque constant, current
unit and limit, firmware) come from ``config/dynamixel_models.yaml``.
"""
import enum
from dataclasses import dataclass

from rotation_control.config_files import load_yaml
from rotation_control.errors import ConfigError, unknown_choice


@dataclass(frozen=True)
class Item:
    """One control-table entry.

    `address`, `size` in bytes, `access` 'R' or 'RW', `initial` value, `signed`, `unit` (as the
    e-Manual gives it, or '') and `eeprom` (writable only with torque off).
    """

    name: str
    address: int
    size: int
    access: str
    initial: int = 0
    signed: bool = False
    unit: str = ''
    eeprom: bool = False


def _eeprom(name, address, size, access, initial=0, signed=False, unit=''):
    return Item(name, address, size, access, initial, signed, unit, eeprom=True)


ITEMS = (
    _eeprom('model_number', 0, 2, 'R'),
    _eeprom('model_information', 2, 4, 'R'),
    _eeprom('firmware_version', 6, 1, 'R'),
    _eeprom('id', 7, 1, 'RW', 1),
    _eeprom('baud_rate', 8, 1, 'RW', 1),
    _eeprom('return_delay_time', 9, 1, 'RW', 250, unit='2 us'),
    _eeprom('drive_mode', 10, 1, 'RW', 0),
    _eeprom('operating_mode', 11, 1, 'RW', 3),
    _eeprom('secondary_id', 12, 1, 'RW', 255),
    _eeprom('protocol_type', 13, 1, 'RW', 2),
    _eeprom('homing_offset', 20, 4, 'RW', 0, True, 'pulse'),
    _eeprom('moving_threshold', 24, 4, 'RW', 10, unit='0.229 rev/min'),
    _eeprom('temperature_limit', 31, 1, 'RW', 80, unit='degC'),
    _eeprom('max_voltage_limit', 32, 2, 'RW', 160, unit='0.1 V'),
    _eeprom('min_voltage_limit', 34, 2, 'RW', 95, unit='0.1 V'),
    _eeprom('pwm_limit', 36, 2, 'RW', 885, unit='0.113 %'),
    _eeprom('current_limit', 38, 2, 'RW', 1193, unit='current unit'),
    _eeprom('acceleration_limit', 40, 4, 'RW', 32767),
    _eeprom('velocity_limit', 44, 4, 'RW', 350, unit='0.229 rev/min'),
    _eeprom('max_position_limit', 48, 4, 'RW', 4095, unit='pulse'),
    _eeprom('min_position_limit', 52, 4, 'RW', 0, unit='pulse'),
    _eeprom('shutdown', 63, 1, 'RW', 52),
    Item('torque_enable', 64, 1, 'RW'),
    Item('led', 65, 1, 'RW'),
    Item('status_return_level', 68, 1, 'RW', 2),
    Item('registered_instruction', 69, 1, 'R'),
    Item('hardware_error_status', 70, 1, 'R'),
    Item('velocity_i_gain', 76, 2, 'RW', 1920),
    Item('velocity_p_gain', 78, 2, 'RW', 100),
    Item('position_d_gain', 80, 2, 'RW', 0),
    Item('position_i_gain', 82, 2, 'RW', 0),
    Item('position_p_gain', 84, 2, 'RW', 800),
    Item('feedforward_2nd_gain', 88, 2, 'RW'),
    Item('feedforward_1st_gain', 90, 2, 'RW'),
    Item('bus_watchdog', 98, 1, 'RW', unit='20 ms'),
    Item('goal_pwm', 100, 2, 'RW', 0, True, '0.113 %'),
    Item('goal_current', 102, 2, 'RW', 0, True, 'current unit'),
    Item('goal_velocity', 104, 4, 'RW', 0, True, '0.229 rev/min'),
    Item('profile_acceleration', 108, 4, 'RW'),
    Item('profile_velocity', 112, 4, 'RW'),
    Item('goal_position', 116, 4, 'RW', 2048, True, 'pulse'),
    Item('realtime_tick', 120, 2, 'R', unit='ms'),
    Item('moving', 122, 1, 'R'),
    Item('moving_status', 123, 1, 'R'),
    Item('present_pwm', 124, 2, 'R', 0, True),
    Item('present_current', 126, 2, 'R', 0, True, 'current unit'),
    Item('present_velocity', 128, 4, 'R', 0, True, '0.229 rev/min'),
    Item('present_position', 132, 4, 'R', 2048, True, 'pulse'),
    Item('velocity_trajectory', 136, 4, 'R', 0, True),
    Item('position_trajectory', 140, 4, 'R', 0, True),
    Item('present_input_voltage', 144, 2, 'R', 120, unit='0.1 V'),
    Item('present_temperature', 146, 1, 'R', 30, unit='degC'),
)
TABLE = {item.name: item for item in ITEMS}
BY_ADDRESS = {item.address: item for item in ITEMS}
TABLE_SIZE = 147          # bytes 0..146 are emulated; indirect addresses are not
EEPROM_SIZE = max(item.address + item.size for item in ITEMS if item.eeprom)   # 64: bytes 0..63


def block(first, last=None):
    """(address, length) of the items `first` .. `last` (`first` alone when `last` is None).

    For a (Sync) Read or Write of consecutive items by name.
    """
    start, end = TABLE[first], TABLE[last or first]
    return start.address, end.address + end.size - start.address


def within(span, name):
    """The bytes of item `name` within the data of a block `span` = (address, length), a slice."""
    item = TABLE[name]
    start = item.address - span[0]
    if start < 0 or start + item.size > span[1]:
        raise ValueError(f'{name} ({item.address}..{item.address + item.size - 1}) is not in the '
                         f'block {span[0]}..{span[0] + span[1] - 1}')
    return slice(start, start + item.size)


# Per-tick blocks: one read of present current..position, one write per operating mode.
READ_BLOCK = block('present_current', 'present_position')          # 126..135
CURRENT_WRITE_BLOCK = block('goal_current')                         # 102..103
# goal current (the current limit in current-based position mode) .. goal position: 102..119,
# with goal velocity and the profile left at 0 (no profile).
POSITION_WRITE_BLOCK = block('goal_current', 'goal_position')
GAINS_WRITE_BLOCK = block('position_d_gain', 'position_p_gain')    # 80..85: D, I, P

TICKS_PER_REV = 4096
CENTER_TICKS = 2048
VELOCITY_UNIT = 0.229      # rev/min per count
RETURN_DELAY_UNIT = 2e-6   # s per count

# Baud Rate(8) register values and the bit rates they select [bit/s].
BAUD_RATES = {0: 9600, 1: 57600, 2: 115200, 3: 1_000_000, 4: 2_000_000, 5: 3_000_000,
              6: 4_000_000, 7: 4_500_000}
DEFAULT_BAUD_INDEX = 3   # Baud Rate(8) where neither servo config nor caller names one: 1 Mbps
DEFAULT_BAUDRATE = BAUD_RATES[DEFAULT_BAUD_INDEX]   # [bit/s]
BAUD_INDEX = {rate: index for index, rate in BAUD_RATES.items()}   # bit/s -> Baud Rate(8)


class OperatingMode(enum.IntEnum):
    """Operating Mode(11) values."""

    CURRENT = 0
    VELOCITY = 1
    POSITION = 3
    EXTENDED_POSITION = 4
    CURRENT_BASED_POSITION = 5
    PWM = 16


class HardwareError(enum.IntFlag):
    """Hardware Error Status(70) bits; any of them sets the alert bit (0x80) of status packets."""

    INPUT_VOLTAGE = 0x01
    OVERHEATING = 0x04
    MOTOR_ENCODER = 0x08
    ELECTRICAL_SHOCK = 0x10
    OVERLOAD = 0x20


FAULT_NAMES = {'voltage': HardwareError.INPUT_VOLTAGE, 'overheating': HardwareError.OVERHEATING,
               'encoder': HardwareError.MOTOR_ENCODER,
               'electrical_shock': HardwareError.ELECTRICAL_SHOCK,
               'overload': HardwareError.OVERLOAD}


@dataclass(frozen=True)
class ServoModel:
    """Datasheet facts of one Dynamixel model (at 12.0 V).

    `torque_constant` in [N·m/A] is stall_torque / stall_current; `current_unit` in [A] per
    count; `current_limit` in counts; `no_load_speed` in [rad/s].
    """

    name: str
    model_number: int
    stall_torque: float
    stall_current: float
    no_load_speed: float
    current_unit: float
    current_limit: int
    min_firmware: int
    fast_read_firmware: int

    @property
    def torque_constant(self):
        """Output torque per motor current [N·m/A]."""
        return self.stall_torque / self.stall_current

    @property
    def max_current(self):
        """Largest current the Current Limit allows [A]."""
        return self.current_limit * self.current_unit


def load_models(path='dynamixel_models.yaml'):
    """Return {model name: ServoModel} from the models YAML."""
    data, _ = load_yaml(path)
    models = {}
    for name, facts in data.items():
        try:
            models[name] = ServoModel(
                name, int(facts['model_number']), float(facts['stall_torque']),
                float(facts['stall_current']), float(facts['no_load_speed']),
                float(facts['current_unit']), int(facts['current_limit']),
                int(facts['min_firmware']), int(facts['fast_read_firmware']))
        except KeyError as exc:
            raise ConfigError(f'model {name} in {path} lacks the field {exc}') from exc
    return models


def model(name, models):
    """Return models[name] or a ConfigError listing the known models."""
    if name not in models:
        raise unknown_choice('servo model', name, models)
    return models[name]
