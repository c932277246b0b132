#!/usr/bin/env python3
"""Writes the fuzz seed corpus: valid commands and states of several joint counts (an
encoder independent of the C++ one, following hw/PROTOCOL.md) and a few near misses."""
import os
import struct
import sys


def crc32c(data: bytes) -> int:
    c = 0xFFFFFFFF
    for x in data:
        c ^= x
        for _ in range(8):
            c = (c >> 1) ^ 0x82F63B78 if c & 1 else c >> 1
    return c ^ 0xFFFFFFFF


def header(kind, length, count, flags, seq, model_hash, stamp):
    return struct.pack('<HBBHBBIIQ', 0x5A54, 1, kind, length, count, flags, seq, model_hash, stamp)


def command(n, mode=1, flags=0):
    body = header(1, 44 + 16 * n, n, flags, 7, 0x1234ABCD, 10**9)
    body += struct.pack('<B7xd', mode, 1.5)
    for i in range(n):
        body += struct.pack('<dd', 0.01 * i, -0.5 * i)
    return body + struct.pack('<I', crc32c(body))


def state(n, status=0):
    body = header(2, 60 + 24 * n, n, 0, 9, 0x1234ABCD, 2 * 10**9)
    body += struct.pack('<BBHIQdd', 1, status, 0, 7, 10**9, 0.015, 0.3)
    for i in range(n):
        body += struct.pack('<ddd', 0.02 * i, 0.1 * i, 0.0)
    return body + struct.pack('<I', crc32c(body))


def main(out_dir):
    os.makedirs(out_dir, exist_ok=True)
    seeds = {}
    for n in (1, 2, 11, 16):
        seeds[f'command_{n}'] = command(n)
        seeds[f'state_{n}'] = state(n, status=4)
    seeds['command_11_position_close_estop'] = command(11, mode=2, flags=3)
    seeds['command_11_hold'] = command(11, mode=0)
    good = command(11)
    seeds['truncated'] = good[:100]
    seeds['bad_crc'] = good[:-1] + bytes([good[-1] ^ 1])
    seeds['extra_byte'] = good + b'\0'
    seeds['empty'] = b''
    for name, data in seeds.items():
        with open(os.path.join(out_dir, name), 'wb') as f:
            f.write(data)


if __name__ == '__main__':
    main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), 'corpus'))
