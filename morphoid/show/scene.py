"""Pictures of a robot's symmetries: stick figures at g.q, one panel per element or per mode.

Each panel of a symmetry picture draws the robot at ``g.q`` (pinocchio's forward kinematics, world
frame, which is the base frame at the neutral base pose), the element's reflection plane or
rotation axis through the base origin, and the environment (a ground patch below the robot at
``q`` and a gravity arrow) mapped by ``R_g``. Because the isometry acts as ``X_g X_B X_g^-1`` with
``X_g = (R_g, 0)`` and the joints by ``(g.q)_i = sign_i q[perm_i] + offset_i``, the points of panel
g are ``R_g`` applied to the points of panel e: joint i of panel g sits at ``R_g p_(perm_i)``.

A mode picture draws one panel per isotypic subspace X_k of TqQ_js: the robot at
``q0 (+) a u_k`` (pinocchio's integrate), ``u_k`` the sum of the rows of T_k scaled to a largest
entry of 1, over a grey ghost of the neutral pose q0.

Where the robot's shapes are at hand (:mod:`morphoid.show.meshes`), each panel draws them
instead of the sticks: every link's surface, decimated once in its own frame and placed at the
panel's configuration, coloured by its limb and shaded by a fixed light.

Geometry is returned as frozen dataclasses (metres, world frame); :func:`draw` and
:func:`render` turn a :class:`Picture` into a matplotlib figure and a PNG or SVG file.
"""

from __future__ import annotations

import io
import math
import os
import textwrap
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin

from morphoid.errors import ConfigurationError, DataError, MissingPlotDependency, UsageError
from morphoid.geometry.shapes import RobotGeometry
from morphoid.io.atomic import atomic_write
from morphoid.robot.kinematics import length_scale
from morphoid.robot.model import CONTINUOUS, PRISMATIC, Robot
from morphoid.robot.sampling import NearNeutral, random_configurations
from morphoid.show.meshes import LinkMesh, RobotMeshes, placed_meshes, robot_meshes
from morphoid.symmetry.action import act_q
from morphoid.symmetry.branches import branch_types, subtree
from morphoid.symmetry.element_selection import select_elements

RANDOM_AMPLITUDE = 0.6  # [rad] (or [L] for prismatic joints): --q random stays legible
MODE_AMPLITUDE = 0.5  # [rad] (or [L]) of the largest joint displacement in a mode panel
GROUND_HALF = 0.75  # [L] half side of the ground patch
PLANE_HALF = 0.85  # [L] half side of the drawn reflection plane
AXIS_HALF = 1.1  # [L] half length of the drawn rotation axis
DEGENERATE = 1e-6  # [L] spread under which base anchors count as collinear or coplanar
PANEL_INCHES = (3.6, 3.8)  # one panel, width x height
HEADER_INCHES = 0.9  # title and one row of the colour legend above the grid
LEGEND_ROW_INCHES = 0.2  # each further row of the legend
LEGEND_ENTRY_INCHES = 1.6  # width of one legend entry
DPI = 100  # with the sizes above, whole pixels: 360 x 380 per panel
MAX_COLUMNS = 4
ELEVATION, AZIMUTH = 22.0, -58.0  # [deg] the fixed camera
FORMATS = ("png", "svg")


@dataclass(frozen=True)
class Limb:
    """A chain of joints drawn in one colour: a branch instance, split where the tree forks."""

    name: str  # URDF name of the chain's first joint
    branch: str  # label of the kinematic branch type it belongs to (b1, ...)
    colour: int  # index into the picture's legend
    joints: tuple[int, ...]  # joint indices (pinocchio order)
    points: np.ndarray  # (k, 3) [m] joint origins
    segments: np.ndarray  # (s, 2, 3) [m] parent joint origin -> joint origin, leaf -> tip


@dataclass(frozen=True)
class StickFigure:
    """The robot at one configuration: joint origins, limbs and the base outline."""

    joints: np.ndarray  # (n_js, 3) [m] joint origins in joint-space order
    limbs: tuple[Limb, ...]
    base_origin: np.ndarray  # (3,) [m]
    base_outline: np.ndarray  # (s, 2, 3) [m] hull of the branch anchors, spokes to the others

    def points(self) -> np.ndarray:
        """Every drawn point (segment ends, joints, base origin), (N, 3)."""
        parts = [self.joints, self.base_origin[None], self.base_outline.reshape(-1, 3)]
        parts += [limb.segments.reshape(-1, 3) for limb in self.limbs]
        return np.vstack(parts)


@dataclass(frozen=True)
class Environment:
    """Ground patch and gravity arrow, already mapped by the panel's isometry."""

    ground: np.ndarray  # (4, 3) [m] corners, in order
    gravity: np.ndarray  # (3, 2, 3) [m] shaft (tail -> tip) and the two strokes of the head

    def points(self) -> np.ndarray:
        """Every drawn point, (10, 3)."""
        return np.vstack([self.ground, self.gravity.reshape(-1, 3)])


@dataclass(frozen=True)
class SymmetryMarker:
    """What R_g fixes: ``kind`` is identity, rotation, reflection, rotoreflection or inversion."""

    kind: str
    plane: np.ndarray | None  # (4, 3) [m] corners of the drawn plane (R c = c for a reflection)
    axis: np.ndarray | None  # (2, 3) [m] ends of the drawn axis
    centre: np.ndarray  # (3,) [m] the base origin about which R acts


@dataclass(frozen=True)
class Panel:
    """One panel: a title, the isometry R applied to the environment, and what is drawn."""

    title: str
    subtitle: str
    R: np.ndarray  # (3, 3)
    q: np.ndarray  # (nq,) the configuration drawn (g.q, or the mode's displaced configuration)
    figure: StickFigure
    environment: Environment
    marker: SymmetryMarker | None
    ghost: StickFigure | None = None
    meshes: tuple[LinkMesh, ...] = ()  # the links' surfaces at q (drawn instead of the sticks)
    highlight: str = ""  # the link drawn in full colour, the others faded (the partner of the chosen link)

    def points(self) -> np.ndarray:
        """Every drawn point of the robot (sticks, and meshes when drawn), (N, 3)."""
        return np.vstack([self.figure.points(), *(m.vertices for m in self.meshes)])


@dataclass(frozen=True)
class Picture:
    """A grid of panels with one camera: the box ``lower``..``upper`` at equal scale on every axis."""

    title: str
    panels: tuple[Panel, ...]
    legend: tuple[str, ...]  # limb name per colour index
    lower: np.ndarray  # (3,) [m]
    upper: np.ndarray  # (3,) [m]
    columns: int
    dpi: int = DPI
    meshes: RobotMeshes | None = None  # the shapes drawn, None for stick figures

    @property
    def rows(self) -> int:
        """Rows of the grid."""
        return math.ceil(len(self.panels) / self.columns)

    @property
    def legend_columns(self) -> int:
        """Entries per row of the colour legend."""
        width = self.columns * PANEL_INCHES[0]
        return max(1, min(len(self.legend), int(width / LEGEND_ENTRY_INCHES)))

    @property
    def header_inches(self) -> float:
        """Height of the title and legend above the panels [in]."""
        rows = math.ceil(len(self.legend) / self.legend_columns)
        return HEADER_INCHES + LEGEND_ROW_INCHES * max(rows - 1, 0)

    @property
    def inches(self) -> tuple[float, float]:
        """Figure size (width, height) [in]."""
        return self.columns * PANEL_INCHES[0], self.rows * PANEL_INCHES[1] + self.header_inches

    @property
    def pixels(self) -> tuple[int, int]:
        """Size of the PNG (width, height) [px]."""
        return tuple(int(round(x * self.dpi)) for x in self.inches)


# ----------------------------------------------------------------------------- configurations
def configuration(robot: Robot, q: str | Path = "random", seed: int = 0) -> np.ndarray:
    """The full configuration for ``--q``: ``random`` (seeded), ``neutral`` or a file.

    ``random`` moves each joint uniformly within +-RANDOM_AMPLITUDE rad (L for prismatic joints)
    clipped to its limits and keeps the base at the neutral pose, so every panel shows the same
    base and only the legs move.
    """
    if str(q) == "neutral":
        return robot.neutral()
    if str(q) == "random":
        prismatic = any(j.type == PRISMATIC for j in robot.joints)
        mode = NearNeutral(RANDOM_AMPLITUDE, length_scale(robot) if prismatic else 1.0)
        return random_configurations(robot, 1, np.random.default_rng(seed), mode)[0]
    return read_configuration(robot, Path(q))


def read_configuration(robot: Robot, path: Path) -> np.ndarray:
    """One configuration from .npy, .npz, .csv or .txt: full (nq) or joint space (nq_js)."""
    from morphoid.io.arrays import check_input_file, load_arrays, load_npy

    usage = "the configuration q is random, neutral or a .npy/.npz/.csv/.txt file with one configuration"
    suffix = path.suffix.lower()
    try:
        check_input_file(path)
        if suffix == ".npy":
            values = load_npy(path)
        elif suffix == ".npz":
            arrays = load_arrays(path)
            names = list(arrays)
            key = "q" if "q" in names else (names[0] if len(names) == 1 else None)
            if key is None:
                raise ConfigurationError(f"{path}: holds arrays {', '.join(names)}; "
                                         "name the configuration q")
            values = arrays[key]
        elif suffix in (".csv", ".txt"):
            values = np.loadtxt(path, delimiter="," if suffix == ".csv" else None, ndmin=1)
        else:
            raise ConfigurationError(f"{path}: unknown file type {suffix or '(none)'}; {usage}")
        values = np.asarray(values, dtype=float)
    except DataError as e:
        raise ConfigurationError(f"{e}; {usage}") from e
    except (ValueError, TypeError, OSError, EOFError) as e:
        raise ConfigurationError(f"{path}: cannot read a configuration ({e}); {usage}") from e
    if values.ndim == 2 and 1 in values.shape:
        values = values.reshape(-1)
    if values.ndim != 1:
        raise ConfigurationError(f"{path}: holds an array of shape {values.shape}; "
                                 "pass one configuration (a single row)")
    return _full_configuration(robot, values, str(path))


def _full_configuration(robot: Robot, values: np.ndarray, where: str) -> np.ndarray:
    nq, nq_js = robot.model.nq, robot.nq_js
    if values.size == nq:
        q = values.copy()
    elif values.size == nq_js:
        q = robot.neutral()
        q[robot.q_js_offset():] = values
    else:
        full = (f"{nq} (base position, quaternion x y z w, then the joints) or "
                if robot.floating_base else "")
        raise ConfigurationError(f"{where}: {values.size} values, expected {full}{nq_js} "
                                 f"({robot.n_js} joints of {robot.name} in pinocchio order)")
    if not np.all(np.isfinite(q)):
        raise ConfigurationError(f"{where}: has NaN or infinite values")
    blocks = [(3, 7, "base quaternion")] if robot.floating_base else []
    blocks += [(j.idx_q, j.idx_q + 2, f"(cos, sin) of {j.name}")
               for j in robot.joints if j.type == CONTINUOUS]
    for start, stop, what in blocks:
        norm = np.linalg.norm(q[start:stop])
        if norm < 1e-9:
            raise ConfigurationError(f"{where}: the {what} is zero; give a unit vector")
        q[start:stop] /= norm
    return q


# ----------------------------------------------------------------------------- geometry
def stick_figure(robot: Robot, q: np.ndarray) -> StickFigure:
    """Forward kinematics at the full configuration ``q``: joints, limbs and base outline."""
    model = robot.model
    data = model.createData()
    pin.forwardKinematics(model, data, q)
    joints = np.array([data.oMi[j.pin_id].translation for j in robot.joints]).reshape(-1, 3)
    base = data.oMi[robot.base_pin_id]
    tips = {i: (data.oMi[robot.joints[i].pin_id] * local).translation
            for i, local in _tips(robot).items()}
    limbs = []
    for colour, (name, label, members) in enumerate(_limb_layout(robot)):
        segments = []
        for i in members:
            parent = robot.joints[i].parent
            if parent >= 0:
                segments.append((joints[parent], joints[i]))
            if i in tips:
                segments.append((joints[i], tips[i]))
        limbs.append(Limb(name, label, colour, members, joints[list(members)],
                          np.array(segments, dtype=float).reshape(-1, 2, 3)))
    anchors = joints[robot.children(-1)]
    origin = base.translation.copy()
    return StickFigure(joints, tuple(limbs), origin, _base_outline(origin, anchors))


def _limb_layout(robot: Robot) -> list[tuple[str, str, tuple[int, ...]]]:
    """(first joint name, branch label, joints) per limb: a new limb at the base and every fork."""
    label_of = {}
    for branch in branch_types(robot):
        for root in branch.instances:
            for i in subtree(robot, root):
                label_of[i] = branch.label
    limb_of: dict[int, int] = {}
    limbs: list[list[int]] = []
    for i, joint in enumerate(robot.joints):  # pinocchio order: parents first
        siblings = robot.children(joint.parent)
        if joint.parent < 0 or len(siblings) > 1:
            limb_of[i] = len(limbs)
            limbs.append([i])
        else:
            limb_of[i] = limb_of[joint.parent]
            limbs[limb_of[i]].append(i)
    return [(robot.joints[m[0]].name, label_of[m[0]], tuple(m)) for m in limbs]


def _tips(robot: Robot) -> dict[int, pin.SE3]:
    """Leaf joints -> placement of their farthest frame (a foot, a sole, a tool flange)."""
    out = {}
    for i, joint in enumerate(robot.joints):
        if robot.children(i):
            continue
        frames = [f.placement for f in robot.model.frames
                  if f.parentJoint == joint.pin_id and f.type != pin.FrameType.JOINT]
        far = max(frames, key=lambda p: np.linalg.norm(p.translation), default=None)
        if far is not None and np.linalg.norm(far.translation) > 1e-6:
            out[i] = far
    return out


def _base_outline(origin: np.ndarray, anchors: np.ndarray) -> np.ndarray:
    """Segments of the convex hull of the branch anchors, spokes from the origin to the rest.

    The hull of R P is R (hull of P), so the outline maps like every other drawn point; anchors
    that are not coplanar get spokes only (a 3D hull's triangulation is not unique).
    """
    from scipy.spatial import ConvexHull

    if len(anchors) == 0:
        return np.zeros((0, 2, 3))
    centred = anchors - anchors.mean(axis=0)
    _, spread, vt = np.linalg.svd(centred)
    scale = DEGENERATE * max(np.abs(anchors - origin).max(), 1e-3)
    ring: list[int] = []
    if len(anchors) >= 3 and spread[1] > scale and (len(spread) < 3 or spread[2] <= scale):
        ring = list(ConvexHull(centred @ vt[:2].T).vertices)
    elif len(anchors) >= 2 and spread[0] > scale and (len(spread) < 2 or spread[1] <= scale):
        distance = np.linalg.norm(anchors[:, None] - anchors[None], axis=2)
        ring = list(np.unravel_index(np.argmax(distance), distance.shape))
    segments = [(anchors[a], anchors[b]) for a, b in zip(ring, ring[1:] + ring[:1]) if a != b]
    if len(ring) == 2:
        segments = segments[:1]
    segments += [(origin, anchors[k]) for k in range(len(anchors)) if k not in ring]
    return np.array(segments, dtype=float).reshape(-1, 2, 3)


def environment(figure: StickFigure, length: float, lowest: float | None = None) -> Environment:
    """The ground patch just below ``figure`` (or ``lowest`` [m]) and a gravity arrow beside it (unmapped)."""
    low = min(figure.points()[:, 2].min(), np.inf if lowest is None else lowest) - 0.03 * length
    cx, cy = figure.base_origin[:2]
    h = GROUND_HALF * length
    ground = np.array([[cx - h, cy - h, low], [cx + h, cy - h, low],
                       [cx + h, cy + h, low], [cx - h, cy + h, low]])
    tail = np.array([cx - 0.9 * h, cy - 0.9 * h, low + 0.6 * length])
    tip = np.array([tail[0], tail[1], low + 0.1 * length])
    head = 0.1 * length
    strokes = [tip + [s * 0.5 * head, 0.0, head] for s in (-1, 1)]
    gravity = np.array([[tail, tip], [tip, strokes[0]], [tip, strokes[1]]])
    return Environment(ground, gravity)


def map_environment(env: Environment, R: np.ndarray) -> Environment:
    """``R`` applied to every point of the environment (about the base origin at the world origin)."""
    return Environment(env.ground @ R.T, env.gravity @ R.T)


def symmetry_marker(R: np.ndarray, length: float) -> SymmetryMarker:
    """The fixed plane and/or axis of R through the base origin, drawn at the robot's scale."""
    R = np.asarray(R, dtype=float)
    centre = np.zeros(3)
    det = np.linalg.det(R)
    sign = 1.0 if det > 0 else -1.0
    if np.allclose(R, sign * np.eye(3), atol=1e-9):
        return SymmetryMarker("identity" if det > 0 else "inversion", None, None, centre)
    axis = _null_vector(R - sign * np.eye(3))  # rotation: R a = a; (roto)reflection: R a = -a
    ends = centre + np.outer([-AXIS_HALF * length, AXIS_HALF * length], axis)
    if det > 0:
        return SymmetryMarker("rotation", None, ends, centre)
    u = _null_vector(np.vstack([axis, np.eye(3)[np.argmin(np.abs(axis))]]))
    v = np.cross(axis, u)
    h = PLANE_HALF * length
    plane = centre + h * np.array([u + v, -u + v, -u - v, u - v])
    if abs(np.trace(R) - 1.0) < 1e-9:
        return SymmetryMarker("reflection", plane, None, centre)
    return SymmetryMarker("rotoreflection", plane, ends, centre)


def _null_vector(M: np.ndarray) -> np.ndarray:
    """Unit vector of the (numerical) null space of M, largest entry positive."""
    v = np.linalg.svd(M)[2][-1]
    return v if v[np.argmax(np.abs(v))] > 0 else -v


# ----------------------------------------------------------------------------- pictures
def symmetry_picture(group, robot: Robot, q: np.ndarray, elements=None, caption: str = "",
                     meshes: RobotMeshes | None = None, highlight: str | None = None) -> Picture:
    """One panel per element chosen by ``elements`` (all by default), in the group's order.

    ``elements`` is read by :func:`~morphoid.symmetry.element_selection.select_elements` (names, ``all``,
    ``gravity``); the identity is always drawn, first. With ``meshes``
    (:func:`morphoid.show.meshes.robot_meshes`) each panel draws the links' surfaces at g.q;
    ``highlight`` names a link drawn in full colour in panel e, and in panel g its mirrored
    partner (:func:`partner_link`), the other links faded.
    """
    if highlight is not None and highlight not in link_colours(robot):
        raise UsageError(f"no link {highlight!r} in {robot.name}; links: {', '.join(link_colours(robot))}")
    length = group.robot.length_scale
    chosen = [group.elements[k] for k in sorted(select_elements(group, elements))]
    base_env = environment(stick_figure(robot, q), length, _lowest(robot, meshes, q))
    panels = []
    for element in chosen:
        R = np.asarray(element.R, dtype=float)
        gq = act_q(robot, R, element.action, q)
        panels.append(Panel(element.name, element.words, R, gq, stick_figure(robot, gq),
                            map_environment(base_env, R), symmetry_marker(R, length),
                            meshes=placed_meshes(robot, meshes, gq) if meshes is not None else (),
                            highlight=partner_link(robot, element.action, highlight) if highlight else ""))
    title = f"{group.robot.name}: {group.title}" + (f"; panels show g.q, {caption}" if caption else "")
    return _picture(title, panels, robot, length, meshes)


def _lowest(robot: Robot, meshes: RobotMeshes | None, q: np.ndarray) -> float | None:
    """The lowest point of the drawn surfaces at q [m] (the ground goes below it), or None."""
    placed = placed_meshes(robot, meshes, q) if meshes is not None else ()
    return min((float(m.vertices[:, 2].min()) for m in placed if len(m.vertices)), default=None)


def picture_meshes(robot: Robot, geometry: RobotGeometry) -> RobotMeshes:
    """The shapes of ``geometry`` decimated for a picture, each link in its limb's colour."""
    return robot_meshes(robot, geometry, link_colours(robot))


def partner_link(robot: Robot, action, link: str) -> str:
    """The link that ``action`` maps ``link`` onto: at g.q it sits where R puts ``link`` at q.

    Body k (the base, or joint k's links) goes to body phi(k); within a body of several links
    (merged by fixed joints) the link at the same place in the image body's list.
    """
    bodies = [robot.base_links, *(j.links for j in robot.joints)]
    image = [0, *(1 + int(k) for k in action.joint_map)]
    for k, links in enumerate(bodies):
        if link in links:
            target = bodies[image[k]]
            return target[links.index(link)] if links.index(link) < len(target) else target[0]
    raise UsageError(f"no link {link!r} in {robot.name}")


def link_colours(robot: Robot) -> dict[str, int]:
    """Each link's legend index: the limb its joint belongs to (-1 for the base's links)."""
    out = dict.fromkeys(robot.base_links, -1)
    for colour, (_, _, members) in enumerate(_limb_layout(robot)):
        for i in members:
            out.update(dict.fromkeys(robot.joints[i].links, colour))
    return out


def mode_picture(group, robot: Robot, amplitude: float = MODE_AMPLITUDE, meshes: RobotMeshes | None = None) -> Picture:
    """One panel per isotypic subspace of TqQ_js: the robot at q0 displaced along it (its surfaces with ``meshes``)."""
    from morphoid.reps.modes import describe_modes

    if robot.n_js == 0:
        raise UsageError(f"{group.robot.name} has no joints, so TqQ_js has no isotypic subspaces "
                         "to draw; draw its symmetries instead (symmetry_picture)")
    rep = group.rep("TqQ_js")
    basis = rep.isotypic_decomposition()
    modes = describe_modes(group, rep, basis)
    length = group.robot.length_scale
    q0 = robot.neutral()
    ghost = stick_figure(robot, q0)
    scale = np.array([length if j.type == PRISMATIC else 1.0 for j in robot.joints for _ in range(j.nv)])
    shown = []
    for k, subspace in enumerate(basis.subspaces):
        u = basis.rows(k).sum(axis=0)
        v = np.zeros(robot.model.nv)
        v[robot.v_js_offset():] = amplitude * scale * u / np.abs(u).max()
        q = pin.integrate(robot.model, q0, v)
        title = f"{k}: {subspace.irrep} ({subspace.dim} dim{'s' * (subspace.dim > 1)})"
        shown.append((title, textwrap.fill(modes[k].summary, 48, max_lines=2, placeholder=" ..."), q))
    figures = [stick_figure(robot, q) for _, _, q in shown]
    lowest = min(figures + [ghost], key=lambda f: f.points()[:, 2].min())
    surfaces = [_lowest(robot, meshes, q) for _, _, q in shown]
    env = environment(lowest, length, min((x for x in surfaces if x is not None), default=None))
    eye = np.eye(3)
    panels = [Panel(t, s, eye, q, f, env, None, ghost,
                    meshes=placed_meshes(robot, meshes, q) if meshes is not None else ())
              for (t, s, q), f in zip(shown, figures)]
    title = f"{group.robot.name}: isotypic subspaces of TqQ_js under {group.title}"
    return _picture(title, panels, robot, length, meshes)


def _picture(title: str, panels: list[Panel], robot: Robot, length: float,
             meshes: RobotMeshes | None = None) -> Picture:
    """Shared camera: the box holding every panel's robot and environment, with a margin."""
    points = np.vstack([p.points() for p in panels] + [p.environment.points() for p in panels])
    margin = 0.05 * length
    legend = tuple(name for name, _, _ in _limb_layout(robot))
    return Picture(title, tuple(panels), legend, points.min(axis=0) - margin,
                   points.max(axis=0) + margin, min(MAX_COLUMNS, len(panels)), meshes=meshes)


# ----------------------------------------------------------------------------- rendering
def draw(picture: Picture):
    """The matplotlib Figure of ``picture`` (Agg canvas; no pyplot, no display).

    Robot and environment artists are Line3D with gids ``robot/...`` and ``env/...`` whose
    ``get_data_3d()`` are the panel's points (segments separated by NaN). A panel with meshes
    draws them as one Poly3DCollection, gid ``robot/meshes``, one polygon per triangle of its
    links in order (so matplotlib sorts them by depth together), instead of the robot's sticks.
    """
    try:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
        from matplotlib.lines import Line2D
        from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    except ImportError as e:
        raise MissingPlotDependency("the robot's picture") from e
    colours = [c for k, c in enumerate(_TAB10) if k != 7]
    colour = lambda k: colours[k % len(colours)]  # noqa: E731
    width, height = picture.inches
    fig = Figure(figsize=(width, height), dpi=picture.dpi)
    FigureCanvasAgg(fig)
    top = 1 - picture.header_inches / height
    fig.subplots_adjust(left=0, right=1, bottom=0.0, top=top, wspace=0.0, hspace=0.12)
    fig.suptitle(textwrap.fill(picture.title, int(width * 13)), y=1 - 0.12 / height, fontsize=11)
    handles = [Line2D([], [], color=colour(k), lw=2.5, label=n) for k, n in enumerate(picture.legend)]
    fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 1 - 0.42 / height),
               ncol=picture.legend_columns, fontsize=8, frameon=False)
    lower, upper = picture.lower, picture.upper
    for n, panel in enumerate(picture.panels):
        ax = fig.add_subplot(picture.rows, picture.columns, n + 1, projection="3d")
        ax.set_proj_type("ortho")
        ax.view_init(elev=ELEVATION, azim=AZIMUTH)
        ax.set_xlim(lower[0], upper[0])
        ax.set_ylim(lower[1], upper[1])
        ax.set_zlim(lower[2], upper[2])
        ax.set_box_aspect(tuple(upper - lower), zoom=1.05)
        ax.set_axis_off()
        ax.computed_zorder = False
        ax.set_title(f"{panel.title}\n{panel.subtitle}", fontsize=9, y=0.96, zorder=10,
                     bbox={"facecolor": "white", "alpha": 0.85, "edgecolor": "none", "pad": 1.5})
        env = panel.environment
        ax.add_collection3d(Poly3DCollection([env.ground], facecolor="#c9b38f", alpha=0.35,
                                             edgecolor="none", zorder=1, gid="fill/ground"))
        _lines(ax, [np.vstack([env.ground, env.ground[:1]])], "env/ground", color="#8c7350",
               lw=0.8, zorder=1)
        _lines(ax, env.gravity, "env/gravity", color="#2f6f3e", lw=1.6, zorder=5)
        ax.text(*env.gravity[0, 0], " g", color="#2f6f3e", fontsize=8, zorder=5)
        marker = panel.marker
        if marker is not None and marker.plane is not None:
            ax.add_collection3d(Poly3DCollection([marker.plane], facecolor="#4a90d9", alpha=0.22,
                                                 edgecolor="none", zorder=2, gid="fill/plane"))
            _lines(ax, [np.vstack([marker.plane, marker.plane[:1]])], "marker/plane",
                   color="#2a6cb5", lw=0.8, zorder=2)
        if marker is not None and marker.axis is not None:
            _lines(ax, [marker.axis], "marker/axis", color="#7a1f8f", lw=1.6, ls="-.", zorder=6)
        if marker is not None and marker.kind == "inversion":
            _lines(ax, [marker.centre[None]], "marker/centre", color="#7a1f8f", marker="*",
                   ms=11, ls="none", zorder=6)
        if panel.ghost is not None:
            _figure(ax, panel.ghost, "ghost", lambda k: "#b8b8b8", zorder=3, lw=1.4)
        if panel.meshes:
            ax.add_collection3d(_surfaces(panel.meshes, colour, panel.highlight))
        else:
            _figure(ax, panel.figure, "robot", colour, zorder=4, lw=2.2)
    return fig


BASE_COLOUR = "#8a8a8a"
FADED_COLOUR = (0.86, 0.86, 0.86)
_LIGHT = np.array([math.cos(math.radians(ELEVATION)) * math.cos(math.radians(AZIMUTH)),
                   math.cos(math.radians(ELEVATION)) * math.sin(math.radians(AZIMUTH)),
                   math.sin(math.radians(ELEVATION)) + 1.0])  # from the camera, raised
_LIGHT = _LIGHT / np.linalg.norm(_LIGHT)


def _surfaces(meshes: tuple[LinkMesh, ...], colour, highlight: str = ""):
    """One Poly3DCollection of every link's triangles, each shaded by |n . light| (CAD normals are unreliable).

    With ``highlight``, that link keeps its colour and the others fade to a pale grey.
    """
    from matplotlib.colors import to_rgb
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    triangles = np.concatenate([m.vertices[m.faces] for m in meshes])
    def rgb(m: LinkMesh):
        if highlight and m.link != highlight:
            return FADED_COLOUR
        return to_rgb(BASE_COLOUR if m.colour < 0 else colour(m.colour))

    base = np.concatenate([np.tile(rgb(m), (len(m.faces), 1)) for m in meshes])
    normal = np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0])
    normal /= np.maximum(np.linalg.norm(normal, axis=1, keepdims=True), 1e-300)
    shade = 0.45 + 0.55 * np.abs(normal @ _LIGHT)
    faces = np.column_stack([np.clip(base * shade[:, None], 0.0, 1.0), np.ones(len(base))])
    return Poly3DCollection(triangles, facecolors=faces, edgecolors="none", linewidths=0.0, zorder=4,
                            gid="robot/meshes")


def _figure(ax, figure: StickFigure, prefix: str, colour, zorder: int, lw: float) -> None:
    _lines(ax, figure.base_outline, f"{prefix}/base", color="#222222" if prefix == "robot"
           else colour(0), lw=lw * 1.2, zorder=zorder)
    _lines(ax, [figure.base_origin[None]], f"{prefix}/base-origin", color="#222222", marker="o",
           ms=3, ls="none", zorder=zorder)
    for limb in figure.limbs:
        _lines(ax, limb.segments, f"{prefix}/limb/{limb.name}", color=colour(limb.colour), lw=lw,
               zorder=zorder)
        _lines(ax, [limb.points], f"{prefix}/joints/{limb.name}", color=colour(limb.colour),
               marker="o", ms=3.2, ls="none", zorder=zorder + 0.5)


def _lines(ax, polylines, gid: str, **style) -> None:
    """One Line3D through every polyline of ``polylines``, NaN between them."""
    polylines = [np.asarray(p, dtype=float).reshape(-1, 3) for p in polylines]
    if not polylines or not sum(len(p) for p in polylines):
        return
    gap = np.full((1, 3), np.nan)
    xyz = np.vstack([x for p in polylines for x in (p, gap)][:-1])
    (line,) = ax.plot(xyz[:, 0], xyz[:, 1], xyz[:, 2], **style)
    line.set_gid(gid)


def render(picture: Picture, path: str | Path, metadata: dict[str, str] | None = None) -> Path:
    """Write ``picture`` as PNG or SVG (by the suffix), atomically; return the path."""
    path = Path(path)
    kind = path.suffix.lower().lstrip(".")
    if kind not in FORMATS:
        raise UsageError(f"{path}: cannot write {kind or 'a file without suffix'}; "
                         "name a .png or .svg file")
    fig = draw(picture)
    buffer = io.BytesIO()
    info = {"Software": None} if kind == "png" else {"Date": None, "Creator": None}
    info.update(metadata or {})
    fig.savefig(buffer, format=kind, dpi=picture.dpi, metadata=info)
    atomic_write(path, buffer.getvalue())
    umask = os.umask(0)  # the temporary file is private (0600); an image is for sharing
    os.umask(umask)
    os.chmod(path, 0o666 & ~umask)
    return path


_TAB10 = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
          "#7f7f7f", "#bcbd22", "#17becf")
