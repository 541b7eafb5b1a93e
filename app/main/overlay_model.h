// Fills the Dear ImGui overlay's model (app/overlay) from the running scene: the scene
// tree, the selected node's fields (dynamic ones with their Tcl source), statistics,
// diagnostics and the key help; and applies the edits the user made in the inspector.
#pragma once

#ifdef SLV_HAVE_OVERLAY
#include "overlay/overlay.h"

namespace slv::app {

class App;
void fill_overlay_model(App& app, overlay::OverlayModel& model);
void apply_overlay_edits(App& app, const overlay::OverlayModel& model);

}  // namespace slv::app
#endif
