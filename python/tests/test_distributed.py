"""sinew.distributed on a LocalCluster of two worker processes (loopback only), one of which is
killed while it runs a trial: its task runs again, nothing is lost or written twice, and the
results equal a single-process run bit for bit. A failing trial is reported, the others finish,
and a second run skips what is done."""

import glob
import os
import signal

import numpy as np
import pytest

import sinew
from sinew import distributed as sd

distributed = pytest.importorskip("distributed")


def motion(model, frames, amplitude):
    t = np.linspace(0.0, 1.0, frames)
    table = {"time": t}
    for k, name in enumerate(model.user_coordinates):
        table[name] = np.full(frames, model.posture()[k])
    table["GH.z"] = 10.0 + amplitude * np.sin(np.pi * t)
    return table


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                       dashboard_address=None, silence_logs=40)
    with distributed.Client(cluster) as c:
        yield c
    cluster.close()


def test_trials_survive_a_killed_worker(client, model, tmp_path):
    trials = [sd.MotionTrial(f"raise_{k}", motion(model, 600, 40 + 5 * k),
                             hand_load=np.tile([0.0, -5.0 * k, 0.0], (600, 1)), options={"reactions": True})
              for k in range(6)]
    grid = np.array([model.posture({"GH.z": z, "UH": 60}) for z in (20, 50, 80)])
    trials += [sd.PostureTrial(f"grid_{w}", grid, options={"hand_load": (0, -w, 0)}) for w in (10, 40)]
    broken = {k: v for k, v in motion(model, 20, 40).items() if k != "UR"}
    trials.append(sd.MotionTrial("broken", broken))

    killed = []

    def kill_once(done, total, name):
        if killed:
            return
        busy = [w for w, keys in client.processing().items() if keys]
        if busy:
            pid = client.run(os.getpid, workers=[busy[0]])[busy[0]]
            os.kill(pid, signal.SIGKILL)
            killed.append(pid)

    report = sd.run_trials(trials, str(tmp_path), client, progress=kill_once)
    assert killed, "no worker was busy to kill"
    assert sorted(report.done) == sorted(t.name for t in trials if t.name != "broken")
    assert list(report.failed) == ["broken"] and "UR" in report.failed["broken"]
    assert (tmp_path / "broken.error.txt").exists() and not (tmp_path / "broken.npz").exists()
    written = sorted(os.path.basename(p) for p in glob.glob(str(tmp_path / "*")))
    assert written == sorted([t.name + ".npz" for t in trials if t.name != "broken"] + ["broken.error.txt"])
    for t in trials[:-1]:
        mine = sd.load_result(str(tmp_path), t.name)
        alone = sd.compute(t)
        assert mine.keys() == alone.keys()
        for key in alone:
            assert np.array_equal(mine[key], alone[key]), (t.name, key)
    # Done trials are skipped; the failed one is tried again (and fails again).
    again = sd.run_trials(trials, str(tmp_path), client, progress=False)
    assert sorted(again.skipped) == sorted(report.done) and again.done == [] and list(again.failed) == ["broken"]
