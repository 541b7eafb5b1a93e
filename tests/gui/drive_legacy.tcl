# --script for test_legacy_slider.sh in legacy/legacy-pyramid.slf (real Tk): the legacy
# SLIDEUI.tcl panel's scale moves the apex of the pyramid.
source [file join [file dirname [info script]] gui_lib.tcl]
::gui::main {

set scale .slfWindow.pyr_pyr.sheight
::gui::check "our legacy SLIDEUI.tcl was sourced (CreateScale exists)" {[info commands CreateScale] ne ""}
::gui::check "MATH.tcl too (DegToRad)" {[::gui::near [DegToRad 180] $SLF_PI]}
::gui::check "CreateScale set the default pyr_height 0.5" {[::gui::near $pyr_height 0.5]}
::gui::check "the scale exists and is a classic Tk scale" {[winfo exists $scale] && [winfo class $scale] eq "Scale"}

slide frames 1
set s0 [slide stats mPyramid]
set b0 [::gui::bbox mPyramid]
slide screenshot [::gui::path before.png]
::gui::check "5 vertices, 8 edges, 5 facets, closed" \
    {[dict get $s0 vertices] == 5 && [dict get $s0 edges] == 8 && [dict get $s0 facets] == 5 && [dict get $s0 boundary_edges] == 0}
::gui::check "apex at 0.5" {[::gui::near [lindex $b0 4] 0.5]}

set v [::gui::drag_scale $scale 1.7]
::gui::check "the drag set pyr_height to 1.7" {[::gui::near $v 1.7] && [::gui::near $pyr_height 1.7]}
slide frames 2
set s1 [slide stats mPyramid]
set b1 [::gui::bbox mPyramid]
slide screenshot [::gui::path after.png]
::gui::check "the apex followed the slider" {[::gui::near [lindex $b1 4] 1.7]}
::gui::check "the base did not move" {[::gui::near [lindex $b1 0] -1] && [::gui::near [lindex $b1 5] 1]}
::gui::check "geometry_updates grew" {[dict get $s1 geometry_updates] > [dict get $s0 geometry_updates]}
::gui::check "topology built once" {[dict get $s0 topology_builds] == 1 && [dict get $s1 topology_builds] == 1}

::gui::finish
}
