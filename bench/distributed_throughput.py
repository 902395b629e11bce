#!/usr/bin/env python3
"""Throughput of sinew.distributed on a LocalCluster (docs/distributed.md): frames/s per worker
for motion trials (hand load, Σa² solve, reactions), and the cost per task of the machinery
alone (trials of 2 frames: scheduling, pickling, the atomic write).

    PYTHONPATH=build/python python3 bench/distributed_throughput.py [--workers 2] [--trials 16]
"""

import argparse
import os
import tempfile
import time

import numpy as np

import sinew
from sinew import distributed as sd


def motion(model, frames, amplitude):
    t = np.linspace(0.0, 10.0, frames)
    table = {"time": t}
    for k, name in enumerate(model.user_coordinates):
        table[name] = np.full(frames, model.posture()[k])
    table["GH.z"] = 10.0 + amplitude * np.sin(np.pi * t / 10.0)
    table["UH"] = 20.0 + 6.0 * t
    return table


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--trials", type=int, default=16)
    p.add_argument("--frames", type=int, default=5000)
    args = p.parse_args()
    from distributed import Client, LocalCluster

    model = sinew.default_model()
    big = [sd.MotionTrial(f"m{k}", motion(model, args.frames, 40 + k),
                          hand_load=np.tile([0.0, -10.0 - k, 0.0], (args.frames, 1)), options={"reactions": True})
           for k in range(args.trials)]
    tiny = [sd.MotionTrial(f"t{k}", motion(model, 2, 40)) for k in range(200)]

    start = time.perf_counter()
    sd.compute(big[0])
    alone = time.perf_counter() - start
    print(f"one trial in this process: {args.frames} frames in {alone:.3f} s = {args.frames / alone:.0f} frames/s")

    with LocalCluster(n_workers=args.workers, threads_per_worker=1, host="127.0.0.1", dashboard_address=None,
                      silence_logs=40) as cluster, Client(cluster) as client, tempfile.TemporaryDirectory() as out:
        client.submit(sd.compute, tiny[0]).result()  # workers warm: sinew imported, model loaded
        r = sd.run_trials(big, os.path.join(out, "big"), client, progress=False)
        frames = args.trials * args.frames
        size = os.path.getsize(sd.result_path(os.path.join(out, "big"), "m0"))
        print(f"{args.trials} trials x {args.frames} frames on {args.workers} workers: {r.seconds:.2f} s = "
              f"{frames / r.seconds:.0f} frames/s ({frames / r.seconds / args.workers:.0f} per worker); "
              f"{size / 1e6:.1f} MB per trial written")
        r = sd.run_trials(tiny, os.path.join(out, "tiny"), client, progress=False)
        print(f"200 trials of 2 frames on {args.workers} workers: {r.seconds:.2f} s = "
              f"{1000 * r.seconds / 200:.1f} ms per trial end to end ({len(tiny) / r.seconds:.0f} trials/s)")


if __name__ == "__main__":
    main()
