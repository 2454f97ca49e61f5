"""envlight.occlusion against `envlight occlusion` on the same mesh, and closed forms."""

import json

import numpy as np
import pytest

import envlight
from conftest import run_cli


def floor_and_box():
    """A 6 x 6 floor grid at y = 0 and a closed box above its middle: (positions, triangles)."""
    g = np.linspace(-1.0, 1.0, 6, dtype=np.float32)
    xs, zs = np.meshgrid(g, g)
    positions = [np.stack([xs.ravel(), np.zeros(36, np.float32), zs.ravel()], axis=1)]
    triangles = []
    for i in range(5):
        for j in range(5):
            a, b, c, d = i * 6 + j, i * 6 + j + 1, (i + 1) * 6 + j, (i + 1) * 6 + j + 1
            triangles += [[a, c, b], [b, c, d]]  # counter-clockwise seen from +Y
    lo, hi = np.float32(-0.3), np.float32(0.3)
    corners = np.array([[x, y, z] for x in (lo, hi) for y in (np.float32(0.2), np.float32(0.6))
                        for z in (lo, hi)], dtype=np.float32)
    positions.append(corners)
    o = 36
    # faces of the box, outward: index = 4 x + 2 y + z over the corners above
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    for q in quads:
        triangles += [[o + q[0], o + q[1], o + q[2]], [o + q[0], o + q[2], o + q[3]]]
    positions, triangles = np.concatenate(positions), np.array(triangles, dtype=np.int32)
    # Vertices numbered by first use in the face list: the order in which assimp reads an
    # OBJ's face corners, so the CLI's vertices (and the reference's per-receiver random
    # streams, ray_reference.cpp) come in the same order as ours.
    first = np.unique(triangles.ravel(), return_index=True)[1]
    order = triangles.ravel()[np.sort(first)]
    renumber = np.empty(len(positions), np.int32)
    renumber[order] = np.arange(len(order))
    return positions[order], renumber[triangles]


def write_obj(path, positions, triangles):
    lines = [f"v {x:.9g} {y:.9g} {z:.9g}" for x, y, z in positions]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in triangles]
    path.write_text("\n".join(lines) + "\n")


def by_position(positions, *columns):
    return {tuple(float(v) for v in p): tuple(c[i] for c in columns) for i, p in enumerate(positions)}


@pytest.mark.parametrize("backend, extra", [("cpu", []), ("reference", ["--rays", 4])])
def test_occlusion_equals_the_cli_json(tmp_path, backend, extra):
    positions, triangles = floor_and_box()
    write_obj(tmp_path / "mesh.obj", positions, triangles)
    run_cli("occlusion", "--mesh", tmp_path / "mesh.obj", "--dirs", 16, "--backend", backend, *extra,
            "-o", tmp_path / "o.json")
    cli = json.loads((tmp_path / "o.json").read_text())
    r = envlight.occlusion(positions, triangles, dirs=16, backend=backend, rays=4)
    assert r["visibility"].shape == (len(positions), 16) and r["ao"].shape == (len(positions),)
    assert r["visibility"].dtype == np.float32
    ours = by_position(r["positions"], r["visibility"], r["ao"], r["normals"])
    theirs = by_position(np.array(cli["positions"], np.float32), np.array(cli["visibility"]), np.array(cli["ao"]),
                         np.array(cli["normals"]))
    assert ours.keys() == theirs.keys()
    for p, (vis, ao, normal) in theirs.items():
        np.testing.assert_allclose(ours[p][0], vis, rtol=0, atol=1e-6)
        np.testing.assert_allclose(ours[p][1], ao, rtol=0, atol=1e-6)
        np.testing.assert_allclose(ours[p][2], normal, rtol=0, atol=1e-6)
    np.testing.assert_allclose(r["directions"], np.array(cli["directions"]), atol=0)
    assert r["ao"].min() < 0.9  # the box shadows the floor around it: the comparison has content


def test_a_lone_triangle_is_unoccluded_and_corners_are_welded():
    # Two triangles of a quad given with six unshared corners: four welded vertices, each
    # in the plane of the others, which subtend no solid angle: visibility 1 everywhere.
    p = np.array([[0, 0, 0], [1, 0, 0], [1, 0, -1], [0, 0, 0], [1, 0, -1], [0, 0, -1]], np.float32)
    r = envlight.occlusion(p, np.array([[0, 1, 2], [3, 4, 5]]), dirs=9)
    assert r["visibility"].shape == (4, 9)
    np.testing.assert_allclose(r["visibility"], 1.0, atol=1e-6)
    np.testing.assert_allclose(r["normals"], np.broadcast_to([0, 1, 0], (4, 3)), atol=1e-6)
    np.testing.assert_array_equal(r["positions"][r["vertex_disk"]], p)
