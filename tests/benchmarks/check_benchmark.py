#!/usr/bin/env python3
"""Runs a Google Benchmark program once and fails on what its exit code hides.

Google Benchmark exits with 0 even when a benchmark called SkipWithError, and it checks
no counter. This wrapper (the ctest smoke test of every benchmark program, see
cmake/RledHelpers.cmake, rled_add_benchmark) runs the program with JSON output and fails
when:
  - the program exits with a non-zero code or reports no benchmark;
  - a benchmark reports an error (error_occurred, or skipped with an error);
  - a counter is not finite (NaN, inf);
  - an expectation is missed. An expectation is "NAME_REGEX:COUNTER OP BOUND" with OP one
    of < <= > >= ==; every benchmark whose name matches NAME_REGEX (re.search) must have
    COUNTER, and it must satisfy the comparison; a regex that matches no benchmark fails.

A run that misses only expectations (it exits with 0 and reports no error and no
non-finite counter) is run once more, and fails if the second run misses any: a speed
ratio measured for milliseconds on a shared machine can be preempted once, while a
regression, or an accuracy bound (deterministic inputs), misses both runs.

  check_benchmark.py [--expect SPEC]... -- PROGRAM [ARGS...]
"""

import argparse
import json
import math
import operator
import os
import re
import subprocess
import sys
import tempfile

OPERATORS = {"<=": operator.le, ">=": operator.ge, "==": operator.eq, "<": operator.lt, ">": operator.gt}
# Keys of a benchmark's JSON record that are not user counters.
NOT_COUNTERS = {
    "name", "family_index", "per_family_instance_index", "run_name", "run_type", "repetitions",
    "repetition_index", "threads", "iterations", "real_time", "cpu_time", "time_unit", "label",
    "error_occurred", "error_message", "skipped", "skip_message", "aggregate_name", "aggregate_unit",
    "big_o", "rms", "complexity",
}
SPEC = re.compile(r"^(?P<name>.+):(?P<counter>[A-Za-z0-9_]+)\s*(?P<op><=|>=|==|<|>)\s*(?P<bound>\S+)$")


def parse_expectation(text):
    match = SPEC.match(text)
    if match is None:
        raise SystemExit(f"check_benchmark: --expect '{text}' is not NAME_REGEX:COUNTER OP BOUND")
    return match["name"], match["counter"], match["op"], float(match["bound"])


def counters(record):
    return {k: v for k, v in record.items() if k not in NOT_COUNTERS and isinstance(v, (int, float))}


def check(records, expectations):
    """Returns the list of failures, each naming the benchmark and the counter at fault."""
    return check_records(records) + check_expectations(records, expectations)


def check_records(records):
    """The failures that do not depend on the expectations: no benchmark, an error, a
    counter that is not finite."""
    failures = []
    if not records:
        failures.append("the program reported no benchmark")
    for r in records:
        name = r.get("name", "?")
        if r.get("error_occurred") or r.get("skipped") == "error":
            message = r.get("error_message", r.get("skip_message", ""))
            failures.append(f"{name}: reported an error: {message}")
        for counter, value in counters(r).items():
            if not math.isfinite(value):
                failures.append(f"{name}: counter {counter} = {value} is not finite")
    return failures


def check_expectations(records, expectations):
    """The missed expectations."""
    failures = []
    for name_regex, counter, op, bound in expectations:
        matched = [r for r in records if re.search(name_regex, r.get("name", ""))]
        if not matched:
            failures.append(f"expectation {name_regex}:{counter} {op} {bound:g}: no benchmark matches '{name_regex}'")
        for r in matched:
            value = counters(r).get(counter)
            if value is None:
                failures.append(f"{r['name']}: has no counter {counter} (expected {counter} {op} {bound:g})")
            elif not OPERATORS[op](value, bound):
                failures.append(f"{r['name']}: {counter} = {value:.6g}, expected {op} {bound:g}")
    return failures


def main():
    if "--" not in sys.argv:
        raise SystemExit(__doc__)
    split = sys.argv.index("--")
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--expect", action="append", default=[], metavar="SPEC")
    options = parser.parse_args(sys.argv[1:split])
    command = sys.argv[split + 1:]
    if not command:
        raise SystemExit("check_benchmark: no program after --")
    expectations = [parse_expectation(e) for e in options.expect]
    program = os.path.basename(command[0])
    for attempt in (1, 2):
        records, failure = run_program(command)
        if failure is not None:
            print(f"check_benchmark: FAILED: {program}: {failure}")
            return 1
        failures = check_records(records)
        for f in failures:
            print(f"check_benchmark: FAILED: {program}: {f}")
        if failures:
            return 1
        misses = check_expectations(records, expectations)
        if not misses:
            break
        if attempt == 1:
            for miss in misses:
                print(f"check_benchmark: {program}: missed in the first run, measured again: {miss}")
            continue
        for miss in misses:
            print(f"check_benchmark: FAILED: {program}: missed in both runs: {miss}")
        return 1
    print(f"check_benchmark: {program}: {len(records)} benchmarks without error, every counter finite, "
          f"{len(expectations)} expectations met")
    return 0


def run_program(command):
    """Runs the benchmark program with JSON output: (its records, None), or (None, why it failed)."""
    program = os.path.basename(command[0])
    with tempfile.TemporaryDirectory() as directory:
        out = os.path.join(directory, "out.json")
        # Benchmarks time the framework as users run it: without dependency checking,
        # which the test presets turn on for every other test.
        environment = dict(os.environ, RLED_CHECK_DEPENDENCIES="0")
        code = subprocess.call(command + [f"--benchmark_out={out}", "--benchmark_out_format=json"], env=environment)
        if code != 0:
            return None, f"{program} exited with code {code}"
        try:
            with open(out, encoding="utf-8") as f:
                return json.load(f).get("benchmarks", []), None
        except (OSError, ValueError) as e:
            return None, f"cannot read its JSON output {out}: {e}"


if __name__ == "__main__":
    sys.exit(main())
