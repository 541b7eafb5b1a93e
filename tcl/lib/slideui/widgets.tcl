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
# constant's number into the global VARNAME. Returns the frame.
proc ::slideui::RadioFrame {parent widget varName label names} {
    set path [childPath $parent $widget]
    labelframe $path -text $label -padx 2 -pady 2
    set i 0
    foreach name $names {
        radiobutton $path.r$i -text $name -variable $varName \
            -value [constValue $name] -anchor w
        pack $path.r$i -side top -anchor w
        incr i
    }
    return $path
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
