#!/usr/bin/env python3
"""A parameter study through sinew.distributed: muscle activations and the feasible elevation
torque against the load in the hand, over a grid of arm postures, on a local Dask cluster.

Each trial is one hand load; it solves every posture of the grid (humeral elevation GH.z ×
elbow flexion UH) as `sinew pose --hand-load 0,-W,0` would. Results go to OUT/<trial>.npz
(a rerun skips what is there); the figure to OUT/parameter_study.png.

    PYTHONPATH=build/python python3 examples/parameter_study.py [--out study] [--workers 2]

On a real cluster give the scheduler's address (--scheduler tcp://host:8786; docs/distributed.md).
"""

import argparse
import os

import numpy as np

import sinew
from sinew import distributed as sd

LOADS = [0, 10, 20, 30, 40, 60, 80]                  # N, downward at the hand
ELEVATIONS = np.arange(10.0, 91.0, 10.0)            # GH.z, deg
ELBOW = [0.0, 45.0, 90.0]                           # UH, deg
SHOWN = ["deltoid_lateral", "supraspinatus", "infraspinatus", "biceps_long", "trapezius_upper"]


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", default="parameter_study")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--scheduler", help="address of a running Dask scheduler (default: a LocalCluster)")
    args = p.parse_args()

    from distributed import Client, LocalCluster
    model = sinew.default_model()
    grid = np.array([model.posture({"GH.z": z, "UH": u}) for u in ELBOW for z in ELEVATIONS])
    trials = [sd.PostureTrial(f"load_{w:03d}N", grid, options={"hand_load": (0.0, -float(w), 0.0)}) for w in LOADS]
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        client = Client(LocalCluster(n_workers=args.workers, threads_per_worker=1, host="127.0.0.1",
                                     dashboard_address=None))
    with client:
        report = sd.run_trials(trials, args.out, client)
    print(f"done {len(report.done)}, skipped {len(report.skipped)}, failed {len(report.failed)} "
          f"in {report.seconds:.1f} s")
    for name, why in report.failed.items():
        print(f"  {name}: {why}")
    plot(model, trials, args.out)


def plot(model, trials, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    results = {t.name: sd.load_result(out, t.name) for t in trials if os.path.exists(sd.result_path(out, t.name))}
    lines = list(model.lines[k].name for k in range(len(model.lines)))
    shown = [n for n in SHOWN if n in lines]
    n_e = len(ELEVATIONS)
    fig, axes = plt.subplots(1, len(ELBOW) + 1, figsize=(4.2 * (len(ELBOW) + 1), 4), constrained_layout=True)
    loads = [w for w, t in zip(LOADS, trials) if t.name in results]
    # Activations at 90° elbow flexion against the load, one curve per elevation.
    for e, ax in zip(range(len(ELBOW)), axes[:-1]):
        for name in shown:
            l = lines.index(name)
            mean = [np.nanmean(results[t.name]["activations"][e * n_e:(e + 1) * n_e, l])
                    for t in trials if t.name in results]
            ax.plot(loads, mean, marker="o", label=name)
        ax.set_title(f"UH = {ELBOW[e]:.0f}°: mean over GH.z")
        ax.set_xlabel("hand load (N)")
        ax.set_ylabel("activation")
        ax.set_ylim(0, 1)
    axes[0].legend(fontsize=7)
    # Feasible GH.z torque range against elevation, elbow straight, per load.
    ax = axes[-1]
    k = list(next(iter(results.values()))["axes"]).index("GH.z")
    for t, w in zip(trials, LOADS):
        if t.name not in results:
            continue
        r = results[t.name]["ranges"][:n_e, k]
        line, = ax.plot(ELEVATIONS, results[t.name]["requested"][:n_e, k], label=f"{w} N")
        ax.plot(ELEVATIONS, r[:, 1], linestyle="--", color=line.get_color(), linewidth=0.8)
    ax.set_title("GH.z torque (UH = 0°): requested —, largest --", fontsize=9)
    ax.set_xlabel("GH.z (deg)")
    ax.set_ylabel("torque (N·m)")
    ax.legend(fontsize=7)
    path = os.path.join(out, "parameter_study.png")
    fig.savefig(path, dpi=110)
    print(f"figure: {path}")


if __name__ == "__main__":
    main()
