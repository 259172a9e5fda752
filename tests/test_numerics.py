"""The two angle wraps and the offset wrap against hand-computed values."""

import numpy as np
import pytest

from morphoid._numerics import wrap_angle, wrap_angle_upper, wrap_offsets

ANGLE_TOL = 1e-12  # [rad]


@pytest.mark.parametrize("angle, lower, upper", [
    (0.0, 0.0, 0.0),
    (np.pi, -np.pi, np.pi),  # the half turn: the two conventions differ only here
    (-np.pi, -np.pi, np.pi),
    (3 * np.pi, -np.pi, np.pi),
    (0.5, 0.5, 0.5),
    (0.5 + 4 * np.pi, 0.5, 0.5),
    (-0.5 - 2 * np.pi, -0.5, -0.5),
    (1.5 * np.pi, -0.5 * np.pi, -0.5 * np.pi),
])
def test_wraps_by_hand(angle, lower, upper):
    assert wrap_angle(angle) == pytest.approx(lower, abs=ANGLE_TOL)
    assert wrap_angle_upper(angle) == pytest.approx(upper, abs=ANGLE_TOL)


def test_wraps_stay_in_their_intervals_and_keep_the_angle():
    angles = np.random.default_rng(0).uniform(-20.0, 20.0, 10_000)
    for wrapped, inside in ((wrap_angle(angles), lambda w: (w >= -np.pi) & (w < np.pi)),
                            (wrap_angle_upper(angles), lambda w: (w > -np.pi) & (w <= np.pi))):
        assert inside(wrapped).all()
        turns = (angles - wrapped) / (2 * np.pi)
        assert np.abs(turns - np.round(turns)).max() < 1e-9


def test_wrap_offsets_wraps_angles_only_and_snaps_half_turns():
    offsets = np.array([-np.pi + 1e-13, 2 * np.pi + 0.25, 7.0, 1e-14, -np.pi])
    periodic = [True, True, False, True, False]
    out = wrap_offsets(offsets, periodic, snap=1e-12)
    assert out[0] == np.pi  # a rounding error above -pi is the half turn +pi
    assert out[1] == pytest.approx(0.25, abs=ANGLE_TOL)
    assert out[2] == 7.0 and out[4] == -np.pi  # lengths are not wrapped
    assert out[3] == 0.0
    assert offsets[1] == 2 * np.pi + 0.25  # the input is not modified
