"""Learn a Swimmer controller in Nekton's water with CMA-ES, a whole population per batch.

    pip install ./python -r python/examples/requirements.txt
    python python/examples/train_swimmer_cmaes.py [--generations 40] [--population 16] [--out DIR]

The policy is linear, as in Mania et al.'s random search for Swimmer (2018): the action is
``clip(W o + b, -1, 1)`` for Swimmer-v5's observation ``o`` (8 numbers), 18 parameters. CMA-ES
(the ``cma`` package, Hansen's implementation) proposes a population of parameter sets each
generation; all of them swim one episode together in one ``SwimmerVectorEnv`` (a copy per member,
stepped in parallel in Rust), from the same seeded start, and the returns come back to CMA-ES. The
learning curve (each generation's best and mean return, and the return of the distribution's mean)
is written to ``DIR/swimmer_cmaes.csv`` and drawn in ``DIR/swimmer_cmaes.png`` (default
``docs/figures``). Takes a few minutes on two cores; not part of the tests.
"""

import argparse
import csv
import pathlib
import time

import cma
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from nekton_sim.envs import SwimmerVectorEnv  # noqa: E402

OBSERVATION, ACTION = 8, 2
PARAMETERS = OBSERVATION * ACTION + ACTION


def actions(parameters, observations):
    """Each copy's linear policy on its observation, clipped to the action space."""
    w = parameters[:, : OBSERVATION * ACTION].reshape(-1, ACTION, OBSERVATION)
    b = parameters[:, OBSERVATION * ACTION:]
    return np.clip(np.einsum("nao,no->na", w, observations) + b, -1.0, 1.0)


def returns(env, parameters, seed, steps):
    """One episode of `steps` env steps per parameter set, all in one batch."""
    padded = np.zeros((env.num_envs, PARAMETERS))
    padded[: len(parameters)] = parameters
    observations, _ = env.reset(seed=[seed] * env.num_envs)
    total = np.zeros(env.num_envs)
    for _ in range(steps):
        observations, rewards, terminated, truncated, _ = env.step(actions(padded, observations))
        total += rewards
    return total[: len(parameters)]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--generations", type=int, default=40)
    parser.add_argument("--population", type=int, default=16)
    parser.add_argument("--steps", type=int, default=1000, help="env steps per episode (0.04 s each)")
    parser.add_argument("--fluid", choices=["nekton", "mujoco"], default="nekton")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("docs/figures"))
    args = parser.parse_args()
    for name, value, low, high in [("generations", args.generations, 1, 10000), ("population", args.population, 2, 1024),
                                   ("steps", args.steps, 1, 1000)]:
        if not low <= value <= high:
            parser.error(f"--{name}: expected {low} to {high}, got {value}")
    args.out.mkdir(parents=True, exist_ok=True)
    # One more copy than the population: the last swims the distribution's mean each generation.
    env = SwimmerVectorEnv(args.population + 1, fluid=args.fluid, max_episode_steps=args.steps)
    strategy = cma.CMAEvolutionStrategy(np.zeros(PARAMETERS), 0.5,
                                        {"popsize": args.population, "seed": args.seed, "verbose": -9})
    rows, start = [], time.perf_counter()
    for generation in range(args.generations):
        candidates = np.array(strategy.ask())
        scored = returns(env, np.vstack([candidates, strategy.mean]), seed=args.seed + generation, steps=args.steps)
        strategy.tell(list(candidates), list(-scored[:-1]))
        rows.append((generation, float(scored[:-1].max()), float(scored[:-1].mean()), float(scored[-1])))
        print(f"generation {generation:3d}: best {rows[-1][1]:8.2f}, mean {rows[-1][2]:8.2f}, "
              f"distribution mean {rows[-1][3]:8.2f}  ({time.perf_counter() - start:.0f} s)", flush=True)
    steps = args.generations * (args.population + 1) * args.steps
    print(f"{steps} env steps in {time.perf_counter() - start:.1f} s")
    with open(args.out / "swimmer_cmaes.csv", "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["generation", "best_return", "mean_return", "distribution_mean_return"])
        writer.writerows(rows)
    g, best, mean, centre = (np.array(c) for c in zip(*rows))
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(g, best, label="best of the population")
    ax.plot(g, mean, label="population mean")
    ax.plot(g, centre, label="CMA-ES distribution mean", linestyle="--")
    ax.set_xlabel("generation")
    ax.set_ylabel(f"episode return ({args.steps} steps of 0.04 s)")
    ax.set_title(f"nekton/Swimmer-v0 ({args.fluid} water): linear policy, CMA-ES, population {args.population}")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.out / "swimmer_cmaes.png", dpi=120)
    print(f"wrote {args.out / 'swimmer_cmaes.csv'} and {args.out / 'swimmer_cmaes.png'}")


if __name__ == "__main__":
    main()
