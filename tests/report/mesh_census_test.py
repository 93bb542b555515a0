#!/usr/bin/python3
"""The mesh census (reports/tfreport/mesh_census.py) on meshes whose answers are known: a 4 x 4
grid of unit squares has area 16 and one boundary loop of 16 nodes; without one inner square it
has area 15 and a hole of 4 nodes; a right triangle of legs 2 is one triangle four times the
regular size dx^2 / 2 for dx = 1. Usage: mesh_census_test.py REPORTS_DIR"""
import sys

import numpy as np

sys.path.insert(0, sys.argv[1])
from tfreport.mesh_census import census  # noqa: E402


def grid(skip=None):
    x, y = np.meshgrid(np.arange(5.0), np.arange(5.0))
    x, y = x.ravel(), y.ravel()
    tri = []
    for j in range(4):
        for i in range(4):
            if (i, j) == skip:
                continue
            a, b, c, d = 5 * j + i, 5 * j + i + 1, 5 * (j + 1) + i + 1, 5 * (j + 1) + i
            tri += [[a, b, c], [a, c, d]]
    return x, y, np.array(tri)


def check(name, got, expected):
    if got != expected:
        sys.exit(f"{name}: {got}, expected {expected}")


whole = census(*grid(), dx=1.0)
check("grid area", round(whole.area, 12), 16.0)
check("grid loops", whole.loops, [16])
check("grid big triangles", whole.big, 0)
check("grid mean over regular", round(whole.mean_over_regular, 12), 1.0)

holed = census(*grid(skip=(1, 2)), dx=1.0)
check("holed area", round(holed.area, 12), 15.0)
check("holed loops", holed.loops, [16, 4])

big = census(np.array([0.0, 2.0, 0.0]), np.array([0.0, 0.0, 2.0]), np.array([[0, 1, 2]]), dx=1.0)
check("big count", big.big, 1)
check("big area", round(big.big_area, 12), 2.0)
check("big mean over regular", round(big.mean_over_regular, 12), 4.0)
print("mesh census: all checks passed")
