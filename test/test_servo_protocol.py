# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Protocol 2.0 framing against the ROBOTIS e-Manual's worked examples, byte for byte."""
import pytest

from rotation_control.servo import protocol as p
from rotation_control.servo.protocol import Instruction as I


def h(text):
    return bytes.fromhex(text)


# (built packet, e-Manual bytes); XM430-W210 examples of the Protocol 2.0 page.
EXAMPLES = {
    'ping': (p.instruction_packet(1, I.PING), h('FFFFFD00 01 0300 01 194E')),
    'ping_broadcast': (p.instruction_packet(0xFE, I.PING), h('FFFFFD00 FE 0300 01 3142')),
    'ping_status_1': (p.status_packet(1, 0, h('060426')), h('FFFFFD00 01 0700 55 00 060426 655D')),
    'ping_status_2': (p.status_packet(2, 0, h('060426')), h('FFFFFD00 02 0700 55 00 060426 6F6D')),
    'read': (p.instruction_packet(1, I.READ, h('84000400')),
             h('FFFFFD00 01 0700 02 84000400 1D15')),
    'read_status': (p.status_packet(1, 0, h('A6000000')),
                    h('FFFFFD00 01 0800 55 00 A6000000 8CC0')),
    'write': (p.instruction_packet(1, I.WRITE, h('7400 00020000')),
              h('FFFFFD00 01 0900 03 7400 00020000 CA89')),
    'write_status': (p.status_packet(1), h('FFFFFD00 01 0400 55 00 A10C')),
    'reboot': (p.instruction_packet(1, I.REBOOT), h('FFFFFD00 01 0300 08 2F4E')),
    'sync_read': (p.instruction_packet(0xFE, I.SYNC_READ, h('8400 0400 0102')),
                  h('FFFFFD00 FE 0900 82 8400 0400 0102 CEFA')),
    'sync_read_status_2': (p.status_packet(2, 0, h('1F080000')),
                           h('FFFFFD00 02 0800 55 00 1F080000 BABE')),
    'sync_write': (p.instruction_packet(0xFE, I.SYNC_WRITE,
                                        h('7400 0400 01 96000000 02 AA000000')),
                   h('FFFFFD00 FE 1100 83 7400 0400 01 96000000 02 AA000000 8287')),
    'bulk_read': (p.instruction_packet(0xFE, I.BULK_READ, h('01 9000 0200 02 9200 0100')),
                  h('FFFFFD00 FE 0D00 92 01 9000 0200 02 9200 0100 1A05')),
    'bulk_read_status_2': (p.status_packet(2, 0, h('24')), h('FFFFFD00 02 0500 55 00 24 8BA9')),
    'fast_sync_read': (p.instruction_packet(0xFE, I.FAST_SYNC_READ, h('8400 0400 030704')),
                       h('FFFFFD00 FE 0A00 8A 8400 0400 030704 20F2')),
}


@pytest.mark.parametrize('name', sorted(EXAMPLES))
def test_packet_matches_emanual(name):
    """Our packet bytes equal the e-Manual's example, CRC included."""
    built, manual = EXAMPLES[name]
    assert built.hex(' ') == manual.hex(' ')


def test_crc_table_is_the_emanual_table():
    """The table generated from polynomial 0x8005 equals the one the e-Manual (and SDK) lists."""
    from dynamixel_sdk import Protocol2PacketHandler
    sdk = Protocol2PacketHandler()
    for data in (b'\x00', b'\xff\xff\xfd\x00\x01\x03\x00\x01', bytes(range(256))):
        assert p.crc16(data) == sdk.updateCRC(0, list(data), len(data))
    assert p.CRC_TABLE[:4] == (0x0000, 0x8005, 0x800F, 0x000A)
    assert p.CRC_TABLE[-1] == 0x0202


def test_fast_sync_read_chain_of_crcs():
    """Each servo's CRC in a Fast Sync Read reply is the CRC of the packet so far (e-Manual)."""
    manual = h('FFFFFD00 FE 1900 55 00 03 A6000000 8408 00 07 1F080000 16CA 00 04 FF030000 D19E')
    wire = bytearray(manual[:8])
    for servo, data in ((3, 'A6000000'), (7, '1F080000'), (4, 'FF030000')):
        wire += bytes([0, servo]) + h(data)
        wire += p.le(p.crc16(wire), 2)
    assert bytes(wire) == manual
    packet = p.decode(manual, stuffing=False)
    assert packet.packet_id == 0xFE and packet.is_status


@pytest.mark.parametrize('body', [b'\x03\xff\xff\xfd\x01', b'\x03\xff\xff\xfd\xfd',
                                  b'\xff\xff\xfd', b'\x03\x01\x02'])
def test_stuffing_round_trip(body):
    """Stuffing adds one 0xFD after each FF FF FD, unstuffing removes it, decode undoes frame."""
    stuffed = p.stuff(body)
    assert stuffed.count(b'\xff\xff\xfd\xfd') >= body.count(b'\xff\xff\xfd')
    assert p.unstuff(stuffed) == body
    packet = p.decode(p.frame(5, body))
    assert bytes([packet.instruction]) + packet.params == body


def test_stuffed_packet_length_counts_the_stuffing():
    """LEN counts the stuffed bytes (e-Manual: Length modified after stuffing)."""
    raw = p.instruction_packet(1, I.WRITE, h('7400 FFFFFD00'))
    assert raw[5] == 3 + 6 + 1
    assert p.decode(raw).params == h('7400 FFFFFD00')


def test_decode_rejects_bad_crc_and_length():
    """A flipped CRC byte or a wrong length is a PacketError naming the cause."""
    raw = bytearray(EXAMPLES['read_status'][1])
    raw[-1] ^= 0x01
    with pytest.raises(p.PacketError, match='CRC mismatch'):
        p.decode(raw)
    with pytest.raises(p.PacketError, match='length'):
        p.decode(EXAMPLES['read_status'][1][:-1])


def test_stream_parser_resynchronises_after_corruption():
    """Garbage, a corrupt packet and a split packet: the good packets come out, errors counted."""
    good1, good2 = EXAMPLES['ping'][1], EXAMPLES['read'][1]
    bad = bytearray(EXAMPLES['write'][1])
    bad[9] ^= 0x10
    stream = b'\x00\x13' + good1 + bytes(bad) + good2
    parser = p.StreamParser()
    packets, errors = parser.feed(stream[:20])
    more, more_errors = parser.feed(stream[20:])
    assert [x.raw for x in packets + more] == [good1, good2]
    assert len(errors + more_errors) == 1 and parser.corrupt == 1
    assert 'CRC' in str((errors + more_errors)[0])


def test_stream_parser_rejects_impossible_length():
    """A header with a length beyond the maximum is dropped, and parsing continues."""
    parser = p.StreamParser()
    packets, errors = parser.feed(h('FFFFFD00 01 FFFF 01') + EXAMPLES['ping'][1])
    assert [x.raw for x in packets] == [EXAMPLES['ping'][1]]
    assert errors and 'length' in str(errors[0])


def test_frame_rejects_bad_id():
    """IDs above 252 other than broadcast are refused with the valid range."""
    with pytest.raises(p.PacketError, match='out of range'):
        p.instruction_packet(0xFD, I.PING)
