# pre-commit hook: each changed description must still have the symmetry recorded in its spec.
# In a description repository's .pre-commit-config.yaml:
#   - repo: <this repository>
#     rev: <tag>
#     hooks:
#       - id: morphoid-check
#         args: [--specs, robot_specs]   # the folder of <name>.symmetry.yaml files
#         files: ^urdf/robots/           # narrow to complete robots (xacro macro files have no spec)
- id: morphoid-check
  name: morphoid check (morphological symmetry)
  description: Fail when a URDF or xacro no longer has the symmetry group, joint map or link pairing recorded in its spec.
  entry: morphoid check
  language: python
  files: \.(urdf|xacro)$
  args: [--specs, robot_specs]
  pass_filenames: true
