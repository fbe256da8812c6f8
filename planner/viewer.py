"""Scene viewer: a self-contained interactive 3-D HTML (plotly) and a PNG (matplotlib).

Contacts are drawn as their support rectangles in the paper's colours (Fig. 5): left foot red,
right foot green, left palm cyan, right palm magenta. CoM paths are drawn as lines.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from planner.atomic import atomic_path
from planner.contact import Contact
from planner.plan_file import plan_contacts
from planner.robot import Robot
from planner.terrain import Environment

EFFECTOR_COLORS = {
    "left_foot": "red",
    "right_foot": "green",
    "left_palm": "cyan",
    "right_palm": "magenta",
}
KIND_COLORS = {"ground": "#b9a88f", "wall": "#8fa3b9"}
#: a mesh scene's planar regions (``env.meta["regions"]``), one shade each
REGION_COLORS = {
    "ground": ("#b9a88f", "#d2b98a", "#a39372", "#c9ad7f", "#8f8468", "#dcc7a1"),
    "wall": ("#8fa3b9", "#7f96b3", "#a6b7cc", "#6f87a3", "#b3c2d6", "#93a8c6"),
}
PATH_COLORS = ("red", "blue", "orange", "black")


def contact_corners(contact: Contact, size: tuple[float, float], lift: float = 0.004) -> np.ndarray:
    """(4, 3) world corners of a contact's support rectangle, lifted ``lift`` [m] off it."""
    lx, ly = 0.5 * size[0], 0.5 * size[1]
    R = contact.rotation
    local = np.array([[lx, ly, lift], [-lx, ly, lift], [-lx, -ly, lift], [lx, -ly, lift]])
    return contact.position + local @ R.T


def _line3d(go, pts: np.ndarray, **kw):
    """A plotly 3-D polyline through ``pts`` (K, 3)."""
    return go.Scatter3d(x=pts[:, 0], y=pts[:, 1], z=pts[:, 2], **kw)


def surface_colors(env: Environment) -> list[str]:
    """Each surface's colour: by kind, shaded by planar region in a mesh scene."""
    regions = env.meta.get("regions")
    if regions is None or len(regions) != len(env.surfaces):
        return [KIND_COLORS[s.kind] for s in env.surfaces]
    return [REGION_COLORS[s.kind][r % 6] for s, r in zip(env.surfaces, regions, strict=True)]


def _surface_traces(go, env: Environment):
    regions = env.meta.get("regions") or [None] * len(env.surfaces)
    for s, color, r in zip(env.surfaces, surface_colors(env), regions, strict=False):
        v = s.vertices
        n = len(v)
        yield go.Mesh3d(
            x=v[:, 0],
            y=v[:, 1],
            z=v[:, 2],
            i=[0] * (n - 2),
            j=list(range(1, n - 1)),
            k=list(range(2, n)),
            color=color,
            opacity=0.55 if s.kind == "wall" else 1.0,
            flatshading=True,
            name=f"{s.kind} {s.id}",
            hovertext=f"{s.kind} {s.id} mu={s.mu}" + ("" if r is None else f" region {r}"),
            showlegend=False,
        )
        yield _line3d(
            go,
            np.vstack([v, v[:1]]),
            mode="lines",
            line={"color": "#555555", "width": 2},
            showlegend=False,
            hoverinfo="skip",
        )


def _contact_traces(go, contacts, robot: Robot):
    shown = set()
    for i, c in enumerate(contacts):
        q = contact_corners(c, robot.support(c.effector))
        yield _line3d(
            go,
            np.vstack([q, q[:1]]),
            mode="lines",
            line={"color": EFFECTOR_COLORS[c.effector], "width": 6},
            name=c.effector,
            legendgroup=c.effector,
            showlegend=c.effector not in shown,
            hovertext=f"#{i} {c.effector} on {c.surface}",
        )
        shown.add(c.effector)


def _figure(env: Environment, contacts, com_paths, robot: Robot):
    import plotly.graph_objects as go

    fig = go.Figure()
    for trace in (*_surface_traces(go, env), *_contact_traces(go, contacts, robot)):
        fig.add_trace(trace)
    for (label, path), color in zip(com_paths.items(), PATH_COLORS, strict=False):
        fig.add_trace(
            _line3d(
                go,
                np.asarray(path),
                mode="lines+markers",
                marker={"size": 2, "color": color},
                line={"color": color, "width": 4},
                name=label,
            )
        )
    g = env.goal
    t = np.linspace(0, 2 * np.pi, 64)
    _, zg, _ = env.queries.project_vertical(np.array([g.center]))
    zg = float(np.nan_to_num(zg[0]))
    ring = np.stack(
        [g.center[0] + g.radius * np.cos(t), g.center[1] + g.radius * np.sin(t), zg + 0.01 + 0 * t],
        axis=1,
    )
    fig.add_trace(_line3d(go, ring, mode="lines", name="goal", line={"color": "gold", "width": 5}))
    fig.update_layout(
        title=f"dyncontact: {env.name}",
        scene={"aspectmode": "data"},
        margin={"l": 0, "r": 0, "t": 40, "b": 0},
    )
    return fig


def _png(env: Environment, contacts, com_paths, robot: Robot, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    fig = plt.figure(figsize=(10, 7), dpi=110)
    ax = fig.add_subplot(projection="3d")
    for s, color in zip(env.surfaces, surface_colors(env), strict=True):
        ax.add_collection3d(
            Poly3DCollection(
                [s.vertices],
                facecolor=color,
                edgecolor="#555555",
                linewidth=0.6,
                alpha=0.45 if s.kind == "wall" else 0.9,
            )
        )
    for c in contacts:
        q = contact_corners(c, robot.support(c.effector), lift=0.01)
        ax.add_collection3d(
            Poly3DCollection(
                [q], facecolor=EFFECTOR_COLORS[c.effector], edgecolor="k", linewidth=0.5
            )
        )
    for (label, p), color in zip(com_paths.items(), PATH_COLORS, strict=False):
        p = np.asarray(p)
        ax.plot(p[:, 0], p[:, 1], p[:, 2], color=color, label=label, linewidth=1.5)
    lo, hi = env.bounds()
    pts = [lo, hi] + [np.asarray(p).reshape(-1, 3) for p in com_paths.values()]
    allp = np.vstack(pts)
    lo, hi = allp.min(0), allp.max(0)
    mid, half = 0.5 * (lo + hi), 0.5 * float(np.max(hi - lo))
    ax.set_xlim(mid[0] - half, mid[0] + half)
    ax.set_ylim(mid[1] - half, mid[1] + half)
    ax.set_zlim(mid[2] - half, mid[2] + half)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    ax.view_init(elev=35, azim=-60)
    ax.set_title(f"dyncontact: {env.name}")
    if com_paths:
        ax.legend(loc="upper left")
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png")
    plt.close(fig)


def render(
    env: Environment,
    out_stem: str | Path,
    contacts: Sequence[Contact] | None = None,
    com_paths: Mapping[str, np.ndarray] | None = None,
    robot: Robot | None = None,
) -> tuple[Path, Path]:
    """Write ``<out_stem>.html`` (plotly, JavaScript embedded: offline) and ``<out_stem>.png``.

    Args:
        out_stem: output path without suffix; parent folders are created.
        contacts: contacts to draw (a plan's sequence; the start stance when None).
        com_paths: label -> (T, 3) CoM positions [m] in the world frame.
        robot: gives the support rectangle sizes (default :class:`Robot`).

    Returns:
        (html path, png path).
    """
    robot = robot or Robot()
    contacts = list(env.start.contacts if contacts is None else contacts)
    com_paths = dict(com_paths or {})
    stem = Path(out_stem)
    html, png = stem.with_suffix(".html"), stem.with_suffix(".png")
    fig = _figure(env, contacts, com_paths, robot)
    with atomic_path(html) as tmp:
        fig.write_html(tmp, include_plotlyjs=True, full_html=True)
    _png(env, contacts, com_paths, robot, png)
    return html, png


def render_plan(env: Environment, robot: Robot, result, out_stem: str | Path) -> tuple[Path, Path]:
    """:func:`render` of a :class:`planner.confirmation.PlanResult`: its contacts, the CoM
    the oracle predicted at each state and the optimized CoM trajectory."""
    path = result.path()
    paths = {"predicted CoM": np.array([s.com for s in path])} if path else {}
    traj = getattr(result.sequence, "trajectory", None)
    if traj is not None and np.all(np.isfinite(traj.com)):
        paths["optimized CoM"] = traj.com
    return render(env, out_stem, plan_contacts(path) or None, paths, robot)
