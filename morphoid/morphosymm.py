"""Export a spec as a MorphoSymm robot config (``morpho_symm/cfg/robot/<name>.yaml``).

MorphoSymm (github.com/Danfoa/MorphoSymm) builds each representation from one signed
permutation per group generator, ``rho(g)[i, perm[i]] = reflection[i]``, the spec's own
convention ``(g.x)_i = sign_i x[perm_i]``. Its joint positions are measured from a zero
configuration ``q_zero`` (base position, base quaternion xyzw, then the joints), on which the
action must be linear. morphoid's affine action ``(g.q)_i = s_i q[p_i] + o_i`` becomes linear
about a common fixed point ``q*`` (``q*_i = s_i q*[p_i] + o_i`` modulo 2 pi for every g), so
``q_zero`` holds ``q*``: for Solo's up/down reflection ``q -> pi - q`` of the hip
flexion, ``q* = pi/2``. A continuous joint may instead keep a half turn about ``q*`` (``t -> t +
pi`` flips both ``cos`` and ``sin``, still a signed permutation). Offsets that no ``q*``
absorbs (a revolute joint turned by a quarter turn, say) raise ExportError.

MorphoSymm names its generators after its own group objects (``group_label``); the lists here
follow morphoid's generators, recorded under ``morphoid_generators``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .errors import MorphoidError
from .representations import main_branch
from .spec import atomic_write, dump_yaml
from .symmetry_group import SymmetryGroup

FIXED_POINT_TOL = 1e-9  # [rad] or [m]: residual of the centred action accepted as exact


class ExportError(MorphoidError):
    """The spec cannot be expressed in the target format (the message says why)."""


@dataclass(frozen=True)
class MorphoSymmConfig:
    """The config document and notes for the user (unknown labels, generator order)."""

    document: dict
    notes: tuple[str, ...]


def morphosymm_label(label: str) -> str | None:
    """MorphoSymm's ``group_label`` for a morphoid structure label, or None if it has none.

    MorphoSymm labels dihedral groups by their order (``D6`` = morphoid's D3) and calls
    ``D_n x C2`` ``DH<n>`` (Solo's C2xC2xC2 = D2 x C2 is ``DH2``).
    """
    if label == "C2xC2":
        return "K4"
    if label == "C2xC2xC2":
        return "DH2"
    if re.fullmatch(r"C\d+", label):
        return label
    if match := re.fullmatch(r"D(\d+)", label):
        return f"D{2 * int(match.group(1))}"
    if match := re.fullmatch(r"D(\d+)xC2", label):
        return f"DH{match.group(1)}"
    return None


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
        carriers = {}  # image joint i -> first element carrying j onto i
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
    wrapped = np.pi - (np.pi - fixed) % (2 * np.pi)  # into (-pi, pi]
    fixed = np.where(angles, wrapped, fixed)
    return np.where(np.abs(fixed) < FIXED_POINT_TOL, 0.0, fixed)


def morphosymm_config(group: SymmetryGroup) -> MorphoSymmConfig:
    """The MorphoSymm config of ``group``: one permutation and reflection list per generator."""
    joints = group.robot.joints
    starts = np.cumsum([0] + [int(j[2]) for j in joints])
    q_star = joint_fixed_point(group)
    generators = [group.element(name) for name in group.generators]
    perm_q, refl_q, perm_v, refl_v = [], [], [], []
    for e in generators:
        perm, refl = [0] * int(starts[-1]), [0] * int(starts[-1])
        for i, (_, kind, _, _) in enumerate(joints):
            p, s = int(e.action.perm[i]), int(e.action.sign[i])
            r, c = int(starts[i]), int(starts[p])
            if kind == "continuous":  # (cos, sin) -> (cos, s sin), times -1 for a half turn
                turned = _residual(kind, _centred_offset(q_star, e.action, i)) == np.pi
                half = -1 if turned else 1
                perm[r:r + 2], refl[r:r + 2] = [c, c + 1], [half, half * s]
            else:
                perm[r], refl[r] = c, s
        perm_q.append(perm)
        refl_q.append(refl)
        perm_v.append([int(p) for p in e.action.perm])
        refl_v.append([int(s) for s in e.action.sign])
    label = morphosymm_label(group.label)
    notes = []
    if label is None:
        notes.append(f"MorphoSymm has no group label for {group.label}; group_label is left as "
                     f"{group.label}, edit it to one MorphoSymm's get_escnn_group knows")
    notes.append(f"one permutation per morphoid generator, in the order "
                 f"{', '.join(group.generators) or '(none)'}; check that MorphoSymm's "
                 f"{label or group.label} lists its generators in the same order")
    document = {
        "defaults": ["base_robot", "_self_"],
        "name": group.robot.name,
        "group_label": label or group.label,
        "morphoid_generators": list(group.generators),
        "fix_base": group.robot.base == "fixed",
    }
    if np.any(q_star):
        q_zero = [0.0] * 6 + [1.0]  # base position, identity quaternion (xyzw)
        for i, (_, kind, _, _) in enumerate(joints):
            t = float(q_star[i])
            q_zero += [float(np.cos(t)), float(np.sin(t))] if kind == "continuous" else [t]
        document["q_zero"] = [_clean(x) for x in q_zero]
    document |= {"permutation_Q_js": perm_q, "reflection_Q_js": refl_q,
                 "permutation_TqQ_js": perm_v, "reflection_TqQ_js": refl_v}
    legs = main_branch(group)
    if legs is not None and len(legs.instances) > 1:
        # MorphoSymm's rows take their entry from perm[b]: the instance that goes to b.
        document["permutation_kin_chain"] = [
            [int(a) for a in np.argsort(group.branch_permutations[e.name][legs.label])]
            for e in generators
        ]
        document["reflection_kin_chain"] = [[1] * len(legs.instances) for _ in generators]
    return MorphoSymmConfig(document, tuple(notes))


def write_morphosymm(group: SymmetryGroup, path: str | Path) -> MorphoSymmConfig:
    """Write the MorphoSymm config YAML atomically; return it with its notes."""
    config = morphosymm_config(group)
    header = (
        f"# MorphoSymm robot config exported by morphoid from the spec of {group.robot.name}.\n"
        f"# Group {group.title}; generators {', '.join(group.generators) or '(none)'}.\n"
        "# rho(g)[i, perm[i]] = reflection[i]; q_zero = base (7) + joints, the point about which\n"
        "# the joint-space action is linear.\n"
    )
    atomic_write(Path(path), header + dump_yaml(config.document))
    return config


# ----------------------------------------------------------------------------- helpers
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
    wrapped = (offset + np.pi) % (2 * np.pi) - np.pi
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


def _clean(x: float) -> float:
    return 0.0 if abs(x) < 1e-15 else float(x)

