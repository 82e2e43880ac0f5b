"""The paper look (close to `jianzhi render --look paper`): paper red fronts, the deep wine inside
(back faces), and the rims of the holes drawn in gold by a geometry-nodes modifier ("jianzhi
rim": the cut mesh's boundary edges, the edges of one face, swept by a thin circle), so the line
is as thin as the renderer's outline wherever the mesh is fine or coarse."""
import bpy
import numpy as np

PAPER_RED = (0xC8 / 255, 0x10 / 255, 0x2E / 255)
INSIDE = (0x4A / 255, 0x08 / 255, 0x16 / 255)
GOLD = (0xE8 / 255, 0xB0 / 255, 0x4A / 255)
RIM_MODIFIER = "jianzhi rim"


def _linear(c):
    """sRGB -> the linear values Blender's colour sockets hold."""
    return tuple(x / 12.92 if x <= 0.04045 else ((x + 0.055) / 1.055) ** 2.4 for x in c) + (1.0,)


def _material(name, build):
    m = bpy.data.materials.get(name)
    if m is not None and m.get("jianzhi_paper"):
        return m
    m = bpy.data.materials.new(name)
    m["jianzhi_paper"] = 1
    m.use_nodes = True
    m.use_backface_culling = False
    nt = m.node_tree
    nt.nodes.clear()
    out = nt.nodes.new("ShaderNodeOutputMaterial")
    bsdf = nt.nodes.new("ShaderNodeBsdfPrincipled")
    bsdf.location = (-300, 0)
    nt.links.new(bsdf.outputs["BSDF"], out.inputs["Surface"])
    build(m, nt, bsdf)
    return m


def paper_material():
    def build(m, nt, bsdf):
        m.diffuse_color = _linear(PAPER_RED)
        bsdf.inputs["Roughness"].default_value = 0.85
        if "Specular" in bsdf.inputs:  # "Specular IOR Level" from Blender 4.0 on
            bsdf.inputs["Specular"].default_value = 0.2
        geo = nt.nodes.new("ShaderNodeNewGeometry")
        side = nt.nodes.new("ShaderNodeMixRGB")  # fronts red, back faces the inside
        side.inputs[1].default_value = _linear(PAPER_RED)
        side.inputs[2].default_value = _linear(INSIDE)
        geo.location, side.location = (-800, 0), (-550, 0)
        nt.links.new(geo.outputs["Backfacing"], side.inputs["Fac"])
        nt.links.new(side.outputs["Color"], bsdf.inputs["Base Color"])
    return _material("jianzhi paper", build)


def gold_material():
    def build(m, nt, bsdf):
        m.diffuse_color = _linear(GOLD)
        bsdf.inputs["Base Color"].default_value = _linear(GOLD)
        bsdf.inputs["Metallic"].default_value = 0.6
        bsdf.inputs["Roughness"].default_value = 0.35
    return _material("jianzhi gold", build)


def _socket(ng, in_out, socket_type, name):
    """A group input or output (Blender 4's interface API, or 3.x's inputs and outputs)."""
    if hasattr(ng, "interface"):
        return ng.interface.new_socket(name, in_out=in_out, socket_type=socket_type)
    return (ng.inputs if in_out == "INPUT" else ng.outputs).new(socket_type, name)


def _input_identifier(ng, name):
    if hasattr(ng, "interface"):
        return ng.interface.items_tree[name].identifier
    return ng.inputs[name].identifier


def rim_node_group():
    ng = bpy.data.node_groups.get(RIM_MODIFIER)
    if ng is not None:
        return ng
    ng = bpy.data.node_groups.new(RIM_MODIFIER, "GeometryNodeTree")
    _socket(ng, "INPUT", "NodeSocketGeometry", "Geometry")
    _socket(ng, "INPUT", "NodeSocketFloat", "Radius").default_value = 0.002
    _socket(ng, "OUTPUT", "NodeSocketGeometry", "Geometry")
    n = ng.nodes
    gin, gout = n.new("NodeGroupInput"), n.new("NodeGroupOutput")
    faces = n.new("GeometryNodeInputMeshEdgeNeighbors")
    one = n.new("FunctionNodeCompare")
    one.data_type, one.operation = "INT", "EQUAL"
    one.inputs[3].default_value = 1
    to_curve = n.new("GeometryNodeMeshToCurve")
    circle = n.new("GeometryNodeCurvePrimitiveCircle")
    circle.inputs["Resolution"].default_value = 6
    sweep = n.new("GeometryNodeCurveToMesh")
    gold = n.new("GeometryNodeSetMaterial")
    gold.inputs["Material"].default_value = gold_material()
    join = n.new("GeometryNodeJoinGeometry")
    L = ng.links
    L.new(faces.outputs["Face Count"], one.inputs[2])
    L.new(gin.outputs["Geometry"], to_curve.inputs["Mesh"])
    L.new(one.outputs["Result"], to_curve.inputs["Selection"])
    L.new(gin.outputs["Radius"], circle.inputs["Radius"])
    L.new(to_curve.outputs["Curve"], sweep.inputs["Curve"])
    L.new(circle.outputs["Curve"], sweep.inputs["Profile Curve"])
    L.new(sweep.outputs["Mesh"], gold.inputs["Geometry"])
    L.new(gold.outputs["Geometry"], join.inputs["Geometry"])
    L.new(gin.outputs["Geometry"], join.inputs["Geometry"])
    L.new(join.outputs["Geometry"], gout.inputs["Geometry"])
    for i, node in enumerate((gin, faces, one, to_curve, circle, sweep, gold, join, gout)):
        node.location = (i * 200 - 900, 0)
    return ng


def assign(obj):
    """The paper material on obj's cut mesh and the gold rim modifier on obj (its radius 0.04%
    of the model's diagonal). The base mesh keeps the original's materials."""
    paper, gold = paper_material(), gold_material()
    mats = obj.data.materials
    mats.clear()
    mats.append(paper)
    mats.append(gold)  # the rim's faces take it by name through the modifier
    mod = obj.modifiers.get(RIM_MODIFIER) or obj.modifiers.new(RIM_MODIFIER, "NODES")
    mod.node_group = rim_node_group()
    co = np.empty(len(obj.data.vertices) * 3, np.float32)
    obj.data.vertices.foreach_get("co", co)
    co = co.reshape(-1, 3)
    diag = float(np.linalg.norm(co.max(0) - co.min(0))) if len(co) else 1.0
    mod[_input_identifier(mod.node_group, "Radius")] = 0.0004 * diag
    return paper


def remove_rim(obj):
    mod = obj.modifiers.get(RIM_MODIFIER)
    if mod is not None:
        obj.modifiers.remove(mod)
