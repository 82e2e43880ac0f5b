#pragma once
// The editor panel: the selected placement (or the next one) as sliders made from the schema
// (app/editor_fields.h), its region (a circle's k; a drawn region and the button that starts
// drawing it), its mirror, and its readouts. Edits go through applyEditorEdit.
#include "app/edit_context.h"
#include "app/stroke_tool.h"
#include "app/widget_rects.h"

namespace jz::app {

void drawEditorPanel(EditContext& ctx, StrokeTool& stroke, WidgetRects& rects);

}  // namespace jz::app
