"""Write a Solo12 trot for the walk-through: ``walk.npz``, ``walk.csv`` and ``data.npz``.

Nothing is fetched: the robot is example-robot-data's Solo12 and every number comes from its
kinematics and dynamics (pinocchio).

- Feet [m]: a trot of period ``PERIOD`` (diagonal pairs FL+HR and FR+HL alternate, duty 1/2).
  A stance foot stays where it landed in the world; a swing foot moves forward by one stride on a
  cycloid, ``x = x0 + D (s - sin(2 pi s) / (2 pi))``, ``z = H (1 - cos(2 pi s)) / 2``, so it
  leaves and lands with zero velocity.
- Base: forward at ``SPEED`` [m/s], its height dipping twice a stride (``BOB`` [m]) and rolling
  toward the stance pair (``ROLL`` [rad]).
- Joints: inverse kinematics of the four feet at every sample (damped least squares on
  pinocchio's frame Jacobians, to ``IK_TOL`` [m]), from the standing posture
  (hip flexion +-0.8 rad, knee -+1.6 rad).
- ``v`` and the acceleration ``a`` are central differences on the configuration manifold
  (``pin.difference``), so q, v and a agree by differentiation.
- ``tau`` [N m]: with M(q) a + h(q, v) = S^T tau + J_c^T f, the stance feet's forces f come
  from the six base rows, ``M_B a + h_B = J_cB^T f`` (least squares: two point feet cannot push
  a moment about the line through them, so part of the base wrench stays unexplained and is
  printed), then ``tau = (M a + h - J_c^T f)[6:]``; the floating base is kept because a
  walking robot's base is not fixed, and a fixed-base ``rnea`` would put the weight the feet carry
  into the hip torques.

``data.npz`` (for ``morphoid augment``) holds one row per sample: ``q_js``, ``v_js``, ``tau``,
``base_lin_vel`` and ``base_ang_vel`` (base frame), ``imu_acc`` (specific force in the base frame,
classical acceleration minus gravity [m/s^2]), ``base_quat`` (x y z w) and ``energy``
(kinetic energy, 1/2 v^T M v [J]).

    python examples/make_gait.py                # in the current folder
    python examples/make_gait.py -o out --samples 100
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pinocchio as pin

import morphoid

PERIOD = 0.5  # [s] one stride: each diagonal pair stands for half of it
SPEED = 0.3  # [m/s] forward speed of the base
LIFT = 0.05  # [m] swing height of a foot
BOB = 0.005  # [m] dip of the base at mid-stance
ROLL = 0.02  # [rad] roll toward the stance pair
IK_TOL = 1e-10  # [m] foot position error left by the inverse kinematics
IK_ITERATIONS = 50
FEET = ("FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT")
PAIR = {"FL_FOOT": 0, "HR_FOOT": 0, "FR_FOOT": 1, "HL_FOOT": 1}  # trot: diagonal pairs
STANDING = {"HAA": 0.0, "FRONT": (0.8, -1.6), "HIND": (-0.8, 1.6)}  # hip flexion, knee [rad]
GRAVITY = np.array([0.0, 0.0, -9.81])  # [m/s^2], pinocchio's default


def standing(model: pin.Model) -> np.ndarray:
    """Solo12 standing on its four feet, base at the origin: left/right and front/back symmetric."""
    q = pin.neutral(model)
    for name in ("FL", "FR", "HL", "HR"):
        hfe, kfe = STANDING["FRONT" if name.startswith("F") else "HIND"]
        for joint, value in ((f"{name}_HAA", STANDING["HAA"]), (f"{name}_HFE", hfe), (f"{name}_KFE", kfe)):
            q[model.joints[model.getJointId(joint)].idx_q] = value
    return q


def base_pose(t: float, height: float) -> pin.SE3:
    """The base at time t: forward at SPEED, dipping at mid-stance, rolling toward the stance pair."""
    phase = 2 * np.pi * t / PERIOD
    position = np.array([SPEED * t, 0.0, height - BOB * 0.5 * (1 - np.cos(2 * phase))])
    return pin.SE3(pin.rpy.rpyToMatrix(ROLL * np.sin(phase), 0.0, 0.0), position)


def foot_targets(t: float, landing: dict[str, np.ndarray]) -> dict[str, tuple[np.ndarray, bool]]:
    """Each foot's world position at time t and whether it stands (pair 0 stands first)."""
    stride = SPEED * PERIOD  # a foot moves forward by what the base covers in one stride
    out = {}
    for foot, start in landing.items():
        cycle, s = divmod(t / PERIOD + 0.5 * PAIR[foot], 1.0)  # s in [0, 1): [0, 1/2) stance
        x0 = start[0] + stride * cycle
        if s < 0.5:
            out[foot] = (np.array([x0, start[1], start[2]]), True)
        else:
            u = 2 * s - 1  # swing progress
            x = x0 + stride * (u - np.sin(2 * np.pi * u) / (2 * np.pi))
            out[foot] = (np.array([x, start[1], start[2] + LIFT * 0.5 * (1 - np.cos(2 * np.pi * u))]), False)
    return out


def inverse_kinematics(model, data, q: np.ndarray, targets: dict[str, np.ndarray],
                       frames: dict[str, int]) -> np.ndarray:
    """The configuration with q's base whose joints put every foot frame at its target [m]."""
    q = q.copy()
    for _ in range(IK_ITERATIONS):
        pin.framesForwardKinematics(model, data, q)
        errors = np.concatenate([targets[f] - data.oMf[frames[f]].translation for f in FEET])
        if np.abs(errors).max() < IK_TOL:
            return q
        pin.computeJointJacobians(model, data, q)
        jacobian = np.vstack([pin.getFrameJacobian(model, data, frames[f], pin.LOCAL_WORLD_ALIGNED)[:3, 6:]
                              for f in FEET])
        step = np.linalg.solve(jacobian.T @ jacobian + 1e-12 * np.eye(jacobian.shape[1]), jacobian.T @ errors)
        q = pin.integrate(model, q, np.concatenate([np.zeros(6), step]))
    raise RuntimeError(f"inverse kinematics did not reach {IK_TOL} m (error {np.abs(errors).max():.1e} m)")


def trot(samples: int, dt: float) -> dict[str, np.ndarray]:
    """The trot's arrays, ``samples`` samples ``dt`` [s] apart."""
    robot = morphoid.load_robot("solo12")
    model = robot.model
    data = model.createData()
    frames = {f: model.getFrameId(f) for f in FEET}
    q_stand = standing(model)
    pin.framesForwardKinematics(model, data, q_stand)
    height = -min(data.oMf[frames[f]].translation[2] for f in FEET)  # feet on the ground, z = 0
    landing = {f: data.oMf[frames[f]].translation + np.array([0.0, 0.0, height]) for f in FEET}

    times = (np.arange(samples + 4) - 2) * dt  # two extra samples each side for central differences
    qs, stance = [], []
    q = q_stand.copy()
    for t in times:
        pose = base_pose(t, height)
        q[:3], q[3:7] = pose.translation, pin.Quaternion(pose.rotation).coeffs()
        targets = foot_targets(t, landing)
        q = inverse_kinematics(model, data, q, {f: p for f, (p, _) in targets.items()}, frames)
        qs.append(q.copy())
        stance.append([targets[f][1] for f in FEET])
    qs = np.array(qs)
    # central differences in the tangent space at q_k (the base twist in the base frame at sample k)
    vs = np.array([(pin.difference(model, qs[k], qs[k + 1]) - pin.difference(model, qs[k], qs[k - 1])) / (2 * dt)
                   for k in range(1, len(qs) - 1)])
    accs = (vs[2:] - vs[:-2]) / (2 * dt)  # a free flyer's a is dv/dt of its body-frame twist
    qs, vs, stance, times = qs[2:-2], vs[1:-1], np.array(stance[2:-2]), times[2:-2]

    tau, imu, energy, unexplained = [], [], [], []
    base_frame = model.getFrameId(robot.base_links[0])
    for q, v, a, standing_feet in zip(qs, vs, accs, stance, strict=True):
        mass_matrix = pin.crba(model, data, q)
        mass_matrix = np.triu(mass_matrix) + np.triu(mass_matrix, 1).T
        rhs = mass_matrix @ a + pin.nonLinearEffects(model, data, q, v)  # M a + h
        pin.computeJointJacobians(model, data, q)
        pin.framesForwardKinematics(model, data, q)
        contact = np.vstack([pin.getFrameJacobian(model, data, frames[f], pin.LOCAL_WORLD_ALIGNED)[:3]
                             for f, on in zip(FEET, standing_feet, strict=True) if on])
        forces = np.linalg.lstsq(contact[:, :6].T, rhs[:6], rcond=None)[0]
        unexplained.append(np.abs(rhs[:6] - contact[:, :6].T @ forces))
        tau.append((rhs - contact.T @ forces)[6:])
        pin.forwardKinematics(model, data, q, v, a)
        pin.updateFramePlacements(model, data)
        acc = pin.getFrameClassicalAcceleration(model, data, base_frame, pin.LOCAL).linear
        imu.append(acc - data.oMf[base_frame].rotation.T @ GRAVITY)
        energy.append(0.5 * v @ mass_matrix @ v)
    weight = float(sum(i.mass for i in model.inertias) * -GRAVITY[2])
    return {"q": qs, "v": vs, "tau": np.array(tau), "t": times - times[0], "imu_acc": np.array(imu),
            "energy": np.array(energy), "unexplained": np.array(unexplained), "weight": np.array(weight)}


def write(folder: Path, arrays: dict[str, np.ndarray]) -> list[Path]:
    """walk.npz and walk.csv (q, v, tau, t) and data.npz (the augment dataset) in ``folder``."""
    folder.mkdir(parents=True, exist_ok=True)
    q, v, tau, t = arrays["q"], arrays["v"], arrays["tau"], arrays["t"]
    np.savez(folder / "walk.npz", q=q, v=v, tau=tau, t=t)
    header = ["t", *(f"q_{i}" for i in range(q.shape[1])), *(f"v_{i}" for i in range(v.shape[1])),
              *(f"tau_{i}" for i in range(tau.shape[1]))]
    np.savetxt(folder / "walk.csv", np.column_stack([t, q, v, tau]), delimiter=",", header=",".join(header),
               comments="", fmt="%.17g")
    np.savez(folder / "data.npz", q_js=q[:, 7:], v_js=v[:, 6:], tau=tau, base_lin_vel=v[:, :3],
             base_ang_vel=v[:, 3:6], imu_acc=arrays["imu_acc"], base_quat=q[:, 3:7], energy=arrays["energy"])
    return [folder / name for name in ("walk.npz", "walk.csv", "data.npz")]


def main(argv: list[str] | None = None) -> None:
    """Write the files and say what they hold."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("-o", "--output", type=Path, default=Path("."), help="folder to write into [default: .]")
    parser.add_argument("--samples", type=int, default=400, help="samples [default: 400, 4 strides]")
    parser.add_argument("--dt", type=float, default=0.005, help="time step [s] [default: 0.005]")
    args = parser.parse_args(argv)
    if args.samples < 2 or not args.dt > 0:
        parser.error("--samples must be at least 2 and --dt positive")
    arrays = trot(args.samples, args.dt)
    for path in write(args.output, arrays):
        print(f"wrote {path}")
    force, moment = arrays["unexplained"][:, :3].max(), arrays["unexplained"][:, 3:].max()
    print(f"Solo12 trot: {args.samples} samples, dt {args.dt} s, {SPEED} m/s; what two point feet cannot "
          f"push (a moment about the diagonal): up to {force:.2g} N and {moment:.2g} N m of the base wrench "
          f"(weight {float(arrays['weight']):.3g} N)")


if __name__ == "__main__":
    main()
