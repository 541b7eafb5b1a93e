# --script for the idle test: records the mesh's geometry_updates, then waits (in the
# viewer's own main loop, through `after`) until the test creates the file 'stop',
# and exits 0 if the static mesh was never re-evaluated meanwhile, else 1.
source [file join [file dirname [info script]] gui_lib.tcl]
slide frames 1
set ::idle_g0 [dict get [slide stats mTetra] geometry_updates]
close [open [::gui::path ready] w]
proc idle_poll {} {
  if {![file exists [::gui::path stop]]} { after 100 idle_poll; return }
  set g [dict get [slide stats mTetra] geometry_updates]
  ::gui::check "an idle static mesh is not re-evaluated" {$g == $::idle_g0}
  ::gui::finish
}
after 100 idle_poll
