"""The Python package through the real path: a scene file, the engine, numbers. Expected values
are worked by hand in the scenes' comments (tests/scenes/held_commands.ron, linear_damping.ron,
diverging.ron)."""

import math

import numpy as np
import pytest

import nekton_sim as nekton


def test_a_held_torque_drives_a_motor_joint_as_tau_over_i(scene):
    engine = nekton.Engine(scene("tests/scenes/held_commands.ron"))
    assert engine.robots == ["motor", "servo", "ball"]
    assert engine.joints("motor") == ["drive"]
    engine.set_joint_torques("motor", np.array([1e-3]))
    engine.step(1000)
    angle, rate, torque = engine.joint_states("motor")[0]
    # alpha = tau / I = 10 rad/s^2: at 0.1 s, qd = 1.0 rad/s and q = 0.05 rad (the scene's comment).
    assert engine.time == pytest.approx(0.1)
    assert rate == pytest.approx(1.0, abs=1e-3)
    assert angle == pytest.approx(0.05, abs=1e-4)
    assert torque == pytest.approx(1e-3, abs=1e-9)


def test_a_held_load_pushes_the_ball_and_shows_in_its_applied_entry(scene):
    engine = nekton.Engine(scene("tests/scenes/held_commands.ron"))
    start = engine.root_states()[2].copy()
    engine.set_load("ball", "ball", [0.3094395, 0.0, 0.0])
    engine.step(5000)
    ball = engine.root_states()[2]
    # a = F / (m + m_a) = 0.1 m/s^2 for 0.5 s: v = 0.05 m/s, dx = 0.0125 m.
    assert ball[7] == pytest.approx(0.05, abs=1e-5)
    assert ball[0] - start[0] == pytest.approx(0.0125, abs=1e-5)
    wrenches = engine.wrenches("ball")
    assert wrenches.shape == (1, len(engine.force_models), 6)
    applied = engine.force_models.index("applied")
    assert wrenches[0, applied, 0] == pytest.approx(0.3094395)


def test_held_targets_replace_the_gaits(scene):
    engine = nekton.Engine(scene("tests/scenes/held_commands.ron"))
    engine.set_joint_targets("servo", np.array([0.1]))
    engine.step(5000)
    # Critically damped toward 0.1 rad: 0.1 (1 - 6 e^-5) = 0.0959572 at 0.5 s.
    assert engine.joint_states("servo")[0, 0] == pytest.approx(0.0959572, abs=5e-5)


def test_linear_damping_decays_a_coasting_ball(scene):
    engine = nekton.Engine(scene("tests/scenes/linear_damping.ron"))
    engine.step(round(engine.duration / engine.dt))
    # v = 0.1 e^-1 after one time constant.
    assert engine.root_states()[0, 7] == pytest.approx(0.1 * math.exp(-1.0), rel=2e-4)


def test_a_set_override_is_the_scenes_own_run(scene):
    path = scene("scenes/p000_three_link_fish.ron")
    by_set = nekton.Engine(path, set={"robots[fish000].gait.frequency": 1.5, "robots[fish000].gait.ramp": "1.0"})
    by_call = nekton.Engine(path)
    by_call.set_gait("fish000", "frequency", 1.5)
    by_set.step(2000)
    by_call.step(2000)
    assert by_set.root_states().tobytes() == by_call.root_states().tobytes()


def test_reset_starts_over_and_a_seeded_reset_repeats_bit_for_bit(scene):
    engine = nekton.Engine(scene("tests/scenes/held_commands.ron"))
    start = engine.root_states()
    engine.set_load("ball", "ball", [1.0, 0.0, 0.0])
    engine.step(100)
    engine.reset()
    assert engine.steps == 0
    assert engine.root_states().tobytes() == start.tobytes()
    engine.reset(seed=7, position=0.01, velocity=0.03)
    seven = engine.root_states()
    engine.reset(seed=8, position=0.01, velocity=0.03)
    assert engine.root_states().tobytes() != seven.tobytes()
    engine.reset(seed=7, position=0.01, velocity=0.03)
    assert engine.root_states().tobytes() == seven.tobytes()
    assert np.abs(seven[2, :3] - start[2, :3]).max() <= 0.01 + 1e-6
    with pytest.raises(ValueError, match="perturbation velocity"):
        engine.reset(seed=7, velocity=-1.0)
    with pytest.raises(TypeError, match="reset: no keyword `speed`; the perturbation's are position, angle"):
        engine.reset(seed=7, speed=0.1)
    with pytest.raises(TypeError, match="reset: joint_rate is a scale"):
        engine.reset(seed=7, joint_rate="fast")
    with pytest.raises(ValueError, match="a perturbation needs a seed"):
        engine.reset(joint_angle=0.1)


def test_reads_are_fresh_arrays(scene):
    engine = nekton.Engine(scene("tests/scenes/held_commands.ron"))
    a, b = engine.root_states(), engine.root_states()
    assert not np.shares_memory(a, b)
    assert a.dtype == np.float64 and a.shape == (3, 13)


def test_a_divergence_raises_and_the_engine_can_be_reset(scene):
    engine = nekton.Engine(scene("tests/scenes/diverging.ron"))
    with pytest.raises(nekton.DivergenceError, match=r"robot `rocket`, link `ball`, step 7, t = 0\.007000 s"):
        engine.step(1000)
    engine.reset()
    engine.step(3)
    assert engine.steps == 3


def test_a_scene_error_names_file_line_and_column(scene, tmp_path):
    text = open(scene("tests/scenes/diverging.ron")).read().replace("mass: 0.01", "mass: -0.01")
    bad = tmp_path / "bad.ron"
    bad.write_text(text)
    with pytest.raises(nekton.SceneError, match=r"bad\.ron:12:71: robots\[rocket\]\.params\.links\[0\]\.mass: expected a positive"):
        nekton.Engine(str(bad))
    with pytest.raises(nekton.SceneError, match=r"--set dt=-1\.0: dt: expected a number from 1e-6 to 0\.1 s"):
        nekton.Engine(scene("tests/scenes/diverging.ron"), set={"dt": -1.0})
    with pytest.raises(nekton.SceneError, match="cannot read"):
        nekton.Engine(str(tmp_path / "missing.ron"))


def test_bad_arguments_are_refused_with_what_was_expected(scene):
    engine = nekton.Engine(scene("tests/scenes/held_commands.ron"))
    with pytest.raises(KeyError, match="robot `fish` is not in the scene"):
        engine.joint_states("fish")
    with pytest.raises(ValueError, match=r"torques\[0\]: expected a finite number, got NaN"):
        engine.set_joint_torques("motor", np.array([math.nan]))
    with pytest.raises(ValueError, match="expected 1 values"):
        engine.set_joint_torques("motor", np.array([1.0, 2.0]))
    with pytest.raises(KeyError, match="gait parameter `speed`"):
        engine.set_gait("servo", "speed", 1.0)


def test_the_summary_is_the_engines(scene):
    engine = nekton.Engine(scene("scenes/p000_three_link_fish.ron"),
                           set={"robots[fish000].metrics.settling": 2.0, "duration": 5.0})
    engine.step(round(engine.duration / engine.dt))
    summary = engine.summary("fish000")
    assert summary["cycles"] > 0 and summary["U"] > 0
    assert summary["St"] is not None and summary["COT"] is not None


def test_a_scene_given_as_text_and_a_joint_without_a_servo(scene):
    text = """(version: 1, duration: 1.0, gravity: 0.0, robots: [(name: "arm", morphology: "chain", mount: Fixed,
        params: (links: [(name: "base", shape: Sphere(radius: 0.01), mass: 0.1),
                         (name: "tip", shape: Sphere(radius: 0.01), mass: 0.1)],
                 joints: [(name: "hinge", parent: "base", child: "tip", kind: Revolute(axis: (0.0, 0.0, 1.0)),
                           parent_anchor: (0.05, 0.0, 0.0), child_anchor: (-0.02, 0.0, 0.0))]))])"""
    engine = nekton.Engine(text)
    assert engine.links("arm") == ["base", "tip"]
    assert (engine.joints("arm"), engine.driven_joints("arm")) == (["hinge"], [])
    with pytest.raises(ValueError, match=r"expected 0 values \(one per driven joint of robot `arm`\), got 1"):
        engine.set_joint_torques("arm", np.array([0.1]))
    with pytest.raises(nekton.SceneError, match=r"<text>:2:\d+: robots\[arm\]\.params\.links\[0\]\.mass: expected a positive"):
        nekton.Engine(text.replace("mass: 0.1", "mass: -0.1", 1))


def test_a_full_run_gives_the_speed_nekton_run_prints(scene):
    # The README's demo: `cargo run` prints fish000's U 0.2523 m/s, St 0.330, A/L 0.208 over 10
    # cycles of paper 000's fish; the same scene stepped from Python gives the same numbers.
    engine = nekton.Engine(scene("scenes/p000_three_link_fish.ron"))
    engine.step(round(engine.duration / engine.dt))
    summary = engine.summary("fish000")
    assert summary["cycles"] == 10
    assert f"{summary['U']:.4f} {summary['St']:.3f} {summary['A_over_L']:.3f}" == "0.2523 0.330 0.208"


def test_a_panic_in_rust_is_an_exception_not_a_crash():
    # pyo3's PanicException derives from BaseException: the interpreter goes on after it.
    with pytest.raises(BaseException, match="a panic raised on purpose") as raised:
        nekton._native._panic_for_tests()
    assert type(raised.value).__name__ == "PanicException"
    with pytest.raises(nekton.SceneError, match="robots: expected at least one robot"):
        nekton.Engine("(version: 1, duration: 1.0, robots: [])")
