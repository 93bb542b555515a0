"""What a PFEM mesh is made of, snapshot by snapshot (composite_beach README, case C's contact
gap): its area, its boundary loops (the outline and each hole: a pocket of air kept as air),
and how many triangles are more than twice the regular size dx^2 / 2 with their area (pockets
the remesh filled, or water spread thin). Used by scripts/pfem-mesh-census."""
from dataclasses import dataclass

import numpy as np


@dataclass
class MeshCensus:
    area: float            # m2, the triangles' total
    triangles: int
    loops: list            # nodes in each boundary loop, largest first
    big: int               # triangles of area > 2 dx^2 / 2
    big_area: float        # m2, their total
    mean_over_regular: float  # mean triangle area over dx^2 / 2


def triangle_areas(x, y, tri):
    """Unsigned areas of the triangles (m x 3 node indices)."""
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    return 0.5 * np.abs((x[b] - x[a]) * (y[c] - y[a]) - (x[c] - x[a]) * (y[b] - y[a]))


def boundary_loops(tri):
    """Node counts of the connected chains of boundary edges (edges of one triangle only)."""
    edges = np.sort(np.concatenate([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]]), axis=1)
    unique, count = np.unique(edges, axis=0, return_counts=True)
    neighbours = {}
    for i, j in unique[count == 1]:
        neighbours.setdefault(int(i), []).append(int(j))
        neighbours.setdefault(int(j), []).append(int(i))
    seen, loops = set(), []
    for start in neighbours:
        if start in seen:
            continue
        stack, size = [start], 0
        while stack:
            node = stack.pop()
            if node in seen:
                continue
            seen.add(node)
            size += 1
            stack.extend(neighbours[node])
        loops.append(size)
    return sorted(loops, reverse=True)


def census(x, y, tri, dx):
    areas = triangle_areas(x, y, tri)
    regular = dx * dx / 2
    big = areas > 2 * regular
    return MeshCensus(float(areas.sum()), len(tri), boundary_loops(tri), int(big.sum()), float(areas[big].sum()),
                      float(areas.mean() / regular) if len(tri) else float("nan"))
