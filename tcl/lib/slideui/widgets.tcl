# widgets.tcl - the widget helpers slideui panels are made of.
#
# Classic Tk widgets only (not ttk): a classic `scale -resolution 1` yields integers,
# which integer fields such as `subdivisions` need; ttk::scale yields fractions.

namespace eval ::slideui {
    # Width in pixels of every scale, so all panels line up and labels fit.
    variable scaleLength 260
}

# slideui's CreateScale PARENT WIDGET VARNAME LABEL MIN MAX RESOLUTION
#   creates the horizontal scale PARENT.WIDGET bound to the global VARNAME (which may
#   be an array element such as param(x)), labelled LABEL, and returns its path for
#   the caller to pack. When VARNAME is unset it starts at MIN (Tk's rule).
#
# The legacy SLIDEUI.tcl has a CreateScale of its own with ten arguments
# (NAME PARENT THIS TEXT DEFAULT MIN MAX RESOLUTION TICKINTERVAL ORIENT), and real
# scenes load both files, in either order. So whichever file is loaded last, the
# global CreateScale chooses by argument count: 7 is this form, 8 to 10 the legacy one.
proc ::slideui::CreateScale {parent widget varName label min max resolution} {
    foreach {what v} [list minimum $min maximum $max resolution $resolution] {
        if {![string is double -strict $v]} {
            return -code error "CreateScale: $what must be a number, got \"$v\""
        }
    }
    set path [::slideui::childPath $parent $widget]
    scale $path -label $label -from $min -to $max -resolution $resolution \
        -orient horizontal -length $::slideui::scaleLength -showvalue 1 \
        -variable $varName
    return $path
}

proc CreateScale {args} {
    set n [llength $args]
    if {$n == 7} {
        return [::slideui::CreateScale {*}$args]
    }
    if {$n >= 8 && $n <= 10 && [info commands ::slfui::LegacyCreateScale] ne ""} {
        return [::slfui::LegacyCreateScale {*}$args]
    }
    return -code error "wrong # args: should be \"CreateScale parent widget varName label min max resolution\"\
        (slideui) or \"CreateScale name parent this text default min max resolution tickinterval orient\"\
        (SLIDEUI.tcl, source it first)"
}

# PARENT.NAME, or NAME under the root when PARENT is "." or empty.
proc ::slideui::childPath {parent name} {
    if {$parent eq "" || $parent eq "."} { return .$name }
    return $parent.$name
}

# The value of the global SLF_ constant NAME (an error naming it if it is missing).
proc ::slideui::constValue {name} {
    if {![info exists ::$name]} {
        return -code error "slideui: the SLF constant $name is not defined"
    }
    return [set ::$name]
}

# A labelled frame of radio buttons, one per SLF_ name in NAMES, each storing the
# constant's number into the global VARNAME. Returns the frame. The buttons show short
# labels (shortLabels: "catmull clark", not SLF_SUBDIVISION_CATMULL_CLARK) and fill
# columns of at most radioRows buttons, so that a family of six long names stays a
# compact block and the panel fits beside the GL window on a 1366x768 screen.
# radioConst(PATH) keeps the full SLF_ name of each button for scripts and tests.
namespace eval ::slideui {
    variable radioRows 4
    variable radioConst
    array set radioConst {}
}
proc ::slideui::RadioFrame {parent widget varName label names} {
    variable radioRows
    variable radioConst
    set path [childPath $parent $widget]
    labelframe $path -text $label -padx 2 -pady 2
    set rows [rowsFor [llength $names]]
    set i 0
    foreach name $names text [shortLabels $names] {
        radiobutton $path.r$i -text $text -variable $varName \
            -value [constValue $name] -anchor w
        set radioConst($path.r$i) $name
        grid $path.r$i -row [expr {$i % $rows}] -column [expr {$i / $rows}] -sticky w
        incr i
    }
    return $path
}

# Rows of a radio group of N buttons: columns of at most radioRows, balanced (7 names
# make 4 + 3, not 4 + 4 + ... ), and a group of up to radioRows + 1 stays one column
# (five shadings are easier to read stacked than as 3 + 2).
proc ::slideui::rowsFor {n} {
    variable radioRows
    if {$n <= $radioRows + 1} { return [expr {max($n, 1)}] }
    set cols [expr {($n + $radioRows - 1) / $radioRows}]
    return [expr {($n + $cols - 1) / $cols}]
}

# NAMES without the prefix they share up to an underscore and without SLF_, in lower
# case with spaces: {SLF_VORONOI_OFF SLF_VORONOI_CONES} -> {off cones}. A single name
# or names sharing only SLF_ lose just that.
proc ::slideui::shortLabels {names} {
    set prefix [lindex $names 0]
    foreach n $names {
        while {[string first $prefix $n] != 0} { set prefix [string range $prefix 0 end-1] }
    }
    # Cut back to the last underscore, so a shared partial word stays (DELAUNAY_DIVIDE
    # and DELAUNAY_DIRECT keep DIVIDE and DIRECT whole).
    set cut [string last _ $prefix]
    if {[llength $names] < 2 || $cut < 0} {
        set cut [expr {[string match SLF_* [lindex $names 0]] ? 3 : -1}]
    }
    set out {}
    foreach n $names {
        set s [string range $n [expr {$cut + 1}] end]
        if {$s eq ""} { set s $n }
        lappend out [string map {_ { }} [string tolower $s]]
    }
    return $out
}

# The width in pixels a widget showing TEXT in the default font asks for, plus EXTRA
# (indicator, padding). Under the stand-ins, which measure nothing, 7 px a character.
proc ::slideui::textWidth {text extra} {
    if {[catch {font measure TkDefaultFont $text} w] || ![string is integer -strict $w]} {
        set w [expr {7 * [string length $text]}]
    }
    return [expr {$w + $extra}]
}

# The width a RadioFrame of NAMES labelled LABEL asks for (computed, not measured, so
# that the panel can be laid out before Tk has drawn anything).
proc ::slideui::radioFrameWidth {label names} {
    set rows [rowsFor [llength $names]]
    set labels [shortLabels $names]
    set w 12
    for {set c 0} {$c * $rows < [llength $labels]} {incr c} {
        set widest 0
        foreach t [lrange $labels [expr {$c * $rows}] [expr {($c + 1) * $rows - 1}]] {
            set widest [expr {max($widest, [textWidth $t 28])}]
        }
        incr w $widest
    }
    return [expr {max($w, [textWidth $label 24])}]
}

# A check button for an on/off field: SLF_ON when checked, SLF_OFF when not.
proc ::slideui::CheckButton {parent widget varName label} {
    set path [childPath $parent $widget]
    checkbutton $path -text $label -variable $varName \
        -onvalue [constValue SLF_ON] -offvalue [constValue SLF_OFF] -anchor w
    return $path
}

# ::slideui::DragScale SCALE VALUE
# Move SCALE to VALUE as a user would: press on the slider, drag in two motions,
# release, all with `event generate` (under real Tk the scale must be on screen:
# call `update` first). Works the same under the Tk stand-ins. For --script files
# and GUI tests; returns the scale's value afterwards.
proc ::slideui::DragScale {scale value} {
    lassign [$scale coords [$scale get]] x0 y0
    lassign [$scale coords $value] x1 y1
    set xm [expr {($x0 + $x1) / 2}]
    set ym [expr {($y0 + $y1) / 2}]
    event generate $scale <Enter> -x $x0 -y $y0
    event generate $scale <ButtonPress-1> -x $x0 -y $y0
    event generate $scale <B1-Motion> -x $xm -y $ym
    event generate $scale <B1-Motion> -x $x1 -y $y1
    event generate $scale <ButtonRelease-1> -x $x1 -y $y1
    return [$scale get]
}

# CreateSLIDEEnumList NAMES -> {{NAME value} ...}: the legacy SLIDEUI.tcl proc, also
# here so slideui-only scenes can build radio lists (the same definition either way).
if {[info commands ::CreateSLIDEEnumList] eq ""} {
    proc ::CreateSLIDEEnumList {names} {
        set out {}
        foreach n $names {
            if {![info exists ::$n]} {
                return -code error "CreateSLIDEEnumList: $n is not a defined SLF constant"
            }
            lappend out [list $n [set ::$n]]
        }
        return $out
    }
}
