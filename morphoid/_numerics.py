"""Angles modulo a full turn, in the two conventions the code needs.

- :func:`wrap_angle` maps into [-pi, pi): the natural choice for a *difference* of angles, whose
  size is all that matters (a gap, a residual, an angular distance).
- :func:`wrap_angle_upper` maps into (-pi, pi]: for an angle that is *stored or shown*, where a
  half turn reads as +pi, never -pi (joint offsets in a spec, fixed points, a trajectory's angles).
- :func:`wrap_offsets` applies the second convention to a joint action's offsets, angles only
  (a prismatic offset is a length), with a tolerance for offsets a rounding error below +pi.

The two formulas are not interchangeable bit for bit: keep each caller's, since wrapped offsets are
written to the committed specs.
"""

from __future__ import annotations

import numpy as np

TWO_PI = 2 * np.pi
ZERO_OFFSET = 1e-12  # [rad] or [m]: an offset this small is written as exactly 0


def wrap_angle(angle):
    """``angle`` [rad] (scalar or array) modulo 2 pi, into [-pi, pi)."""
    return (angle + np.pi) % TWO_PI - np.pi


def wrap_angle_upper(angle):
    """``angle`` [rad] (scalar or array) modulo 2 pi, into (-pi, pi]."""
    return np.pi - (np.pi - angle) % TWO_PI


def wrap_offsets(offsets: np.ndarray, periodic, snap: float) -> np.ndarray:
    """Joint offsets with the angles (``periodic``, a mask) wrapped into (-pi, pi].

    An angle within ``snap`` above -pi is the half turn +pi (composing two half turns in floating
    point can land either side of the cut), and any offset below ``ZERO_OFFSET`` becomes 0, so
    that offsets compare and print exactly.
    """
    out = np.array(offsets, dtype=float)
    for i in np.flatnonzero(periodic):
        w = wrap_angle(out[i])
        out[i] = np.pi if abs(w + np.pi) < snap else w
    return np.where(np.abs(out) < ZERO_OFFSET, 0.0, out)
