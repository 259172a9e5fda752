"""The arrays of a spec's NPZ: its representations, isotypic bases and modes, computed from the group.

What :func:`morphoid.io.spec.save_spec` writes to ``SPEC.npz`` (``|G|`` elements in the order of
``group.elements``, n joint velocities, nq position coordinates):

- ``element_names``, ``generators``, ``cayley`` (|G| x |G|), ``R`` (|G| x 3 x 3)
- ``rep_Q_js`` (|G| x nq x nq, the linear part), ``offset_Q_js`` (|G| x nq; equal to
  ``(I - rep_Q_js[g]) q*`` to the digit where a common fixed point q* exists, see
  :func:`~morphoid.reps.fixed_point.fixed_point_consistent_offsets`), ``periodic_Q_js`` (nq,
  angles modulo 2 pi), ``coordinates_Q_js``
- ``rep_TqQ_js`` (|G| x n x n, n joint velocities: 3 per ball joint), ``coordinates_TqQ_js``
  (joint names; ``<joint>.wx|wy|wz`` for a ball joint)
- for X in Q_js, TqQ_js: ``T_X`` (orthogonal, rows grouped by subspace, ``x_iso = T_X @ x``),
  ``dims_X``, ``irreps_X``, ``kinds_X``, ``multiplicities_X``, ``descriptions_X``
- ``rep_R3``, ``rep_R3_pseudo``, and when the robot has branches ``rep_legs``, ``legs``
- ``irrep_names``, ``irrep_dims``, ``irrep_kinds``, ``characters`` (irreps x |G|), and
  ``irrep_<name>`` (|G| x d x d) for each irrep

Strings are unicode arrays (never dtype object, which would need pickle to load).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable

import numpy as np

from morphoid._numerics import rotation_entry
from morphoid.reps.fixed_point import fixed_point_consistent_offsets
from morphoid.reps.modes import describe_modes
from morphoid.reps.representations import main_branch
from morphoid.symmetry.group import SymmetryGroup

__all__ = ["spec_arrays"]


def spec_arrays(group: SymmetryGroup) -> dict[str, np.ndarray]:
    """Every array of ``SPEC.npz`` but its ``format_version`` (see the module docstring).

    Computed from each R as the YAML writes it (:func:`morphoid._numerics.rotation_entry`), so a
    loaded spec saves the same pair.
    """
    group = dataclasses.replace(group, elements=tuple(
        dataclasses.replace(e, R=np.vectorize(rotation_entry)(np.asarray(e.R, dtype=float)))
        for e in group.elements))
    arrays: dict[str, np.ndarray] = {
        "element_names": _strings(group.names),
        "generators": _strings(group.generators),
        "cayley": np.asarray(group.cayley, dtype=np.int64),
        "R": np.array([e.R for e in group.elements], dtype=float),
    }
    for name in ("Q_js", "TqQ_js"):
        rep = group.rep(name)
        basis = rep.isotypic_decomposition()
        arrays[f"rep_{name}"] = rep.matrices
        arrays[f"coordinates_{name}"] = _strings(rep.coordinates)
        arrays[f"T_{name}"] = np.asarray(basis.T)
        arrays[f"dims_{name}"] = np.asarray(basis.dims, dtype=np.int64)
        arrays[f"irreps_{name}"] = _strings(s.irrep for s in basis.subspaces)
        arrays[f"kinds_{name}"] = _strings(s.kind for s in basis.subspaces)
        arrays[f"multiplicities_{name}"] = np.array(
            [s.multiplicity for s in basis.subspaces], dtype=np.int64
        )
        arrays[f"descriptions_{name}"] = _strings(
            m.summary for m in describe_modes(group, rep, basis)
        )
        if name == "Q_js":
            arrays["offset_Q_js"] = fixed_point_consistent_offsets(group, rep.offsets)
            arrays["periodic_Q_js"] = rep.periodic
    arrays["rep_R3"] = group.rep("R3").matrices
    arrays["rep_R3_pseudo"] = group.rep("R3_pseudo").matrices
    legs = main_branch(group)
    if legs is not None:
        arrays["rep_legs"] = group.rep("legs").matrices
        arrays["legs"] = _strings(legs.instance_names)
    irreps = group.irreps
    arrays["irrep_names"] = _strings(i.name for i in irreps)
    arrays["irrep_dims"] = np.array([i.dim for i in irreps], dtype=np.int64)
    arrays["irrep_kinds"] = _strings(i.kind for i in irreps)
    arrays["characters"] = np.array([i.character for i in irreps], dtype=float)
    for irrep in irreps:
        arrays[f"irrep_{irrep.name}"] = np.asarray(irrep.matrices, dtype=float)
    return arrays


def _strings(values: Iterable[object]) -> np.ndarray:
    """A unicode array (never dtype object, which would need pickle to load)."""
    texts = [str(v) for v in values]
    return np.array(texts, dtype=f"<U{max([1, *(len(v) for v in texts)])}")
