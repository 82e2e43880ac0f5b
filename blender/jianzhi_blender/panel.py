"""The sidebar panel (3D Viewport > Sidebar > jianzhi): the pattern menu with thumbnails, the
tool, the placements, and the selected placement's parameters (from the schema), scale,
rotation, region and mirror."""
import bpy

from . import document, schema


class JIANZHI_UL_placements(bpy.types.UIList):
    def draw_item(self, context, layout, data, item, icon, active_data, active_property, index=0):
        row = layout.row()
        row.label(text=f"{index}: {item.pattern}", icon="CHECKMARK" if item.status.startswith("cut") else "ERROR")
        row.label(text=f"scale {item.scale:.2f}")


class VIEW3D_PT_jianzhi(bpy.types.Panel):
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "jianzhi"
    bl_label = "jianzhi paper cuts"

    def draw(self, context):
        layout = self.layout
        wm = context.window_manager.jianzhi
        obj = context.active_object
        layout.template_icon_view(wm, "pattern", show_labels=True, scale=6.0, scale_popup=5.0)
        row = layout.row(align=True)
        row.prop(wm, "pattern", text="")
        row.prop(wm, "scale")
        layout.operator("jianzhi.place_tool", text="Place on Mesh (click)", icon="BRUSH_DATA")
        row = layout.row(align=True)
        row.operator("jianzhi.import_scene", text="Import Scene", icon="IMPORT")
        if obj is None or obj.type != "MESH":
            layout.label(text="Select a mesh to decorate")
            return
        jz = obj.jianzhi
        if not jz.enabled:
            return
        row.operator("jianzhi.export_scene", text="Export Scene", icon="EXPORT")
        layout.label(text=jz.report or "")
        t = document.live_timings(obj)
        if t:
            layout.label(text=f"last edit: cut {t['cut']:.1f} ms, mesh {t['transfer']:.1f} ms")
        layout.template_list("JIANZHI_UL_placements", "", jz, "placements", jz, "active", rows=3)
        if jz.placements:
            p = jz.placements[min(jz.active, len(jz.placements) - 1)]
            box = layout.box()
            box.prop(p, "pattern")
            for q in schema.params_of(p.pattern):
                box.prop(p, schema.param_prop(p.pattern, q["name"]), text=f"{q['name']} ({q['unit']})")
            box.prop(p, "scale")
            box.prop(p, "rotation_deg")
            box.prop(p, "region_mode")
            row = box.row()
            row.prop(p, "region_k")
            if p.region_mode == "strip":
                row.prop(p, "region_width")
            row = box.row()
            row.prop(p, "mirror")
            if p.mirror:
                row.prop(p, "mirror_plane", text="")
                if p.mirror_plane == "principal":
                    row.prop(p, "mirror_axis")
                elif p.mirror_plane == "given":
                    box.row().prop(p, "mirror_point")
                    box.row().prop(p, "mirror_normal")
            col = box.column()
            col.scale_y = 0.8
            for line in _wrap(p.status, 48):
                col.label(text=line)
            box.operator("jianzhi.remove_placement", icon="X")
        col = layout.column(align=True)
        col.operator("jianzhi.paper_material", icon="MATERIAL")
        col.operator("jianzhi.export_cut_svgs", icon="FILE_IMAGE")
        col.operator("jianzhi.apply", icon="CHECKMARK")
        col.operator("jianzhi.remove", icon="LOOP_BACK")


def _wrap(text, width):
    words, lines, line = text.split(), [], ""
    for w in words:
        if line and len(line) + len(w) + 1 > width:
            lines.append(line)
            line = w
        else:
            line = (line + " " + w).strip()
    if line:
        lines.append(line)
    return lines


classes = (JIANZHI_UL_placements, VIEW3D_PT_jianzhi)


def register():
    for c in classes:
        bpy.utils.register_class(c)


def unregister():
    for c in reversed(classes):
        bpy.utils.unregister_class(c)
