# panel_layout.tcl - what slideview's window placement (app/main/window_placement.cpp)
# asks of Tk: the scene's panel toplevels and their sizes, and moving them.
#
#   ::slv::panels::sizes
#       -> {PATH REQWIDTH REQHEIGHT ...} for every toplevel that is not withdrawn (the
#          viewer's own .slfWindow and the root "." are), in creation order. Runs
#          `update idletasks` first, so the sizes are those Tk will give the windows.
#   ::slv::panels::titles SCENE
#       gives every shown toplevel that still has Tk's default title (its own name,
#       `ui`) the title "SCENE: NAME", so that panels say which scene they belong to.
#   ::slv::panels::place PATH X Y LEFT TOP ?HEIGHT?
#       moves PATH so that its client area's top-left corner is at X,Y on the screen,
#       LEFT and TOP being the width of the window manager's frame left of and above
#       the client (0 without a manager; the viewer knows them from its GL window: a
#       Tk window just mapped may not be framed yet, so it cannot measure its own).
#       With HEIGHT smaller than the panel asks for, the panel's content goes into a
#       canvas with a vertical scroll bar (the mouse wheel scrolls it too) and the
#       toplevel is HEIGHT pixels high. Widget paths and variables do not change.
#
# Needs real Tk (the stand-ins have no screen); loaded after Tk by tcl/session.cpp.

namespace eval ::slv::panels {}

proc ::slv::panels::toplevels {{w .}} {
    set out {}
    foreach c [winfo children $w] {
        # Any class of toplevel (`toplevel .x -class Dialog`), but not menus, which
        # are toplevels to Tk and not windows the manager places.
        if {[winfo toplevel $c] eq $c && [winfo class $c] ne "Menu"} { lappend out $c }
        lappend out {*}[toplevels $c]
    }
    return $out
}

proc ::slv::panels::sizes {} {
    update idletasks
    set out {}
    foreach t [toplevels] {
        if {[catch {wm state $t} state] || $state ne "normal"} { continue }
        lappend out $t [winfo reqwidth $t] [winfo reqheight $t]
    }
    return $out
}

proc ::slv::panels::titles {scene} {
    foreach t [toplevels] {
        if {[catch {wm state $t} state] || $state ne "normal"} { continue }
        if {[wm title $t] eq [winfo name $t]} { wm title $t "$scene: [winfo name $t]" }
    }
}

proc ::slv::panels::place {top x y left topd {height ""}} {
    if {$height ne "" && $height < [winfo reqheight $top]} { scrolling $top $height }
    # `wm geometry +X+Y` places the window manager's frame, not the client area (Tk
    # asks for NorthWest gravity): take the decorations off.
    wm geometry $top +[expr {$x - $left}]+[expr {$y - $topd}]
}

# Puts the packed content of TOP into a canvas HEIGHT pixels high with a scroll bar.
# The content widgets stay where they are in the widget tree (a canvas may show any
# descendant of its parent as a window item), stacked in their packing order.
proc ::slv::panels::scrolling {top height} {
    set c $top.slvScroll
    if {[winfo exists $c]} {
        $c configure -height $height
        wm geometry $top {}
        return
    }
    set kids [pack slaves $top]
    if {![llength $kids]} { return }
    set sb $top.slvScrollBar
    canvas $c -highlightthickness 0 -borderwidth 0 -yscrollcommand [list $sb set]
    scrollbar $sb -orient vertical -command [list $c yview]
    set y 0
    set width 0
    foreach k $kids {
        set kw [winfo reqwidth $k]
        set kh [winfo reqheight $k]
        pack forget $k
        $c create window 0 $y -window $k -anchor nw
        # The canvas was made after K: without this it would hide K (stacking order).
        raise $k
        incr y $kh
        set width [expr {max($width, $kw)}]
    }
    $c configure -width $width -height $height -scrollregion [list 0 0 $width $y] \
        -yscrollincrement 20
    pack $sb -side right -fill y
    pack $c -side left -fill both -expand 1
    # The wheel anywhere over the panel (every widget in TOP has TOP among its bindtags).
    bind $top <Button-4> [list $c yview scroll -3 units]
    bind $top <Button-5> [list $c yview scroll 3 units]
    bind $top <MouseWheel> [list apply {{c d} { $c yview scroll [expr {$d > 0 ? -3 : 3}] units }} $c %D]
}
