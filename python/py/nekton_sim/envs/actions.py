"""The one check every environment makes of an action."""

import numpy as np


def checked_action(action, shape, bound):
    """``action`` as float64 numbers of ``shape``, every one finite (a ``ValueError`` naming the
    first that is not, or the wrong shape), clipped to ``[-bound, bound]``: a learner's Gaussian
    policy samples past the space's bounds, where Gymnasium's MuJoCo environments leave the
    clipping to the caller."""
    action = np.asarray(action, dtype=np.float64)
    if action.shape != tuple(shape):
        raise ValueError(f"action: expected shape {tuple(shape)}, got {action.shape}")
    bad = np.flatnonzero(~np.isfinite(action))
    if bad.size:
        raise ValueError(f"action[{bad[0]}]: expected a finite number, got {action[bad[0]]}")
    return np.clip(action, -bound, bound)
