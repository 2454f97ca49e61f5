#!/usr/bin/env python3
"""A mesh made denser without changing its shape: welded by position, then each triangle
cut into four at its edges' midpoints, `--levels` times (4^L the triangles).

For measuring how the disk tree and the ray reference scale with the vertex count on
the same surface (docs/results.md, "At the scale of a scan"): the scans the occlusion is
meant for have 5k-25k vertices, the bundled ones a few thousand.

Reads OBJ (v and f lines; polygons fanned) or ASCII PLY (vertex x y z first, face
lists); writes OBJ.

Usage: bench/subdivide_mesh.py MESH --levels 2 -o OUT.obj
"""
import argparse
import sys


def read_obj(path):
    vertices, faces = [], []
    with open(path) as f:
        for line in f:
            w = line.split()
            if not w:
                continue
            if w[0] == "v":
                vertices.append(tuple(float(x) for x in w[1:4]))
            elif w[0] == "f":
                idx = [int(t.split("/")[0]) for t in w[1:]]
                idx = [i - 1 if i > 0 else len(vertices) + i for i in idx]
                faces += [(idx[0], idx[k], idx[k + 1]) for k in range(1, len(idx) - 1)]
    return vertices, faces


def read_ascii_ply(path):
    with open(path) as f:
        lines = f.read().split("\n")
    if not lines[1].startswith("format ascii"):
        sys.exit(f"{path}: only ASCII PLY is read here")
    nv = nf = 0
    i = 0
    while lines[i].strip() != "end_header":
        w = lines[i].split()
        if w[:2] == ["element", "vertex"]:
            nv = int(w[2])
        elif w[:2] == ["element", "face"]:
            nf = int(w[2])
        i += 1
    i += 1
    vertices = [tuple(float(x) for x in lines[i + k].split()[:3]) for k in range(nv)]
    faces = []
    for k in range(nf):
        w = [int(x) for x in lines[i + nv + k].split()]
        idx = w[1:1 + w[0]]
        faces += [(idx[0], idx[j], idx[j + 1]) for j in range(1, len(idx) - 1)]
    return vertices, faces


def weld(vertices, faces):
    first, welded, remap = {}, [], []
    for v in vertices:
        if v not in first:
            first[v] = len(welded)
            welded.append(v)
        remap.append(first[v])
    return welded, [tuple(remap[i] for i in f) for f in faces]


def subdivide(vertices, faces):
    vertices = list(vertices)
    middle = {}

    def mid(a, b):
        key = (min(a, b), max(a, b))
        if key not in middle:
            middle[key] = len(vertices)
            vertices.append(tuple((p + q) / 2 for p, q in zip(vertices[a], vertices[b])))
        return middle[key]

    out = []
    for a, b, c in faces:
        ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
        out += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
    return vertices, out


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("mesh")
    p.add_argument("--levels", type=int, default=1)
    p.add_argument("-o", "--out", required=True)
    a = p.parse_args()
    if not 1 <= a.levels <= 4:
        sys.exit("--levels: must be 1..4")
    read = read_ascii_ply if a.mesh.lower().endswith(".ply") else read_obj
    vertices, faces = weld(*read(a.mesh))
    for _ in range(a.levels):
        vertices, faces = subdivide(vertices, faces)
    with open(a.out, "w") as f:
        f.write("".join(f"v {x:.6f} {y:.6f} {z:.6f}\n" for x, y, z in vertices))
        f.write("".join(f"f {i + 1} {j + 1} {k + 1}\n" for i, j, k in faces))
    print(f"wrote {a.out}: {len(vertices)} vertices, {len(faces)} triangles")


if __name__ == "__main__":
    main()
