"""The artist's mesh data carried from the base mesh onto the cut: per face the smooth flag and
the material of the polygon its base triangle came from; per corner every UV map and the
colour and other corner attributes; per vertex the vertex-group weights and point attributes.

The base faces are Blender's own triangles of the base mesh (loop_triangles: a quad's or an
n-gon's triangles name that polygon's loops), and every cut face lies in the plane of the base
triangle it came from (Session.live_face_source). So a corner's barycentric coordinates in that
triangle give its UVs and colours, and a vertex the cut made takes its weights from any face
around it (faces of different base triangles agree along the edge they share). A corner or
vertex the cut kept is the base vertex (Session.live_vertex_source) and keeps its values as
they were, bit for bit. Everything is numpy over whole arrays: a live edit pays a few array
passes per attribute, not a Python step per element.

Not carried: edge data (seams, sharp edges, creases: the cut makes new edges), custom split
normals, string attributes."""
import itertools

import bpy
import numpy as np

# data_type -> (the property foreach_get reads, numpy type, components, interpolated). Integer
# and boolean values are not interpolated: a new corner takes the nearest corner's value.
_VALUES = {
    "FLOAT": ("value", np.float32, 1, True),
    "FLOAT2": ("vector", np.float32, 2, True),
    "FLOAT_VECTOR": ("vector", np.float32, 3, True),
    "FLOAT_COLOR": ("color", np.float32, 4, True),
    "BYTE_COLOR": ("color", np.float32, 4, True),
    "INT": ("value", np.int32, 1, False),
    "INT8": ("value", np.int32, 1, False),
    "INT32_2D": ("value", np.int32, 2, False),
    "BOOLEAN": ("value", np.bool_, 1, False),
}
# What the polygons' fields or the geometry itself carry (Blender 4 shows them as attributes).
_OWN = {"position", "sharp_face", "material_index"}

try:  # bpy.ops without its view-layer update before and after each call (see _to_vertex_group)
    from _bpy import ops as _ops
    _op_call = _ops.call
except (ImportError, AttributeError):
    _op_call = None


def _get(collection, prop, count, dtype, width=1):
    a = np.empty(count * width, dtype)
    if count:
        collection.foreach_get(prop, a)
    return a.reshape(count, width) if width > 1 else a


class BaseAttributes:
    """What the base mesh carries, read once per session, per base triangle where it is a
    face's or a corner's."""

    def __init__(self, me, triangles):
        me.calc_loop_triangles()
        nt = len(me.loop_triangles)
        if nt != len(triangles):
            raise ValueError("jianzhi: the base mesh's triangles changed under its session")
        self.tri_poly = _get(me.loop_triangles, "polygon_index", nt, np.int32)
        self.tri_loops = _get(me.loop_triangles, "loops", nt, np.int32, 3)
        npoly = len(me.polygons)
        self.smooth = _get(me.polygons, "use_smooth", npoly, np.bool_)[self.tri_poly]
        self.material = _get(me.polygons, "material_index", npoly, np.int32)[self.tri_poly]
        nloops = len(me.loops)
        self.uvs = [(uv.name, _get(uv.data, "uv", nloops, np.float32, 2)) for uv in me.uv_layers]
        self.uv_active = me.uv_layers.active.name if me.uv_layers.active else None
        self.uv_render = next((uv.name for uv in me.uv_layers if uv.active_render), None)
        uv_names = {name for name, _ in self.uvs}
        self.attributes = []  # (name, domain, data_type, values: per vertex, loop or base triangle)
        for a in me.attributes:
            spec = _VALUES.get(a.data_type)
            if (spec is None or a.name.startswith(".") or a.name in _OWN or a.name in uv_names or
                    a.domain not in ("POINT", "CORNER", "FACE")):
                continue
            prop, dtype, width, _ = spec
            if a.data_type == "BYTE_COLOR" and len(a.data) and _bytes_raw():
                values = _raw_bytes(a.data, len(a.data)).copy()  # the bytes themselves, mixed as sRGB
            else:
                values = _get(a.data, prop, len(a.data), dtype, width)
            if a.domain == "FACE":
                values = values[self.tri_poly]
            self.attributes.append((a.name, a.domain, a.data_type, values))
        colours = getattr(me, "color_attributes", None)
        self.colour_active = self.colour_render = None
        if colours is not None:
            active = getattr(colours, "active_color", None)
            self.colour_active = active.name if active is not None else None
            k = getattr(colours, "render_color_index", -1)
            self.colour_render = colours[k].name if 0 <= k < len(colours) else None
        self._read_groups(me)

    def _read_groups(self, me):
        """The vertex groups' names and flags (held by the mesh, read through an object: a mesh
        alone does not show them) and their weights as a dense vertices x groups array. Blender
        has no bulk read of weights: one pass over the vertices, once per session."""
        probe = bpy.data.objects.new("jianzhi vertex groups", me)
        try:
            self.groups = [(g.name, g.lock_weight) for g in probe.vertex_groups]
            self.group_active = probe.vertex_groups.active_index
        finally:
            bpy.data.objects.remove(probe)
        self.weights = None
        if not self.groups:
            return
        verts = me.vertices
        counts = np.fromiter((len(v.groups) for v in verts), np.int64, len(verts))
        pairs = np.fromiter(itertools.chain.from_iterable((g.group, g.weight) for v in verts for g in v.groups),
                            np.float64, 2 * int(counts.sum()))
        rows = np.repeat(np.arange(len(verts)), counts)
        cols = pairs[0::2].astype(np.int64)
        keep = cols < len(self.groups)
        self.weights = np.zeros((len(verts), len(self.groups)), np.float32)
        self.weights[rows[keep], cols[keep]] = pairs[1::2][keep]


class CornerWeights:
    """Where each cut corner (faces f of vertices v) lies in its face's base triangle (base
    vertex ids tri, m x 3). A corner that is one of the triangle's own vertices is that vertex
    (kept: at[j, c] names which, k in 0..2); the others (new, rows j, c) have barycentric
    coordinates w (r x 3) solved in the triangle's plane, and at[j, c] their largest."""

    def __init__(self, base_vertices, tri, v, f, vsrc):
        same = vsrc[f][:, :, None] == tri[:, None, :]
        self.at = same.argmax(axis=2)
        self.j, self.c = np.nonzero(~same.any(axis=2))
        self.w = barycentric(v[f[self.j, self.c]], base_vertices[tri[self.j]])
        self.at[self.j, self.c] = self.w.argmax(axis=1)


def barycentric(p, t):
    """Barycentric coordinates of points p (k x 3) in triangles t (k x 3 x 3), from the normal
    equations of p - t0 = b (t1 - t0) + c (t2 - t0); a degenerate triangle gives its nearest corner."""
    e0, e1, d = t[:, 1] - t[:, 0], t[:, 2] - t[:, 0], p - t[:, 0]
    d00, d01, d11 = (e0 * e0).sum(1), (e0 * e1).sum(1), (e1 * e1).sum(1)
    d20, d21 = (d * e0).sum(1), (d * e1).sum(1)
    den = d00 * d11 - d01 * d01
    with np.errstate(divide="ignore", invalid="ignore"):
        b = (d11 * d20 - d01 * d21) / den
        c = (d00 * d21 - d01 * d20) / den
    w = np.stack([1 - b - c, b, c], axis=1)
    bad = ~np.isfinite(w).all(axis=1) | (np.abs(den) <= 1e-30 * (d00 * d11 + 1e-300))
    if bad.any():
        near = np.linalg.norm(t[bad] - p[bad][:, None, :], axis=2).argmin(axis=1)
        w[bad] = np.eye(3)[near]
    return w


def _mix(values, ids, w, interpolated):
    """values (N x k or N) at base ids (r x 3) mixed by weights w (r x 3): interpolated, or the
    value at the corner of the largest weight."""
    if not interpolated:
        return values[np.take_along_axis(ids, w.argmax(axis=1)[:, None], axis=1)[:, 0]]
    g = values[ids].astype(np.float64)
    mixed = (w * g).sum(axis=1) if g.ndim == 2 else np.einsum("rj,rjk->rk", w, g)
    if values.dtype == np.uint8:  # a byte colour's own bytes
        return np.clip(np.rint(mixed), 0, 255).astype(np.uint8)
    return mixed


def _probe_triangle(name):
    """A new mesh of one triangle (vertices at the origin), on which a layout of Blender's
    arrays is checked once before the transfer writes into them in place."""
    me = bpy.data.meshes.new(name)
    me.vertices.add(3)
    me.loops.add(3)
    me.loops.foreach_set("vertex_index", np.array([0, 1, 2], np.int32))
    me.polygons.add(1)
    me.polygons.foreach_set("loop_start", np.array([0], np.int32))
    me.polygons.foreach_set("loop_total", np.array([3], np.int32))
    return me


_material_attribute = None  # whether polygons read their material from the "material_index" attribute


def _set_materials(me, index):
    """The polygons' material indices: the "material_index" face attribute where Blender keeps
    them there (3.4 on: a whole-array copy), checked once on a small mesh; else the polygons'
    property, which foreach_set takes one item at a time."""
    global _material_attribute
    if _material_attribute is None:
        _material_attribute = False
        probe = _probe_triangle("jianzhi material probe")
        try:
            for _ in range(3):
                probe.materials.append(None)
            a = probe.attributes.new("material_index", "INT", "FACE")
            if a is not None:
                a.data.foreach_set("value", np.array([2], np.int32))
                _material_attribute = probe.polygons[0].material_index == 2
        except (RuntimeError, TypeError):
            pass
        finally:
            bpy.data.meshes.remove(probe)
    if _material_attribute:
        a = me.attributes.get("material_index")
        if a is None or a.domain != "FACE" or a.data_type != "INT":
            if a is not None:
                me.attributes.remove(a)
            a = me.attributes.new("material_index", "INT", "FACE")
        a.data.foreach_set("value", np.ascontiguousarray(index, np.int32))
    else:
        me.polygons.foreach_set("material_index", index)


def _is_paper(me):
    m = me.materials[0] if len(me.materials) else None
    return m is not None and m.get("jianzhi_paper") == 1


def _to_vertex_group(obj):
    """The mesh's active attribute becomes a vertex group of its name (Blender's own Convert
    Attribute, in C over every vertex: Blender has no bulk write of weights). Called without
    bpy.ops' view-layer update before and after the call, which would evaluate the whole scene
    per group; the mesh is updated once after the transfer."""
    with bpy.context.temp_override(object=obj, active_object=obj):
        if _op_call is not None:
            try:
                _op_call("geometry.attribute_convert", None, {"mode": "VERTEX_GROUP"})
                return
            except TypeError:  # another Blender's signature
                pass
        bpy.ops.geometry.attribute_convert(mode="VERTEX_GROUP")


def _new_attribute(me, name, data_type, domain, values):
    a = me.attributes.new(name, data_type, domain)
    if data_type == "BYTE_COLOR" and values.dtype == np.uint8:
        _raw_bytes(a.data, len(values))[:] = values
        return a
    prop, dtype = _VALUES[data_type][:2]
    a.data.foreach_set(prop, np.ascontiguousarray(values, dtype).ravel())
    return a


_byte_colours = None  # whether a byte colour's values lie as 4 bytes each (_bytes_raw)


def _bytes_raw():
    """Blender keeps a byte colour as 4 bytes per element (sRGB, 0-255), and foreach_get and
    foreach_set convert each one to and from linear floats one item at a time. Checked once on a
    small mesh: the element stride is 4 bytes and bytes written in place read back through
    foreach_get as foreach_set's own bytes do. When anything differs, False, and the floats go
    through foreach_set."""
    global _byte_colours
    if _byte_colours is not None:
        return _byte_colours
    _byte_colours = False
    me = bpy.data.meshes.new("jianzhi byte colour probe")
    try:
        me.vertices.add(3)
        a = me.attributes.new("probe", "BYTE_COLOR", "POINT")
        if a.data[1].as_pointer() - a.data[0].as_pointer() != 4:
            return False
        values = np.array([0.0, 0.25, 0.5, 1.0, 1.0, 0.75, 0.02, 0.0, 0.6, 0.3, 0.1, 0.9], np.float32)
        a.data.foreach_set("color", values)
        raw = _raw_bytes(a.data, 3)
        mine = raw.copy()
        raw[:] = mine[::-1]  # in place, then back through Blender's conversion
        back = np.empty(12, np.float32)
        a.data.foreach_get("color", back)
        expect = np.empty(12, np.float32)
        raw[:] = mine
        a.data.foreach_get("color", expect)
        _byte_colours = bool(np.array_equal(back.reshape(3, 4), expect.reshape(3, 4)[::-1]) and
                             np.allclose(expect, values, atol=1 / 255 + 1e-6))
    finally:
        bpy.data.meshes.remove(me)
    return _byte_colours


_uv_floats = None  # floats per UV element when its uv lies in its first two (_uvs_raw), else 0


def _uvs_raw():
    """Blender 3.4 keeps a UV map's elements as (u, v, flags) records, and foreach_set fills them
    one item at a time. Checked once on a small mesh: records of 2 or more floats whose first two
    are what foreach_get reads. Otherwise 0, and UVs go through foreach_set."""
    global _uv_floats
    if _uv_floats is not None:
        return _uv_floats
    _uv_floats = 0
    me = _probe_triangle("jianzhi uv probe")
    try:
        me.update(calc_edges=True)
        layer = me.uv_layers.new(name="probe", do_init=False)
        stride = layer.data[1].as_pointer() - layer.data[0].as_pointer()
        if stride < 8 or stride % 4:
            return 0
        view = _raw_floats(layer.data, 3, stride // 4)
        view[:, :2] = np.array([[0.125, 0.5], [0.75, 0.25], [1.5, -2.0]], np.float32)
        back = np.empty(6, np.float32)
        layer.data.foreach_get("uv", back)
        if np.array_equal(back.reshape(3, 2), view[:, :2]):
            _uv_floats = stride // 4
    finally:
        bpy.data.meshes.remove(me)
    return _uv_floats


def _raw_floats(data, count, width):
    import ctypes
    return np.ctypeslib.as_array((ctypes.c_float * (width * count)).from_address(data[0].as_pointer())).reshape(count, width)


def _raw_bytes(data, count):
    """count x 4 uint8 over the elements of a byte colour's data, in place (see _bytes_raw)."""
    import ctypes
    return np.ctypeslib.as_array((ctypes.c_uint8 * (4 * count)).from_address(data[0].as_pointer())).reshape(count, 4)


def transfer(obj, me, base, base_vertices, base_triangles, s):
    """base's data onto me, the mesh write_mesh just filled from session s's live arrays (its
    geometry written, me.update() not yet called). obj: the object whose data me is (vertex
    groups are written through it)."""
    v, f = s.live_arrays()[:2]
    src, vsrc = s.live_face_source(), s.live_vertex_source()
    m, n = len(f), len(v)
    if m == 0:
        return
    tri = base_triangles[src]
    cw = CornerWeights(base_vertices, tri, v, f, vsrc)

    from .document import raw_polygons
    polys = raw_polygons(me)
    if polys is not None:  # in place: foreach_set takes the flag one item at a time
        polys[:, 2] = base.smooth[src].astype(np.int32) << 16
    else:
        me.polygons.foreach_set("use_smooth", base.smooth[src])
    if not _is_paper(me):  # the paper look is one material (the rim modifier adds the gold)
        _set_materials(me, base.material[src])

    # per vertex: a kept vertex is its base vertex; a new one is mixed at one of its corners
    # (the corners of a new vertex are all new)
    kept = vsrc >= 0
    new = np.flatnonzero(~kept)
    if len(new):
        corner = np.full(n, -1, np.int64)
        corner[f[cw.j, cw.c]] = np.arange(len(cw.j))
        new_w = cw.w[corner[new]]
        new_ids = tri[cw.j[corner[new]]]

    def per_vertex(values, interpolated):
        exact = not interpolated or values.dtype == np.uint8
        out = np.empty((n,) + values.shape[1:], values.dtype if exact else np.float64)
        out[kept] = values[vsrc[kept]]
        if len(new):
            out[new] = _mix(values, new_ids, new_w, interpolated)
        return out

    loops = base.tri_loops[src]  # m x 3: the base loops of each face's base triangle
    at_loop = np.take_along_axis(loops, cw.at, axis=1).ravel()  # per cut corner: its base loop
    new_corners = 3 * cw.j + cw.c

    def per_corner(values, interpolated):
        out = values[at_loop]  # kept corners exactly; new ones at their nearest corner
        if interpolated and len(new_corners):
            out[new_corners] = _mix(values, loops[cw.j], cw.w, True)
        return out

    # vertex groups first: each is made from an attribute of its own name
    if base.groups:
        if len(obj.vertex_groups):
            obj.vertex_groups.clear()
        weights = np.ascontiguousarray(per_vertex(base.weights, True).T, np.float32)
        for k, (name, _) in enumerate(base.groups):
            me.attributes.active = _new_attribute(me, name, "FLOAT", "POINT", weights[k])
            _to_vertex_group(obj)
        for g, (_, lock) in zip(obj.vertex_groups, base.groups):
            g.lock_weight = lock
        obj.vertex_groups.active_index = base.group_active

    for name, uv in base.uvs:
        layer = me.uv_layers.new(name=name, do_init=False)
        values = per_corner(uv, True).astype(np.float32)
        width = _uvs_raw() if len(values) else 0
        if width:
            _raw_floats(layer.data, len(values), width)[:, :2] = values
        else:
            layer.data.foreach_set("uv", values.ravel())
    for name, _ in base.uvs:
        layer = me.uv_layers.get(name)
        if layer is not None:
            if name == base.uv_active:
                me.uv_layers.active = layer
            if name == base.uv_render:
                layer.active_render = True

    for name, domain, data_type, values in base.attributes:
        interpolated = _VALUES[data_type][3]
        if domain == "POINT":
            out = per_vertex(values, interpolated)
        elif domain == "CORNER":
            out = per_corner(values, interpolated)
        else:
            out = values[src]
        _new_attribute(me, name, data_type, domain, out)
    colours = getattr(me, "color_attributes", None)
    if colours is not None:
        try:
            if base.colour_active in colours:
                colours.active_color = colours[base.colour_active]
            if base.colour_render in colours:
                colours.render_color_index = list(colours).index(colours[base.colour_render])
        except (AttributeError, TypeError):  # another Blender's names for them
            pass
