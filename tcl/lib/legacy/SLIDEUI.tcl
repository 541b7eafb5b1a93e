# SLIDEUI.tcl - slideview's compatible version of the legacy SLIDE UI helpers.
#
# Older scenes `source SLIDEUI.tcl` (not a package). Conventions (spec 5.5):
#   - the panel for entity NAME is the toplevel PARENT.slf_NAME;
#   - every value is the global variable NAME_FIELD (gRoot_lod, f_wsr, ...), which
#     scene files read as {expr $NAME_FIELD};
#   - every Create* proc sets NAME_FIELD to its DEFAULT and returns the widget it
#     made, for the caller to pack (the Create*UI procs pack their own toplevel).
# Needs the SLF_ constants and MATH.tcl; both are loaded from next to this file when
# missing (the original needed them sourced first).

namespace eval ::slfui {
    # normalized when allowed (a later `cd` must not break it); a safe interpreter
    # forbids `file normalize` but its script paths are absolute tokens anyway
    variable dir [file dirname [expr {[catch {file normalize [info script]} p] ? [info script] : $p}]]
    # Legacy scales are this long, so labels and values fit.
    variable scaleLength 250
}
if {![info exists ::SLF_FULL]} { source [file join $::slfui::dir SLFCONSTS.tcl] }
if {[info commands ::DegToRad] eq ""} { source [file join $::slfui::dir MATH.tcl] }

# ---------------------------------------------------------------------------
# Paths and variables

# The toplevel (or frame) path for entity NAME under PARENT, as the legacy procs and
# real scenes spell it: PARENT.slf_NAME, or .slf_NAME under the root.
proc ::slfui::rootPath {parent name} {
    if {$parent eq "" || $parent eq "."} { return .slf_$name }
    return $parent.slf_$name
}

proc ::slfui::childPath {parent name} {
    if {$parent eq "" || $parent eq "."} { return .$name }
    return $parent.$name
}

# Widget names must start with a lower-case letter in Tk; field names need not.
proc ::slfui::widgetName {prefix field} {
    return $prefix[string map {. _ " " _} $field]
}

proc ::slfui::setDefault {var value} {
    uplevel #0 [list set $var $value]
}

# Tk draws one label per tick. The corpus passes 1 for every scale, so a
# TICKINTERVAL is kept only when it gives between 2 and 11 labels across the range:
# 1 on -90..90 would be 181 labels, 1 on 0.05..0.5 a stray "0" outside the range.
proc ::slfui::tickInterval {tick min max} {
    if {![string is double -strict $tick] || $tick <= 0} { return 0 }
    set n [expr {abs(double($max) - double($min)) / $tick}]
    if {$n > 10.0 || $n < 1.0} { return 0 }
    return $tick
}

# ---------------------------------------------------------------------------
# Scales

# CreateScale NAME PARENT THIS TEXT DEFAULT MIN MAX RESOLUTION TICKINTERVAL ORIENT
# A scale PARENT.sTHIS bound to the global NAME_THIS, which is set to DEFAULT.
proc ::slfui::LegacyCreateScale {name parent this text default min max resolution
                                 {tick 0} {orient horizontal} {command ""}} {
    foreach {what v} [list default $default minimum $min maximum $max resolution $resolution] {
        if {![string is double -strict $v]} {
            return -code error "CreateScale $name $this: $what must be a number, got \"$v\""
        }
    }
    set var ${name}_$this
    setDefault $var $default
    set path [childPath $parent [widgetName s $this]]
    # Tk 8.6 runs -command only when the scale is moved; slideview runs it once more
    # when the panel first comes up, as SLIDE's Tk did (tcl/lib/tkcompat/scale_display.tcl).
    scale $path -label $text -from $min -to $max -resolution $resolution \
        -tickinterval [tickInterval $tick $min $max] -orient $orient \
        -length $::slfui::scaleLength -showvalue 1 -variable $var -command $command
    return $path
}

# The global CreateScale picks the form by argument count, because scenes load this
# file and the slideui package (7-argument CreateScale) in either order.
proc CreateScale {args} {
    set n [llength $args]
    if {$n >= 8 && $n <= 10} { return [::slfui::LegacyCreateScale {*}$args] }
    if {$n == 7 && [info commands ::slideui::CreateScale] ne ""} {
        return [::slideui::CreateScale {*}$args]
    }
    return -code error "wrong # args: should be \"CreateScale name parent this text default\
        min max resolution tickinterval orient\""
}

# CreateScaleCmd NAME PARENT THIS TEXT DEFAULT MIN MAX RESOLUTION TICKINTERVAL ORIENT
# COMMAND: CreateScale plus a -command (Tk calls it with the new value appended).
proc CreateScaleCmd {name parent this text default min max resolution tick orient command} {
    return [::slfui::LegacyCreateScale $name $parent $this $text $default $min $max \
                $resolution $tick $orient $command]
}

# CreateDoubleScale NAME PARENT THIS1 THIS2 TEXT DEFAULT1 DEFAULT2 MIN MAX RESOLUTION
#   ?TICKINTERVAL? ?ORIENT?
# Two scales in a frame for a (low, high) pair such as left/right; they are linked
# so that NAME_THIS1 <= NAME_THIS2 always holds: moving one past the other pushes it.
proc CreateDoubleScale {name parent this1 this2 text default1 default2 min max resolution
                        {tick 0} {orient horizontal}} {
    set f [::slfui::childPath $parent [::slfui::widgetName d $this1]]
    frame $f
    label $f.l -text $text
    set s1 [::slfui::LegacyCreateScale $name $f $this1 $this1 $default1 $min $max $resolution $tick $orient]
    set s2 [::slfui::LegacyCreateScale $name $f $this2 $this2 $default2 $min $max $resolution $tick $orient]
    $s1 configure -command [list ::slfui::keepOrdered ${name}_$this1 ${name}_$this2 low]
    $s2 configure -command [list ::slfui::keepOrdered ${name}_$this1 ${name}_$this2 high]
    pack $f.l -side top -anchor w
    pack $s1 $s2 -side top -fill x
    return $f
}

proc ::slfui::keepOrdered {lowVar highVar moved value} {
    upvar #0 $lowVar low $highVar high
    if {$low > $high} {
        if {$moved eq "low"} { set high $low } else { set low $high }
    }
}

# ---------------------------------------------------------------------------
# Radio button frames

# CreateSLIDEEnumList NAMES -> {{NAME value} ...} from the globals of those names.
proc CreateSLIDEEnumList {names} {
    set out {}
    foreach n $names {
        if {![info exists ::$n]} {
            return -code error "CreateSLIDEEnumList: $n is not a defined SLF constant"
        }
        lappend out [list $n [set ::$n]]
    }
    return $out
}

# CreateRadioButtonFrame NAME PARENT THIS TEXT DEFAULT ENUMLIST
# A frame PARENT.rTHIS with a label and one radio button per {LABEL value} pair of
# ENUMLIST (a plain SLF_ name is also accepted), bound to NAME_THIS = DEFAULT.
proc CreateRadioButtonFrame {name parent this text default enumList} {
    set var ${name}_$this
    ::slfui::setDefault $var $default
    set f [::slfui::childPath $parent [::slfui::widgetName r $this]]
    frame $f -relief groove -borderwidth 2
    label $f.l -text $text
    pack $f.l -side top -anchor w
    set i 0
    foreach e $enumList {
        if {[llength $e] == 1} { set e [lindex [CreateSLIDEEnumList [list $e]] 0] }
        lassign $e label value
        radiobutton $f.b$i -text $label -variable $var -value $value -anchor w
        pack $f.b$i -side top -anchor w
        incr i
    }
    return $f
}

proc CreateLODFrame {name parent} {
    return [CreateRadioButtonFrame $name $parent lod "Level of Detail" $::SLF_FULL \
                [CreateSLIDEEnumList {SLF_OFF SLF_BOUND SLF_EDGES SLF_FULL}]]
}
proc CreateShadingFrame {name parent} {
    return [CreateRadioButtonFrame $name $parent shading "Shading" $::SLF_INHERIT \
                [CreateSLIDEEnumList {SLF_INHERIT SLF_WIRE SLF_FLAT SLF_GOURAUD SLF_PHONG}]]
}
proc CreateSolidFrame {name parent} {
    return [CreateRadioButtonFrame $name $parent solid "Solid" $::SLF_SOLID \
                [CreateSLIDEEnumList {SLF_SOLID SLF_HOLLOW}]]
}
proc CreateProjectionFrame {name parent} {
    return [CreateRadioButtonFrame $name $parent projection "Projection" $::SLF_PERSPECTIVE \
                [CreateSLIDEEnumList {SLF_PARALLEL SLF_PERSPECTIVE}]]
}
proc CreateLightTypeFrame {name parent} {
    return [CreateRadioButtonFrame $name $parent type "Light Type" $::SLF_AMBIENT \
                [CreateSLIDEEnumList {SLF_AMBIENT SLF_DIRECTIONAL SLF_POINT SLF_SPOT}]]
}

# ---------------------------------------------------------------------------
# Colours

# CreateRGBColorUI NAME PARENT THIS ?TEXT?
# Three scales (0..1) for NAME_THIS_r, _g, _b in a frame; each starts at 0.5 unless
# already set. Returns the frame.
proc CreateRGBColorUI {name parent this {text ""}} {
    if {$text eq ""} { set text $this }
    set f [::slfui::childPath $parent [::slfui::widgetName c $this]]
    frame $f
    label $f.l -text $text
    pack $f.l -side top -anchor w
    foreach c {r g b} {
        set var ${name}_${this}_$c
        set init [expr {[info exists ::$var] ? [set ::$var] : 0.5}]
        pack [::slfui::LegacyCreateScale $name $f ${this}_$c $c $init 0 1 0.01 0 horizontal] \
            -side top -fill x
    }
    return $f
}

# CreateRGBColorButton NAME PARENT THIS ?TEXT?
# A button that opens (or raises) a toplevel with the RGB scales of NAME_THIS_r/g/b.
# The variables are set (0.5 each) at once, so scenes can read them before the
# colour panel is ever opened. Returns the button.
proc CreateRGBColorButton {name parent this {text ""}} {
    if {$text eq ""} { set text $this }
    foreach c {r g b} {
        if {![info exists ::${name}_${this}_$c]} { set ::${name}_${this}_$c 0.5 }
    }
    set b [::slfui::childPath $parent [::slfui::widgetName b $this]]
    button $b -text $text -command [list ::slfui::openColorPanel $name $parent $this $text]
    return $b
}

proc ::slfui::openColorPanel {name parent this text} {
    set top [rootPath $parent ${name}_$this]
    if {[winfo exists $top]} { raise $top; return $top }
    toplevel $top
    wm title $top "$name $text"
    pack [CreateRGBColorUI $name $top $this $text] -side top -fill x
    return $top
}

# ---------------------------------------------------------------------------
# Entity panels: each makes the toplevel PARENT.slf_NAME and returns it.

proc ::slfui::panel {parent name} {
    set root [rootPath $parent $name]
    if {![winfo exists $root]} {
        toplevel $root
        wm title $root $name
    }
    return $root
}

# CreateObjectUI PARENT NAME: lod, shading, solid.
proc CreateObjectUI {parent name} {
    set root [::slfui::panel $parent $name]
    pack [CreateLODFrame $name $root] [CreateShadingFrame $name $root] \
        [CreateSolidFrame $name $root] -side left -fill y
    return $root
}

# CreateGroupUI PARENT NAME: lod, shading.
proc CreateGroupUI {parent name} {
    set root [::slfui::panel $parent $name]
    pack [CreateLODFrame $name $root] [CreateShadingFrame $name $root] -side left -fill y
    return $root
}

# CreateInstanceUI PARENT NAME: lod, shading.
proc CreateInstanceUI {parent name} {
    return [CreateGroupUI $parent $name]
}

# CreateCameraUI PARENT NAME: projection and the frustum as three linked pairs:
# left/right and bottom/top in [-10, 10] (defaults -0.5/0.5), back/front in
# [-10, -0.01] (defaults -2/-0.01).
proc CreateCameraUI {parent name} {
    set root [::slfui::panel $parent $name]
    set f [frame $root.scales]
    pack [CreateDoubleScale $name $f left right "left / right" -0.5 0.5 -10 10 0.01] \
        [CreateDoubleScale $name $f bottom top "bottom / top" -0.5 0.5 -10 10 0.01] \
        [CreateDoubleScale $name $f back front "back / front" -2 -0.01 -10 -0.01 0.01] \
        -side top -fill x
    pack [CreateProjectionFrame $name $root] -side left -fill y
    pack $f -side left -fill both -expand 1
    return $root
}

# CreateLightUI PARENT NAME: type, color (NAME_color_r/g/b), dead distance d0
# (0.01..10, 0.1), fall off n1 (1..100, 1), angular fall off n2 (1..100, 1).
proc CreateLightUI {parent name} {
    set root [::slfui::panel $parent $name]
    set f [frame $root.scales]
    pack [CreateRGBColorButton $name $f color "Color"] -side top -anchor w
    pack [::slfui::LegacyCreateScale $name $f d0 "Dead Distance" 0.1 0.01 10 0.01 0 horizontal] \
        [::slfui::LegacyCreateScale $name $f n1 "Fall Off" 1 1 100 1 0 horizontal] \
        [::slfui::LegacyCreateScale $name $f n2 "Angular Fall Off" 1 1 100 1 0 horizontal] \
        -side top -fill x
    pack [CreateLightTypeFrame $name $root] -side left -fill y
    pack $f -side left -fill both -expand 1
    return $root
}

# CreateSurfaceUI PARENT NAME: color (NAME_color_r/g/b), kAmb kDiff kSpec (0..1,
# default 1), nPhong (1..100, default 1) and f (metallic; 1..100 as in the original,
# default 1).
proc CreateSurfaceUI {parent name} {
    set root [::slfui::panel $parent $name]
    pack [CreateRGBColorUI $name $root color "Color"] -side top -fill x
    pack [::slfui::LegacyCreateScale $name $root kAmb "Ambient" 1.0 0 1 0.01 0 horizontal] \
        [::slfui::LegacyCreateScale $name $root kDiff "Diffuse" 1.0 0 1 0.01 0 horizontal] \
        [::slfui::LegacyCreateScale $name $root kSpec "Specular" 1.0 0 1 0.01 0 horizontal] \
        [::slfui::LegacyCreateScale $name $root nPhong "Phong Exponent" 1 1 100 1 0 horizontal] \
        [::slfui::LegacyCreateScale $name $root f "Metallic" 1 1 100 1 0 horizontal] \
        -side top -fill x
    return $root
}
