"""Independent oracles: the spec's group action, written here from its documented definition.

An element g of a spec is R (3x3, orthogonal) and a joint-space map (perm, sign, offset), in
pinocchio's joint order. The README ("Use") and the schema's ``joint_space`` define its action:

    (g.q)_i = sign_i q[perm_i] + offset_i        joint coordinate i (a continuous joint's angle
                                                  is atan2(sin, cos) of its (cos, sin) pair)
    (g.v)_i = sign_i v[perm_i]                    joint velocity i
    floating base: p -> R p,  R_B -> R R_B R^T    (the pose X_B conjugated by X_g = (R, 0))
                   v_lin -> R v_lin,  w -> det(R) R w   (base-frame twist; w is a pseudo-vector)

Nothing here calls morphoid's own action code (``morphoid.symmetry.action``), so a test comparing
that code, or pinocchio quantities at g.q, with these functions compares against the definition.
Elements may be given as spec documents (``to_document(group)["group"]["elements"][k]``) or as
:class:`~morphoid.symmetry.elements.SymmetryElement` objects.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

ANGLE_ATOL = 1e-9  # [rad | m] two configurations closer than this are the same


def element_fields(element) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(R, perm, sign, offset) of a spec element (document dict) or a SymmetryElement."""
    if isinstance(element, dict):
        js = element["joint_space"]
        R, perm, sign, offset = element["R"], js["perm"], js["sign"], js["offset"]
    else:
        R, perm, sign, offset = element.R, element.action.perm, element.action.sign, element.action.offset
    return (np.array(R, dtype=float), np.array(perm, dtype=int), np.array(sign, dtype=float),
            np.array(offset, dtype=float))


def joint_models(model: pin.Model, floating: bool) -> list:
    """The joints a spec's joint_space acts on: every joint after the universe (and the free flyer)."""
    return [model.joints[j] for j in range(2 if floating else 1, model.njoints)]


def is_prismatic(jm) -> bool:
    """A prismatic joint (PX, PY, PZ or PrismaticUnaligned): its coordinate is a length, not an angle."""
    return jm.shortname().startswith("JointModelP")


def act_q(model: pin.Model, floating: bool, element, q: np.ndarray) -> np.ndarray:
    """g.q from the definition in the module docstring."""
    R, perm, sign, offset = element_fields(element)
    out = np.array(q, dtype=float, copy=True)
    joints = joint_models(model, floating)
    angles = [np.arctan2(q[jm.idx_q + 1], q[jm.idx_q]) if jm.nq == 2 else q[jm.idx_q] for jm in joints]
    for i, jm in enumerate(joints):
        value = sign[i] * angles[perm[i]] + offset[i]
        if jm.nq == 2:
            out[jm.idx_q], out[jm.idx_q + 1] = np.cos(value), np.sin(value)
        else:
            out[jm.idx_q] = value
    if floating:
        out[:3] = R @ q[:3]
        rotation = pin.Quaternion(q[6], q[3], q[4], q[5]).matrix()  # pinocchio stores x y z w
        image = pin.Quaternion(R @ rotation @ R.T)
        out[3:7] = [image.x, image.y, image.z, image.w]
    return out


def velocity_rep(model: pin.Model, floating: bool, element) -> np.ndarray:
    """rho(g) on pinocchio's v (nv x nv): base twist by (R, det(R) R), joints by the signed permutation."""
    R, perm, sign, _ = element_fields(element)
    n = len(perm)
    P = np.zeros((n, n))
    P[np.arange(n), perm] = sign
    if not floating:
        return P
    out = np.zeros((model.nv, model.nv))
    out[:3, :3], out[3:6, 3:6], out[6:, 6:] = R, np.linalg.det(R) * R, P
    return out


def random_q(model: pin.Model, floating: bool, rng: np.random.Generator) -> np.ndarray:
    """A configuration inside the joint limits (clipped to +-pi), base position in [-1, 1]^3.

    Drawn with ``rng`` alone (not pinocchio's generator), so a seed gives the same q everywhere.
    """
    lo, hi = model.lowerPositionLimit.copy(), model.upperPositionLimit.copy()
    if floating:
        lo[:3], hi[:3] = -1.0, 1.0
    lo, hi = np.maximum(lo, -np.pi), np.minimum(hi, np.pi)
    q = np.zeros(model.nq)
    for jm in joint_models(model, False):  # the free flyer too, when there is one
        a = jm.idx_q
        if jm.nq == 1:
            q[a] = rng.uniform(lo[a], hi[a])
        elif jm.nq == 2:  # continuous: (cos, sin) of a uniform angle
            t = rng.uniform(-np.pi, np.pi)
            q[a:a + 2] = np.cos(t), np.sin(t)
        elif jm.nq == 7:  # free flyer: position, then a uniform unit quaternion x y z w
            q[a:a + 3] = rng.uniform(lo[a:a + 3], hi[a:a + 3])
            quat = rng.normal(size=4)
            q[a + 3:a + 7] = quat / np.linalg.norm(quat)
        else:
            raise NotImplementedError(f"joint with nq={jm.nq}")
    return q


def same_configuration(model: pin.Model, floating: bool, a: np.ndarray, b: np.ndarray,
                       atol: float = ANGLE_ATOL) -> bool:
    """a and b are one configuration: revolute angles modulo 2 pi, the base quaternion up to sign."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    for jm in joint_models(model, floating):
        i = jm.idx_q
        if jm.nq == 1 and not is_prismatic(jm):
            if abs(np.angle(np.exp(1j * (a[i] - b[i])))) > atol:
                return False
        elif not np.allclose(a[i:i + jm.nq], b[i:i + jm.nq], rtol=0, atol=atol):
            return False
    if floating:
        qa, qb = a[3:7], b[3:7]
        if not np.allclose(a[:3], b[:3], rtol=0, atol=atol):
            return False
        return bool(min(np.abs(qa - qb).max(), np.abs(qa + qb).max()) <= atol)
    return True
