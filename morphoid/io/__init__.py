"""Files: symmetry specs and their arrays, data files, trajectories, MorphoSymm configs."""
