#!/usr/bin/python3
"""Writes the hand-made defect meshes of tests/data (repair_*.obj), each a small subdivided
cube on integer coordinates (midpoints exact, so collinear points are exactly collinear) with
one kind of defect built in. Run from the repository root: /usr/bin/python3 tools/make_repair_meshes.py
The files are committed; this script says how they were made (CC0, like the rest of tests/data)."""
import sys
from collections import Counter

N = 6  # grid cells per cube side


def cube(n=N, origin=(0, 0, 0), verts=None, index=None):
    """Closed cube [o, o + n]^3, each side an n x n grid of quads split into two triangles,
    counter-clockwise seen from outside. Vertices are shared through index (position -> id)."""
    verts = [] if verts is None else verts
    index = {} if index is None else index

    def vid(p):
        if p not in index:
            index[p] = len(verts)
            verts.append(p)
        return index[p]

    tris = []
    ox, oy, oz = origin
    # each side: fixed axis a at value c, the two others (u, v) such that u x v points outward
    for axis in range(3):
        for high in (0, 1):
            u, v = [(1, 2), (2, 0), (0, 1)][axis]
            if not high:
                u, v = v, u
            for i in range(n):
                for j in range(n):
                    def pt(di, dj):
                        p = [0, 0, 0]
                        p[axis] = n * high
                        p[u] = i + di
                        p[v] = j + dj
                        return (p[0] + ox, p[1] + oy, p[2] + oz)
                    a, b, c, d = vid(pt(0, 0)), vid(pt(1, 0)), vid(pt(1, 1)), vid(pt(0, 1))
                    tris += [(a, b, c), (a, c, d)]
    return verts, tris, index


def check_closed_manifold(tris):
    directed = Counter()
    for t in tris:
        for k in range(3):
            directed[(t[k], t[(k + 1) % 3])] += 1
    for (a, b), n in directed.items():
        assert n == 1 and directed[(b, a)] == 1, (a, b)


def write(path, comment, verts, tris):
    with open(path, "w") as f:
        for line in comment.strip().splitlines():
            f.write("# " + line + "\n")
        for p in verts:
            f.write("v %s %s %s\n" % tuple(("%g" % c) for c in p))
        for t in tris:
            f.write("f %d %d %d\n" % tuple(i + 1 for i in t))


def face_index(tris, a, b):
    """The face with directed edge a -> b."""
    for i, t in enumerate(tris):
        for k in range(3):
            if t[k] == a and t[(k + 1) % 3] == b:
                return i, k
    raise KeyError((a, b))


def top_vertex(index, x, y):
    return index[(x, y, N)]


def main(out):
    # duplicates: 6 faces repeated as they are, 3 repeated reversed
    v, t, _ = cube()
    extra = [t[i] for i in (3, 50, 97, 150, 201, 333)] + [t[i][::-1] for i in (10, 120, 400)]
    write(out + "/repair_duplicates.obj",
          "A closed 6x6x6 grid cube with 6 faces repeated and 3 repeated reversed (faces 433-441),\n"
          "built for the tests (tools/make_repair_meshes.py).", v, t + extra)

    # zero-area faces: caps (a vertex on the middle of an edge of its own face) and needles
    # (a vertex split into two at the same position, two faces of no width between them)
    v, t, index = cube()
    for (x, y) in [(1, 1), (3, 2), (4, 4)]:
        a, b = top_vertex(index, x, y), top_vertex(index, x + 1, y + 1)  # a diagonal of a top quad
        i, k = face_index(t, a, b)
        c = t[i][(k + 2) % 3]
        m = len(v)
        v.append((x + 0.5, y + 0.5, N))
        t[i] = (a, m, c)
        t.append((m, b, c))
        t.append((a, b, m))  # the cap: a -> b against the neighbour's b -> a, no area
    # a needle at the top-face vertex (2, 4): its fan's faces on one side of the line x = 2 move
    # to a copy of it, and two faces of no width close the slit
    a = top_vertex(index, 2, 4)
    a2 = len(v)
    v.append(v[a])
    c, e = top_vertex(index, 2, 5), top_vertex(index, 2, 3)
    for i, f in enumerate(t):
        if a in f and all(v[w][0] >= 2 for w in f) and any(v[w][0] > 2 for w in f):
            t[i] = tuple(a2 if w == a else w for w in f)
    for (p, q) in [(a, c), (a, e)]:
        # the needle's edges run against the existing ones
        tri = (q, p, a2)
        directed = {(f[k], f[(k + 1) % 3]) for f in t for k in range(3)}
        if (q, p) in directed or (p, a2) in directed or (a2, q) in directed:
            tri = (p, q, a2)
        t.append(tri)
    check_closed_manifold(t)
    write(out + "/repair_zero_area.obj",
          "A closed 6x6x6 grid cube with 3 zero-area caps (a vertex on the middle of a face's edge)\n"
          "and one needle (a vertex split in two at one position, closed by 2 faces of no width),\n"
          "built for the tests (tools/make_repair_meshes.py).", v, t)

    # pinch: two cubes that share one corner vertex
    v, t, index = cube(4)
    v, t2, _ = cube(4, (4, 4, 4), v, {(4, 4, 4): index[(4, 4, 4)]})
    write(out + "/repair_pinch.obj",
          "Two closed 4x4x4 grid cubes sharing only their corner vertex (4, 4, 4): a pinch vertex,\n"
          "built for the tests (tools/make_repair_meshes.py).", v, t + t2)

    # two solids sharing a face: cubes [0,6]^3 and [6,12]x[0,6]x[0,6] on shared vertices, both
    # with their side x = 6 (the same 72 triangles, opposite orientations)
    v, t, index = cube()
    v, t2, _ = cube(N, (N, 0, 0), v, index)
    write(out + "/repair_shared_face.obj",
          "Two closed 6x6x6 grid cubes sharing their side x = 6 (vertices and the side's 72 faces,\n"
          "once in each orientation): duplicate faces and non-manifold edges, built for the tests\n"
          "(tools/make_repair_meshes.py).", v, t + t2)

    # a fin: a strip of 6 triangles standing on 3 edges of the top side
    v, t, index = cube()
    chain = [top_vertex(index, 1 + i, 3) for i in range(4)]
    tops = []
    for i in range(4):
        tops.append(len(v))
        x, y, z = v[chain[i]]
        v.append((x, y, z + 1))
    for i in range(3):
        t += [(chain[i], chain[i + 1], tops[i + 1]), (chain[i], tops[i + 1], tops[i])]
    write(out + "/repair_fin.obj",
          "A closed 6x6x6 grid cube with a fin (6 triangles standing on 3 edges of its top side:\n"
          "3 non-manifold edges), built for the tests (tools/make_repair_meshes.py).", v, t)

    # flipped faces: 5 faces of a closed cube wound the wrong way
    v, t, _ = cube()
    for i in (7, 77, 177, 277, 377):
        t[i] = t[i][::-1]
    write(out + "/repair_flipped.obj",
          "A closed 6x6x6 grid cube with faces 8, 78, 178, 278 and 378 wound the wrong way,\n"
          "built for the tests (tools/make_repair_meshes.py).", v, t)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "tests/data")
