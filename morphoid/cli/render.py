"""Rich rendering of identification results. Only the CLI prints; the library returns data."""

from __future__ import annotations

import numpy as np
from rich.console import Console
from rich.table import Table

from morphoid.cli.wording import cli_wording
from morphoid.symmetry.group import SymmetryGroup
from morphoid.symmetry.identify import Analysis

_STATUS_STYLE = {"exact": "green", "approximate": "yellow", "broken": "red", "geometric": "cyan"}


def _cycles(perm: list[int], names: tuple[str, ...]) -> str:
    """Cycle notation of a permutation of branch instances, e.g. (FL FR)(HL HR)."""
    seen, out = set(), []
    for start in range(len(perm)):
        if start in seen or perm[start] == start:
            seen.add(start)
            continue
        cycle, k = [], start
        while k not in seen:
            seen.add(k)
            cycle.append(names[k])
            k = perm[k]
        out.append("(" + " ".join(cycle) + ")")
    return "".join(out) or "identity"


def joint_map_summary(group: SymmetryGroup, name: str) -> str:
    """Branch permutations in cycle notation, with the count of sign flips and offsets."""
    element = group.element(name)
    parts = []
    for branch in group.branches:
        perm = group.branch_permutations.get(name, {}).get(branch.label)
        if perm is not None and len(branch.instances) > 1:
            parts.append(f"{branch.label}: {_cycles(perm, branch.instance_names)}")
    flips = int((element.action.sign < 0).sum())
    offsets = int((np.abs(element.action.offset) > 1e-12).sum())
    if flips:
        parts.append(f"{flips} sign flip{'s' * (flips > 1)}")
    if offsets:
        parts.append(f"{offsets} offset{'s' * (offsets > 1)}")
    return "; ".join(parts) or "identity"


def full_joint_map(group: SymmetryGroup, name: str) -> Table:
    """(g.q)_i = sign_i q[perm_i] + offset_i, one row per joint."""
    element = group.element(name)
    names = group.robot.joint_names
    table = Table(title=f"joint map of {name}", show_lines=False)
    for col in ("joint i", "<- source perm_i", "sign", "offset [rad|m]"):
        table.add_column(col)
    for i, src in enumerate(element.action.perm):
        table.add_row(names[i], names[int(src)], f"{int(element.action.sign[i]):+d}",
                      f"{element.action.offset[i]:+.6g}" if element.action.offset[i] else "0")
    return table


def gravity_summary(group: SymmetryGroup) -> str:
    """Which elements keep gravity and the joint limits (what augmenting data under gravity may use)."""
    keep = group.gravity_keeping
    turn = [n for n in group.names if n not in keep]
    limits = [e.name for e in group.elements if not e.verification.feasible_limits]
    close = [e.name for e in group.elements if e.verification.limits_status == "approximate"]
    text = f"keep gravity: {', '.join(keep)}" + (f"; turn it: {', '.join(turn)}" if turn else "")
    if close:
        text += f"; map the joint limits onto themselves approximately: {', '.join(close)}"
    if limits:
        text += f"; map the joint limits outside their ranges (--ignore-limits): {', '.join(limits)}"
    elif not close:
        text += "; all map the joint limits onto themselves"
    return text


def _limits_cell(v) -> str:
    """The limits column: map (exact), the residual (approximate), or differ (--ignore-limits)."""
    if v.limits_status == "exact":
        return "map"
    if v.limits_status == "approximate":
        return f"[yellow]within {v.limit_mismatch:.2g}[/]"
    return f"[yellow]differ {v.limit_mismatch:.2g}[/]"


def render_identify(console: Console, group: SymmetryGroup, analysis: Analysis | None,
                    output: str | None, verbose: bool) -> None:
    """The summary of ``morphoid identify``."""
    r = group.robot
    console.print(f"[bold]{r.name}[/bold]  {r.source}")
    console.print(f"  {r.base} base, {len(r.joints)} joints, mass {r.mass:.4g} kg, "
                  f"size L = {r.length_scale:.3g} m, tol {group.tol:g}"
                  + (", kinematic only" if group.kinematic_only else ""))
    if verbose and analysis is not None:
        _render_stages(console, group, analysis)
    console.print(f"\n[bold]Symmetry group: {group.label} (order {group.order})[/bold], "
                  f"point group {group.point_group} (order {group.order}), "
                  f"generators: {', '.join(group.generators) or 'none'}")
    table = Table(show_lines=False)
    for col in ("element", "isometry", "status", "gravity", "limits", "worst residual", "joint map"):
        table.add_column(col, overflow="fold")
    for e in group.elements:
        v = e.verification
        table.add_row(
            e.name, e.words, f"[{_STATUS_STYLE[e.status]}]{e.status}[/]",
            "kept" if v.preserves_gravity else "[yellow]flipped[/]",
            _limits_cell(v),
            f"{v.worst:.2g}", joint_map_summary(group, e.name),
        )
    console.print(table)
    console.print("  " + gravity_summary(group))
    if group.continuous is not None:
        console.print("  " + group.continuous.summary())
    if group.ladder and len(group.ladder) > 1:
        console.print("  ladder (--tol: largest subgroup): " + "; ".join(r.short() for r in group.ladder))
    for e in group.elements:
        if e.verification.discrepancies:
            worst = e.verification.discrepancies[0]
            more = len(e.verification.discrepancies) - 1
            console.print(f"  [yellow]{e.name}[/] is {e.status}; largest parameter difference: {worst}"
                          + (f" (+{more} more)" if more else ""))
    if verbose:
        for e in group.elements[1:]:
            console.print(full_joint_map(group, e.name))
            console.print("  residuals: " + ", ".join(f"{k} {x:.2g}" for k, x in e.verification.residuals.items()))
        _render_choices(console, group, analysis)
    if group.rejected:
        console.print("\n[bold]Rejected candidates[/bold]")
        rejected = Table(show_lines=False)
        for col in ("candidate", "isometry", "stage", "why", "links that break it"):
            rejected.add_column(col, overflow="fold")
        for x in group.rejected:
            links = "; ".join(str(d) for d in x.discrepancies[:3])
            rejected.add_row(x.name, x.words, x.stage, x.reason, links or "-")
        console.print(rejected)
    shown = group.warnings if verbose else group.warnings[:5]
    for w in shown:
        console.print(f"[yellow]warning:[/] {cli_wording(w)}", markup=True, highlight=False)
    if len(shown) < len(group.warnings):
        console.print(f"[yellow]warning:[/] ... and {len(group.warnings) - len(shown)} more "
                      "(all in the spec under identification.warnings, or with --verbose)")
    if output:
        console.print(f"\nwrote {output}")


def _render_choices(console: Console, group: SymmetryGroup, analysis: Analysis | None) -> None:
    """Where a joint map was chosen among kinematically equivalent ones: the alternatives, and why."""
    if analysis is None or not analysis.joint_map_choices:
        return
    console.print("\n[bold]Joint maps chosen among equivalent ones[/bold] (ranked by: limits kept, "
                  "bodies placed, fewer offsets, fewer sign flips)")
    kept = set(group.names)
    for name, choices in analysis.joint_map_choices.items():
        tag = "" if name in kept else " (rejected)"
        for choice in choices:
            console.print(f"  {name}{tag} at {choice.describe()}", highlight=False)


def _render_stages(console: Console, group: SymmetryGroup, analysis: Analysis) -> None:
    console.print("\n[bold]1. Bodies[/bold] (mass and principal moments equal within 1%)")
    bodies = Table(show_lines=False)
    for col in ("class", "links", "mass [kg]", "principal moments [kg m^2]"):
        bodies.add_column(col, overflow="fold")
    for k, c in enumerate(analysis.body_classes):
        tag = "unique" if len(c.links) == 1 else f"x{len(c.links)}"
        bodies.add_row(f"{k} ({tag})", ", ".join(c.links), f"{c.mass:.4g}",
                       ", ".join(f"{m:.3g}" for m in c.principal_moments))
    console.print(bodies)
    console.print("[bold]2. Candidate isometries G_B[/bold] (about the base frame origin)")
    cands = Table(show_lines=False)
    for col in ("R", "anchors /L", "CoM /L", "inertia (rel)", "in G_B"):
        cands.add_column(col)
    for c in analysis.candidates:
        cands.add_row(str(np.round(c.R, 3).tolist()), f"{c.anchor_error:.2g}", f"{c.com_error:.2g}",
                      f"{c.inertia_error:.2g}", "yes" if c.in_base_group else "no")
    console.print(cands)
    console.print("[bold]3. Kinematic branches[/bold]")
    for b in analysis.branch_types:
        console.print(f"  {b.label}: {b.dof} dof, {len(b.instances)} instance(s): {', '.join(b.instance_names)}")
    console.print("[bold]4-6. Joint-space actions, verification and status[/bold]: below")


def render_geometry(console: Console, report, verified_by_geometry: bool) -> None:
    """The geometry's verdict under the summary of ``morphoid identify --geometry``."""
    how = "verifies the group" if verified_by_geometry else "second witness, the dynamics decides"
    console.print(f"\n[bold]Geometry[/bold] ({report.kind} shapes of {report.links_with_geometry} links, "
                  f"tol {report.tol:g} of a link's size; {how})")
    for line in report.lines():
        console.print(f"  {line}", highlight=False, markup=False)


def print_gravity_notes(out, group, names: list[str], defaulted: bool) -> None:
    """The warning when ``names`` turn gravity, else (default selection) the note on what it left out.

    ``defaulted``: the selection was the gravity-keeping default. The same two texts for augment and every export (:mod:`morphoid.symmetry.element_selection`).
    """
    from morphoid.cli.wording import cli_wording
    from morphoid.symmetry.element_selection import gravity_left_out, gravity_turning, gravity_warning

    included = gravity_turning(group, names)
    if included:
        out.print(f"[yellow]warning:[/] {cli_wording(gravity_warning(included))}", highlight=False)
    elif defaulted and gravity_turning(group):
        out.print(f"note: {cli_wording(gravity_left_out(gravity_turning(group)))}", highlight=False)
    print_geometric_warning(out, group, names, "augmenting data by them")


def print_geometric_warning(out, group, names: list[str] | None, use: str) -> None:
    """The warning when ``names`` (default all) include elements the geometry verified, not the dynamics."""
    from morphoid.cli.wording import cli_wording
    from morphoid.symmetry.element_selection import geometric_elements, geometric_warning

    geometric = geometric_elements(group, names)
    if geometric:
        out.print(f"[yellow]warning:[/] {cli_wording(geometric_warning(geometric, use))}", highlight=False)
