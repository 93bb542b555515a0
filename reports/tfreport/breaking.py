"""The first overturning of the front, searched in a run's snapshots.

A snapshot shows an overturning at x when the vertical line through x crosses fluid, then at
least 2 dx of air, then fluid again, where
- fluid along the line is, for SPH, the union of [y - dx/2, y + dx/2] over the particles within
  dx/2 of the line; for PFEM, the union of the line's intersections with the mesh triangles
  (nodes outside every triangle, walls or isolated nodes, are not fluid);
- the fluid above the air belongs to the main body of water (the largest 8-connected set of
  dx-by-dx cells holding fluid), so a flying drop does not count;
- the line is at the front of the wave, which runs towards +x: x_top - 2 dx <= x <= x_top +
  3 (y_top - still level) + 3 dx, with (x_top, y_top) the highest point of the main body, and
  more than 3 dx away from the right wall, every obstacle and the paddle end of the water
  (splashes on solids are not breakers);
- the overturning is seen on at least two lines dx/2 apart.
The first snapshot with one gives the breaking time t_b (so t_b is known to one snapshot
interval) and x_b, the middle of the overturned lines. Its size is given with it: the tallest
air gap under the overturned water on those lines, and the crest's rise y_top - still level. A
plunging jet's cavity is a fair part of the rise; a gap of about MIN_AIR dx under a crest many
spacings high is the size of the search's threshold, which disordered surface layers can also
make (solitary_A's SPH at dx 0.1 m, benchmarks/solitary_A)."""
from collections import deque

import numpy as np

MIN_AIR = 2.0  # air between the two fluid pieces, in dx


def _cells_of(snap, dx):
    """Points that mark fluid cells: the particles, or the mesh vertices, edge midpoints and
    centroids (triangles are about dx across, so these cover every cell a triangle covers)."""
    if snap.triangles is None:
        return snap.x, snap.y
    tx, ty = snap.x[snap.triangles], snap.y[snap.triangles]
    mx = np.concatenate([tx, 0.5 * (tx + np.roll(tx, 1, axis=1)), tx.mean(axis=1, keepdims=True)], axis=1)
    my = np.concatenate([ty, 0.5 * (ty + np.roll(ty, 1, axis=1)), ty.mean(axis=1, keepdims=True)], axis=1)
    return mx.ravel(), my.ravel()


class FluidCells:
    """The dx grid of cells holding fluid and the largest 8-connected set of them (the main body)."""

    def __init__(self, snap, dx):
        px, py = _cells_of(snap, dx)
        self.dx = dx
        self.x0, self.y0 = px.min() - dx, py.min() - dx
        i = np.floor((px - self.x0) / dx).astype(int)
        j = np.floor((py - self.y0) / dx).astype(int)
        grid = np.zeros((i.max() + 2, j.max() + 2), dtype=bool)
        grid[i, j] = True
        self.main = self._largest_component(grid)

    @staticmethod
    def _largest_component(grid):
        label = np.zeros(grid.shape, dtype=np.int32)
        sizes = [0]
        ni, nj = grid.shape
        for start in zip(*np.nonzero(grid)):
            if label[start]:
                continue
            sizes.append(0)
            n = len(sizes) - 1
            label[start] = n
            queue = deque([start])
            while queue:
                a, b = queue.popleft()
                sizes[n] += 1
                for da in (-1, 0, 1):
                    for db in (-1, 0, 1):
                        c, d = a + da, b + db
                        if 0 <= c < ni and 0 <= d < nj and grid[c, d] and not label[c, d]:
                            label[c, d] = n
                            queue.append((c, d))
        return label == int(np.argmax(sizes)) if len(sizes) > 1 else grid

    def index(self, x, y):
        return int(np.floor((x - self.x0) / self.dx)), int(np.floor((y - self.y0) / self.dx))

    def in_main(self, x, y):
        """Whether (x, y) lies in a main-body cell, or in one beside or above it (not below: below
        is the air being tested)."""
        i, j = self.index(x, y)
        return any(0 <= i + a < self.main.shape[0] and 0 <= j + b < self.main.shape[1] and self.main[i + a, j + b]
                   for a in (-1, 0, 1) for b in (0, 1))

    def top(self, exclude):
        """Highest point (x, y) of the main body outside the x ranges in exclude."""
        i, j = np.nonzero(self.main)
        x = self.x0 + (i + 0.5) * self.dx
        keep = np.ones(len(x), dtype=bool)
        for lo, hi in exclude:
            keep &= (x < lo) | (x > hi)
        if not keep.any():
            return None
        k = np.argmax(np.where(keep, j, -1))
        return x[k], self.y0 + (j[k] + 1) * self.dx


def merged(intervals):
    out = []
    for lo, hi in sorted(intervals):
        if out and lo <= out[-1][1]:
            out[-1][1] = max(out[-1][1], hi)
        else:
            out.append([lo, hi])
    return out


def line_intervals(snap, dx, xc):
    """Fluid along the vertical line x = xc, as merged [y_lo, y_hi] intervals."""
    if snap.triangles is None:
        ys = snap.y[np.abs(snap.x - xc) < dx / 2]
        return merged([(y - dx / 2, y + dx / 2) for y in ys])
    tx, ty = snap.x[snap.triangles], snap.y[snap.triangles]
    hit = (tx.min(axis=1) <= xc) & (tx.max(axis=1) >= xc)
    tx, ty = tx[hit], ty[hit]
    ys = []
    for a, b in ((0, 1), (1, 2), (2, 0)):
        xa, xb, ya, yb = tx[:, a], tx[:, b], ty[:, a], ty[:, b]
        cross = ((xa - xc) * (xb - xc) <= 0) & (xa != xb)
        with np.errstate(invalid="ignore", divide="ignore"):
            y = np.where(cross, ya + (xc - xa) / (xb - xa) * (yb - ya), np.nan)
        ys.append(y)
    ys = np.array(ys)
    ok = np.isfinite(ys).any(axis=0)
    lo, hi = np.nanmin(ys[:, ok], axis=0), np.nanmax(ys[:, ok], axis=0)
    return merged(zip(lo, hi))


def overturning(snap, dx, geometry):
    """(x_b, x_from, x_to, air, rise) of an overturning front in one snapshot, or None: air is the
    tallest gap under the overturned water on its lines, rise the crest's height above still
    water."""
    if len(snap.x) == 0:
        return None
    cells = FluidCells(snap, dx)
    fluid_x = snap.x if snap.triangles is None else snap.x[np.unique(snap.triangles)]
    exclude = geometry.solid_x_ranges(3 * dx) + [(-np.inf, fluid_x.min() + 3 * dx)]
    top = cells.top(exclude)
    if top is None:
        return None
    x_top, y_top = top
    rise = max(y_top - (geometry.still_level if geometry.still_level is not None else y_top), 0.0)
    lines = np.arange(x_top - 2 * dx, x_top + 3 * rise + 3 * dx, dx / 2)
    found, air = [], []
    for xc in lines:
        if any(lo <= xc <= hi for lo, hi in exclude):
            continue
        iv = line_intervals(snap, dx, xc)
        gaps = [above_bottom - below_top for (_, below_top), (above_bottom, _) in zip(iv, iv[1:])
                if above_bottom - below_top >= MIN_AIR * dx and cells.in_main(xc, above_bottom + 0.25 * dx)]
        if gaps:
            found.append(xc)
            air.append(max(gaps))
    found = np.array(found)
    if len(found) < 2 or np.min(np.diff(found)) > dx / 2 + 1e-9:
        return None
    return float(np.median(found)), float(found.min()), float(found.max()), float(max(air)), float(rise)


def first_overturning(snapshots, dx, geometry):
    """{time_s, x_m, x_from_m, x_to_m, air_m, rise_m, searched} of the first snapshot with an
    overturning front, or {searched} when none shows one (searched: how many snapshots were looked
    at)."""
    for k in range(len(snapshots)):
        hit = overturning(snapshots.read(k), dx, geometry)
        if hit:
            return {"time_s": float(snapshots.times[k]), "x_m": hit[0], "x_from_m": hit[1], "x_to_m": hit[2],
                    "air_m": hit[3], "rise_m": hit[4], "searched": k + 1}
    return {"searched": len(snapshots)}
