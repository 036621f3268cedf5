"""Nekton against MuJoCo on the same physics, in one run (issue 13, goal 1; run by hand, not in CI).

Both engines step the same robots: N free chains of ellipsoid links on hinges about z, MuJoCo's
ellipsoid fluid model on every link (`fluidshape="ellipsoid"`, MuJoCo's default coefficients
0.5 / 0.25 / 1.5 / 1.0 / 1.0; in Nekton `fluid: MujocoEllipsoid()` with `added_mass: Off`), water of
density 1000 and viscosity 1e-3, no gravity and no buoyancy, no contacts, a constant 0.01 N side
force on each chain's tail, dt = 1 ms. MuJoCo 4.0.1 (tests/crosscheck/requirements.txt) steps with
implicitfast through `mj_step(nstep=...)`; Nekton runs `nekton run SCENE --quiet` twice with two
durations, and the difference of the two wall times, over the difference of the steps, is its time
per step without setup. A third column runs Nekton's own models on the same chains (quadratic drag
and the implicit joint-space added mass), which MuJoCo has no counterpart for.

The last four columns run Nekton on two threads (`--threads 2`: with contacts off the chains are
split over two rapier worlds stepped in parallel; the numbers are the same bits) against MuJoCo's
single thread.

Same physics is checked, not assumed: after the timed steps the root of the first chain should be
where MuJoCo put it; the distance between the two, and how far the root travelled, are printed
in mm (the position comes from a third, untimed run writing its CSV).

    python3 benches/mujoco_side_by_side.py [--nekton target/debug/nekton] [--steps 2000]
        [--chains 1,10,100] [--links 4] [--long 50] [--repeat 3]

prints one row per case: chains x links, MuJoCo's and Nekton's microseconds per step, Nekton's
speed relative to MuJoCo's (above 1: Nekton is faster), and the position check.
"""

import argparse
import csv
import os
import subprocess
import sys
import tempfile
import time

import mujoco

SEMI_Y, SEMI_Z = 0.02, 0.025
RHO = 1000.0
FORCE = 0.01
DT = 0.001


def half_lengths(links):
    """The chain's links from head to tail: 0.06 m, then shrinking to 0.025 m (4 links: the
    benches/step.rs chain, 0.06 / 0.04 / 0.035 / 0.025)."""
    if links == 4:
        return [0.06, 0.04, 0.035, 0.025]
    return [0.06 - 0.035 * k / max(links - 1, 1) for k in range(links)]


def mass(a):
    return RHO * 4.0 / 3.0 * 3.141592653589793 * a * SEMI_Y * SEMI_Z


def origin(i):
    return (i % 10) * 0.5, (i // 10) * 0.5


def mjcf(chains, links):
    a = half_lengths(links)
    body = []
    for i in range(chains):
        x, y = origin(i)
        xml = ""
        for k in reversed(range(links)):
            geom = (f'<geom type="ellipsoid" size="{a[k]} {SEMI_Y} {SEMI_Z}" mass="{mass(a[k])}" '
                    f'contype="0" conaffinity="0" fluidshape="ellipsoid" fluidcoef="0.5 0.25 1.5 1.0 1.0"/>')
            if k == 0:
                xml = f'<body name="r{i}_l0" pos="{x} {y} 1.0"><freejoint/>{geom}{xml}</body>'
            else:
                xml = (f'<body name="r{i}_l{k}" pos="{-(a[k - 1] + a[k])} 0 0">'
                       f'<joint type="hinge" axis="0 0 1" pos="{a[k]} 0 0"/>{geom}{xml}</body>')
        body.append(xml)
    return (f'<mujoco><option timestep="{DT}" density="{RHO}" viscosity="0.001" gravity="0 0 0" '
            f'integrator="implicitfast"/><worldbody>{"".join(body)}</worldbody></mujoco>')


def scene(chains, links, duration, own_models):
    a = half_lengths(links)
    robots = []
    for i in range(chains):
        x, y = origin(i)
        models = ('added_mass: Auto, drag: [Quadratic(cd: (0.05, 1.0, 1.0))]' if own_models
                  else 'added_mass: Off, fluid: MujocoEllipsoid()')
        link_text = ",".join(
            f'(name: "l{k}", shape: Ellipsoid(semi_axes: ({a[k]}, {SEMI_Y}, {SEMI_Z})), mass: {mass(a[k])}, '
            f'volume: 0.0, {models})' for k in range(links))
        joint_text = ",".join(
            f'(name: "j{k}", parent: "l{k - 1}", child: "l{k}", kind: Revolute(axis: (0.0, 0.0, 1.0)), '
            f'parent_anchor: ({-a[k - 1]}, 0.0, 0.0), child_anchor: ({a[k]}, 0.0, 0.0))' for k in range(1, links))
        robots.append(
            f'(name: "r{i}", morphology: "chain", pose: (position: ({x}, {y}, 1.0)), '
            f'loads: [(link: "l{links - 1}", force: (0.0, {FORCE}, 0.0))], '
            f'params: (links: [{link_text}], joints: [{joint_text}]))')
    return (f'(version: 1, dt: {DT}, duration: {duration}, gravity: 0.0, contacts: false, '
            f'robots: [{",".join(robots)}])')


def mujoco_case(chains, links, steps, repeat):
    """MuJoCo's time per step (the fastest of `repeat` runs from the same start) and where the
    first chain's root ends up."""
    model = mujoco.MjModel.from_xml_string(mjcf(chains, links))
    data = mujoco.MjData(model)
    mujoco.mj_step(model, data, nstep=10)
    per_step = float("inf")
    for _ in range(repeat):
        mujoco.mj_resetData(model, data)
        # After the reset (which clears the applied forces).
        for i in range(chains):
            data.xfrc_applied[model.body(f"r{i}_l{links - 1}").id, :3] = [0.0, FORCE, 0.0]
        start = time.perf_counter()
        mujoco.mj_step(model, data, nstep=steps)
        per_step = min(per_step, (time.perf_counter() - start) / steps)
    # xpos is the pose the last step started from: bring it to the end of the step.
    mujoco.mj_kinematics(model, data)
    root = data.xpos[model.body("r0_l0").id].copy()
    return per_step, root


def nekton_run(binary, text, work, name, threads, csv_dir=None):
    path = os.path.join(work, name)
    with open(path, "w") as f:
        f.write(text)
    args = [binary, "run", path, "--quiet", "--threads", str(threads)] + (["--csv", csv_dir] if csv_dir else [])
    start = time.perf_counter()
    subprocess.run(args, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def nekton_case(binary, chains, links, steps, own_models, work, repeat, threads=1):
    """Nekton's time per step on `threads` threads (the fastest of `repeat` pairs of runs), and
    (a last run, untimed, writing its CSV) where the first chain's root is after `steps` steps."""
    short, long = steps // 4, steps
    t_short = min(nekton_run(binary, scene(chains, links, short * DT, own_models), work, "short.ron", threads)
                  for _ in range(repeat))
    t_long = min(nekton_run(binary, scene(chains, links, long * DT, own_models), work, "long.ron", threads)
                 for _ in range(repeat))
    csv_dir = os.path.join(work, "csv")
    nekton_run(binary, scene(1, links, long * DT, own_models), work, "one.ron", threads, csv_dir)
    with open(os.path.join(csv_dir, "r0.csv")) as f:
        last = list(csv.DictReader(f))[-1]
    root = [float(last["x"]), float(last["y"]), float(last["z"])]
    return (t_long - t_short) / (long - short), root


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    default = os.path.join(os.environ.get("CARGO_TARGET_DIR", "target"), "debug", "nekton")
    parser.add_argument("--nekton", default=default, help="the nekton binary (default: %(default)s)")
    parser.add_argument("--steps", type=int, default=2000, help="timed steps per case (default 2000)")
    parser.add_argument("--chains", default="1,10,100", help="chain counts of the 4-link cases")
    parser.add_argument("--links", type=int, default=4, help="links per chain (default 4)")
    parser.add_argument("--long", type=int, default=50, help="links of the single long chain (0: none)")
    parser.add_argument("--repeat", type=int, default=3,
                        help="timed runs per engine and case, the fastest kept (default 3: a shared "
                             "machine's noise only ever adds time)")
    args = parser.parse_args()
    if not (100 <= args.steps <= 1_000_000):
        sys.exit("--steps: expected 100 to 1000000")
    if not (1 <= args.repeat <= 100):
        sys.exit("--repeat: expected 1 to 100")
    if not (1 <= args.links <= 1000 and 0 <= args.long <= 1000):
        sys.exit("--links and --long: expected up to 1000 links")
    cases = [(int(c), args.links) for c in args.chains.split(",") if c.strip()]
    if args.long:
        cases.append((1, args.long))
    print(f"MuJoCo {mujoco.__version__} implicitfast; Nekton {args.nekton}; dt {DT} s, {args.steps} steps")
    print("chains x links | MuJoCo us/step | Nekton (MuJoCo's model) us/step | ratio | root apart, mm "
          "(of the root's travel) | Nekton (own drag + implicit added mass) us/step | ratio | "
          "on 2 threads: MuJoCo's model us/step, ratio, own models us/step, ratio")
    with tempfile.TemporaryDirectory() as work:
        for chains, links in cases:
            mj, mj_root = mujoco_case(chains, links, args.steps, args.repeat)
            nk, nk_root = nekton_case(args.nekton, chains, links, args.steps, False, work, args.repeat)
            own, _ = nekton_case(args.nekton, chains, links, args.steps, True, work, args.repeat)
            nk2, _ = nekton_case(args.nekton, chains, links, args.steps, False, work, args.repeat, threads=2)
            own2, _ = nekton_case(args.nekton, chains, links, args.steps, True, work, args.repeat, threads=2)
            apart = 1000.0 * sum((p - q) ** 2 for p, q in zip(mj_root, nk_root)) ** 0.5
            x0, y0 = origin(0)
            travel = 1000.0 * sum((p - q) ** 2 for p, q in zip(mj_root, (x0, y0, 1.0))) ** 0.5
            print(f"{chains} x {links} | {1e6 * mj:.1f} | {1e6 * nk:.1f} | {mj / nk:.2f} | {apart:.3f} of {travel:.1f} "
                  f"| {1e6 * own:.1f} | {mj / own:.2f} | {1e6 * nk2:.1f} | {mj / nk2:.2f} | {1e6 * own2:.1f} "
                  f"| {mj / own2:.2f}", flush=True)


if __name__ == "__main__":
    main()
