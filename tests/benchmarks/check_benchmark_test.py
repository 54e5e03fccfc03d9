#!/usr/bin/env python3
"""Each failure check_benchmark.py looks for, on records shaped as Google Benchmark's JSON."""

import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_benchmark  # noqa: E402


def record(name, **fields):
    base = {"name": name, "run_name": name, "run_type": "iteration", "iterations": 10, "real_time": 1.0,
            "cpu_time": 1.0, "time_unit": "ns"}
    base.update(fields)
    return base


class CheckTest(unittest.TestCase):
    def test_clean_run_passes(self):
        records = [record("BM_A/64/1", ratio=1.5), record("BM_B", failures=0)]
        expectations = [check_benchmark.parse_expectation("BM_A/64/:ratio<12"),
                        check_benchmark.parse_expectation("BM_B:failures==0")]
        self.assertEqual(check_benchmark.check(records, expectations), [])

    def test_no_benchmark_fails(self):
        self.assertRegex(check_benchmark.check([], [])[0], "no benchmark")

    def test_error_fails(self):
        failures = check_benchmark.check([record("BM_A", error_occurred=True, error_message="cvode: too much work")], [])
        self.assertRegex(failures[0], r"^BM_A: reported an error: cvode: too much work$")

    def test_skipped_with_error_fails(self):
        failures = check_benchmark.check([record("BM_A", skipped="error", skip_message="bad input")], [])
        self.assertRegex(failures[0], r"^BM_A: reported an error: bad input$")

    def test_non_finite_counter_fails(self):
        failures = check_benchmark.check([record("BM_A", max_dq_rad=math.nan), record("BM_B", rtf=math.inf)], [])
        self.assertRegex(failures[0], r"^BM_A: counter max_dq_rad = nan is not finite$")
        self.assertRegex(failures[1], r"^BM_B: counter rtf = inf is not finite$")

    def test_missed_bound_fails(self):
        failures = check_benchmark.check([record("BM_A/64/1", ratio=14.0)],
                                         [check_benchmark.parse_expectation("BM_A/64/:ratio<12")])
        self.assertRegex(failures[0], r"^BM_A/64/1: ratio = 14, expected < 12$")

    def test_missing_counter_fails(self):
        failures = check_benchmark.check([record("BM_A")], [check_benchmark.parse_expectation("BM_A:ratio<12")])
        self.assertRegex(failures[0], r"^BM_A: has no counter ratio")

    def test_unmatched_expectation_fails(self):
        failures = check_benchmark.check([record("BM_A", ratio=1.0)],
                                         [check_benchmark.parse_expectation("BM_Z:ratio<12")])
        self.assertRegex(failures[0], r"no benchmark matches 'BM_Z'")

    def test_malformed_expectation_is_rejected(self):
        with self.assertRaisesRegex(SystemExit, r"--expect 'BM_A ratio 12' is not NAME_REGEX:COUNTER OP BOUND"):
            check_benchmark.parse_expectation("BM_A ratio 12")



# A stand-in benchmark program: writes one record whose counter "ratio" is the next value of
# its list (one per run, counted in a file), as Google Benchmark writes --benchmark_out.
FAKE_PROGRAM = """
import json, sys
counter_file, values = sys.argv[1], [float(v) for v in sys.argv[2].split(",")]
try:
    runs = int(open(counter_file).read())
except OSError:
    runs = 0
open(counter_file, "w").write(str(runs + 1))
out = next(a.split("=", 1)[1] for a in sys.argv if a.startswith("--benchmark_out="))
json.dump({"benchmarks": [{"name": "BM_A", "run_type": "iteration", "iterations": 1, "real_time": 1.0,
                           "cpu_time": 1.0, "time_unit": "ns", "ratio": values[min(runs, len(values) - 1)]}]},
          open(out, "w"))
"""


class RerunTest(unittest.TestCase):
    def run_check(self, values):
        with tempfile.TemporaryDirectory() as directory:
            program = os.path.join(directory, "fake.py")
            with open(program, "w", encoding="utf-8") as f:
                f.write(FAKE_PROGRAM)
            runs = os.path.join(directory, "runs")
            script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "check_benchmark.py")
            done = subprocess.run([sys.executable, script, "--expect", "BM_A:ratio>=3", "--", sys.executable, program,
                                   runs, values], capture_output=True, text=True)
            with open(runs, encoding="utf-8") as f:
                return done.returncode, done.stdout, int(f.read())

    def test_a_bound_met_at_once_runs_once(self):
        self.assertEqual(self.run_check("4")[0::2], (0, 1))

    def test_a_bound_missed_once_is_measured_again_and_passes(self):
        code, out, runs = self.run_check("2,4")
        self.assertEqual((code, runs), (0, 2))
        self.assertRegex(out, r"missed in the first run, measured again: BM_A: ratio = 2, expected >= 3")

    def test_a_bound_missed_twice_fails(self):
        code, out, runs = self.run_check("2,2.5")
        self.assertEqual((code, runs), (1, 2))
        self.assertRegex(out, r"FAILED: python[0-9.]*: missed in both runs: BM_A: ratio = 2.5, expected >= 3")


if __name__ == "__main__":
    unittest.main()
