# The libraries also work inside a safe interpreter (slideview's safe mode): no
# `file normalize`, no ".." in paths, no file access from parselib's lookup.
source [file join [file dirname [file normalize [info script]]] testlib.tcl]

set access [list [info library] $::libDir]
foreach d [lsort [glob -type d -directory $::libDir *]] { lappend access $d }
safe::interpCreate sc -accessPath $access
interp alias sc slide {} slide

test safe-standins "the Tk stand-ins load in a safe interpreter" -body {
    sc eval [list source [file join $::libDir tkstandin tkstandin.tcl]]
    sc eval {winfo exists .slfWindow}
} -result 1

test safe-slideui "package require slideui, a panel and the generators work" -setup ::fake::reset -body {
    sc eval {
        package require slideui
        toplevel .slfWindow.ui
        CreateSLIDESubdivisionObject oS
        pack [CreateSLIDESubdivisionUI .slfWindow.ui oS]
        .slfWindow.ui.foS.scales.subdivisions set 3
        CreateSLIDEPolyhedrons
    }
    list [sc eval {set oS(subdivisions)}] [::fake::count group] [::fake::closedOriented oDodecahedron]
} -result {3 17 ok}

test safe-parselib "parselib loads; CreateSTLObject leaves the file lookup to the viewer" -setup ::fake::reset -body {
    sc eval {package require parselib}
    cd [file join $::testDir fixtures]
    list [sc eval {CreateSTLObject tile triangle_ascii.stl}] [lindex $::fake::log end]
} -cleanup { cd $::testDir } -result {otile {import object otile triangle_ascii.stl}}

finishTests
