#!/usr/bin/env python3
"""The Python binding's overhead: Model.evaluate_many and sinew.run on 10 000 postures against
the same engine calls made from C++ (bench_python_baseline), measured in the same run, one
thread each, alternating round by round. Prints the medians of the times and of the per-round
ratios Python / C++ (target: within 1.10).

    PYTHONPATH=build/python python3 bench/python_overhead.py [--build build] [--repetitions 5]
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import sinew

FRAMES = 10000


def postures(model):
    """A smooth motion through the workspace: every user coordinate at its default, the
    humerus raised and lowered in two planes and the elbow flexed."""
    t = np.linspace(0.0, 1.0, FRAMES)
    table = {"time": t * 10.0}
    for k, name in enumerate(model.user_coordinates):
        table[name] = np.full(FRAMES, model.posture()[k])
    table["GH.z"] = 10.0 + 70.0 * np.sin(np.pi * t)
    table["GH.y"] = 30.0 * np.sin(4 * np.pi * t)
    table["UH"] = 20.0 + 80.0 * t
    return table


def median_seconds(f, repetitions):
    times = []
    for _ in range(repetitions):
        start = time.perf_counter()
        f()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default="build")
    parser.add_argument("--repetitions", type=int, default=5)
    args = parser.parse_args()
    model = sinew.default_model()
    motion = postures(model)
    hand = np.tile([0.0, -20.0, 0.0], (FRAMES, 1))
    q = np.column_stack([motion[name] for name in model.user_coordinates])

    evaluate = lambda: model.evaluate_many(q, threads=1)
    previous = model.evaluate_many(q, threads=1)
    evaluate_out = lambda: model.evaluate_many(q, threads=1, out=previous)
    solve = lambda: sinew.run(model, motion, hand_load=hand, threads=1)
    cases = [("evaluate_many (C++: new result arrays)", "BM_EvaluatePostures/1", evaluate),
             ("evaluate_many out= (C++: arrays reused)", "BM_EvaluatePostures/0", evaluate_out),
             ("run, hand load, solve", "BM_RunValues", solve)]
    # The machine is shared and noisy: C++ and Python alternate, round by round, and each
    # round gives a ratio; the medians of the times and of the ratios are reported.
    times = {label: ([], []) for label, _, _ in cases}
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "motion.csv")
        with open(path, "w") as f:
            f.write(",".join(["time"] + model.user_coordinates) + "\n")
            for r in range(FRAMES):
                f.write(",".join(repr(float(motion[c][r])) for c in ["time"] + model.user_coordinates) + "\n")
        bench = os.path.join(args.build, "bench", "bench_python_baseline")
        for _ in range(args.repetitions):
            out = subprocess.run([bench, "--benchmark_format=json", "--benchmark_min_time=0.4"],
                                 env={**os.environ, "SINEW_BENCH_MOTION": path}, capture_output=True, text=True,
                                 check=True)
            cpp = {b["run_name"].replace("/real_time", ""): b["real_time"] / 1000.0  # ms -> s
                   for b in json.loads(out.stdout)["benchmarks"]}
            python = {id(f): median_seconds(f, 2) for f in (evaluate, evaluate_out, solve)}
            for label, name, f in cases:
                times[label][0].append(cpp[name])
                times[label][1].append(python[id(f)])
    print(f"{FRAMES} postures, 1 thread, medians of {args.repetitions} alternating rounds")
    print(f"{'':44s} {'C++ (s)':>9s} {'Python (s)':>11s} {'ratio':>7s} {'Python frames/s':>16s}")
    for label, _, _ in cases:
        c, p = times[label]
        ratio = statistics.median(b / a for a, b in zip(c, p))
        print(f"{label:44s} {statistics.median(c):9.4f} {statistics.median(p):11.4f} {ratio:7.3f} "
              f"{FRAMES / statistics.median(p):16.0f}")


if __name__ == "__main__":
    sys.exit(main())
