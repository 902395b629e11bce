"""Every type the binding converts, in and out, and every exception class it raises."""

import math

import numpy as np
import pytest

import sinew

# SC at its elevated, retracted corner: the guide points cannot both reach the thorax
# (tests/batch/run_test.cpp, the invalid-posture case).
NO_CONTACT = {"SC.z": 35.0, "SC.y": -20.0, "SC.x": 26.5}


def test_model_description(model):
    assert isinstance(model.name, str) and model.name
    coords = model.coordinates
    assert all(isinstance(c, sinew.Coordinate) for c in coords)
    gh = next(c for c in coords if c.name == "GH.z")
    assert gh.unit == "deg" and gh.driver == "user" and isinstance(gh.lower, float)
    assert gh.lower < gh.upper and gh.upper > 10.0  # degrees, not radians
    assert [c.name for c in coords if c.driver == "user"] == model.user_coordinates
    lines = model.lines
    assert all(isinstance(l, sinew.Line) and l.max_force > 0 for l in lines)
    assert model.axes == ["SC.z", "SC.y", "GH.x", "GH.y", "GH.z", "UH", "UR"]
    assert model.has_hand and model.has_glenoid
    assert len(model.bodies) > 0 and len(model.joints) > 0


def test_evaluate_types_and_shapes(model):
    ev = model.evaluate({"GH.z": 30.0, "UH": 90.0})
    nq, nl, nb = len(model.coordinates), len(model.lines), len(model.bodies)
    for name, shape in [("q", (nq,)), ("requested", (nq,)), ("lengths", (nl,)), ("moment_arms", (nq, nl)),
                        ("max_torques", (nq, nl)), ("body_origins", (nb, 3)), ("body_rotations", (nb, 3, 3))]:
        a = getattr(ev, name)
        assert isinstance(a, np.ndarray) and a.dtype == np.float64 and a.shape == shape, name
    assert len(ev.path_points) == nl and all(p.ndim == 2 and p.shape[1] == 3 for p in ev.path_points)
    assert ev.q[[c.name for c in model.coordinates].index("GH.z")] == pytest.approx(30.0, abs=1e-12)
    assert all(isinstance(s, str) for s in ev.line_status + ev.limit)
    assert ev.scapulothoracic["status"] == "converged"
    assert ev.scapulothoracic["guide_points"].shape == (2, 3)
    # Rotations are proper: R Rᵀ = I.
    for r in ev.body_rotations:
        np.testing.assert_allclose(r @ r.T, np.eye(3), atol=1e-8)


def test_posture_forms_agree(model):
    as_dict = model.evaluate({"GH.z": 30.0, "UH": 45.0})
    q = model.posture({"GH.z": 30.0, "UH": 45.0})
    assert q.shape == (len(model.user_coordinates),)
    as_array = model.evaluate(q)
    as_list = model.evaluate(list(q))
    scale = np.array([math.degrees(1) if c.unit == "deg" else 1.0 for c in model.coordinates
                      if c.driver == "user"])
    as_radians = model.evaluate(q / scale, degrees=False)
    for other in (as_array, as_list):
        assert np.array_equal(other.lengths, as_dict.lengths)
    np.testing.assert_allclose(as_radians.lengths, as_dict.lengths, rtol=0, atol=1e-12)
    radians_dict = model.posture({"GH.z": math.radians(30.0)}, degrees=False)
    np.testing.assert_allclose(radians_dict * scale, model.posture({"GH.z": 30.0}), atol=1e-12)


def test_clamping_and_strict(model):
    ev = model.evaluate({"UH": 1000.0})
    k = [c.name for c in model.coordinates].index("UH")
    assert ev.limit[k] == "clamped_high" and ev.q[k] == pytest.approx(model.coordinates[k].upper, abs=1e-12)
    assert ev.requested[k] == pytest.approx(1000.0, abs=1e-12)
    with pytest.raises(sinew.InputError, match="outside the limits of UH") as e:
        model.evaluate({"UH": 1000.0}, strict=True)
    assert e.value.field == "q[UH]" and e.value.file == "evaluate()" and e.value.line is None


def test_strict_refuses_postures_outside_the_humerothoracic_limits(model):
    # At the default girdle GH.y alone turns the hanging humerus about its axis; 80 deg of
    # internal rotation exceeds the default model's 70 deg at the side.
    model.evaluate({"GH.y": 80.0})  # allowed without strict: the limits do not clamp
    with pytest.raises(sinew.InputError, match="internal rotation 80.0° exceeds") as e:
        model.evaluate({"GH.y": 80.0}, strict=True)
    assert e.value.field == "q"
    model.evaluate({"GH.y": 60.0}, strict=True)


def test_evaluate_many_matches_evaluate(model):
    rng = np.random.default_rng(1)
    user = model.user_coordinates
    lo = np.array([c.lower for c in model.coordinates if c.driver == "user"])
    hi = np.array([c.upper for c in model.coordinates if c.driver == "user"])
    q = lo + (hi - lo) * (0.3 + 0.4 * rng.random((20, len(user))))
    many = model.evaluate_many(q, threads=1)
    assert many["valid"].dtype == bool and many["moment_arms"].shape == (20, len(model.coordinates), len(model.lines))
    # The first frame is cold-started in both.
    one = model.evaluate(q[0])
    assert np.array_equal(many["lengths"][0], one.lengths)
    assert np.array_equal(many["moment_arms"][0], one.moment_arms)
    assert np.array_equal(many["q"][0], one.q)
    # Later frames are warm-started from the frame before, as in `sinew run`: equal to rounding.
    for f in range(1, 20):
        np.testing.assert_allclose(many["lengths"][f], model.evaluate(q[f]).lengths, rtol=0, atol=1e-9)


def test_evaluate_many_invalid_rows_are_nan(model):
    q = np.array([model.posture(), model.posture(NO_CONTACT)])
    many = model.evaluate_many(q)
    assert many["valid"].tolist() == [True, False]
    assert np.isnan(many["lengths"][1]).all() and np.isfinite(many["lengths"][0]).all()


def test_solve_types(model):
    seed = model.solve({"GH.z": 30.0}, hand_load=(0, -20, 0), seven_axes=True)
    assert seed.axes == model.axes and not seed.girdle and seed.thorax_contact is None
    s = model.solve({"GH.z": 30.0}, hand_load=(0, -20, 0))
    assert isinstance(s, sinew.Solution) and isinstance(s.evaluation, sinew.Evaluation)
    assert s.status == "optimal" and s.optimal and s.stability and s.girdle and s.cost == "sum_squares"
    na, nl = len(s.axes), len(model.lines)
    assert set(model.axes) - {"SC.z", "SC.y"} <= set(s.axes)  # the girdle's rows and the arm's axes
    assert s.activations.shape == (nl,) and s.forces.shape == (nl,)
    assert [set(c) for c in s.thorax_contact] == [{"position", "normal", "force"}] * 2
    # The thorax pushes: each contact force points along its outward normal.
    assert all(c["force"] @ c["normal"] >= 0 for c in s.thorax_contact)
    # The ligament is held by default: SC carries no moment about any axis.
    assert set(s.conoid) == {"origin", "insertion", "direction", "tension"}
    assert s.conoid["tension"] >= -1e-9 and abs(np.linalg.norm(s.conoid["direction"]) - 1) < 1e-12
    assert np.abs(s.joint_reactions["SC"]["moment"]).max() < 1e-6
    # Without it (--no-conoid) SC carries the moment about SC.y.
    loose = model.solve({"GH.z": 30.0}, hand_load=(0, -20, 0), conoid=False)
    assert loose.optimal and loose.conoid is None
    assert np.abs(loose.joint_reactions["SC"]["moment"]).max() > 1.0
    assert s.ranges.shape == (na, 2) and (s.ranges[:, 0] <= s.ranges[:, 1]).all()
    assert s.requested.shape == (na,) and s.nearest is None and s.failing_axes == []
    assert ((s.activations >= 0) & (s.activations <= 1)).all()
    np.testing.assert_allclose(s.forces, s.activations * np.array([l.max_force for l in model.lines]), rtol=1e-15)
    assert set(s.joint_reactions) == set(model.joints)
    assert all(v.shape == (3,) for j in s.joint_reactions.values() for v in j.values())
    assert s.glenoid["inside"] is True and isinstance(s.glenoid["angle"], float)
    # The requested torques balance the load: the muscles' torques meet them.
    assert np.abs(s.residual).max() < 1e-6 * np.abs(s.requested).max()


def test_solve_options(model):
    none = model.solve(hand_load=(0, -20, 0), stability=False)
    assert not none.stability
    minmax = model.solve(hand_load=(0, -20, 0), cost="min_max")
    assert minmax.cost == "min_max" and minmax.stability  # every criterion takes the glenoid's rows
    stress = model.solve(hand_load=(0, -20, 0), cost="stress")
    assert stress.exponent == 3.0
    power = model.solve(hand_load=(0, -20, 0), cost="sum_power", exponent=2.5)
    assert power.exponent == 2.5 and power.stability
    axes = model.solve(torques={"UH": 5.0}, axes=["UH", "UR"])
    assert axes.axes == ["UH", "UR"] and axes.requested.tolist() == [5.0, 0.0]
    no_weights = model.solve(hand_load=(0, 0, 0), weights=False)
    assert np.abs(no_weights.requested).max() == 0.0
    moment = model.solve(hand_moment=(0, 0, 1.0))
    assert moment.status == "optimal"


def test_infeasible_solution(model):
    s = model.solve(hand_load=(0, -500, 0))
    assert s.status == "infeasible" and s.failing_axes and s.nearest.shape == (len(s.axes),)
    assert s.joint_reactions is None and s.glenoid is None
    with pytest.raises(sinew.SolveError, match="infeasible"):
        model.solve(hand_load=(0, -500, 0), check=True)


def test_error_hierarchy():
    assert issubclass(sinew.ModelError, sinew.InputError)
    assert issubclass(sinew.InputError, sinew.Error) and issubclass(sinew.InputError, ValueError)
    assert issubclass(sinew.PostureError, sinew.SolveError) and issubclass(sinew.SolveError, sinew.Error)


def test_model_errors(tmp_path):
    with pytest.raises(sinew.ModelError) as e:
        sinew.load_model(tmp_path / "absent.yaml")
    assert "absent.yaml" in str(e.value)
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nbodies:\n  - name: thorax\n    mass: -1\n")
    with pytest.raises(sinew.ModelError) as e:
        sinew.load_model(bad)
    assert e.value.file == str(bad) and isinstance(e.value.line, int) and e.value.line > 0


def test_input_errors(model):
    cases = [
        (dict(hand_load=(0, -20, 0), cost="stres"), "cost=stres", "did you mean 'stress'"),
        (dict(hand_load=(0, -20, 0), exponent=2.0), "exponent", "has no exponent"),
        (dict(hand_load=(0, -20, 0), cost="sum_power"), "cost=sum_power", "needs exponent"),
        (dict(hand_load=(0, -20, 0), cost="stress", exponent=0.5), "exponent", "must be between"),
        (dict(torques={"SC.y": 3.0}, conoid=False), "torques[SC.y]", "is not a constrained axis"),
        (dict(torques={"GH.q": 3.0}), "torques[GH.q]", "unknown coordinate"),
        (dict(hand_load=(0, -20)), "hand_load", "needs 3 numbers"),
        (dict(torques={"UH": 1.0}, weights=False), "weights", "no hand_load"),
        (dict(hand_load=(0, -20, 0), axes=["UH", "UH"]), "axes", "given twice"),
        (dict(), "torques", "nothing to solve"),
        (dict(hand_load=(0, -20, 0), seven_axes=True, axes=["UH"]), "seven_axes", "give one of them"),
        (dict(hand_load=(0, -20, 0), seven_axes=True, balance_sc_y=True), "balance_sc_y", "leaves out"),
        (dict(hand_load=(0, -20, 0), balance_sc_y=True), "balance_sc_y", "balances it already"),
    ]
    for kwargs, field, message in cases:
        with pytest.raises(sinew.InputError, match=message.replace("[", r"\[")) as e:
            model.solve(**kwargs)
        assert e.value.field == field, (kwargs, e.value.field)
        assert str(e.value).startswith("solve(): field '" + field + "': ")
    with pytest.raises(sinew.InputError, match="one value per user coordinate"):
        model.evaluate([1.0, 2.0])
    with pytest.raises(sinew.InputError, match="finite"):
        model.evaluate(np.full(len(model.user_coordinates), np.nan))
    with pytest.raises(sinew.InputError, match="is not set by a posture"):
        model.evaluate({"AC.z": 3.0})
    with pytest.raises(sinew.InputError, match="not a coordinate"):
        model.evaluate({"XX": 3.0})
    n = len(model.user_coordinates)
    with pytest.raises(sinew.InputError, match=rf"\(n, {n}\) array"):
        model.evaluate_many(np.zeros(n))


def test_posture_error(model):
    with pytest.raises(sinew.PostureError, match="no AC angles put both guide points"):
        model.evaluate(NO_CONTACT)
    with pytest.raises(sinew.PostureError):
        model.solve(NO_CONTACT, hand_load=(0, -20, 0))


def test_models_pickle_as_their_file(model, examples):
    import pickle
    again = pickle.loads(pickle.dumps(model))
    assert again.name == model.name and again.source_file == model.source_file
    seed = sinew.load_model(examples.parent / "models" / "default_arm.yaml")
    assert pickle.loads(pickle.dumps(seed)).source_file == seed.source_file
    assert len(seed.lines) > 0


def test_rhythm_models_pickle_with_their_rhythm_and_refuse_sc(examples):
    import pickle
    model = sinew.default_model(rhythm=True)
    again = pickle.loads(pickle.dumps(model))
    assert again.rhythm and again.user_coordinates == model.user_coordinates
    assert not sinew.default_model().rhythm
    ev = again.evaluate({"GH.z": 30.0})
    sc = [i for i, c in enumerate(again.coordinates) if c.name.startswith("SC.")]
    # The rhythm moves the clavicle off its default as the arm rises.
    assert any(abs(ev.q[i] - again.coordinates[i].default) > 1.0 for i in sc)
    with pytest.raises(sinew.InputError):
        model.evaluate({"SC.z": 10.0, "GH.z": 30.0})
    seed = sinew.load_model(examples.parent / "models" / "default_arm.yaml", rhythm=True)
    assert pickle.loads(pickle.dumps(seed)).rhythm


def test_rhythm_on_a_model_without_a_girdle_is_refused(examples):
    arm26 = examples.parent.parent / "shared" / "reference" / "arm26" / "arm26.osim"
    if not arm26.exists():
        pytest.skip(f"the shared reference models are absent ({arm26})")
    with pytest.raises(sinew.InputError, match="scapulothoracic"):
        sinew.load_model(arm26, rhythm=True)
