#!/usr/bin/python3
"""damage_log.py IN.lcmlog OUT.lcmlog KIND: writes a damaged copy of an LCM log, for the test
that `oa-sil replay` rejects every such copy as "log damaged/incomplete at record N" (exit 2)
instead of replaying it as identical or crashing. Written from the LCM event-log format
(big-endian: magic EDA1DA01, int64 event number, int64 timestamp, int32 channel length, int32
data length, channel, data) and the layouts of sil/lcmtypes/*.lcm; no project code. KINDS:

  cut_half, cut_one_byte          the file cut at half its size, or one byte short
  zero_100k                       100 KB of zeros over the middle of the file
  drop_step, dup_step             one OA_FW_IO record (a firmware step) removed / repeated,
                                  the records after it numbered as they are
  drop_step_renumbered,           the same with the event numbers made contiguous again
  dup_step_renumbered             (only the step counter shows it)
  drop_motor_renumbered           one OA_MOTOR message lost (as UDP loses one in a live
                                  capture), numbers contiguous: only the end-of-run counts show it
  no_end_of_run                   the last record (the end-of-run event) removed: a run killed
                                  between two records, or a log from before end-of-run records
  line_len_8000, line_len_ffff    a frame-store line record whose length is 0x8000 / 0xFFFF
                                  (negative as int16), with that many pixel bytes
  nbytes_7fffffff, nbytes_negative  OA_FW_IO's nbytes set to 0x7FFFFFFF / 0x80000000
  scan_ncodes_negative            an OA_SCAN whose ncodes is -1
  event_string_negative           an OA_EVENT whose kind has length -5
"""
import struct
import sys

HEADER = struct.Struct(">IqqII")
MAGIC = 0xEDA1DA01


def read(path):
    out = []
    with open(path, "rb") as f:
        while True:
            h = f.read(HEADER.size)
            if not h:
                return out
            sync, num, ts, clen, dlen = HEADER.unpack(h)
            assert sync == MAGIC and len(h) == HEADER.size
            out.append([num, ts, f.read(clen), f.read(dlen)])


def write(path, events, renumber=False):
    with open(path, "wb") as f:
        for i, (num, ts, chan, data) in enumerate(events):
            f.write(HEADER.pack(MAGIC, i if renumber else num, ts, len(chan), len(data)))
            f.write(chan + data)


def middle(events, channel, pred=lambda d: True):
    """Index of the first record on channel in the second half of the log."""
    for i in range(len(events) // 2, len(events)):
        if events[i][2] == channel and pred(events[i][3]):
            return i
    raise SystemExit("damage_log: no %s record in the second half" % channel.decode())


def first_line(io):
    """Offset of the first frame-store line record with pixels in a packed OA_FW_IO stream."""
    at = 0
    while at < len(io):
        op = io[at] >> 4
        if op in (0, 1):
            at += 2
        elif op == 2:
            at += 3
        elif op == 3:
            length = (io[at + 3] << 8) | io[at + 4]
            result = struct.unpack(">h", io[at + 5:at + 7])[0]
            if result == 0:
                return at, length
            at += 7
        elif op == 4:
            at += 1
        elif op in (5, 6, 8):  # serial receive, send, guidance read
            at += 4
        else:
            raise ValueError("unknown record op %d" % op)
    return None


def fw_io_with_line(data):
    return first_line(data[8 + 8 + 4 + 4 + 4:]) is not None


def main(src, dst, kind):
    raw = open(src, "rb").read()
    ev = read(src)
    if kind == "cut_half":
        open(dst, "wb").write(raw[:len(raw) // 2])
    elif kind == "cut_one_byte":
        open(dst, "wb").write(raw[:-1])
    elif kind == "zero_100k":
        m = len(raw) // 2
        open(dst, "wb").write(raw[:m] + bytes(100 * 1024) + raw[m + 100 * 1024:])
    elif kind in ("drop_step", "drop_step_renumbered"):
        del ev[middle(ev, b"OA_FW_IO")]
        write(dst, ev, renumber=kind.endswith("renumbered"))
    elif kind in ("dup_step", "dup_step_renumbered"):
        i = middle(ev, b"OA_FW_IO")
        ev.insert(i + 1, list(ev[i]))
        write(dst, ev, renumber=kind.endswith("renumbered"))
    elif kind == "drop_motor_renumbered":
        del ev[middle(ev, b"OA_MOTOR")]
        write(dst, ev, renumber=True)
    elif kind == "no_end_of_run":
        write(dst, ev[:-1])
    elif kind in ("line_len_8000", "line_len_ffff"):
        i = middle(ev, b"OA_FW_IO", fw_io_with_line)
        d = ev[i][3]
        head, io = d[:28], d[28:]
        at, length = first_line(io)
        new_len = 0x8000 if kind == "line_len_8000" else 0xFFFF
        pix = (io[at + 7:at + 7 + length] * (new_len // max(length, 1) + 1))[:new_len]
        io = io[:at + 3] + struct.pack(">H", new_len) + io[at + 5:at + 7] + pix + \
            io[at + 7 + length:]
        ev[i][3] = head[:24] + struct.pack(">i", len(io)) + io
        write(dst, ev)
    elif kind in ("nbytes_7fffffff", "nbytes_negative"):
        i = middle(ev, b"OA_FW_IO")
        d = ev[i][3]
        v = 0x7FFFFFFF if kind == "nbytes_7fffffff" else -0x80000000
        ev[i][3] = d[:24] + struct.pack(">i", v) + d[28:]
        write(dst, ev)
    elif kind == "scan_ncodes_negative":
        i = middle(ev, b"OA_SCAN")
        d = ev[i][3]
        at = 8 + 8 + 4 + 3 * 256
        ev[i][3] = d[:at] + struct.pack(">h", -1) + d[at + 2:]
        write(dst, ev)
    elif kind == "event_string_negative":
        i = 0  # the first record: the logged scenario, read before anything else
        assert ev[i][2] == b"OA_EVENT"
        d = ev[i][3]
        ev[i][3] = d[:16] + struct.pack(">i", -5) + d[20:]
        write(dst, ev)
    else:
        raise SystemExit("damage_log: unknown kind " + kind)
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
