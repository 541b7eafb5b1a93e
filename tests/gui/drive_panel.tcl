# --script for test_panel_slider.sh, run in scenes/panel-mesh.slf with real Tk: drag
# the panel's sliders as a user would and check that the mesh follows in the next
# frames, by position updates only (the topology is built once).
source [file join [file dirname [info script]] gui_lib.tcl]
::gui::main {

set height .slfWindow.panel.height     ;# CreateScale PARENT WIDGET ... -> PARENT.WIDGET
set twist .slfWindow.panel.twist

slide frames 1
set s0 [slide stats mTent]
set b0 [::gui::bbox mTent]
slide screenshot [::gui::path before.png]
::gui::check "162 vertices, 320 edges, 160 quads" \
    {[dict get $s0 vertices] == 162 && [dict get $s0 edges] == 320 && [dict get $s0 facets] == 160}
::gui::check "the cushion is closed" {[dict get $s0 boundary_edges] == 0}
::gui::check "the peak starts at the scene's 0.6" {[::gui::near [lindex $b0 4] 0.6]}

# 1. Drag the height slider from 0.6 to 1.25.
set v [::gui::drag_scale $height 1.25]
::gui::check "the drag reached 1.25" {[::gui::near $v 1.25]}
::gui::check "the drag set the bound variable" {[::gui::near $tent(height) 1.25]}
slide frames 2
set s1 [slide stats mTent]
set b1 [::gui::bbox mTent]
slide screenshot [::gui::path after-height.png]
::gui::check "the peak (top of the bbox) follows the slider" {[::gui::near [lindex $b1 4] 1.25]}
::gui::check "the rim stays within x = -1..1 without twist" \
    {[::gui::near [lindex $b1 0] -1] && [::gui::near [lindex $b1 3] 1]}
::gui::check "geometry_updates grew" {[dict get $s1 geometry_updates] > [dict get $s0 geometry_updates]}
::gui::check "no topology rebuild for a position change" \
    {[dict get $s0 topology_builds] == 1 && [dict get $s1 topology_builds] == 1}
::gui::check "same counts after the drag" \
    {[dict get $s1 vertices] == 162 && [dict get $s1 edges] == 320 && [dict get $s1 facets] == 160}

# 2. Drag the twist slider to 45 degrees: the corners (r = sqrt 2) turn by 45 degrees,
# so the corner (1, 1) moves to (0, sqrt 2) and the box widens to +-sqrt 2 in x.
set v [::gui::drag_scale $twist 45]
::gui::check "the twist drag reached 45" {$v == 45 && $tent(twist) == 45}
slide frames 2
set s2 [slide stats mTent]
set b2 [::gui::bbox mTent]
::gui::check "the twisted rim reaches x = +-sqrt(2)" \
    {[::gui::near [lindex $b2 3] [expr {sqrt(2)}] 1e-5] && [::gui::near [lindex $b2 0] [expr {-sqrt(2)}] 1e-5]}
::gui::check "the peak height is unchanged by the twist" {[::gui::near [lindex $b2 4] 1.25]}
::gui::check "still one topology build" {[dict get $s2 topology_builds] == 1}
::gui::check "geometry_updates grew again" {[dict get $s2 geometry_updates] > [dict get $s1 geometry_updates]}

# 3. A frame with nothing changed does no geometry work.
slide frames 3
set s3 [slide stats mTent]
::gui::check "idle frames do not update the geometry" \
    {[dict get $s3 geometry_updates] == [dict get $s2 geometry_updates]}
slide screenshot [::gui::path after-twist.png]

::gui::finish
}
