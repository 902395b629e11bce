"""Threads give the same bits; run()'s table inputs and errors."""

import numpy as np
import pytest

import sinew


def long_motion(model, frames):
    """A slow raise and lower of the arm over `frames` frames (degrees), as a column mapping."""
    t = np.linspace(0.0, 1.0, frames)
    user = model.user_coordinates
    base = model.posture()
    table = {"time": t}
    for k, name in enumerate(user):
        table[name] = np.full(frames, base[k])
    table["GH.z"] = 10.0 + 70.0 * np.sin(np.pi * t)
    table["UH"] = 20.0 + 60.0 * t
    return table


def test_run_threads_identical(model):
    motion = long_motion(model, 1300)  # three cold-started blocks of 512 frames
    hand = np.tile([0.0, -20.0, 0.0], (1300, 1))
    one = sinew.run(model, motion, hand_load=hand, reactions=True, threads=1)
    two = sinew.run(model, motion, hand_load=hand, reactions=True, threads=2)
    assert one.summary["threads"] == 1 and two.summary["threads"] == 2
    for c in one:
        assert np.array_equal(one[c], two[c]), c
    assert one.summary["infeasible"] == 0


def test_evaluate_many_threads_identical(model):
    q = np.array([model.posture({"GH.z": 10 + 70 * s, "UH": 20 + 60 * s}) for s in np.linspace(0, 1, 1100)])
    one = model.evaluate_many(q, threads=1)
    two = model.evaluate_many(q, threads=2)
    for key in one:
        assert np.array_equal(one[key], two[key], equal_nan=key != "valid"), key
    # Written over a previous result: the same arrays, the same numbers.
    again = model.evaluate_many(q, threads=2, out=two)
    assert all(again[key] is two[key] for key in two)
    for key in one:
        assert np.array_equal(one[key], again[key], equal_nan=key != "valid"), key
    with pytest.raises(sinew.InputError, match=r"out\[q\]"):
        model.evaluate_many(q[:10], out=two)


def test_run_input_errors(model, examples, tmp_path):
    motion = long_motion(model, 10)
    with pytest.raises(sinew.InputError, match="not both"):
        sinew.run(model, motion, torques=examples / "arm_raise_torques.sto", hand_load=np.zeros((10, 3)))
    with pytest.raises(sinew.InputError, match="'time' column"):
        sinew.run(model, {"GH.z": [1.0, 2.0]})
    bad = dict(motion)
    bad["time"] = bad["time"][::-1].copy()
    with pytest.raises(sinew.InputError, match="time must increase") as e:
        sinew.run(model, bad)
    assert e.value.file == "motion" and e.value.line == 3 and e.value.field == "time"
    missing = {k: v for k, v in motion.items() if k != "UR"}
    with pytest.raises(sinew.InputError, match="UR"):
        sinew.run(model, missing)
    with pytest.raises(sinew.InputError, match="needs torques or hand_load"):
        sinew.run(model, motion, reactions=True)
    with pytest.raises(sinew.InputError, match="none are requested"):
        sinew.run(model, motion, cost="stress")
    with pytest.raises(sinew.InputError, match="must be deg or rad"):
        sinew.run(model, motion, angles="grad")
    with pytest.raises(sinew.InputError) as e:
        sinew.run(model, tmp_path / "absent.mot")
    assert "absent.mot" in str(e.value)
    with pytest.raises(sinew.InputError, match="shape"):
        sinew.run(model, motion, hand_load=np.zeros((9, 3)))
    with pytest.raises(sinew.InputError, match="give one of them") as e:
        sinew.run(model, motion, hand_load=np.zeros((10, 3)), seven_axes=True, axes=["UH"])
    assert e.value.field == "seven_axes"
    with pytest.raises(sinew.InputError, match="their own axes"):
        sinew.run(model, examples / "arm_raise.mot", torques=examples / "arm_raise_torques.sto", seven_axes=True)
    with pytest.raises(sinew.InputError, match="leaves out"):
        sinew.run(model, motion, hand_load=np.zeros((10, 3)), seven_axes=True, balance_sc_y=True)


def test_run_radians_and_ignored_torques(model, examples):
    motion = long_motion(model, 5)
    rad = {k: (v if k == "time" else np.radians(v)) for k, v in motion.items()}
    a = sinew.run(model, motion, lengths=True)
    b = sinew.run(model, rad, lengths=True, angles="rad")
    for c in a:
        np.testing.assert_allclose(a[c], b[c], rtol=0, atol=1e-12)
    torques = {"time": motion["time"], "UH": np.full(5, 2.0), "SC.y": np.zeros(5)}
    with pytest.warns(UserWarning, match="'SC.y' is not a constrained axis"):
        t = sinew.run(model, motion, torques=torques, axes=["UH"])
    assert "UH.torque" in t and np.array_equal(t["UH.torque"], np.full(5, 2.0))
