"""Plain-words normal configuration modes, checked against their definition.

Oracle for the words: a subspace described as "X and Y synchronized" must consist of motions
in which instance Y is the symmetric image of X (``rho(g) v = v`` for the element g carrying X
onto Y), and "anti-phase" of motions with ``rho(g) v = -v``; the paper's figure of Solo's K4
decomposition fixes the expected sentences.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from urdf_factory import star

import morphoid
from morphoid.reps.modes import ModeDescription, describe_modes
from morphoid.reps.representations import restrict

K4 = ["e", "s_xz", "s_yz", "r180_z"]
PAPER_K4 = {  # element acting trivially besides e -> the paper's words
    None: "all legs synchronized",
    "s_xz": "left and right legs synchronized",
    "s_yz": "front and back legs synchronized",
    "r180_z": "diagonal legs synchronized",
}
EXACT = 1e-12
ROOT = Path(__file__).resolve().parents[1]
SPECS = sorted((ROOT / "robot_specs").glob("*.symmetry.yaml"))


@pytest.fixture(scope="module")
def k4(solo12_group):
    return restrict(solo12_group, K4)


def modes_by_kernel(group, rep_name):
    """{element names with chi = +1 (besides e), or None for all} -> description."""
    rep = group.rep(rep_name)
    basis = rep.isotypic_decomposition()
    out = {}
    for s, m in zip(basis.subspaces, describe_modes(group, rep, basis)):
        character = next(i for i in group.irreps if i.name == s.irrep).character
        kept = tuple(n for n, c in zip(group.names[1:], character[1:]) if c > 0)
        out[kept] = (s, m)
    return out


def test_solo12_k4_gives_the_papers_four_three_dimensional_modes(k4):
    """The paper's figure: 12 joint velocities = four 3-dim isotypic subspaces of K4."""
    basis = k4.rep("TqQ_js").isotypic_decomposition()
    assert [(s.irrep_dim, s.multiplicity, s.dim) for s in basis.subspaces] == [(1, 3, 3)] * 4
    found = modes_by_kernel(k4, "TqQ_js")
    assert found[("s_xz", "s_yz", "r180_z")][1].summary == PAPER_K4[None]
    for element in ("s_xz", "s_yz", "r180_z"):
        assert found[(element,)][1].summary == PAPER_K4[element]
    summaries = [m.summary for m in describe_modes(k4, k4.rep("TqQ_js"), basis)]
    assert summaries == list(PAPER_K4.values())  # trivial irrep first, then A1, A2, A3


def test_solo12_full_group_modes(solo12_group):
    """Full group C2xC2xC2 (order 8) on the 12 joint velocities: what identification gives.

    The up/down reflection s_xy acts as -1 on every joint velocity (q -> pi - q on the hip
    flexions, -q elsewhere), so only the four irreps with chi(s_xy) = -1 occur: A4, A5, A6,
    A7, each with multiplicity 3 (four 3-dim subspaces, the same subspaces as K4's). Their
    restrictions to K4 are K4's four irreps, so the words are the paper's, in the order of the
    full group's irreps: A4 diagonal, A5 front and back, A6 left and right, A7 all legs.
    """
    group = solo12_group
    basis = group.rep("TqQ_js").isotypic_decomposition()
    assert [(s.irrep, s.dim) for s in basis.subspaces] == [("A4", 3), ("A5", 3), ("A6", 3), ("A7", 3)]
    s_xy = group.names.index("s_xy")
    for s in basis.subspaces:
        assert next(i for i in group.irreps if i.name == s.irrep).character[s_xy] == -1
    summaries = [m.summary for m in describe_modes(group, group.rep("TqQ_js"), basis)]
    assert summaries == [PAPER_K4["r180_z"], PAPER_K4["s_yz"], PAPER_K4["s_xz"], PAPER_K4[None]]
    k4_basis = restrict(group, K4).rep("TqQ_js").isotypic_decomposition()
    for s in basis.subspaces:  # same subspaces as K4's, in another order
        projector = basis.rows(s.index).T @ basis.rows(s.index)
        assert any(np.abs(projector - k4_basis.projector(k)).max() < EXACT for k in range(4))


@pytest.mark.parametrize("which", ["k4", "full"])
def test_synchronized_means_symmetric_image(which, k4, solo12_group):
    """Definition check: in "X and Y synchronized", rho(g) v = +v for g carrying X onto Y."""
    group = k4 if which == "k4" else solo12_group
    rep = group.rep("TqQ_js")
    basis = rep.isotypic_decomposition()
    mirror = {"left and right": "s_xz", "front and back": "s_yz", "diagonal": "r180_z"}
    for s, m in zip(basis.subspaces, describe_modes(group, rep, basis)):
        v = basis.rows(s.index).T  # columns span the subspace
        for words, element in mirror.items():
            image = rep.matrices[group.names.index(element)] @ v
            synchronized = m.summary in (f"{words} legs synchronized", "all legs synchronized")
            assert np.abs(image - (1 if synchronized else -1) * v).max() < EXACT, m


def test_legs_contact_states_read_like_the_joint_modes(k4):
    legs = [m.summary for m in describe_modes(k4, k4.rep("legs"))]
    assert legs == list(PAPER_K4.values())


def test_biped_legs_in_phase_and_in_anti_phase(identified):
    group = identified("bolt")
    summaries = [m.summary for m in describe_modes(group, group.rep("TqQ_js"))]
    assert summaries == ["left and right legs synchronized", "left and right legs in anti-phase"]


def test_tripod_travelling_wave_uses_the_instance_names(tmp_path):
    urdf = tmp_path / "star3.urdf"
    urdf.write_text(star(3, chiral=0.02))
    group = morphoid.identify(str(urdf))
    modes = describe_modes(group, group.rep("TqQ_js"))
    assert [m.summary for m in modes] == ["all legs synchronized",
                                          "legs 120 deg out of phase (travelling wave)"]
    assert "leg0_hip" in modes[1].detail and "complex" in modes[1].detail


def test_four_legged_star_pairs_opposite_legs(tmp_path):
    """C4 star (legs along +-x, +-y): the 1-dim sign irrep pairs legs by the half turn."""
    urdf = tmp_path / "star4.urdf"
    urdf.write_text(star(4, chiral=0.02))
    group = morphoid.identify(str(urdf))
    assert group.label == "C4"
    summaries = [m.summary for m in describe_modes(group, group.rep("legs"))]
    assert summaries[0] == "all legs synchronized"
    assert "diagonal legs synchronized" in summaries
    assert "legs 90 deg out of phase (travelling wave)" in summaries


def test_single_chain_modes_name_the_joints(identified):
    group = identified("double_pendulum")
    (mode,) = describe_modes(group, group.rep("TqQ_js"))
    assert "joint1" in mode.summary and "joint2" in mode.summary
    assert "sign flipped by s_xz" in mode.detail


def test_representations_without_branches_get_their_symmetry_pattern(k4):
    modes = describe_modes(k4, k4.rep("R3"))
    assert modes[0].summary == "invariant (unchanged by every symmetry)"
    assert all(isinstance(m, ModeDescription) for m in modes)
    assert "unchanged by s_xz; sign flipped by s_yz, r180_z" in [m.summary for m in modes]


@pytest.mark.slow
@pytest.mark.skipif(not SPECS, reason="no robot_specs/*.symmetry.yaml yet")
@pytest.mark.parametrize("path", SPECS, ids=[p.name.split(".")[0] for p in SPECS])
def test_every_committed_spec_has_descriptions(path):
    group = morphoid.SymmetryGroup.load(path)
    for name in ("TqQ_js", "Q_js"):
        modes = describe_modes(group, group.rep(name))
        assert all(m.summary and "\n" not in m.summary for m in modes)


def test_quadruped_with_only_the_sagittal_mirror_pairs_left_and_right(identified):
    group = identified("go1")
    assert group.names == ["e", "s_xz"]
    summaries = [m.summary for m in describe_modes(group, group.rep("TqQ_js"))]
    assert summaries == ["left and right legs synchronized", "left and right legs in anti-phase"]


def test_legs_no_symmetry_maps_onto_each_other_move_independently(identified):
    """hyq at tol 5e-2, limits ignored: only the up/down mirror s_xy, which maps every leg onto itself."""
    group = identified("hyq", tol=5e-2, ignore_limits=True)
    assert group.names == ["e", "s_xy"]
    summaries = [m.summary for m in describe_modes(group, group.rep("TqQ_js"))]
    assert summaries == ["legs move independently (invariant)",
                         "legs move independently (sign flipped by s_xy)"]
