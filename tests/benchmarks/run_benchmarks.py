#!/usr/bin/env python3
"""Runs rled's benchmark programs and writes docs/benchmarks.md.

Builds nothing: it runs the programs of an existing build (default build/release, made by
`cmake --preset release && cmake --build --preset release`) with JSON output and writes one
table per program, each figure next to its peer measured in the same run (the framework
against the same arithmetic written by hand, the arm's math against Orocos KDL on the
paper's arm and on every arm of diagrams/robots/, the reference scenario against its tight
run, tuning on 1 thread against 2), since the machines are shared and absolute times drift.
The header says when, on which CPU and at which commit.

  python3 tests/benchmarks/run_benchmarks.py [--build-dir build/release] [--output docs/benchmarks.md]
                                              [--repetitions 3] [--quick]

--quick runs the ctest smoke settings (minimal times, short scenarios): for checking this
script, not for figures. Single-threaded programs run pinned to one core (taskset -c 1) when
taskset is available.
"""

import argparse
import datetime
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TIME_UNIT_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


class Program:
    def __init__(self, name, pinned, environment, quick_environment):
        self.name = name
        self.pinned = pinned
        self.environment = environment
        self.quick_environment = quick_environment


PROGRAMS = [
    Program("framework_benchmark", True, {}, {}),
    Program("manipulator_benchmark", True, {}, {}),
    Program("robot_files_benchmark", True, {}, {}),
    Program("analytic_ik_benchmark", True, {}, {}),
    Program("ur_ik_benchmark", True, {}, {}),
    Program("ik_block_benchmark", True, {}, {}),
    # The from-scratch study on 10,000 poses per arm, as TRAC-IK's benchmark.
    Program("numeric_ik_benchmark", True, {"RLED_IK_POSES": "10000"}, {"RLED_IK_POSES": "200"}),
    Program("reference_scenario_benchmark", True, {}, {"RLED_BENCH_DURATION": "0.5"}),
    # Two threads against one: not pinned.
    Program("tuning_benchmark", False, {}, {"RLED_BENCH_EVALS": "12", "RLED_BENCH_DURATION": "0.3"}),
]


def run_program(program, build_dir, repetitions, quick):
    """Runs one program; returns {run_name: record}, the median over repetitions if any."""
    binary = os.path.join(build_dir, "tests", "benchmarks", program.name)
    if not os.path.exists(binary):
        raise SystemExit(f"run_benchmarks: {binary} does not exist (build the release preset first)")
    env = dict(os.environ)
    env.update(program.quick_environment if quick else program.environment)
    with tempfile.TemporaryDirectory() as directory:
        out = os.path.join(directory, "out.json")
        command = [binary, f"--benchmark_out={out}", "--benchmark_out_format=json"]
        if quick:
            command.append("--benchmark_min_time=0.001")
        elif repetitions > 1 and program.name != "tuning_benchmark":  # tuning runs its own rounds
            command += [f"--benchmark_repetitions={repetitions}", "--benchmark_report_aggregates_only=false"]
        if program.pinned and shutil.which("taskset"):
            command = ["taskset", "-c", "1"] + command
        print("run_benchmarks: " + " ".join(command), file=sys.stderr, flush=True)
        code = subprocess.call(command, env=env, stdout=sys.stderr)
        if code != 0:
            raise SystemExit(f"run_benchmarks: {program.name} exited with code {code}")
        with open(out, encoding="utf-8") as f:
            records = json.load(f)["benchmarks"]
    by_run = {}
    for r in records:
        if r.get("error_occurred"):
            raise SystemExit(f"run_benchmarks: {program.name}: {r['name']}: {r.get('error_message', '')}")
        run_name = r.get("run_name", r["name"])
        if r.get("run_type") == "aggregate":
            if r.get("aggregate_name") == "median":
                by_run[run_name] = r
        elif run_name not in by_run or by_run[run_name].get("run_type") != "aggregate":
            by_run[run_name] = r  # the last repetition until the median arrives
    return by_run


def cpu_ns(record):
    return record["cpu_time"] * TIME_UNIT_NS[record.get("time_unit", "ns")]


def fmt(value, digits=3):
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "–"
    if value == 0:
        return "0"
    magnitude = abs(value)
    if magnitude >= 1e5 or magnitude < 1e-3:
        return f"{value:.2e}"
    return f"{value:.{digits}g}" if magnitude < 10 ** digits else f"{value:.0f}"


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def framework_section(runs):
    rows = []
    for name, r in runs.items():
        if "ChainDerivatives" not in name:
            continue
        kind = "gain" if "Gain" in name else "pass-through"
        _, blocks, width = name.split("/")[:3]
        rows.append([kind, blocks, width, fmt(cpu_ns(r)), fmt(r["ns_per_block"]), fmt(r["hand_written_ns"]),
                     fmt(r["vs_hand_written"])])
    text = ["## Framework overhead (`framework_benchmark`)", "",
            "Derivative evaluation of a diagram in which a state-holding block feeds a chain of N blocks "
            "that feeds a second one (x₁' = x₂, x₂' = G x₁), at a new time and state every evaluation, "
            "so that every block is computed each time; the peer is the same arithmetic written by hand, "
            "measured in the same run. Both loops include the Euler step of time and state between "
            "evaluations; ns / block is ns / evaluation over N, fixed costs included. Thread CPU time.", "",
            table(["chain", "blocks", "width", "framework ns / evaluation", "ns / block",
                   "hand-written ns / evaluation", "framework / hand-written"], rows)]
    step = runs.get("BM_PendulumDemoStep")
    if step is not None:
        text += ["", f"Pendulum demo, one RK4 step of 1 ms with its logger: {fmt(cpu_ns(step))} ns; "
                     f"heap allocations per step after initialization: {fmt(step['allocations_per_step'])}."]
    return "\n".join(text)


# (label, rled benchmark, KDL benchmark): each pair computes the same outputs (the pairs of
# manipulator_benchmark's own summary).
MANIPULATOR_PAIRS = [
    ("FK, tool frame only", "ToolFrame", "ForwardKinematics"),
    ("FK, all frames", "ForwardKinematics", "ForwardKinematicsAllFrames"),
    ("Jacobian", "Jacobian", "Jacobian"),
    ("J̇", "JacobianDot", "JacobianDot"),
    ("M (CRBA vs JntToMass)", "MassMatrix", "MassMatrix"),
    ("RNEA", "Rnea", "Rnea"),
    ("forward dynamics (ABA)", "ForwardDynamics", "ForwardDynamics"),
    ("forward dynamics (CRBA + LLT)", "CrbaForwardDynamics", "ForwardDynamics"),
    ("IK: analytic, 8 solutions vs LMA, 1", "InverseKinematics", "InverseKinematics"),
    ("IK: analytic, 1 solution vs LMA, 1", "InverseKinematicsOne", "InverseKinematics"),
    ("IK: numeric (Ipopt) vs LMA, 1e-9", "NumericInverseKinematics", "NumericInverseKinematics"),
]


def manipulator_section(runs):
    rows = []
    for label, ours, theirs in MANIPULATOR_PAIRS:
        a, b = runs.get("BM_Rled_" + ours), runs.get("BM_Kdl_" + theirs)
        if a is None or b is None:
            continue
        agreement = b.get("max_abs_diff_vs_rled")
        rows.append([label, fmt(cpu_ns(a)), fmt(cpu_ns(b)), fmt(cpu_ns(b) / cpu_ns(a)),
                     fmt(agreement) if agreement is not None else ""])
    only = []
    for name, r in runs.items():
        if name.startswith("BM_Rled_OperationalToJointSpace"):
            only.append(["q̇, q̈" + (", q⃛" if name.endswith("/1") else "") + " from the tool's motion",
                         fmt(cpu_ns(r))])
    text = ["## Arm kinematics and dynamics against Orocos KDL (`manipulator_benchmark`)", "",
            "The paper's arm, 64 random states per call, thread CPU time per call; speed-up = KDL / rled. "
            "Agreement: the largest difference between the two libraries' outputs over the 64 states "
            "(in the outputs' units; empty where the outputs differ in kind).", "",
            table(["call", "rled ns", "KDL ns", "speed-up", "agreement"], rows)]
    if only:
        text += ["", "Without a KDL peer:", "", table(["call", "rled ns"], only)]
    return "\n".join(text)


# (label, benchmark) of robot_files_benchmark, and its arms (diagrams/robots/<arm>.urdf).
ROBOT_FILES_CALLS = [
    ("tool pose", "BM_ToolPose"),
    ("Jacobian", "BM_Jacobian"),
    ("J̇", "BM_JacobianDot"),
    ("M (CRBA vs JntToMass)", "BM_MassMatrix"),
    ("RNEA", "BM_Rnea"),
    ("g(q) (vs JntToGravity)", "BM_Gravity"),
    ("forward dynamics (ABA vs ChainFdSolver_RNE)", "BM_ForwardDynamics"),
]
ROBOT_FILES_ARMS = ["paper_arm", "puma560", "ur5", "kr6r700", "panda"]


def robot_files_section(runs):
    ratios, times, worst = [], [], 0.0
    for label, name in ROBOT_FILES_CALLS:
        cells = [runs.get(f"{name}/{arm}") for arm in ROBOT_FILES_ARMS]
        if all(r is None for r in cells):
            continue
        ratios.append([label] + [fmt(r["kdl_over_rled"]) if r else "" for r in cells])
        times.append([label] + [f"{fmt(r['rled_ns'])} / {fmt(r['kdl_ns'])}" if r else "" for r in cells])
        worst = max([worst] + [r["max_abs_diff_vs_rled"] for r in cells if r])
    return "\n".join(["## Every shipped arm against Orocos KDL (`robot_files_benchmark`)", "",
                       "Each arm of diagrams/robots/ read from its URDF by both libraries (rled's LoadRobot, KDL's "
                       "kdl_parser), 64 random states per call, the two libraries timed in alternating blocks of "
                       "the same states (thread CPU time per call, averaged over the blocks). Speed-up = KDL / rled; target ≥ 3 on every call "
                       "and arm. KDL's JntToCoriolis (the vector C q̇) has no rled peer and is not timed.", "",
                       table(["call"] + ROBOT_FILES_ARMS, ratios), "",
                       "rled ns / KDL ns per call:", "",
                       table(["call"] + ROBOT_FILES_ARMS, times), "",
                       f"Agreement: the largest difference between the two libraries' outputs over every call, "
                       f"arm and state: {fmt(worst)} (in the outputs' units)."])


def analytic_ik_section(runs):
    rows = []
    for name, r in runs.items():
        if name.startswith("BM_Opw_Solve/"):
            arm = name.split("/")[1]
            one = runs.get("BM_Opw_SolveOne/" + arm)
            rows.append([arm, fmt(r["ns_per_solve"]), fmt(cpu_ns(one)) if one else "", fmt(r["kdl_lma_ns"]),
                         fmt(r["kdl_lma_over_opw"]), fmt(r["max_pose_error"])])
    paper = runs.get("BM_Opw_Solve/paper")
    text = ["## Analytic IK of the OPW arms (`analytic_ik_benchmark`)", "",
            "OpwInverseKinematics, 1,024 poses from random q per arm, thread CPU time per call; KDL's "
            "ChainIkSolverPos_LMA finds one solution from a warm start 0.1 rad away (64 poses). Pose error: "
            "the largest ‖FK(q) − pose‖ over every solution. Target: all 8 solutions in at most 1 µs.", "",
            table(["arm", "8 solutions, ns", "solution 2, ns", "KDL LMA ns", "LMA / OPW", "pose error"], rows)]
    if paper is not None and "vs_geometric" in paper:
        text += ["", f"On the paper's arm, OPW / geometric method (same run): {fmt(paper['vs_geometric'])}; "
                     f"largest joint difference between the two: {fmt(paper['max_diff_vs_geometric'])} rad."]
    return "\n".join(text)


UR_ARMS = ["UR5", "UR10", "UR5e", "UR5 (URDF)"]


def ur_ik_section(runs):
    rows = []
    for index, arm in enumerate(UR_ARMS):
        every, one, lma = (runs.get(f"{name}/{index}")
                           for name in ("BM_Rled_UrIkAll", "BM_Rled_UrIkOne", "BM_Kdl_UrLma"))
        if every is None or one is None or lma is None:
            continue
        rows.append([arm, fmt(cpu_ns(every)), fmt(cpu_ns(one)), fmt(cpu_ns(lma)), fmt(cpu_ns(lma) / cpu_ns(every)),
                     fmt(every["max_pose_error"])])
    return "\n".join(["## UR-class analytic IK against KDL's LMA (`ur_ik_benchmark`)", "",
                      "UrInverseKinematics on 64 poses FK(q) of random q per arm, thread CPU time per call: all 8 "
                      "solutions, one numbered solution, and KDL's ChainIkSolverPos_LMA (one solution, from q "
                      "perturbed by up to 0.1 rad) on the same poses. Pose error: the largest |FK(solution) − pose| "
                      "over every solution. Target: all 8 solutions under 1000 ns.", "",
                      table(["arm", "all 8, ns", "one, ns", "KDL LMA, ns", "LMA / all 8", "pose error"], rows)])


def ik_block_section(runs):
    r = runs.get("BM_IkBlockSolve/iterations:5")
    if r is None:
        return ""
    rows = [["offset_wrist (6 joints, no closed form)", fmt(r["us_per_call"]), fmt(r["kdl_lma_us_per_call"]),
             fmt(r["kdl_lma_over_rled"]), fmt(r["failure_rate"]), fmt(r["max_q_error_rad"])]]
    return "\n".join(["## The IK block's numeric solver against KDL's LMA (`ik_block_benchmark`)", "",
                      "LevenbergMarquardtIkSolver (tolerance 1e-12 m and rad) on 4,000 poses of a smooth joint path "
                      "sampled every 1 ms, each seeded as the IK block seeds it (its unwrap reference), and KDL's "
                      "ChainIkSolverPos_LMA (eps 1e-10) on the same poses from the same seeds; thread CPU time per "
                      "solve. q error: the largest |q − generating q| of rled's solutions. Target: a solve far "
                      "below an LMA solve (the ctest bound is 3×).", "",
                      table(["arm", "rled, µs", "KDL LMA, µs", "LMA / rled", "rled failures", "q error, rad"], rows)])


def numeric_ik_section(runs):
    arms = {"0": "paper's arm (6 joints, no limits)", "1": "Panda-class (7 joints, Franka's limits)"}
    tracking = []
    for arm, label in arms.items():
        ours, theirs = runs.get(f"BM_Rled_Tracking/{arm}"), runs.get(f"BM_Kdl_LmaTracking/{arm}")
        if ours is None:
            continue
        tracking.append([label, fmt(ours["us_per_call"]), fmt(ours["us_per_call_best_block"]),
                         fmt(ours["mean_iterations"]), fmt(ours["failure_rate"]),
                         fmt(theirs["us_per_call"]) if theirs else "", fmt(theirs["failure_rate"]) if theirs else ""])
    scratch = []
    for arm, label in arms.items():
        r = runs.get(f"BM_FromScratch/{arm}/iterations:1")
        if r is None:
            continue
        scratch.append([label, f"{r['poses']:.0f}",
                        f"{100 * r['success_rate']:.2f} %", fmt(r["median_us"]),
                        f"{100 * r['kdl_lma_success_rate']:.2f} % ({100 * r['kdl_lma_within_limits_rate']:.2f} %)",
                        fmt(r["kdl_lma_median_us"]),
                        f"{100 * r['kdl_nrjl_success_rate']:.2f} %", fmt(r["kdl_nrjl_median_us"])])
    text = ["## Numeric IK for any chain against Orocos KDL (`numeric_ik_benchmark`)", "",
            "Tracking: one call per 1 ms sample of a smooth joint path (each joint over half its range at "
            "0.7–1.5 rad/s), warm-started from the previous solution, tolerance 1e-9 m and rad; thread CPU time "
            "per call (mean, and the fastest block of 64 calls). KDL: `ChainIkSolverPos_LMA` (L = 1, eps = 1e-9) "
            "warm-started the same way. Target: 5 µs.", "",
            table(["arm", "rled µs", "rled µs, best block", "iterations", "failures", "KDL LMA µs", "KDL failures"],
                  tracking), "",
            "From scratch, as TRAC-IK's benchmark: random reachable poses (FK of q uniform within the limits, "
            "[−π, π] without limits), seeded from mid-range, 1e-5 tolerance, 5 ms wall-clock timeout; medians "
            "of the wall time over all poses (a failure counts its 5 ms). `RandomRestartInverseKinematics` against "
            "KDL's `ChainIkSolverPos_LMA` (L = 1, eps = 1e-5, in brackets the share also within the limits, which "
            "LMA ignores) and `ChainIkSolverPos_NR_JL` (one iteration per call in the timed loop, as TRAC-IK's "
            "benchmark), on the same poses in the same run. Target: ≥ 99.5 %.", "",
            table(["arm", "poses", "rled success", "rled median µs", "LMA success", "LMA median µs",
                   "NR_JL success", "NR_JL median µs"], scratch)]
    return "\n".join(text)


def reference_section(runs):
    rows, controller = [], []
    for name, r in runs.items():
        if name.startswith("BM_ReferenceScenario/"):
            setting = name.split("/")[1]
            rows.append([setting, fmt(r["cpu_s"]), fmt(r["rtf_cpu"]), f"{r['steps']:.0f}", f"{r['f_evals']:.0f}",
                         fmt(r["max_dq_rad"])])
    evaluation = {n: r for n, r in runs.items() if n.startswith("BM_ControllerEvaluation")}
    ratio = runs.get("BM_ControllerJerkOverJerkFree")
    text = ["## The paper's reference scenario (`reference_scenario_benchmark`)", "",
            "The 8 s scenario (docs/model.md §4) per integrator setting: thread CPU time per run, real-time "
            "factor on it, and the largest joint-angle difference over the log samples against a tight run "
            "(cvode-bdf, rtol 1e-10, atol 1e-13) made in the same program.", "",
            table(["setting", "CPU s per run", "real-time factor", "steps", "f evaluations", "max Δq, rad"], rows)]
    if ratio is not None:
        text += ["", "The controller with the reference it needs, per evaluation (thread CPU time), in "
                     "alternating blocks of 2,000 evaluations:", "",
                 table(["law", "ns / evaluation"],
                       [["(55), without jerk", fmt(ratio["jerk_free_ns"])],
                        ["(51), with jerk", fmt(ratio["with_jerk_ns"])],
                        ["(51) / (55)", fmt(ratio["jerk_over_jerk_free"])]])]
    elif evaluation:
        text += ["", table(["benchmark", "ns / evaluation"], [[n, fmt(r["ns_per_eval"])] for n, r in evaluation.items()])]
    return "\n".join(text)


def tuning_section(runs):
    r = next((r for n, r in runs.items() if n.startswith("BM_TuningEvaluations")), None)
    if r is None:
        return ""
    rows = [["evaluations (failed)", f"{r['evaluations']:.0f} ({r['failed']:.0f})"],
            ["wall s, 1 thread", fmt(r["wall_1_thread_s"])],
            ["wall s, 2 threads", fmt(r["wall_2_threads_s"])],
            ["speed-up, 1 thread / 2 threads", fmt(r["speedup"])],
            ["CPU per evaluation, 1 thread / 2 threads", fmt(r["cpu_efficiency"])],
            ["evaluations per s, 2 threads", fmt(r["evals_per_s_2_threads"])]]
    return "\n".join(["## Tuning throughput (`tuning_benchmark`)", "",
                      "Evaluations of the paper's scenario through the tuner (GN_ISRES), in rounds of a 1-thread "
                      "run followed by a 2-thread run of the same problem; medians over the rounds. The speed-up "
                      "needs two otherwise idle cores; the CPU ratio does not.", "",
                      table(["", "value"], rows)])


SECTIONS = {
    "framework_benchmark": framework_section,
    "manipulator_benchmark": manipulator_section,
    "robot_files_benchmark": robot_files_section,
    "analytic_ik_benchmark": analytic_ik_section,
    "ur_ik_benchmark": ur_ik_section,
    "ik_block_benchmark": ik_block_section,
    "numeric_ik_benchmark": numeric_ik_section,
    "reference_scenario_benchmark": reference_section,
    "tuning_benchmark": tuning_section,
}


def output_of(command):
    try:
        return subprocess.run(command, capture_output=True, text=True, check=True, cwd=ROOT).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def cpu_model():
    for line in output_of(["lscpu"]).splitlines():
        if line.startswith("Model name:"):
            return line.split(":", 1)[1].strip()
    return "unknown"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build-dir", default=os.path.join(ROOT, "build", "release"))
    parser.add_argument("--output", default=os.path.join(ROOT, "docs", "benchmarks.md"))
    parser.add_argument("--repetitions", type=int, default=3, help="per benchmark; the tables show medians")
    parser.add_argument("--quick", action="store_true", help="the smoke settings: checks this script only")
    parser.add_argument("--only", action="append", choices=[p.name for p in PROGRAMS],
                        help="run only these programs (repeatable)")
    options = parser.parse_args()
    started = datetime.datetime.now(datetime.timezone.utc)
    load = os.getloadavg()[0]
    # The commit of the tree as the run starts: one made during the run is not what ran.
    commit = output_of(["git", "describe", "--always", "--dirty"])
    sections = []
    for program in PROGRAMS:
        if options.only and program.name not in options.only:
            continue
        runs = run_program(program, options.build_dir, options.repetitions, options.quick)
        sections.append(SECTIONS[program.name](runs))
    header = [
        "# Benchmarks",
        "",
        "Written by `python3 tests/benchmarks/run_benchmarks.py` from the release build; every figure "
        "below is from that one run. Run it again to reproduce them on another machine.",
        "",
        f"- Date: {started.strftime('%Y-%m-%d %H:%M')} UTC",
        f"- CPU: {cpu_model()}, {os.cpu_count()} cores"
        + (" (single-threaded programs pinned to core 1)" if shutil.which("taskset") else ""),
        f"- Commit: {commit} (the source tree when the run started; the build is assumed to match it)",
        f"- Load average (1 min) at the start: {load:.1f}, at the end: {os.getloadavg()[0]:.1f} "
        "(other work on the machine slows wall times; thread CPU times and same-run ratios less so)",
        f"- Repetitions: {'smoke settings (--quick), not figures' if options.quick else options.repetitions}"
        + ("" if options.quick else " per benchmark (medians), the tuning benchmark its own rounds"),
    ]
    with open(options.output, "w", encoding="utf-8") as f:
        f.write("\n".join(header) + "\n\n" + "\n\n".join(s for s in sections if s) + "\n")
    print(f"run_benchmarks: wrote {options.output}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
