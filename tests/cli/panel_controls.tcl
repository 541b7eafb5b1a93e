# --script for test_panel_controls.sh: operate every control of the panel
# .slfWindow.panel.foP, one at a time, as a user would (radio and check buttons by
# `invoke`, scales by ::slideui::DragScale), and after each write the picture
# (slide screenshot) and the result's counts (slide stats nP) to $SLV_PANEL_OUT:
#   default.png/.txt        the scene as it starts
#   N.png/.txt              after control N moved away from its start
#   again.png/.txt          after every control was put back (must equal default)
# and controls.txt, one line per control: N FIELD VALUE (what was chosen).
# The controls are found in the widget tree, so a control the panel gains is tested too.
set out $env(SLV_PANEL_OUT)
set panel .slfWindow.panel.foP

# The result's own numbers: counters of work done (topology_builds, eval_ms, ...) are
# left out, as they change whenever anything is evaluated again.
proc snap {tag} {
    global out
    slide frames 1
    slide screenshot [file join $out $tag.png]
    set f [open [file join $out $tag.txt] w]
    if {![catch {slide stats nP} st]} {
        # Real numbers to 9 digits: a different algorithm may sum an area in another order.
        foreach k {vertices edges facets boundary_edges genus bbox area monotone_pieces self_intersections} {
            if {[dict exists $st $k]} { puts $f "$k [lmap x [concat {*}[dict get $st $k]] {format %.9g $x}]" }
        }
    }
    close $f
    # The work an algorithm did (terrain: Delaunay flips and point-location steps).
    set f [open [file join $out $tag.work] w]
    if {![catch {slide stats nP} st]} {
        foreach k {delaunay_flips delaunay_walk_steps} {
            if {[dict exists $st $k]} { puts $f "$k [dict get $st $k]" }
        }
    }
    close $f
}

proc controls {w} {
    set found {}
    foreach c [winfo children $w] {
        switch -- [winfo class $c] {
            Radiobutton - Checkbutton - Scale { lappend found $c }
            default { lappend found {*}[controls $c] }
        }
    }
    return $found
}

# The field a control edits: the element of oP its -variable names.
proc fieldOf {w} {
    regexp {^oP\((.*)\)$} [$w cget -variable] -> field
    return $field
}

snap default
set list [open [file join $out controls.txt] w]
set n 0
foreach w [controls $panel] {
    set var [$w cget -variable]
    set start [set ::$var]
    switch -- [winfo class $w] {
        Radiobutton {
            set value [$w cget -value]
            if {$value == $start} continue   ;# the button already chosen
            $w invoke
        }
        Checkbutton { $w invoke }
        Scale {
            # To the far end (the nearer one when the start is already at the far end).
            set value [$w cget -to]
            if {$value == $start} { set value [$w cget -from] }
            ::slideui::DragScale $w $value
        }
    }
    incr n
    puts $list "$n [fieldOf $w] [set ::$var]"
    snap $n
    set ::$var $start
}
close $list
snap again
exit 0
