"""Angles modulo a full turn, in the two conventions the code needs.

- :func:`wrap_angle` maps into [-pi, pi): the natural choice for a *difference* of angles, whose
  size is all that matters (a gap, a residual, an angular distance).
- :func:`wrap_angle_upper` maps into (-pi, pi]: for an angle that is *stored or shown*, where a
  half turn reads as +pi, never -pi (joint offsets in a spec, fixed points, a trajectory's angles).
- :func:`wrap_offsets` applies the second convention to a joint action's offsets, angles only
  (a prismatic offset is a length), with a tolerance for offsets a rounding error below +pi.

The two formulas are not interchangeable bit for bit: keep each caller's, since wrapped offsets are
written to the committed specs.

Round-off never reaches a spec or a message: :func:`denoise` writes a value below ``NOISE_RTOL``
times its scale as exactly 0 (a dummy link's principal moments -2e-22, 3e-23 next to 3e-6 kg m^2
are 0, 0), and :func:`significant` keeps ``SIGNIFICANT_DIGITS`` of a computed measure, so that
the same robot gives the same bytes on every CPU and BLAS kernel. Sorting by a measure uses the
same rounding (:func:`rank_key`), with names breaking ties, so that mirror-image links whose
measures differ in the last bits are listed in one order everywhere.
"""

from __future__ import annotations

import math

import numpy as np

TWO_PI = 2 * np.pi
# Double-precision round-off is ~1e-16 of a value's scale; chains of products (forward kinematics,
# eigenvalues) grow it to ~1e-14. A computed value below 1e-9 of its scale is taken as that
# round-off, five orders of magnitude above it and below anything a URDF or MJCF writes on purpose.
NOISE_RTOL = 1e-9
ZERO_OFFSET = NOISE_RTOL  # [rad] or [m]: an offset this small is round-off, written as exactly 0
# Significant digits of a computed measure written to a spec (principal moments, relative
# differences): enough to see a 1e-4 relative edit; a BLAS kernel moves the 15th or 16th.
SIGNIFICANT_DIGITS = 6
# Significant digits of a sum or norm of the description's own numbers (the robot's mass, its
# length scale L): every digit a URDF or MJCF writes (rarely more than 9) and none of the last
# bits that the order of summation decides (2.50000279, not 2.5000027900000004).
SUM_DIGITS = 12


def euclidean_norm(x: np.ndarray) -> float:
    """``numpy.linalg.norm(x)`` of a real array (Frobenius for a matrix), bit for bit, without its dispatch.

    numpy computes it as ``sqrt(x.ravel(order="K") @ itself)``; the hot loops of identification
    call it on 3-vectors and 3x3 matrices, where the dispatch costs ten times the arithmetic.
    """
    flat = x.ravel(order="K")
    return math.sqrt(flat.dot(flat))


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


def denoise(values, scale: float | None = None) -> np.ndarray:
    """``values`` with every entry of magnitude at most ``NOISE_RTOL * scale`` written as 0.

    ``scale`` defaults to the largest magnitude among ``values`` (the principal moments of one
    body); pass the quantity's own scale where all of ``values`` may be noise (a CoM against the
    robot's length).
    """
    out = np.array(values, dtype=float)
    scale = float(np.max(np.abs(out), initial=0.0)) if scale is None else float(scale)
    return np.where(np.abs(out) <= NOISE_RTOL * scale, 0.0, out) + 0.0  # + 0.0: no -0.0


def significant(x: float, digits: int = SIGNIFICANT_DIGITS) -> float:
    """``x`` rounded to ``digits`` significant digits (a spec's or a sort's view of a measure)."""
    return float(f"{float(x):.{digits}g}") + 0.0


def rank_key(x: float, scale: float = 1.0) -> float:
    """A measure as sorting compares it, so that round-off cannot reorder ties.

    Round-off against ``scale`` (1 for the relative differences, fractions and residuals most
    sorts compare) is 0, the rest :func:`significant`.
    """
    return significant(denoise([x], scale)[0])


def stored_measure(x: float, digits: int) -> float:
    """A relative measure (a residual, a fingerprint component, >= 0) as a spec stores it.

    Round-off (at most ``NOISE_RTOL``) is 0, the rest keeps ``digits`` significant digits.
    """
    return 0.0 if x <= NOISE_RTOL else significant(min(float(x), 1e300), digits)


ROTATION_DECIMALS = 10  # a rotation's entries as written: orthogonal to 1e-10
_NICE_ENTRIES = tuple(float(s * x) for x in (0.0, 0.5, 1.0, 0.5 ** 0.5, 3 ** 0.5 / 2) for s in (1, -1))


def rotation_entry(v: float) -> float:
    """Within 1e-12 of 0, +-1/2, +-sqrt(2)/2, +-sqrt(3)/2 or +-1: that value; else ``ROTATION_DECIMALS``.

    An approximate element's R comes from noisy CAD anchors through an SVD, whose last digits vary
    with the BLAS kernel: the spec's YAML and its NPZ both hold R as written here.
    """
    for nice in _NICE_ENTRIES:
        if abs(v - nice) <= 1e-12:
            return nice + 0.0
    return round(v, ROTATION_DECIMALS) + 0.0

