# Under real Tk (needs an X display; the lead runs it under xvfb-run): the slideui
# panel works with real widgets, a simulated mouse drag on the subdivisions scale
# moves oSubdivision(subdivisions), and the Tk stand-ins agree with real Tk on a
# whole panel-building scenario (scenario_panels.tcl).
# Exits with 77 (skipped) only when there is no DISPLAY.
source [file join [file dirname [file normalize [info script]]] testlib.tcl]

if {![info exists ::env(DISPLAY)] || $::env(DISPLAY) eq ""} {
    puts "SKIP: no DISPLAY (run under xvfb-run)"
    exit 77
}
package require Tk
wm withdraw .
toplevel .slfWindow
toplevel .slfWINDOW

test real-scenario-runs "the scenario runs under real Tk" -body {
    uplevel #0 [list source [file join $::testDir scenario_panels.tcl]]
    dict size $::result
} -match glob -result {*}

test standins-agree "the stand-ins give the same variables as real Tk for the same scenario" -body {
    interp create standin
    standin eval [list set ::libDir $::libDir]
    standin eval [list set ::auto_path $::auto_path]
    standin eval [list source [file join $::libDir tkstandin tkstandin.tcl]]
    standin eval [list source [file join $::testDir scenario_panels.tcl]]
    set other [standin eval {set ::result}]
    interp delete standin
    set diffs {}
    dict for {k v} $::result {
        if {![dict exists $other $k]} { lappend diffs "$k missing" ; continue }
        if {[dict get $other $k] ne $v} { lappend diffs "$k: Tk {$v} stand-in {[dict get $other $k]}" }
    }
    expr {$diffs eq {} ? "agree" : $diffs}
} -result agree

test real-values "spot values under real Tk" -body {
    dict with ::result {}
    list [dict get $::result oSubdivision(subdivisions)] [dict get $::result oSubdivision(type)] \
         [dict get $::result oOffset(height)] [dict get $::result f_gon] [dict get $::result cmdCalls]
} -result {4 3 -2.00 12 7}

test real-drag "a simulated drag of the subdivisions slider (event generate) sets the array" -body {
    set s .slfWindow.ui.foSubdivision.scales.subdivisions
    $s set 0
    wm deiconify .slfWindow.ui
    raise .slfWindow.ui
    update
    after 200
    update
    lassign [$s coords 0] x0 y0
    lassign [$s coords 5] x5 y5
    event generate $s <Enter> -x $x0 -y $y0
    event generate $s <ButtonPress-1> -x $x0 -y $y0
    event generate $s <B1-Motion> -x [expr {($x0 + $x5) / 2}] -y $y0
    event generate $s <B1-Motion> -x $x5 -y $y5
    event generate $s <ButtonRelease-1> -x $x5 -y $y5
    update
    set ::oSubdivision(subdivisions)
} -result 5

test real-dragscale "::slideui::DragScale drags a real scale to a value" -body {
    set s .slfWindow.ui.foSubdivision.scales.subdivisions
    update
    list [::slideui::DragScale $s 2] $::oSubdivision(subdivisions)
} -result {2 2}

test real-panel-size "the subdivision panel is readable without resizing (fits 1280x1024)" -body {
    update
    set w .slfWindow.ui.foSubdivision
    list [expr {[winfo reqwidth $w] <= 1280}] [expr {[winfo reqheight $w] <= 1024}] \
         [expr {[winfo reqwidth $w] >= 300}]
} -result {1 1 1}


test real-panel-widths "every generated panel is at most 560 px wide (beside a GL window on 1366x768)" -body {
    set wide {}
    foreach kind {Mesh ConvexHull Terrain GeneralFace Subdivision Offset Dual Mirror Object Group} {
        toplevel .w$kind
        pack [CreateSLIDE${kind}UI .w$kind w$kind]
        update idletasks
        if {[winfo reqwidth .w$kind] > 560} { lappend wide "$kind [winfo reqwidth .w$kind]" }
        destroy .w$kind
    }
    set wide
} -result {}

source [file join $::libDir tkcompat panel_layout.tcl]

test real-panel-sizes "::slv::panels::sizes lists the shown toplevels with their requested sizes" -body {
    wm withdraw .slfWindow   ;# as slideview keeps its own (tcl/session.cpp)
    toplevel .p1
    pack [CreateSLIDEOffsetUI .p1 p1Offset]
    set got [::slv::panels::sizes]
    set i [lsearch -exact $got .p1]
    list [expr {$i >= 0}] [expr {[lindex $got [expr {$i + 1}]] == [winfo reqwidth .p1]}] \
         [expr {[lindex $got [expr {$i + 2}]] == [winfo reqheight .p1]}] \
         [expr {".slfWindow" in $got}] [expr {"." in $got}]
} -result {1 1 1 0 0}

test real-panel-scrolls "a panel taller than asked scrolls: HEIGHT px high, a scroll bar, same widget paths" -body {
    toplevel .tall
    foreach n {1 2 3} { pack [CreateSLIDESubdivisionUI .tall tall$n] -side top }
    update idletasks
    set full [winfo reqheight .tall]
    ::slv::panels::place .tall 20 30 0 0 300
    update
    set s .tall.ftall3.scales.subdivisions
    $s set 4
    list [expr {$full > 600}] [winfo height .tall] [winfo class .tall.slvScrollBar] \
         [winfo exists $s] $::tall3(subdivisions) [winfo rootx .tall] [winfo rooty .tall] \
         [expr {[lindex [.tall.slvScroll yview] 1] < 0.5}]
} -result {1 300 Scrollbar 1 4 20 30 1}

test real-panel-wheel "the wheel over the panel scrolls it" -body {
    set before [lindex [.tall.slvScroll yview] 0]
    event generate .tall.ftall1 <Button-5>
    update
    expr {[lindex [.tall.slvScroll yview] 0] > $before}
} -result 1

finishTests
