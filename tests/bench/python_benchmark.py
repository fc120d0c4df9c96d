#!/usr/bin/env python3
"""Speed of hexbench from Python, against the C++ benchmarks run beside it on the same machine.

Targets (issue 29):
  a single Hexapod.ik call from Python          <= 3 us
  Hexapod.ik on 1e5 poses, per pose             <= 2 x the C++ BM_LegLengths (kinematics_benchmark)
  Workspace.solve, warm (the Jacobian kept)     <= 1.1 x the C++ BM_SolveReusedJacobian (compliant_benchmark),
                                                   on the same 50 commands (compliant_benchmark.cc, commands())
  two threads, a workspace each                 >= 1.6 x the solves per second of one (the GIL is released
                                                   while solving; on a machine of at least 2 cores)

    python3 tests/bench/python_benchmark.py --build build [--scenarios scenarios] [--smoke]

Exit code 1 when a target is missed; --smoke runs everything small and checks nothing (CTest).
Medians of repeated runs; the C++ figures are the medians Google Benchmark reports.
"""

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import timeit

import numpy as np

import hexbench


def cpp_median(program, name, scenarios, smoke):
    """The median real time (s) of one C++ benchmark, run now."""
    with tempfile.TemporaryDirectory() as folder:
        out = os.path.join(folder, "out.json")
        arguments = [program, f"--benchmark_filter=^{name}(/|$)", f"--benchmark_out={out}", "--benchmark_out_format=json",
                     "--scenarios", scenarios]
        if smoke:
            arguments.append("--smoke")
        subprocess.run(arguments, check=True, capture_output=True, timeout=600)
        with open(out, encoding="utf-8") as f:
            runs = json.load(f)["benchmarks"]
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
    medians = [r for r in runs if r.get("aggregate_name") == "median"] or runs
    return medians[0]["real_time"] * scale[medians[0]["time_unit"]]


def median_per_call(call, number, repeat):
    return statistics.median(timeit.repeat(call, number=number, repeat=repeat)) / number


def commands(home, count):
    """compliant_benchmark.cc's commands: home + amplitude * sin(1 + 6n + k)."""
    amplitude = np.array([6e-3] * 3 + [0.6 * math.pi / 180] * 3)
    n = np.arange(count)[:, None]
    k = np.arange(6)[None, :]
    return home + amplitude * np.sin(1.0 + 6.0 * n + k)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default="build")
    parser.add_argument("--scenarios", default="scenarios")
    parser.add_argument("--smoke", action="store_true")
    a = parser.parse_args()
    bench = os.path.join(a.build, "tests", "bench")
    hexapod = hexbench.Hexapod.load(os.path.join(a.scenarios, "hexapod.yaml"))
    repeat = 3 if a.smoke else 7
    results = []

    pose = hexapod.home_pose + np.array([1e-3, -2e-3, 3e-3, 1e-3, 2e-3, -1e-3])
    single = median_per_call(lambda: hexapod.ik(pose), 200 if a.smoke else 20000, repeat)
    results.append(("ik, one pose from Python", single <= 3e-6, f"{single * 1e6:.3g} us, target 3 us"))

    count = 1000 if a.smoke else 100000
    rng = np.random.default_rng(1)
    poses = hexapod.home_pose + rng.uniform(-1, 1, (count, 6)) * ([6e-3] * 3 + [0.01] * 3)
    per_pose = median_per_call(lambda: hexapod.ik(poses), 1, repeat) / count
    cpp = cpp_median(os.path.join(bench, "kinematics_benchmark"), "BM_LegLengths", a.scenarios, a.smoke)
    results.append(("ik, 1e5 poses, per pose / C++ BM_LegLengths", per_pose / cpp <= 2.0,
                    f"{per_pose * 1e9:.3g} ns against {cpp * 1e9:.3g} ns: {per_pose / cpp:.3g}x, target 2x"))

    ws = hexbench.CompliantModel(hexapod).workspace()
    targets = commands(hexapod.home_pose, 50)
    ws.solve(targets[0])  # builds the Jacobian once, as the C++ benchmark does
    state = {"i": 0}

    def solve():
        ws.solve(targets[state["i"]])
        state["i"] = (state["i"] + 1) % len(targets)

    warm = median_per_call(solve, 20 if a.smoke else 500, repeat)
    cpp = cpp_median(os.path.join(bench, "compliant_benchmark"), "BM_SolveReusedJacobian", a.scenarios, a.smoke)
    results.append(("warm solve / C++ BM_SolveReusedJacobian", warm / cpp <= 1.1,
                    f"{warm * 1e3:.4g} ms against {cpp * 1e3:.4g} ms: {warm / cpp:.3g}x, target 1.1x"))

    def solves_per_second(threads, n):
        import threading  # noqa: PLC0415

        def work():
            own = hexbench.CompliantModel(hexapod).workspace()
            own.solve(targets[0])
            for i in range(n):
                own.solve(targets[i % len(targets)])

        def once():
            pool = [threading.Thread(target=work) for _ in range(threads)]
            for t in pool:
                t.start()
            for t in pool:
                t.join()

        return threads * n / median_per_call(once, 1, repeat)

    n = 20 if a.smoke else 400
    speedup = solves_per_second(2, n) / solves_per_second(1, n)
    if (os.cpu_count() or 1) >= 2:
        results.append(("two threads' solves per second / one thread's", speedup >= 1.6,
                        f"{speedup:.3g}x, target at least 1.6x"))

    missed = 0
    print("speed targets (medians):")
    for name, met, text in results:
        missed += 0 if met or a.smoke else 1
        print(f"  {name:48s} {text}  {'met' if met else 'MISSED'}")
    if a.smoke:
        print("smoke run (small problems): every benchmark ran; speed targets not checked")
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main())
