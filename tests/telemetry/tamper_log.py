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


def main(src, dst, what):
    done = None
    with open(dst, "wb") as out:
        for num, ts, chan, data in events(src):
            if done is None and chan == b"OA_FW_IO":
                io = oa.fw_io_t.decode(data)
                for i, r in enumerate(io.records):
                    if what == "pia_write" and r.op == r.OP_PIA_WRITE and io.step_count >= 0:
                        r.value ^= 1
                    elif what == "line" and r.op == r.OP_FS_LINE and r.ndata > 0:
                        px = bytearray(r.data)
                        px[r.ndata // 2] ^= 0x40
                        r.data = bytes(px)
                    else:
                        continue
                    done = "step %d (t=%.6f s) record %d" % (io.step_count, io.utime / 1e6, i + 1)
                    data = io.encode()
                    break
            out.write(HEADER.pack(0xEDA1DA01, num, ts, len(chan), len(data)) + chan + data)
    if done is None:
        print("tamper_log: no %s record in %s" % (what, src))
        return 3
    print("tamper_log: changed the %s of %s" % (what, done))
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
