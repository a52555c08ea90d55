# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Read back a recording whose writer was killed: every message of its complete chunks.

A killed run's MCAP file ends inside a chunk and has no summary or footer, so readers that
start from the footer (rosbags, ``ros2 bag``) refuse it. Read front to back, its records are
intact up to the last chunk written out (:class:`McapRecorder` closes one at least every
``flush_period`` seconds); :func:`recover` copies those into a complete file, as ``mcap
recover`` does.
"""
from pathlib import Path

from mcap.exceptions import McapError
from mcap.records import Channel, Footer, Header, Message, Schema
from mcap.stream_reader import StreamReader
from mcap.writer import CompressionType, Writer


def read_records(path):
    """(header, schemas, channels, messages, complete) of `path` read front to back.

    ``complete`` is False when the file ends early (inside a record, or without a footer);
    messages of a chunk cut short are not among ``messages``.
    """
    header, schemas, channels, messages, complete = None, {}, {}, [], False
    with open(path, 'rb') as f:
        try:
            for record in StreamReader(f, validate_crcs=True).records:
                if isinstance(record, Header):
                    header = record
                elif isinstance(record, Schema):
                    schemas[record.id] = record
                elif isinstance(record, Channel):
                    channels[record.id] = record
                elif isinstance(record, Message):
                    messages.append(record)
                elif isinstance(record, Footer):
                    complete = True
        except (McapError, EOFError, ValueError, IndexError):   # the cut-off end
            complete = False
    return header, schemas, channels, messages, complete


def recover(path, out):
    """Write every message of `path`'s complete chunks to `out`, a complete MCAP file.

    Returns:
        dict: ``messages`` (count copied), ``complete`` (whether `path` was whole already).
    """
    header, schemas, channels, messages, complete = read_records(path)
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with open(out, 'wb') as f:
        writer = Writer(f, compression=CompressionType.ZSTD)
        writer.start(profile=header.profile if header else 'ros2',
                     library=(header.library if header else '') + ' (recovered)')
        schema_ids = {sid: writer.register_schema(s.name, s.encoding, s.data)
                      for sid, s in schemas.items()}
        channel_ids = {cid: writer.register_channel(c.topic, c.message_encoding,
                                                    schema_ids.get(c.schema_id, 0), c.metadata)
                       for cid, c in channels.items()}
        for m in messages:
            writer.add_message(channel_ids[m.channel_id], m.log_time, m.data, m.publish_time,
                               m.sequence)
        writer.finish()
    return {'messages': len(messages), 'complete': complete}
