"""Identification: unique bodies, candidate isometries, branches, joint actions, verification, the group."""
