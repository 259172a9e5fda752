"""Closed loops (MJCF ``<equality connect>``): an element must map the constraint set onto itself.

The robot is the ball-hip biped of ``mjcf_factory.ball_legged`` (frames aligned, so a right-leg
anchor is the left one with y negated); the constraints tie a shin to the pelvis.
"""

from __future__ import annotations

import pytest
from mjcf_factory import ball_legged

from morphoid.io.spec import from_document, to_document
from morphoid.symmetry.identify import identify

LEFT = '<connect body1="l_shin" body2="pelvis" anchor="0.01 0.02 -0.3"/>'
RIGHT = '<connect body1="r_shin" body2="pelvis" anchor="0.01 -0.02 -0.3"/>'
RIGHT_WRONG_ANCHOR = '<connect body1="r_shin" body2="pelvis" anchor="0.01 -0.02 -0.1"/>'
RIGHT_SWAPPED = '<connect body1="pelvis" body2="r_shin" anchor="0 -0.12 -0.5"/>'
TO_WORLD = ('<connect body1="l_shin" anchor="0 0 -0.2"/>\n'
            '<connect body1="r_shin" body2="world" anchor="0 0 -0.2"/>')


def _identify(tmp_path, loops: str):
    path = tmp_path / "looped.xml"
    path.write_text(ball_legged(2, tilted=False, loops=loops))
    return identify(path)


@pytest.mark.parametrize("loops", [f"{LEFT}\n{RIGHT}", f"{LEFT}\n{RIGHT_SWAPPED}", TO_WORLD],
                         ids=["mirrored", "swapped bodies", "to the world"])
def test_symmetric_constraints_keep_the_mirror(tmp_path, loops):
    group = _identify(tmp_path, loops)
    assert group.label == "C2" and group.names == ["e", "s_xz"]
    assert "s_xz" not in {x.name for x in group.rejected}
    assert any(w.startswith("equality connect") and "kinematic tree" in w for w in group.warnings)


@pytest.mark.parametrize("loops", [LEFT, f"{LEFT}\n{RIGHT_WRONG_ANCHOR}"], ids=["one side", "wrong anchor"])
def test_asymmetric_constraints_leave_the_mirror_out(tmp_path, loops):
    group = _identify(tmp_path, loops)
    assert group.label == "C1"
    (rejection,) = [x for x in group.rejected if x.name == "s_xz"]
    assert rejection.stage == "loops"
    line = 1 + ball_legged(2, tilted=False, loops=loops).splitlines().index(LEFT)
    named = f'equality connect (line {line}) "l_shin"-"pelvis" maps onto bodies "r_shin" and "pelvis"'
    assert rejection.reason.startswith(named) and "\n" not in rejection.reason
    assert any(w.startswith(named) and w.endswith("s_xz is left out of the group") for w in group.warnings)
    # the tree's dynamics alone is symmetric: the rejection is the loops', not the verification's
    assert max(rejection.residuals[k] for k in ("mass_matrix_js", "gravity_torque")) < 1e-9
    doc = to_document(group)
    assert from_document(doc).rejected[-1].stage in {x.stage for x in group.rejected}


def test_a_constraint_naming_no_body_is_one_line(tmp_path):
    from morphoid.errors import DescriptionError
    from morphoid.robot.load import load_robot

    path = tmp_path / "typo.xml"
    path.write_text(ball_legged(2, tilted=False, loops=LEFT.replace("l_shin", "l_shinn")))
    with pytest.raises(DescriptionError, match='names body "l_shinn", which the file does not have') as raised:
        load_robot(path)
    assert "\n" not in str(raised.value)
