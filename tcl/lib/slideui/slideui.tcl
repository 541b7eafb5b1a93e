# slideui.tcl - the `slideui` package: entry point.
#
#   package require slideui
#   CreateSLIDESubdivisionObject oSubdivision          ;# global array of defaults
#   pack [CreateSLIDESubdivisionUI .slfWindow.ui oSubdivision]
#
# The pieces, one purpose per file:
#   widgets.tcl     CreateScale and the radio/check button helpers
#   nodes.tcl       CreateSLIDE<Kind>Object / CreateSLIDE<Kind>UI for every node kind
#   mesh_build.tcl  pure-Tcl polygon mesh helpers (weld, triangulate, frames, stars)
#   generators.tcl  CreateSLIDEGrid, CreateSLIDECubeGrid, the frames and stars
#   polyhedra.tcl   CreateSLIDEPolyhedrons
# Needs the SLF_ enum globals; when they are missing (plain tclsh or wish) they
# come from slideview's own SLFCONSTS.tcl.

namespace eval ::slideui {
    # normalized when allowed (a later `cd` must not break it); a safe interpreter
    # forbids `file normalize` but its script paths are absolute tokens anyway
    variable dir [file dirname [expr {[catch {file normalize [info script]} p] ? [info script] : $p}]]
}

if {![info exists ::SLF_FULL]} {
    source [file join [file dirname $::slideui::dir] legacy SLFCONSTS.tcl]
}

foreach ::slideui::part {widgets nodes mesh_build generators polyhedra} {
    source [file join $::slideui::dir $::slideui::part.tcl]
}
unset ::slideui::part

# The original slideui also brought the file readers: READ_SURF.slf requires only
# slideui and then calls CreateSTLObject.
package require parselib

package provide slideui 1.0
