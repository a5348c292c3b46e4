#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_pioneer_packet (tests/fuzz/corpus/pioneer_packet/) from the
recorded ARIA-AMRISim session. Each file is 4 control bytes the harness reads first
(COUNT bound, two chunk sizes, clock step/expire flag) and then the byte stream.
    usage: make_fuzz_corpus.py SHARED_DIR OUT_DIR
"""
import pathlib
import sys


def load(path):
    streams = {">": [], "<": []}  # one entry per record
    lines = path.read_text().splitlines()
    for header, hexline in zip(lines[0::2], lines[1::2]):
        streams[header[0]].append(bytes.fromhex(hexline))
    return streams


def control(max_count, chunk_a, chunk_b, step_ms, expire_each_chunk):
    return bytes([(max_count - 3) % 253, chunk_a - 1, chunk_b - 1, step_ms | (0x80 if expire_each_chunk else 0)])


def main():
    shared, out = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    rec = load(shared / "pioneer" / "aria-client-amrisim-robot.hexlog")
    client, robot = rec[">"], rec["<"]
    pulse = bytes.fromhex("fafb03000000")
    open1 = bytes.fromhex("fafb06013b0100023b")
    files = {
        "client_session": control(255, 256, 16, 0, False) + b"".join(client),
        "robot_handshake_config": control(255, 64, 3, 0, False) + b"".join(robot[:4]),
        "robot_sips_expiring": control(255, 89, 1, 1, True) + b"".join(robot[4:7]),
        "sync2_config_bytewise": control(255, 1, 1, 0, False) + robot[2] + robot[3],
        "garbage_false_headers": control(200, 7, 5, 4, True)
        + b"WMS2\r\xfa" + pulse + b"\xfa\xfb\x05\x01\x02" + pulse + b"\xfa\xfb\x20" + pulse + open1
        + bytes(20) + b"\xfa\xfb\x02\xfa\xfb\xc9" + open1,
        "truncated_then_silence": control(255, 40, 16, 127, True) + robot[4][:40] + pulse,
    }
    out.mkdir(parents=True, exist_ok=True)
    for name, data in files.items():
        (out / (name + ".bin")).write_bytes(data)


if __name__ == "__main__":
    main()
