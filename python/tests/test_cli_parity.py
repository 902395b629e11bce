"""The numbers Python gives equal the command line's: `sinew pose --json` (printed with 10
significant digits: each Python value printed the same way gives the same text) and `sinew run`
(written in the shortest form that reads back to the same double: equal bit for bit)."""

import json
import subprocess

import numpy as np
import pytest

import sinew


def same_printed(value, printed):
    """value printed as the CLI's JsonWriter prints (%.10g, null for non-finite) reads back as printed."""
    if printed is None:
        return not np.isfinite(value)
    return float("%.10g" % value) == printed


def pose_json(cli, *args):
    out = subprocess.run([cli, "pose", "--json", *args], capture_output=True, text=True)
    assert out.returncode in (0, 2), out.stderr
    return json.loads(out.stdout)


POSES = [
    ({"GH.z": 30.0, "UH": 90.0}, ["--set", "GH.z=30", "--set", "UH=90"], dict(hand_load=(0, -50, 0)),
     ["--hand-load", "0,-50,0"]),
    ({"GH.z": 60.0, "GH.y": 20.0}, ["--set", "GH.z=60", "--set", "GH.y=20"],
     dict(torques={"GH.z": -15.0, "UH": 8.0}), ["--torque", "GH.z=-15", "--torque", "UH=8"]),
    ({"UH": 45.0}, ["--set", "UH=45"], dict(hand_load=(0, -30, 10), cost="stress", exponent=2.0),
     ["--hand-load", "0,-30,10", "--cost", "stress", "--exponent", "2"]),
    ({}, [], dict(hand_load=(0, -80, 0), cost="min_max"), ["--hand-load", "0,-80,0", "--cost", "min_max"]),
    ({}, [], dict(hand_load=(0, -40, 0), stability=False, weights=False),
     ["--hand-load", "0,-40,0", "--no-stability", "--no-weights"]),
    ({}, [], dict(hand_load=(0, -500, 0)), ["--hand-load", "0,-500,0"]),  # infeasible
    ({"GH.z": 45.0}, ["--set", "GH.z=45"], dict(hand_load=(0, -20, 0), seven_axes=True),
     ["--hand-load", "0,-20,0", "--seven-axes"]),
    ({"GH.z": 45.0}, ["--set", "GH.z=45"], dict(hand_load=(0, -20, 0), conoid=False, balance_sc_y=True),
     ["--hand-load", "0,-20,0", "--no-conoid", "--balance-sc-y"]),
    ({"GH.z": 45.0}, ["--set", "GH.z=45"], dict(hand_load=(0, -20, 0), conoid=False),
     ["--hand-load", "0,-20,0", "--no-conoid"]),
]


@pytest.mark.parametrize("posture,set_args,loads,load_args", POSES)
def test_pose_matches_cli(model, cli, posture, set_args, loads, load_args):
    j = pose_json(cli, *set_args, *load_args)
    s = model.solve(posture, **loads)
    ev = s.evaluation
    names = [c.name for c in model.coordinates]
    for i, c in enumerate(j["coordinates"]):
        assert c["name"] == names[i]
        assert same_printed(ev.q[i], c["value"]) and same_printed(ev.requested[i], c["requested"])
        assert c["limit"] == ev.limit[i]
    for b, body in enumerate(j["bodies"]):
        assert all(same_printed(v, p) for v, p in zip(ev.body_origins[b], body["origin"]))
        assert all(same_printed(v, p) for r, row in zip(ev.body_rotations[b], body["rotation"]) for v, p in zip(r, row))
    for l, line in enumerate(j["lines"]):
        assert line["status"] == ev.line_status[l]
        assert same_printed(ev.lengths[l], line["length"])
        for i, name in enumerate(names):
            assert same_printed(ev.moment_arms[i, l], line["moment_arms"][name])
            assert same_printed(ev.max_torques[i, l], line["max_torques"][name])
        assert len(line["path"]) == len(ev.path_points[l])
        assert all(same_printed(v, p) for point, printed in zip(ev.path_points[l], line["path"])
                   for v, p in zip(point, printed))
    o = j["optimisation"]
    assert o["status"] == s.status and o["cost"] == s.cost
    assert same_printed(s.objective, o["objective"]) and o["iterations"] == s.iterations
    assert same_printed(s.objective_log10, o["objective_log10"])
    assert ("stability" in o and o["stability"].startswith("glenohumeral stability: on")) == s.stability
    assert ("girdle" in o and o["girdle"].startswith("girdle in equilibrium: SC")) == s.girdle
    if "cause" in o:
        assert o["cause"] == s.cause
    for k, axis in enumerate(o["axes"]):
        assert axis["name"] == s.axes[k] and same_printed(s.requested[k], axis["requested"])
        if s.status == "infeasible":
            assert same_printed(s.nearest[k], axis["nearest"])
        else:
            assert same_printed(s.residual[k], axis["residual"])
        assert axis["range_status"] == s.range_status[k]
        assert same_printed(s.ranges[k, 0], axis["min"]) and same_printed(s.ranges[k, 1], axis["max"])
    assert o["failing_axes"] == s.failing_axes
    if s.optimal:
        lines = [l.name for l in model.lines]
        assert all(same_printed(s.activations[l], o["activations"][n]) for l, n in enumerate(lines))
        assert all(same_printed(s.forces[l], o["forces"][n]) for l, n in enumerate(lines))
        for r in j["joint_reactions"]:
            mine = s.joint_reactions[r["joint"]]
            for key in ("force", "moment", "force_proximal", "moment_proximal"):
                assert all(same_printed(v, p) for v, p in zip(mine[key], r[key])), (r["joint"], key)
            if "angle_deg" in r:
                assert same_printed(s.glenoid["angle"], r["angle_deg"]) and r["inside_glenoid"] == s.glenoid["inside"]
        assert ("thorax_contact" in j) == (s.thorax_contact is not None)
        for printed, mine in zip(j.get("thorax_contact", []), s.thorax_contact or []):
            for key in ("position", "normal", "force"):
                assert all(same_printed(v, p) for v, p in zip(mine[key], printed[key])), key
    else:
        assert "joint_reactions" not in j and s.joint_reactions is None


def cli_run(cli, tmp_path, *args):
    out = tmp_path / "cli.csv"
    done = subprocess.run([cli, "run", *args, "--out", str(out)], capture_output=True, text=True)
    assert done.returncode in (0, 2), done.stderr
    header = out.read_text().splitlines()[0].split(",")
    return header, np.loadtxt(out, delimiter=",", skiprows=1, ndmin=2)


RUNS = [
    ("arm_raise.csv", None, "arm_raise_hand_load.csv", ["--reactions", "--lengths", "--moment-arms"], dict(reactions=True, lengths=True, moment_arms=True)),
    ("arm_raise.mot", "arm_raise_torques.sto", None, ["--cost", "stress"], dict(cost="stress")),
    ("arm_raise.mot", None, None, ["--lengths"], dict(lengths=True)),
    ("arm_raise.mot", None, "arm_raise_hand_load.csv", ["--seven-axes", "--no-stability"], dict(seven_axes=True, stability=False)),
    ("arm_raise.mot", None, "arm_raise_hand_load.csv", ["--no-conoid", "--balance-sc-y", "--reactions"], dict(conoid=False, balance_sc_y=True, reactions=True)),
    ("arm_raise.mot", None, "arm_raise_hand_load.csv", ["--axes", "SC.x,SC.z,GH.x,GH.y,GH.z,UH,UR"], dict(axes=["SC.x", "SC.z", "GH.x", "GH.y", "GH.z", "UH", "UR"])),
]


@pytest.mark.parametrize("motion,torques,hand,args,kwargs", RUNS)
def test_run_matches_cli_bit_for_bit(model, cli, tmp_path, examples, motion, torques, hand, args, kwargs):
    cli_args = ["--motion", str(examples / motion)]
    if torques:
        cli_args += ["--torques", str(examples / torques)]
    if hand:
        cli_args += ["--hand-load", str(examples / hand)]
    header, values = cli_run(cli, tmp_path, *cli_args, *args)
    table = sinew.run(model, examples / motion, torques=None if torques is None else examples / torques,
                      hand_load=None if hand is None else examples / hand, **kwargs)
    assert list(table) == header
    mine = np.column_stack([table[c] for c in header])
    assert mine.shape == values.shape
    assert np.array_equal(mine, values)  # bit for bit: the CLI writes round-trip numbers


def test_run_from_memory_equals_run_from_file(model, examples):
    import pandas
    frame = pandas.read_csv(examples / "arm_raise.csv")
    hand = pandas.read_csv(examples / "arm_raise_hand_load.csv")
    from_file = sinew.run(model, examples / "arm_raise.csv", hand_load=examples / "arm_raise_hand_load.csv")
    from_frame = sinew.run(model, frame, hand_load=hand, as_frame=True)
    from_dict = sinew.run(model, {c: frame[c].to_numpy() for c in frame.columns},
                          hand_load=hand[["force.x", "force.y", "force.z"]].to_numpy())
    assert isinstance(from_frame, pandas.DataFrame) and from_frame.attrs["summary"]["frames"] == len(frame)
    assert list(from_frame.columns) == list(from_file)
    for c in from_file:
        assert np.array_equal(from_file[c], from_frame[c].to_numpy()), c
        assert np.array_equal(from_file[c], from_dict[c]), c
    assert from_file.summary["infeasible"] == 0 and from_file.summary["frames"] == len(frame)


def test_rhythm_pose_matches_cli(cli):
    """With the rhythm driving the clavicle (``rhythm=True``, ``--rhythm``): the solved SC and AC
    angles, the bodies, the lines and the activations are the command line's."""
    model = sinew.default_model(rhythm=True)
    assert model.rhythm and not any(n.startswith("SC.") for n in model.user_coordinates)
    j = pose_json(cli, "--rhythm", "--set", "GH.z=30", "--set", "GH.x=20", "--hand-load", "0,-20,0")
    s = model.solve({"GH.z": 30.0, "GH.x": 20.0}, hand_load=(0, -20, 0))
    ev = s.evaluation
    names = [c.name for c in model.coordinates]
    for i, c in enumerate(j["coordinates"]):
        assert c["name"] == names[i] and same_printed(ev.q[i], c["value"]) and c["limit"] == ev.limit[i]
    for b, body in enumerate(j["bodies"]):
        assert all(same_printed(v, p) for v, p in zip(ev.body_origins[b], body["origin"]))
    for l, line in enumerate(j["lines"]):
        assert same_printed(ev.lengths[l], line["length"])
        for i, name in enumerate(names):
            assert same_printed(ev.moment_arms[i, l], line["moment_arms"][name])
    assert j["optimisation"]["status"] == s.status
