"""The joint-space fixed point ``q*``: where the affine action on joint positions becomes linear.

A spec's element acts on joint positions as ``(g.q)_i = s_i q[p_i] + o_i`` (angles modulo 2 pi).
Measured from a common fixed point ``q*`` (``q*_i = s_i q*[p_i] + o_i`` for every g), the action is
the signed permutation ``q - q* -> s (q - q*)[p]``: for Solo's up/down reflection ``q -> pi - q``
of the hip flexion, ``q* = pi/2``. A continuous joint may instead keep a half turn about ``q*``
(``t -> t + pi`` flips both ``cos`` and ``sin``, still a signed permutation). Offsets that no
``q*`` absorbs (a revolute joint turned by a quarter turn, say) raise ExportError, as no linear
format (MorphoSymm's ``q_zero``) can represent them.

Used by the MorphoSymm export and check (``q_zero = q*``), the NPZ's offsets
(:func:`fixed_point_consistent_offsets`), and the harmonic
analysis (its reference configuration ``q_ref``).
"""

from __future__ import annotations

import numpy as np

from morphoid._numerics import wrap_angle, wrap_angle_upper
from morphoid.errors import ExportError
from morphoid.symmetry.group import SymmetryGroup

FIXED_POINT_TOL = 1e-9  # [rad] or [m]: residual of the centred action accepted as exact


def fixed_point_offsets(group: SymmetryGroup, q_star: np.ndarray | None = None) -> np.ndarray:
    """``(|G|, n)`` offsets ``q*_i - s_i q*[p_i]``: the spec's, to the digit consistent with ``q*``.

    They equal the spec's offsets modulo 2 pi (checked; ExportError otherwise) and are what
    MorphoSymm's centred action ``q_zero - rho (q_zero - q)`` adds. Continuous joints keep the
    spec's offset (their half turns are in the signed permutation instead).
    """
    q_star = joint_fixed_point(group) if q_star is None else q_star
    joints = group.robot.joints
    out = np.zeros((group.order, len(joints)))
    for g, e in enumerate(group.elements):
        a = e.action
        exact = q_star - a.sign * q_star[a.perm]
        for i, (name, kind, _, _) in enumerate(joints):
            if kind == "continuous":
                out[g, i] = a.offset[i]
                continue
            d = exact[i] - a.offset[i]
            turns = 0.0 if kind == "prismatic" else 2 * np.pi * np.round(d / (2 * np.pi))
            if abs(d - turns) > FIXED_POINT_TOL:
                raise ExportError(f"joint {name}: element {e.name}'s offset {a.offset[i]:.6g} is "
                                  f"not q*_i - s_i q*[p_i] = {exact[i]:.6g} modulo 2 pi")
            out[g, i] = a.offset[i] + turns
    return np.where(np.abs(out) < 1e-15, 0.0, out)


def fixed_point_consistent_offsets(group: SymmetryGroup, offsets: np.ndarray) -> np.ndarray:
    """``offset_Q_js``: the spec's offsets, each revolute angle's written as ``(I - A_g) q*``.

    ``q*`` is the common fixed point of the joint-space action (MorphoSymm's ``q_zero``, the
    centre of ``morphoid decompose``): the offsets then agree with it to the digit, not only
    modulo 2 pi (Solo's hind hip flexions read -pi, their front ones pi). Without such a point
    (a joint turned by a quarter turn) the spec's offsets are kept.
    """
    try:
        exact = fixed_point_offsets(group, joint_fixed_point(group))
    except ExportError:
        return offsets
    out = np.array(offsets, dtype=float, copy=True)
    start = 0
    for i, (_, kind, nq, _) in enumerate(group.robot.joints):
        if kind != "continuous":
            out[:, start] = exact[:, i]
        start += int(nq)
    return out


def joint_fixed_point(group: SymmetryGroup) -> np.ndarray:
    """Joint values ``q*`` [rad or m] about which every element acts linearly (see above).

    Per orbit of joints: the representative j takes the first candidate angle its stabiliser
    allows (0, else ``o/2`` or ``o/2 + pi`` for an element reflecting j with offset o); the
    orbit follows from ``q*_i = s_i q*_j + o_i``. Raises ExportError naming the joint and the
    element when no candidate works.
    """
    joints = group.robot.joints
    n = len(joints)
    actions = [e.action for e in group.elements]
    fixed = np.zeros(n)
    done = np.zeros(n, dtype=bool)
    for j in range(n):
        if done[j]:
            continue
        carriers: dict[int, int] = {}  # image joint i -> first element carrying j onto i
        for g, a in enumerate(actions):
            i = int(np.argsort(a.perm)[j])
            carriers.setdefault(i, g)
        orbit = sorted(carriers)
        best, best_score = None, None
        for x in _candidates(joints[j][1], j, actions):
            trial = fixed.copy()
            for i, g in carriers.items():
                trial[i] = actions[g].sign[i] * x + actions[g].offset[i]
            residuals = [_residual(joints[i][1], r) for i in orbit
                         for r in (_centred_offset(trial, a, i) for a in actions)]
            if any(r is None for r in residuals):
                continue
            score = sum(r != 0.0 for r in residuals)  # half turns kept by continuous joints
            if best_score is None or score < best_score:
                best, best_score = trial, score
        if best is None:
            g, i = _first_obstruction(joints, actions, j, orbit)
            raise ExportError(
                f"joint {joints[i][0]}: element {group.names[g]} maps it with sign "
                f"{actions[g].sign[i]:+.0f} and offset {actions[g].offset[i]:.4g}, which no "
                f"zero configuration q_zero makes linear; MorphoSymm cannot represent it"
            )
        fixed[orbit] = best[orbit]
        done[orbit] = True
    angles = np.array([kind != "prismatic" for _, kind, _, _ in joints], dtype=bool)
    fixed = np.where(angles, wrap_angle_upper(fixed), fixed)
    return np.where(np.abs(fixed) < FIXED_POINT_TOL, 0.0, fixed)


def keeps_half_turn(q_star: np.ndarray, action, i: int) -> bool:
    """Whether continuous joint ``i`` keeps a half turn about ``q*`` under ``action`` (t -> t + pi)."""
    return _residual("continuous", _centred_offset(q_star, action, i)) == np.pi


def _candidates(kind: str, j: int, actions) -> list[float]:
    """Values of q*_j its stabiliser allows: 0, then the midpoints of reflections."""
    values = [0.0]
    for a in actions:
        if int(a.perm[j]) == j and a.sign[j] < 0:
            half = a.offset[j] / 2.0
            values += [half] if kind == "prismatic" else [half, half + np.pi]
    return list(dict.fromkeys(values))


def _centred_offset(q_star: np.ndarray, action, i: int) -> float:
    """``q*_i - s_i q*[p_i] - o_i``: the offset left once coordinates are measured from q*."""
    return float(q_star[i] - action.sign[i] * q_star[int(action.perm[i])] - action.offset[i])


def _residual(kind: str, offset: float) -> float | None:
    """0 if the offset vanishes (modulo 2 pi for angles), pi for a continuous half turn.

    None if the centred action is not a signed permutation.
    """
    if kind == "prismatic":
        return 0.0 if abs(offset) < FIXED_POINT_TOL else None
    wrapped = wrap_angle(offset)
    if abs(wrapped) < FIXED_POINT_TOL:
        return 0.0
    if kind == "continuous" and abs(abs(wrapped) - np.pi) < FIXED_POINT_TOL:
        return np.pi
    return None


def _first_obstruction(joints, actions, j: int, orbit: list[int]) -> tuple[int, int]:
    """(element, joint) of the first non-zero offset in j's orbit, for the error message."""
    for g, a in enumerate(actions):
        for i in orbit:
            if abs(a.offset[i]) > FIXED_POINT_TOL:
                return g, i
    return 0, j
