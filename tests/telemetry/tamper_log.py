#!/usr/bin/python3
"""tamper_log.py IN.lcmlog OUT.lcmlog WHAT: copies an LCM log, changing one firmware record,
so that `oa-sil replay` must report a difference. WHAT is `pia_write` (flip bit 0 of the first
PIA write's value after initialisation) or `line` (change one pixel of the first frame-store
line read). Prints what it changed; exit 3 when the log has no such record.
Needs OA_LCMTYPES_PYDIR (the generated oa Python package)."""
import os
import struct
import sys

sys.path.insert(0, os.environ["OA_LCMTYPES_PYDIR"])
import oa  # noqa: E402

HEADER = struct.Struct(">IqqII")


def events(path):
    with open(path, "rb") as f:
        while True:
            h = f.read(HEADER.size)
            if len(h) < HEADER.size:
                return
            sync, num, ts, clen, dlen = HEADER.unpack(h)
            assert sync == 0xEDA1DA01
            yield num, ts, f.read(clen), f.read(dlen)


def tamper(io_bytes, what):
    """Changes the first matching record of a packed OA_FW_IO record stream (layout in
    sil/lcmtypes/fw_io_t.lcm); returns (new bytes, record number) or None."""
    b = bytearray(io_bytes)
    at, n = 0, 0
    while at < len(b):
        op, n = b[at] >> 4, n + 1
        at += 1
        if op in (0, 1):  # PIA write, read: value
            if what == "pia_write" and op == 0:
                b[at] ^= 1
                return bytes(b), n
            at += 1
        elif op == 2:  # freeze: result
            at += 2
        elif op == 3:  # line: row, len, result, pixels when result is 0
            length = (b[at + 2] << 8) | b[at + 3]
            result = struct.unpack(">h", bytes(b[at + 4:at + 6]))[0]
            at += 6
            if result == 0:
                if what == "line" and length > 0:
                    b[at + length // 2] ^= 0x40
                    return bytes(b), n
                at += length
        elif op == 4:  # release
            pass
        elif op in (5, 6, 8):  # serial receive, send, guidance read: value, result
            at += 3
        else:
            raise ValueError("unknown record op %d" % op)
    return None


def main(src, dst, what):
    done = None
    with open(dst, "wb") as out:
        for num, ts, chan, data in events(src):
            if done is None and chan == b"OA_FW_IO":
                io = oa.fw_io_t.decode(data)
                if what != "pia_write" or io.step_count >= 0:
                    changed = tamper(io.io, what)
                    if changed is not None:
                        io.io = changed[0]
                        data = io.encode()
                        done = "step %d (t=%.6f s) record %d" % (io.step_count, io.utime / 1e6,
                                                                 changed[1])
            out.write(HEADER.pack(0xEDA1DA01, num, ts, len(chan), len(data)) + chan + data)
    if done is None:
        print("tamper_log: no %s record in %s" % (what, src))
        return 3
    print("tamper_log: changed the %s of %s" % (what, done))
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
