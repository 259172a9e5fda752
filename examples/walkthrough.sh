#!/usr/bin/env bash
# The README's commands end to end on example-robot-data's Solo12 and ANYmal, in one folder:
#   bash examples/walkthrough.sh [FOLDER]      (default: ./walkthrough; SAMPLES=N for a shorter gait)
# Every line below is a command of the README; after it, FOLDER holds every file the README names
# (walk.npz, walk.csv, data.npz, solo12.symmetry.yaml, anymal.symmetry.yaml, anymal_b.yaml, ...).
set -euo pipefail
examples="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
mkdir -p "${1:-walkthrough}"
cd "${1:-walkthrough}"

# data: a Solo12 trot from pinocchio (walk.npz, walk.csv, data.npz), and the README's RL layout
python "$examples/make_gait.py" --samples "${SAMPLES:-400}"
cp "$examples/anymal_layout.yaml" anymal_layout.yaml

# identify -> basis
morphoid identify solo12
morphoid identify anymal
morphoid basis solo12.symmetry.yaml
morphoid basis solo12.symmetry.yaml --rep legs*R3 --elements e,s_xz,s_yz,r180_z

# decompose, with a plot of each subspace's share of the kinetic energy
morphoid decompose walk.npz -s solo12.symmetry.yaml --plot walk_energy.png -o walk_iso.npz
morphoid decompose walk.csv -s solo12.symmetry.yaml --format json > walk_summary.json

# augment: 4 copies (the elements that keep gravity)
morphoid augment data.npz -s solo12.symmetry.yaml \
    --field imu_acc=R3 --field base_quat=quat --field energy=invariant -o data_aug.npz

# export: MorphoSymm, Isaac Lab, index map
morphoid export solo12.symmetry.yaml --to morphosymm
morphoid export anymal.symmetry.yaml --to morphosymm
morphoid export anymal.symmetry.yaml --to isaaclab --layout anymal_layout.yaml -o robot_symmetry.py
morphoid export anymal.symmetry.yaml --to index-map --layout anymal_layout.yaml -o anymal_maps.json

# check: the spec, the MorphoSymm config, the group by structure
morphoid check solo12 -s solo12.symmetry.yaml
morphoid check anymal --spec anymal_b.yaml
morphoid check anymal --expect-group C2xC2 --min-order 4
