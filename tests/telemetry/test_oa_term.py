#!/usr/bin/python3
"""tools/oa-term over a pty against a stand-in for the unit's terminal that follows the
dialogue of thesis section 6.2 (banner, 'Q' for the EPROM defaults or any other key to learn,
'C' once the test board is in place, then the template). The real firmware through
`oa-sil run --serial-pty` is tested by tests/telemetry/serial_pty_run_test.sh.
Environment: OA_TERM.
"""
import os
import subprocess
import sys
import threading
import tty
import unittest

TERM = os.environ["OA_TERM"]


class FakeUnit(threading.Thread):
    """Answers on the master side of a pty, byte by byte, as the 8031 terminal code would."""

    def __init__(self, master):
        super().__init__(daemon=True)
        self.master = master
        self.received = b""

    def say(self, text):
        os.write(self.master, text.encode())

    def run(self):
        self.say("OA unit ready. Q: run with default codes, other key: learn\r\n")
        state = "menu"
        while True:
            try:
                c = os.read(self.master, 1)
            except OSError:
                return
            if not c:
                return
            self.received += c
            if state == "menu":
                if c == b"Q":
                    self.say("Running with defaults\r\n")
                    state = "run"
                else:
                    self.say("Place the test board and press C\r\n")
                    state = "learn"
            elif state == "learn" and c == b"C":
                self.say("T1 3 5 T2 3 6 T3 9 21\r\n")
                state = "run"


class OaTerm(unittest.TestCase):
    def setUp(self):
        self.master, self.slave = os.openpty()
        tty.setraw(self.slave)
        self.path = os.ttyname(self.slave)
        self.unit = FakeUnit(self.master)
        self.unit.start()

    def tearDown(self):
        os.close(self.slave)
        os.close(self.master)

    def term(self, *args):
        return subprocess.run([sys.executable, TERM, self.path, "--timeout", "3"] + list(args),
                              capture_output=True, text=True, timeout=30)

    def test_learning_sequence_by_script(self):
        r = self.term("--expect", "other key: learn", "--send", "L",
                      "--expect", "press C", "--send", "C",
                      "--expect", r"T1 (\d+) (\d+) T2 (\d+) (\d+) T3 (\d+) (\d+)\r\n")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("T1 3 5 T2 3 6 T3 9 21", r.stdout)
        self.assertEqual(self.unit.received, b"LC")

    def test_escapes_are_sent_as_bytes(self):
        r = self.term("--expect", "learn", "--send", r"Q\r\x7f", "--expect", "defaults")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(self.unit.received, b"Q\r\x7f")

    def test_an_answer_that_never_comes_times_out_with_what_arrived(self):
        r = self.term("--expect", "learn", "--send", "Q", "--expect", "no such answer")
        self.assertEqual(r.returncode, 1)
        self.assertIn("timed out", r.stderr)
        self.assertIn("Running with defaults", r.stderr)

    def test_bad_device_is_exit_2(self):
        r = subprocess.run([sys.executable, TERM, "/nonexistent/tty", "--send", "x"],
                           capture_output=True, text=True)
        self.assertEqual(r.returncode, 2)
        self.assertEqual(len(r.stderr.strip().splitlines()), 1)


if __name__ == "__main__":
    unittest.main(verbosity=2)
