"""Swimmer's qpos and qvel from a copy's torso state and joint states, in scalar arithmetic
(``math``), so that a single environment and a vector environment give the same bits whatever
numpy's vectorised functions do."""

import math

import numpy as np

#: The torso frame's offset behind the torso capsule's centre, m (MuJoCo's torso body origin: its
#: capsule runs from 0.5 to 1.5 m ahead of it).
TORSO_FRAME = 1.0


def qpos_qvel(torso, joints):
    """``torso``: the torso link's 13 numbers; ``joints``: the robot's joint states (the planar
    mount first, then the two hinges). Returns Swimmer's qpos (x, y, root angle, two joint
    angles) and qvel (x, y velocity, root turn rate, two joint rates)."""
    w, x, y, z = (float(v) for v in torso[3:7])
    yaw = math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
    cos, sin = math.cos(yaw), math.sin(yaw)
    turn = float(torso[12])
    px, py = float(torso[0]) - TORSO_FRAME * cos, float(torso[1]) - TORSO_FRAME * sin
    vx, vy = float(torso[7]) + turn * TORSO_FRAME * sin, float(torso[8]) - turn * TORSO_FRAME * cos
    qpos = np.array([px, py, yaw, float(joints[1, 0]), float(joints[2, 0])])
    qvel = np.array([vx, vy, turn, float(joints[1, 1]), float(joints[2, 1])])
    return qpos, qvel
