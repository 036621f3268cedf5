"""A random-policy rollout of ``nekton/Swimmer-v0``: the interface a Gymnasium user knows.

    python python/examples/random_rollout.py [--fluid nekton|mujoco] [--steps 1000]

Prints the return and where the torso ended.
"""

import argparse

import gymnasium
import numpy as np

import nekton_sim  # noqa: F401  (registers the nekton/ environments)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fluid", choices=["nekton", "mujoco"], default="nekton")
    parser.add_argument("--steps", type=int, default=1000, help="env steps (0.04 s each), at most 1000")
    args = parser.parse_args()
    if not 1 <= args.steps <= 1000:
        parser.error(f"--steps: expected 1 to 1000, got {args.steps}")
    env = gymnasium.make("nekton/Swimmer-v0", fluid=args.fluid)
    observation, info = env.reset(seed=0)
    total = 0.0
    for _ in range(args.steps):
        observation, reward, terminated, truncated, info = env.step(env.action_space.sample())
        total += reward
        if terminated or truncated:
            break
    print(f"{args.steps} random steps in {args.fluid} water: return {total:.3f}, "
          f"torso at x = {info['x_position']:.3f} m, y = {info['y_position']:.3f} m")
    env.close()


if __name__ == "__main__":
    np.set_printoptions(precision=3)
    main()
