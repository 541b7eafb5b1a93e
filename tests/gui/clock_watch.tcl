# --script for the clock part of test_idle_cpu.sh: the scene's only dynamic values read
# $SLF_TIME. Without anyone touching the viewer, within 2 s of wall time SLF_TIME must
# advance and the mesh must be re-evaluated many times (threshold: 10 updates, i.e.
# 5 frames a second on a loaded 2-core machine; an unloaded one does about 60).
source [file join [file dirname [info script]] gui_lib.tcl]
slide frames 1
set ::clock_t0 $SLF_TIME
set ::clock_f0 $SLF_FRAME
set ::clock_g0 [dict get [slide stats mClock] geometry_updates]
set ::clock_start [clock milliseconds]
proc clock_check {} {
  set g [dict get [slide stats mClock] geometry_updates]
  set dt [expr {[clock milliseconds] - $::clock_start}]
  puts "after $dt ms: SLF_TIME $::clock_t0 -> $::SLF_TIME, SLF_FRAME $::clock_f0 -> $::SLF_FRAME, geometry_updates $::clock_g0 -> $g"
  ::gui::check "SLF_TIME advanced by at least 1 s" {$::SLF_TIME - $::clock_t0 >= 1.0}
  ::gui::check "the frame counter grew" {$::SLF_FRAME - $::clock_f0 >= 10}
  ::gui::check "the time-driven mesh was re-evaluated at least 10 times" {$g - $::clock_g0 >= 10}
  ::gui::finish
}
after 2000 clock_check
