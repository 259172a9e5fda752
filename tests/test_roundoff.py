"""Nothing a spec or a message prints depends on round-off (morphoid._numerics).

The oracle is the same quantity computed along another floating-point path: a tensor written in
another frame, a vector with its noise changed, a list of ties in another order. What is printed
must not change, and what is physically zero must print 0.
"""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from morphoid._numerics import NOISE_RTOL, denoise, rank_key, significant, stored_measure
from morphoid.robot.validation import inertia_defect, validate_urdf
from morphoid.symmetry.comparison import fmt_vec

DUMMY = np.diag([0.0, 0.0, 3e-6])  # a 1e-6 kg dummy link's inertia: about one axis only


def _in_frame(tensor, seed):
    R = Rotation.random(random_state=seed).as_matrix()
    return R @ tensor @ R.T


def test_a_dummy_links_moments_print_as_zeros_in_any_frame():
    texts = {inertia_defect(_in_frame(DUMMY, seed)) for seed in range(25)}
    eig = [np.linalg.eigvalsh(_in_frame(DUMMY, seed))[:2] for seed in range(25)]
    assert any(np.any(e != 0) for e in eig), "the frames must produce round-off for the test to mean anything"
    assert len(texts) == 1
    (text,) = texts
    assert "principal moments 0, 0, 3e-06 kg m^2 (an inertia about one axis only)" in text
    assert "(0 < 3e-06)" in text and "e-2" not in text and "e-1" not in text


def test_real_defects_keep_their_numbers():
    # a tensor that is not PSD prints its negative moment; a triangle violation its sum
    assert "-0.1" in inertia_defect(np.diag([-0.1, 1.0, 1.0]))
    text = inertia_defect(np.diag([0.1, 0.2, 1.0]))
    assert "0.1, 0.2, 1 kg m^2 violate" in text and "(0.3 < 1)" in text and "one axis" not in text
    assert inertia_defect(np.diag([0.1, 0.2, 0.25])) is None


def test_urdf_warning_is_identical_whatever_the_frame_of_the_dummy_inertia():
    def urdf(tensor):
        xx, yy, zz = (float(x) for x in np.diag(tensor))
        xy, xz, yz = float(tensor[0, 1]), float(tensor[0, 2]), float(tensor[1, 2])
        return f"""<robot name="r">
  <link name="base"><inertial><mass value="10"/>
    <inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="dummy"><inertial><mass value="1e-6"/>
    <inertia ixx="{xx!r}" iyy="{yy!r}" izz="{zz!r}" ixy="{xy!r}" ixz="{xz!r}" iyz="{yz!r}"/></inertial></link>
  <joint name="j" type="fixed"><parent link="base"/><child link="dummy"/></joint>
</robot>"""
    messages = {tuple(str(p) for p in validate_urdf(urdf(_in_frame(DUMMY, seed)), "r.urdf")) for seed in range(10)}
    assert len(messages) == 1
    (problems,) = messages
    assert len(problems) == 1 and "principal moments 0, 0, 3e-06" in problems[0]


def test_denoise_is_relative_to_the_scale():
    assert list(denoise([-2.4e-22, 3.4e-23, 3e-6])) == [0.0, 0.0, 3e-6]
    assert list(denoise([1e-17, 0.2], scale=1.0)) == [0.0, 0.2]
    # all of a tiny vector is noise against the robot's length, none of it against its own size
    assert list(denoise([1e-17, -3e-18], scale=0.5)) == [0.0, 0.0]
    assert list(denoise([1e-17, -3e-18])) == [1e-17, -3e-18]
    # just above the floor survives
    assert denoise([2 * NOISE_RTOL], scale=1.0)[0] == 2 * NOISE_RTOL
    assert str(denoise([-1e-30], scale=1.0)[0]) == "0.0"  # no -0.0 in a spec


def test_diagnosis_vectors_print_zeros_on_the_plane_of_symmetry():
    for noise in (8.7e-17, -3.7e-18, 0.0):
        assert fmt_vec(np.array([0.0, noise, -0.2043]), "m", 1.0) == "[0, 0, -0.2043] m"
    assert fmt_vec(np.array([1e-4, 0.0, 0.0]), "m", 1.0) == "[0.0001, 0, 0] m"  # a real 0.1 mm offset stays


@pytest.mark.parametrize("x", [0.0943774865712185, 0.09437748657121853, 0.0943774865712186])
def test_measures_equal_up_to_round_off_store_and_sort_alike(x):
    assert significant(x) == 0.0943775
    assert stored_measure(x, 3) == 0.0944
    assert rank_key(x) == rank_key(0.0943774865712185)
    assert stored_measure(8.08e-10, 3) == 0.0  # below NOISE_RTOL: round-off, stored as 0
    assert stored_measure(2.97e-9, 3) == 2.97e-9


def test_ties_sort_by_name_not_by_the_last_bits():
    rows = [("RF", 0.1123175838938482), ("LF", 0.11231758389619217), ("LH", 0.11231758389502346)]
    for order in (rows, rows[::-1], rows[1:] + rows[:1]):
        assert [n for n, _ in sorted(order, key=lambda r: (-rank_key(r[1]), r[0]))] == ["LF", "LH", "RF"]
