#!/usr/bin/env python3
"""Writes seeds for the checkpoint target (checkpoint_fuzz.cpp): checkpoint payloads in the
format of scenario/run_checkpoint.cpp and simulation_snapshot.cpp, each after a first byte that
asks the harness to wrap it in a valid header (odd: header added; bit 2: settled-tank kind).
Usage: make_checkpoint_seeds.py OUT_DIR"""
import os
import struct
import sys


def u8(v): return struct.pack('<B', v)
def u64(v): return struct.pack('<Q', v)
def f64(v): return struct.pack('<d', v)
def vec(fmt, values): return u64(len(values)) + b''.join(struct.pack('<' + fmt, v) for v in values)
def text(s): return u64(len(s)) + s


def optional(values):  # flags then values
    return vec('B', [v is not None for v in values]) + vec('d', [0.0 if v is None else v for v in values])


def series(rows, stations):
    t = [0.1 * k for k in range(rows)]
    out = vec('d', t) + vec('d', [1e-3] * rows) + vec('d', [4.0] * rows) + vec('d', [4.5] * rows)
    out += optional([None if k == 0 else 0.2 * k for k in range(rows)])
    out += optional([0.5] * rows) + optional([None] * rows)
    out += u64(stations)
    for s in range(stations):
        out += f64(0.5 + s) + vec('d', t) + vec('d', [0.01] * rows) + optional([0.3] * rows) + optional([None] * rows)
    return out


def progress(flowing, rows, stations):
    return (u8(flowing) + u8(1) + f64(0.25) + f64(1.5) + u64(rows) + u8(flowing) + u8(1) + u64(3) + f64(0.01)
            + vec('d', [0.004, 0.006]) + text(b'settled') + series(rows, stations))


def snapshot(particles, walls, pair_contacts, wall_contacts):
    out = f64(1.25) + f64(1e-5) + f64(5e-4) + u64(1000) + u64(7)
    out += u64(particles) + u64(particles + 1)
    for _ in range(5):
        out += vec('d', [0.01 * k for k in range(3 * particles)])
    for _ in range(5):
        out += vec('d', [0.002] * particles)
    out += vec('H', [0] * particles) + vec('H', [k % 2 for k in range(particles)]) + vec('Q', list(range(particles)))
    out += vec('d', [0.0] * (3 * particles))  # positions at the last build (moving particles)
    out += vec('B', [1] * walls) + vec('d', [0.5] * (12 * walls)) + vec('d', [0.0] * (3 * walls)) + vec('d', [0.0] * walls)
    out += vec('Q', [k for k in range(2 * pair_contacts)]) + vec('d', [1e-6] * (6 * pair_contacts))
    out += vec('Q', [k for k in range(2 * wall_contacts)]) + vec('d', [1e-6] * (6 * wall_contacts))
    return out


def main():
    out_dir = sys.argv[1]
    os.makedirs(out_dir, exist_ok=True)
    spec = b'{"name":"seed","end_time_s":1.0}'
    seeds = {
        'empty-run': (1, b'', progress(0, 0, 0), snapshot(0, 0, 0, 0)),
        'settling': (1, spec, progress(0, 0, 0), snapshot(3, 2, 1, 1)),
        'flowing': (1, spec, progress(1, 4, 2), snapshot(4, 3, 2, 2)),
        'settled-tank': (3, spec, progress(0, 0, 0), snapshot(2, 1, 0, 1)),
    }
    for name, (mode, spec_text, prog, snap) in seeds.items():
        with open(os.path.join(out_dir, 'seed-' + name), 'wb') as f:
            f.write(u8(mode) + text(spec_text) + prog + snap)
    # A whole file as written by another build (the fingerprint will not match): the header path.
    with open(os.path.join(out_dir, 'seed-foreign-build'), 'wb') as f:
        payload = text(spec) + progress(0, 0, 0) + snapshot(1, 1, 0, 0)
        f.write(u8(0) + b'SCREECKP' + struct.pack('<II', 1, 1) + u64(0x1234) + u64(len(payload)) + u64(0) + payload)


if __name__ == '__main__':
    main()
