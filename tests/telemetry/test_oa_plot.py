#!/usr/bin/python3
"""tools/oa-plot against a synthetic log of known content (tests/telemetry/telemetry_demo.cpp).

Expected counts come from the demo's definition, by hand, for --duration-s 10 (t = 0 .. 10 s
inclusive, 5 ms steps): SIM_TRUTH every 20 ms -> 501, OA_SCAN every 25 ms -> 401, OA_MOTOR 2
chips every 10 ms -> 2002, OA_FW_IO every step -> 2001, OA_AVOID every 0.5 s -> 21, OA_EVENT 3.
Environment: OA_PLOT, OA_DEMO, OA_LCMTYPES_PYDIR.
"""
import csv
import io
import json
import os
import subprocess
import sys
import tempfile
import unittest

PLOT = os.environ["OA_PLOT"]
DEMO = os.environ["OA_DEMO"]


def run(*args):
    return subprocess.run([sys.executable, PLOT] + list(args), capture_output=True, text=True)


class OaPlot(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.log = os.path.join(cls.tmp.name, "demo.lcmlog")
        subprocess.run([DEMO, "--log", cls.log, "--duration-s", "10"], check=True)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_summary_counts_every_channel_of_the_log(self):
        r = run(self.log, "--summary")
        self.assertEqual(r.returncode, 0, r.stderr)
        counts = {l.split()[0]: (int(l.split()[1]), l.split()[2]) for l in r.stdout.splitlines()}
        self.assertEqual(counts, {
            "SIM_TRUTH": (501, "oa.sim_truth_t"), "OA_SCAN": (401, "oa.scan_t"),
            "OA_MOTOR": (2002, "oa.motor_t"), "OA_FW_IO": (2001, "oa.fw_io_t"),
            "OA_AVOID": (21, "oa.avoid_t"), "OA_EVENT": (3, "oa.event_t")})

    def test_csv_exports_truth_with_units_and_expanded_arrays(self):
        r = run(self.log, "--csv", "SIM_TRUTH")
        self.assertEqual(r.returncode, 0, r.stderr)
        rows = list(csv.DictReader(io.StringIO(r.stdout)))
        self.assertEqual(len(rows), 501)
        at1 = [x for x in rows if x["utime"] == "1000000"][0]
        self.assertAlmostEqual(float(at1["t_s"]), 1.0)
        self.assertAlmostEqual(float(at1["x_m"]), 0.1)   # 0.1 m/s for 1 s
        self.assertAlmostEqual(float(at1["wheel_speed_m_s[1]"]), 0.1)
        self.assertEqual(at1["obstacle_in_light"], "0")
        at2 = [x for x in rows if x["utime"] == "2000000"][0]
        self.assertEqual(at2["obstacle_in_light"], "1")

    def test_csv_keeps_variable_length_codes_in_one_cell(self):
        r = run(self.log, "--csv", "OA_SCAN")
        rows = list(csv.DictReader(io.StringIO(r.stdout)))
        # at 2.0 s the demo's block starts at column 40 + 0.5 * 40 = 60: codes 84, 100, ... 148
        s = [x for x in rows if x["utime"] == "2000000"][0]
        self.assertEqual(s["code_cols"], "84 100 116 132 148")
        self.assertEqual(s["leftmost_col"], "84")
        self.assertEqual(s["rightmost_col"], "148")
        self.assertEqual(s["left"], "1")
        self.assertEqual(len([k for k in rows[0] if k.startswith("filtered_grey[")]), 256)

    def test_csv_unpacks_fw_io_records(self):
        r = run(self.log, "--csv", "OA_FW_IO")
        self.assertEqual(r.returncode, 0, r.stderr)
        rows = list(csv.DictReader(io.StringIO(r.stdout)))
        self.assertEqual(len(rows), 2001)
        # the demo writes the step number's low byte to port B once a step
        s = [x for x in rows if x["step_count"] == "259"][0]
        self.assertEqual(json.loads(s["io"]), [{"op": "pia_write", "port": "B", "value": 3}])

    def test_csv_to_a_file(self):
        out = os.path.join(self.tmp.name, "ev.csv")
        r = run(self.log, "--csv", "OA_EVENT", "-o", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(out) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual([x["kind"] for x in rows], ["detected", "drives_taken", "drives_returned"])

    def test_plots_are_written(self):
        d = os.path.join(self.tmp.name, "plots")
        r = run(self.log, "--out", d)
        self.assertEqual(r.returncode, 0, r.stderr)
        for name in ("trajectory.png", "deviation_heading.png", "motor_commands.png",
                     "scan_signals.png"):
            p = os.path.join(d, name)
            self.assertTrue(os.path.getsize(p) > 10000, p)
            with open(p, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")

    def test_unknown_channel_is_a_one_line_error_exit_2(self):
        r = run(self.log, "--csv", "NO_SUCH")
        self.assertEqual(r.returncode, 2)
        self.assertIn("NO_SUCH", r.stderr)
        self.assertEqual(len(r.stderr.strip().splitlines()), 1)

    def test_a_file_that_is_not_a_log_is_an_error_exit_2(self):
        p = os.path.join(self.tmp.name, "junk.lcmlog")
        with open(p, "wb") as f:
            f.write(b"this is not an lcm log at all, no sync word here")
        r = run(p, "--summary")
        self.assertEqual(r.returncode, 2)
        self.assertIn("not an LCM log", r.stderr)
        r = run(os.path.join(self.tmp.name, "missing.lcmlog"), "--summary")
        self.assertEqual(r.returncode, 2)
        self.assertIn("cannot read", r.stderr)

    def test_a_truncated_log_keeps_its_complete_events(self):
        with open(self.log, "rb") as f:
            data = f.read()
        p = os.path.join(self.tmp.name, "cut.lcmlog")
        with open(p, "wb") as f:
            f.write(data[: len(data) - 5])
        r = run(p, "--summary")
        self.assertEqual(r.returncode, 0, r.stderr)
        total = sum(int(l.split()[1]) for l in r.stdout.splitlines())
        self.assertEqual(total, 501 + 401 + 2002 + 2001 + 21 + 3 - 1)


if __name__ == "__main__":
    unittest.main(verbosity=2)
