"""Gymnasium's Swimmer in MuJoCo's water: Nekton against MuJoCo 4.0.1 itself, each converged.

The open-loop torque sequence of ``scripts/swimmer_parity.py`` (two 0.5 Hz sinusoids a quarter
period apart) at a twentieth of full torque for 20 s, from rest: MuJoCo (Gymnasium's own
swimmer.xml, RK4) at 2 and 1 ms, Nekton (``fluid="mujoco"``) at 0.5 and 0.25 ms. Each engine at
a step where halving it moves the path by less than 0.2 % of its length; there the two agree to
1 % of the path and 2 % of the mean forward speed. (At full torque they do not: the joints ride
their +-100 degree ends, where rapier's and MuJoCo's limits differ; docs/physics.md section 6.1.)
"""

import importlib.util

import numpy as np
import pytest

from conftest import ROOT

pytest.importorskip("mujoco")
spec = importlib.util.spec_from_file_location("swimmer_parity", ROOT / "scripts" / "swimmer_parity.py")
parity = importlib.util.module_from_spec(spec)
spec.loader.exec_module(parity)


def largest_gap(a, b, length):
    return float(np.max(np.linalg.norm(a[:, :2] - b[:, :2], axis=1)) / length)


def test_nekton_in_mujocos_water_swims_as_mujoco_does():
    sequence = parity.actions(0.05, 20.0)
    mujoco, mujoco_half = parity.mujoco_path(sequence, 0.002, True), parity.mujoco_path(sequence, 0.001, True)
    nekton, nekton_half = parity.nekton_path(sequence, 0.0005), parity.nekton_path(sequence, 0.00025)
    length = float(np.sum(np.linalg.norm(np.diff(mujoco_half[:, :2], axis=0), axis=1)))
    assert largest_gap(mujoco, mujoco_half, length) < 0.002
    assert largest_gap(nekton, nekton_half, length) < 0.002
    speed = lambda path: path[-1, 0] / 20.0  # noqa: E731
    print(f"path {length:.4f} m; MuJoCo {speed(mujoco_half):.6f} m/s, Nekton {speed(nekton_half):.6f} m/s; "
          f"largest distance {largest_gap(nekton_half, mujoco_half, length) * 100:.3f} % of the path")
    assert largest_gap(nekton_half, mujoco_half, length) < 0.01
    assert speed(nekton_half) == pytest.approx(speed(mujoco_half), rel=0.02)
