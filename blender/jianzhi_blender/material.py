"""The paper look as a material (close to `jianzhi render --look paper`): paper red fronts, the
deep wine inside (back faces), and the rims of the holes in gold (the cut mesh's per-vertex
"jianzhi_rim" attribute, which the add-on writes while the object wears this material)."""
import bpy

PAPER_RED = (0xC8 / 255, 0x10 / 255, 0x2E / 255)
INSIDE = (0x4A / 255, 0x08 / 255, 0x16 / 255)
GOLD = (0xE8 / 255, 0xB0 / 255, 0x4A / 255)


def _linear(c):
    """sRGB -> the linear values Blender's colour sockets hold."""
    return tuple(x / 12.92 if x <= 0.04045 else ((x + 0.055) / 1.055) ** 2.4 for x in c) + (1.0,)


def paper_material(name="jianzhi paper"):
    m = bpy.data.materials.get(name)
    if m is not None and m.get("jianzhi_paper"):
        return m
    m = bpy.data.materials.new(name)
    m["jianzhi_paper"] = 1
    m.use_nodes = True
    m.use_backface_culling = False
    m.diffuse_color = _linear(PAPER_RED)
    nt = m.node_tree
    nt.nodes.clear()
    out = nt.nodes.new("ShaderNodeOutputMaterial")
    bsdf = nt.nodes.new("ShaderNodeBsdfPrincipled")
    bsdf.inputs["Roughness"].default_value = 0.85
    bsdf.inputs["Specular"].default_value = 0.2
    geo = nt.nodes.new("ShaderNodeNewGeometry")
    side = nt.nodes.new("ShaderNodeMixRGB")  # front red, back the inside
    side.inputs[1].default_value = _linear(PAPER_RED)
    side.inputs[2].default_value = _linear(INSIDE)
    rim = nt.nodes.new("ShaderNodeAttribute")
    rim.attribute_name = "jianzhi_rim"
    ramp = nt.nodes.new("ShaderNodeValToRGB")  # a thin band next to the rim vertices
    ramp.color_ramp.interpolation = "CONSTANT"
    ramp.color_ramp.elements[0].color = (0, 0, 0, 1)
    ramp.color_ramp.elements[1].position = 0.72
    ramp.color_ramp.elements[1].color = (1, 1, 1, 1)
    gold = nt.nodes.new("ShaderNodeMixRGB")
    gold.inputs[2].default_value = _linear(GOLD)
    links = nt.links
    links.new(geo.outputs["Backfacing"], side.inputs["Fac"])
    links.new(rim.outputs["Fac"], ramp.inputs["Fac"])
    links.new(ramp.outputs["Color"], gold.inputs["Fac"])
    links.new(side.outputs["Color"], gold.inputs[1])
    links.new(gold.outputs["Color"], bsdf.inputs["Base Color"])
    links.new(bsdf.outputs["BSDF"], out.inputs["Surface"])
    for i, n in enumerate((geo, side, rim, ramp, gold, bsdf, out)):
        n.location = (i * 220 - 700, 0)
    return m


def assign(obj):
    m = paper_material()
    if m.name not in [s.name for s in obj.data.materials if s]:
        obj.data.materials.clear()
        obj.data.materials.append(m)
    return m  # the base mesh keeps the original's materials: restoring gives them back
