"""Env steps per second of nekton/Swimmer-v0 (one env, and the batch of 16 and 64) beside
Gymnasium's MuJoCo Swimmer-v5 (one env, and SyncVectorEnv of 16 and 64), in one run on this
machine: ratios, not absolute numbers, are what to compare. A benchmark, not a test: run it by
hand (``python benches/python/swimmer_steps.py``), with nekton-sim and gymnasium[mujoco] in the
venv.

Nekton's Swimmer steps 20 engine steps of 2 ms an env step (the scene's dt); MuJoCo's, 4 RK4 steps
of 10 ms.
"""

import sys
import time

import gymnasium
import numpy as np

import nekton_sim  # noqa: F401  (registers nekton/Swimmer-v0)


def rate(env, steps, actions):
    env.reset(seed=0)
    start = time.perf_counter()
    for k in range(steps):
        env.step(actions[k % len(actions)])
    return steps / (time.perf_counter() - start)


def accuracy():
    """How far the Swimmer's torso ends from its small-step limit (dt = 0.2 ms) after 250 env steps
    of one random action sequence, at each dt: the position error over the distance, and the
    joints' angle errors."""
    from importlib import resources

    scene = str(resources.files("nekton_sim").joinpath("scenes/swimmer.ron"))
    actions = np.random.default_rng(0).uniform(-1, 1, (250, 2))

    def run(dt):
        engine = nekton_sim.Engine(scene, set={"dt": dt})
        for action in actions:
            engine.set_joint_torques("swimmer", 150.0 * action)
            engine.step(round(0.04 / dt))
        return engine.link_states("swimmer")[0, :3], engine.joint_states("swimmer")[1:, 0]

    limit, limit_angles = run(0.0002)
    print(f"{'dt s':>8} {'position error / distance':>26} {'joint angle errors, rad':>26}")
    for dt in (0.0005, 0.001, 0.002, 0.004, 0.01):
        position, angles = run(dt)
        error = np.linalg.norm(position - limit) / np.linalg.norm(limit)
        print(f"{dt:>8} {error:>26.4f} {np.array2string(angles - limit_angles, precision=4):>26}")


def main(steps=2000):
    rng = np.random.default_rng(0)
    single = rng.uniform(-1, 1, (100, 2))
    rows = []
    for name in ["nekton/Swimmer-v0", "Swimmer-v5"]:
        try:
            env = gymnasium.make(name)
        except Exception as error:  # MuJoCo's env needs gymnasium[mujoco]
            print(f"{name}: not available ({error})", file=sys.stderr)
            continue
        rows.append((name, 1, rate(env, steps, single)))
        for n in (16, 64):
            batched = rng.uniform(-1, 1, (20, n, 2))
            if name.startswith("nekton"):
                vector = gymnasium.make_vec(name, num_envs=n, vectorization_mode="vector_entry_point")
            else:
                vector = gymnasium.make_vec(name, num_envs=n, vectorization_mode="sync")
            rows.append((name, n, n * rate(vector, max(steps // n, 20), batched)))
    print(f"{'env':<20} {'copies':>6} {'env steps/s':>12}")
    for name, n, r in rows:
        print(f"{name:<20} {n:>6} {r:>12.0f}")


if __name__ == "__main__":
    main()
    accuracy()
