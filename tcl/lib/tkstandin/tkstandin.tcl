# tkstandin.tcl - inert stand-ins for Tk's commands, for runs without a display.
#
# slideview loads this file instead of Tk when Tk_Init fails (no DISPLAY: a server,
# CI, `--headless`). Scenes still build their panels in tclinit, so every Tk command
# a scene may call must exist and accept its arguments. The stand-ins draw nothing,
# but they keep what matters to the scene:
#   - each widget is a command named by its path (Tk's rules: the parent must exist,
#     the name must not start with an upper-case letter, no duplicates);
#   - widget options are stored, so `configure`/`cget` return what was set;
#   - the variables widgets are bound to behave as under Tk: a scale's -variable
#     gets its initial value (the -from value when unset), `$scale set v` rounds to
#     -resolution, clamps to the range, writes the variable and runs -command; radio
#     and check buttons select/deselect/toggle/invoke through -variable/-value and
#     -onvalue/-offvalue; entries keep their text in -textvariable;
#   - bindings are stored, and `event generate W <<Virtual>>` or `<Key>`... runs the
#     script bound to that exact sequence on W (with %W substituted), so test scripts
#     can drive a panel without a display.
# Nothing here blocks: tkwait returns at once, tk_messageBox returns its -default
# (or "ok"), file dialogs return "". Tcl's own `update` and `vwait` are left alone.
#
# The toplevels `.slfWindow` and `.slfWINDOW` (spec 11.5) are created, withdrawn, when
# this file is loaded, like the root window ".".

namespace eval ::tkstandin {
    # path -> class name (Frame, Scale, ...). "." always exists.
    variable class
    array set class {}
    # options($path,-name) -> value
    variable options
    array set options {}
    # bindings($tag,$sequence) -> script
    variable bindings
    array set bindings {}
    # manager($path) -> pack|grid|place
    variable manager
    array set manager {}
    # per-widget extra state (entry text, listbox items, canvas ids, menu entries, ...)
    variable state
    array set state {}
    variable wm
    array set wm {}
    variable counter 0

    # Defaults of the options whose value the stand-ins use (or that scenes read
    # back with cget). Other options are accepted and stored as given.
    variable defaults
    array set defaults {
        Toplevel    {-background #d9d9d9 -width 0 -height 0 -relief flat -borderwidth 0 -menu {} -class Toplevel}
        Frame       {-background #d9d9d9 -width 0 -height 0 -relief flat -borderwidth 0 -class Frame}
        Labelframe  {-background #d9d9d9 -text {} -width 0 -height 0 -relief groove -borderwidth 2}
        Label       {-text {} -textvariable {} -image {} -anchor center -justify center -width 0 -relief flat -font TkDefaultFont}
        Message     {-text {} -textvariable {} -width 0 -aspect 150}
        Button      {-text {} -textvariable {} -command {} -state normal -image {} -width 0 -relief raised}
        Checkbutton {-text {} -textvariable {} -command {} -state normal -variable {} -onvalue 1 -offvalue 0 -indicatoron 1 -anchor center}
        Radiobutton {-text {} -textvariable {} -command {} -state normal -variable selectedButton -value {} -indicatoron 1 -anchor center}
        Scale       {-from 0 -to 100 -resolution 1 -variable {} -command {} -orient vertical -label {} -length 100 -showvalue 1 -tickinterval 0 -digits 0 -bigincrement 0 -state normal -sliderlength 30 -width 15}
        Entry       {-textvariable {} -width 20 -state normal -show {} -validate none -validatecommand {} -justify left}
        Spinbox     {-textvariable {} -from 0 -to 0 -increment 1 -values {} -width 20 -state normal -command {}}
        Listbox     {-listvariable {} -height 10 -width 20 -selectmode browse -state normal}
        Text        {-width 80 -height 24 -state normal -wrap char}
        Canvas      {-width 10c -height 7c -background #d9d9d9 -scrollregion {}}
        Scrollbar   {-orient vertical -command {}}
        Menu        {-tearoff 1 -title {} -type normal}
        Menubutton  {-text {} -menu {} -textvariable {} -direction below}
        Panedwindow {-orient horizontal}
        TFrame      {-width 0 -height 0 -padding {}}
        TLabelframe {-text {} -padding {}}
        TLabel      {-text {} -textvariable {} -image {}}
        TButton     {-text {} -textvariable {} -command {} -state normal}
        TCheckbutton {-text {} -textvariable {} -command {} -variable {} -onvalue 1 -offvalue 0}
        TRadiobutton {-text {} -textvariable {} -command {} -variable {} -value {}}
        TEntry      {-textvariable {} -width 20 -state normal -show {}}
        TCombobox   {-textvariable {} -values {} -width 20 -state normal}
        TSpinbox    {-textvariable {} -from 0 -to 0 -increment 1 -values {} -command {}}
        TScale      {-from 0 -to 1 -value 0 -variable {} -command {} -orient horizontal -length 100}
        TProgressbar {-value 0 -maximum 100 -variable {} -mode determinate -orient horizontal}
        TScrollbar  {-orient vertical -command {}}
        TSeparator  {-orient horizontal}
        TNotebook   {-width 0 -height 0 -padding {}}
        TPanedwindow {-orient vertical}
        TMenubutton {-text {} -menu {} -textvariable {}}
        Treeview    {-columns {} -show {tree headings} -selectmode extended -height 10}
        TSizegrip   {}
    }
}

# ---------------------------------------------------------------------------
# Paths

proc ::tkstandin::exists {path} {
    variable class
    return [info exists class($path)]
}

proc ::tkstandin::parentOf {path} {
    set i [string last . $path]
    if {$i <= 0} { return . }
    return [string range $path 0 [expr {$i - 1}]]
}

# Children in creation order, as Tk lists them.
proc ::tkstandin::children {path} {
    variable class
    variable serial
    set out {}
    foreach p [array names class] {
        if {$p ne "." && $p ne $path && [parentOf $p] eq $path} { lappend out [list $serial($p) $p] }
    }
    return [lmap e [lsort -integer -index 0 $out] {lindex $e 1}]
}

# The error messages are Tk's, so scripts that catch them see the same text.
proc ::tkstandin::checkNewPath {path} {
    if {[string index $path 0] ne "." || $path eq "." || [string match *..* $path]
            || [string index $path end] eq "."} {
        return -code error "bad window path name \"$path\""
    }
    set parent [parentOf $path]
    if {![exists $parent]} {
        # Tk names the missing parent
        return -code error "bad window path name \"$parent\""
    }
    if {[exists $path]} {
        set name [string range $path [expr {[string last . $path] + 1}] end]
        return -code error "window name \"$name\" already exists in parent"
    }
    set name [string range $path [expr {[string last . $path] + 1}] end]
    if {[string is upper [string index $name 0]]} {
        return -code error "window name starts with an upper-case letter: \"$name\""
    }
}

proc ::tkstandin::checkPath {path} {
    if {![exists $path]} {
        return -code error "bad window path name \"$path\""
    }
}

# ---------------------------------------------------------------------------
# Options

# Expand an abbreviated option name (Tk accepts unique prefixes: -var, -textvar).
proc ::tkstandin::resolveOption {path opt} {
    variable class
    variable defaults
    variable options
    if {[info exists options($path,$opt)]} { return $opt }
    set known {}
    if {[info exists defaults($class($path))]} {
        foreach {k v} $defaults($class($path)) { lappend known $k }
    }
    foreach k [array names options $path,-*] {
        lappend known [string range $k [string length $path,] end]
    }
    set matches [lsort -unique [lsearch -all -inline -glob $known ${opt}*]]
    if {[llength $matches] == 1} { return [lindex $matches 0] }
    return $opt
}

proc ::tkstandin::setOptions {path arglist} {
    variable options
    if {[llength $arglist] % 2} {
        return -code error "value for \"[lindex $arglist end]\" missing"
    }
    set changed {}
    foreach {opt value} $arglist {
        if {[string index $opt 0] ne "-"} {
            return -code error "unknown option \"$opt\""
        }
        set opt [resolveOption $path $opt]
        set options($path,$opt) $value
        lappend changed $opt
    }
    return $changed
}

proc ::tkstandin::cget {path opt} {
    variable options
    set opt [resolveOption $path $opt]
    if {![info exists options($path,$opt)]} {
        return -code error "unknown option \"$opt\""
    }
    return $options($path,$opt)
}

proc ::tkstandin::configure {path arglist} {
    variable options
    if {[llength $arglist] == 0} {
        set out {}
        foreach k [lsort [array names options $path,-*]] {
            set opt [string range $k [string length $path,] end]
            lappend out [list $opt [string range $opt 1 end] {} {} $options($k)]
        }
        return $out
    }
    if {[llength $arglist] == 1} {
        set opt [resolveOption $path [lindex $arglist 0]]
        if {![info exists options($path,$opt)]} {
            return -code error "unknown option \"$opt\""
        }
        return [list $opt [string range $opt 1 end] {} {} $options($path,$opt)]
    }
    set changed [setOptions $path $arglist]
    afterConfigure $path $changed
    return {}
}

# ---------------------------------------------------------------------------
# Bound variables (all are global, as in Tk)

proc ::tkstandin::varExists {name} {
    if {$name eq ""} { return 0 }
    return [uplevel #0 [list info exists $name]]
}
proc ::tkstandin::varGet {name} {
    return [uplevel #0 [list set $name]]
}
proc ::tkstandin::varSet {name value} {
    uplevel #0 [list set $name $value]
}

# Run a widget's -command at global level, like Tk does.
proc ::tkstandin::runCommand {cmd args} {
    if {$cmd eq ""} { return "" }
    return [uplevel #0 [concat $cmd $args]]
}

# What Tk does when a widget gets (or changes) a bound variable.
proc ::tkstandin::afterConfigure {path changed} {
    variable class
    variable options
    variable state
    switch -- $class($path) {
        Scale {
            if {"-variable" in $changed || "-from" in $changed || "-to" in $changed
                    || "-resolution" in $changed} {
                set var $options($path,-variable)
                if {[varExists $var]} {
                    set v [varGet $var]
                    if {[string is double -strict $v]} {
                        set fv [scaleFormat $path [scaleRound $path $v]]
                        if {$fv != $v} { varSet $var $fv }
                    }
                } elseif {$var ne ""} {
                    varSet $var [scaleFormat $path [scaleRound $path $options($path,-from)]]
                }
            }
        }
        TScale - TProgressbar {
            if {"-variable" in $changed} {
                set var $options($path,-variable)
                if {$var ne "" && ![varExists $var]} {
                    varSet $var $options($path,-value)
                }
            }
        }
        Checkbutton - TCheckbutton {
            if {$options($path,-variable) eq ""} {
                set options($path,-variable) [string range $path [expr {[string last . $path] + 1}] end]
            }
            set var $options($path,-variable)
            if {![varExists $var]} { varSet $var $options($path,-offvalue) }
        }
        Radiobutton - TRadiobutton {
            set var $options($path,-variable)
            if {$var ne "" && ![varExists $var]} { varSet $var "" }
        }
        Entry - TEntry - TCombobox - Spinbox - TSpinbox {
            set var $options($path,-textvariable)
            if {$var ne "" && ![varExists $var]} { varSet $var "" }
        }
    }
}

# ---------------------------------------------------------------------------
# Scale arithmetic: Tk rounds to a multiple of -resolution, clamps to [from, to]
# (either order) and formats with as many decimals as the resolution has.

proc ::tkstandin::scaleRound {path value} {
    variable options
    set res $options($path,-resolution)
    set from $options($path,-from)
    set to $options($path,-to)
    set v [expr {double($value)}]
    if {$res > 0} {
        set v [expr {round($v / $res) * double($res)}]
    }
    set lo [expr {min($from, $to)}]
    set hi [expr {max($from, $to)}]
    if {$v < $lo} { set v $lo }
    if {$v > $hi} { set v $hi }
    return $v
}

proc ::tkstandin::scaleFormat {path value} {
    variable options
    set res $options($path,-resolution)
    if {$res > 0 && $res == round($res)} {
        return [expr {wide(round($value))}]
    }
    set decimals 6
    if {$res > 0} {
        set decimals [expr {max(0, int(ceil(-log10($res) - 1e-9)))}]
    }
    return [format %.${decimals}f $value]
}

# ---------------------------------------------------------------------------
# Widget creation and the widget command

proc ::tkstandin::create {cls path arglist} {
    variable class
    variable options
    variable defaults
    variable serial
    variable counter
    checkNewPath $path
    set class($path) $cls
    set serial($path) [incr counter]
    if {[info exists defaults($cls)]} {
        foreach {k v} $defaults($cls) { set options($path,$k) $v }
    }
    if {[catch {setOptions $path $arglist} msg]} {
        forget $path
        return -code error $msg
    }
    interp alias {} $path {} ::tkstandin::widget $path
    afterConfigure $path [lmap {k v} [concat [expr {[info exists defaults($cls)] ? $defaults($cls) : {}}] $arglist] {set k}]
    return $path
}

# Remove one path's records (not its children).
proc ::tkstandin::forget {path} {
    variable class
    variable options
    variable manager
    variable state
    variable bindings
    variable serial
    unset -nocomplain class($path) manager($path) serial($path)
    array unset options $path,*
    array unset state $path,*
    array unset bindings $path,*
}

proc ::tkstandin::widget {path sub args} {
    variable class
    variable options
    variable state
    set cls $class($path)
    switch -- $sub {
        configure { return [configure $path $args] }
        cget {
            if {[llength $args] != 1} {
                return -code error "wrong # args: should be \"$path cget option\""
            }
            return [cget $path [lindex $args 0]]
        }
    }
    switch -- $cls {
        Scale       { return [scaleCmd $path $sub $args] }
        TScale      { return [ttkScaleCmd $path $sub $args] }
        Checkbutton - TCheckbutton { return [checkCmd $path $sub $args] }
        Radiobutton - TRadiobutton { return [radioCmd $path $sub $args] }
        Button - TButton {
            if {$sub eq "invoke"} {
                if {[cget $path -state] eq "disabled"} { return "" }
                return [runCommand [cget $path -command]]
            }
            return ""
        }
        Entry - TEntry - TCombobox - Spinbox - TSpinbox { return [entryCmd $path $sub $args] }
        Listbox     { return [listboxCmd $path $sub $args] }
        Canvas      { return [canvasCmd $path $sub $args] }
        Menu        { return [menuCmd $path $sub $args] }
        Text        { return [textCmd $path $sub $args] }
        TNotebook   {
            switch -- $sub {
                add    { lappend state($path,tabs) [lindex $args 0]; return "" }
                tabs   { return [expr {[info exists state($path,tabs)] ? $state($path,tabs) : {}}] }
                select {
                    if {[llength $args]} { set state($path,current) [lindex $args 0]; return "" }
                    return [expr {[info exists state($path,current)] ? $state($path,current) : {}}]
                }
                default { return "" }
            }
        }
        TProgressbar {
            switch -- $sub {
                step {
                    set d [expr {[llength $args] ? [lindex $args 0] : 1.0}]
                    set options($path,-value) [expr {$options($path,-value) + $d}]
                    return ""
                }
                default { return "" }
            }
        }
        default {
            # frames, labels, scrollbars, panedwindows, ...: inert
            switch -- $sub {
                get { return 0 }
                default { return "" }
            }
        }
    }
}

proc ::tkstandin::scaleCmd {path sub arglist} {
    variable options
    variable state
    set var $options($path,-variable)
    switch -- $sub {
        get {
            if {[llength $arglist] == 0 && $var ne "" && [varExists $var]} {
                set v [varGet $var]
                if {[string is double -strict $v]} { return [scaleFormat $path [scaleRound $path $v]] }
            }
            if {[info exists state($path,value)]} { return $state($path,value) }
            return [scaleFormat $path [scaleRound $path $options($path,-from)]]
        }
        set {
            if {[llength $arglist] != 1} {
                return -code error "wrong # args: should be \"$path set value\""
            }
            set value [lindex $arglist 0]
            if {![string is double -strict $value]} {
                return -code error "expected floating-point number but got \"$value\""
            }
            if {$options($path,-state) eq "disabled"} { return "" }
            set old [scaleCmd $path get {}]
            set new [scaleFormat $path [scaleRound $path $value]]
            set state($path,value) $new
            if {$var ne ""} { varSet $var $new }
            if {$new != $old} { runCommand $options($path,-command) $new }
            return ""
        }
        coords {
            set v [expr {[llength $arglist] ? [lindex $arglist 0] : [scaleCmd $path get {}]}]
            return [scaleCoords $path $v]
        }
        identify {
            lassign $arglist x y
            lassign [scaleCoords $path [scaleCmd $path get {}]] sx sy
            set along [expr {[cget $path -orient] eq "horizontal" ? $x - $sx : $y - $sy}]
            set half [expr {[toPixels $path [cget $path -sliderlength]] / 2.0}]
            if {abs($along) <= $half} { return slider }
            return [expr {$along < 0 ? "trough1" : "trough2"}]
        }
        default  { return "" }
    }
}

# A stand-in scale has a geometry of its own: the trough runs from pixel OFFSET to
# OFFSET + -length along its orientation, so `coords`, `identify` and simulated
# drags (event generate ... <B1-Motion> -x X) agree with each other as under Tk.
namespace eval ::tkstandin { variable scaleOffset 15 }

proc ::tkstandin::scaleCoords {path value} {
    variable options
    variable scaleOffset
    set from $options($path,-from)
    set to $options($path,-to)
    set len [toPixels $path $options($path,-length)]
    set t [expr {$to == $from ? 0.0 : (double($value) - $from) / (double($to) - $from)}]
    set t [expr {max(0.0, min(1.0, $t))}]
    set along [expr {int(round($scaleOffset + $t * $len))}]
    set across [expr {int([toPixels $path $options($path,-width)] / 2) + 2}]
    if {$options($path,-orient) eq "horizontal"} { return [list $along $across] }
    return [list $across $along]
}

proc ::tkstandin::scaleValueAt {path x y} {
    variable options
    variable scaleOffset
    set along [expr {$options($path,-orient) eq "horizontal" ? $x : $y}]
    set len [toPixels $path $options($path,-length)]
    set t [expr {$len > 0 ? (double($along) - $scaleOffset) / $len : 0.0}]
    set t [expr {max(0.0, min(1.0, $t))}]
    set from $options($path,-from)
    set to $options($path,-to)
    return [expr {$from + $t * ($to - $from)}]
}

# Class bindings in the spirit of Tk's scale.tcl: press on the slider starts a drag,
# press on the trough steps one resolution towards the pointer, motion drags.
proc ::tkstandin::scalePress {w x y} {
    variable state
    switch -- [scaleCmd $w identify [list $x $y]] {
        slider  { set state($w,drag) 1 }
        trough1 - trough2 {
            set res [cget $w -resolution]
            if {$res <= 0} { set res [expr {abs([cget $w -to] - [cget $w -from]) / 100.0}] }
            set dir [expr {[scaleCmd $w identify [list $x $y]] eq "trough1" ? -1 : 1}]
            if {[cget $w -from] > [cget $w -to]} { set dir [expr {-$dir}] }
            scaleCmd $w set [list [expr {[scaleCmd $w get {}] + $dir * $res}]]
        }
    }
}
proc ::tkstandin::scaleMotion {w x y} {
    variable state
    if {[info exists state($w,drag)]} { scaleCmd $w set [list [scaleValueAt $w $x $y]] }
}
proc ::tkstandin::scaleRelease {w x y} {
    variable state
    unset -nocomplain state($w,drag)
}

proc ::tkstandin::ttkScaleCmd {path sub arglist} {
    variable options
    set var $options($path,-variable)
    switch -- $sub {
        get {
            if {$var ne "" && [varExists $var]} { return [varGet $var] }
            return $options($path,-value)
        }
        set {
            set from $options($path,-from)
            set to $options($path,-to)
            set v [expr {double([lindex $arglist 0])}]
            set v [expr {max(min($from, $to), min(max($from, $to), $v))}]
            set options($path,-value) $v
            if {$var ne ""} { varSet $var $v }
            runCommand $options($path,-command) $v
            return ""
        }
        default { return "" }
    }
}

proc ::tkstandin::checkCmd {path sub arglist} {
    variable options
    set var $options($path,-variable)
    set on $options($path,-onvalue)
    set off $options($path,-offvalue)
    switch -- $sub {
        select   { varSet $var $on; return "" }
        deselect { varSet $var $off; return "" }
        toggle {
            if {[varExists $var] && [varGet $var] eq $on} { varSet $var $off } else { varSet $var $on }
            return ""
        }
        invoke {
            if {[info exists options($path,-state)] && $options($path,-state) eq "disabled"} { return "" }
            checkCmd $path toggle {}
            return [runCommand $options($path,-command)]
        }
        instate { return 0 }
        default { return "" }
    }
}

proc ::tkstandin::radioCmd {path sub arglist} {
    variable options
    set var $options($path,-variable)
    set value $options($path,-value)
    switch -- $sub {
        select   { varSet $var $value; return "" }
        deselect {
            if {[varExists $var] && [varGet $var] eq $value} { varSet $var "" }
            return ""
        }
        invoke {
            if {[info exists options($path,-state)] && $options($path,-state) eq "disabled"} { return "" }
            varSet $var $value
            return [runCommand $options($path,-command)]
        }
        instate { return 0 }
        default { return "" }
    }
}

# Entries keep their text in -textvariable when they have one, else privately.
proc ::tkstandin::entryText {path} {
    variable options
    variable state
    set var $options($path,-textvariable)
    if {$var ne ""} {
        if {[varExists $var]} { return [varGet $var] }
        return ""
    }
    if {[info exists state($path,text)]} { return $state($path,text) }
    return ""
}
proc ::tkstandin::entrySetText {path text} {
    variable options
    variable state
    set var $options($path,-textvariable)
    if {$var ne ""} { varSet $var $text } else { set state($path,text) $text }
}
proc ::tkstandin::entryIndex {path index} {
    set len [string length [entryText $path]]
    if {$index eq "end"} { return $len }
    if {[string is integer -strict $index]} { return [expr {max(0, min($len, $index))}] }
    return $len
}

proc ::tkstandin::entryCmd {path sub arglist} {
    switch -- $sub {
        get { return [entryText $path] }
        set { entrySetText $path [lindex $arglist 0]; return "" }
        insert {
            lassign $arglist index str
            set text [entryText $path]
            set i [entryIndex $path $index]
            entrySetText $path [string range $text 0 [expr {$i - 1}]]$str[string range $text $i end]
            return ""
        }
        delete {
            set text [entryText $path]
            set first [entryIndex $path [lindex $arglist 0]]
            set last [expr {[llength $arglist] > 1 ? [entryIndex $path [lindex $arglist 1]] : $first + 1}]
            entrySetText $path [string replace $text $first [expr {$last - 1}]]
            return ""
        }
        index   { return [entryIndex $path [lindex $arglist 0]] }
        current { return 0 }
        invoke  { return [runCommand [cget $path -command]] }
        validate { return 1 }
        default { return "" }
    }
}

proc ::tkstandin::listboxCmd {path sub arglist} {
    variable state
    if {![info exists state($path,items)]} { set state($path,items) {} }
    if {![info exists state($path,sel)]} { set state($path,sel) {} }
    set items $state($path,items)
    set toIndex {{items i} {
        if {$i eq "end"} { return [llength $items] }
        if {[string is integer -strict $i]} { return $i }
        return 0
    }}
    switch -- $sub {
        insert {
            set i [apply $toIndex $items [lindex $arglist 0]]
            set state($path,items) [linsert $items $i {*}[lrange $arglist 1 end]]
        }
        delete {
            set a [apply $toIndex $items [lindex $arglist 0]]
            set b [expr {[llength $arglist] > 1 ? [apply $toIndex $items [lindex $arglist 1]] : $a}]
            if {[lindex $arglist 1] eq "end"} { incr b -1 }
            set state($path,items) [lreplace $items $a $b]
        }
        get {
            set a [apply $toIndex $items [lindex $arglist 0]]
            if {[llength $arglist] == 1} { return [lindex $items $a] }
            set b [lindex $arglist 1]
            return [lrange $items $a $b]
        }
        size { return [llength $items] }
        curselection { return $state($path,sel) }
        selection {
            switch -- [lindex $arglist 0] {
                set      { set state($path,sel) [lsort -integer -unique [concat $state($path,sel) [lindex $arglist 1]]] }
                clear    { set state($path,sel) {} }
                includes { return [expr {[lindex $arglist 1] in $state($path,sel)}] }
            }
        }
    }
    return ""
}

proc ::tkstandin::canvasCmd {path sub arglist} {
    variable state
    switch -- $sub {
        create {
            if {![info exists state($path,next)]} { set state($path,next) 0 }
            set id [incr state($path,next)]
            lappend state($path,items) $id
            return $id
        }
        find    { return [expr {[info exists state($path,items)] ? $state($path,items) : {}}] }
        coords  { return {} }
        bbox    { return {0 0 0 0} }
        canvasx - canvasy { return [lindex $arglist 0] }
        default { return "" }
    }
}

proc ::tkstandin::menuCmd {path sub arglist} {
    variable state
    if {![info exists state($path,entries)]} { set state($path,entries) {} }
    switch -- $sub {
        add {
            lappend state($path,entries) [concat [list -type [lindex $arglist 0]] [lrange $arglist 1 end]]
            return ""
        }
        insert {
            set state($path,entries) [linsert $state($path,entries) [lindex $arglist 0] \
                [concat [list -type [lindex $arglist 1]] [lrange $arglist 2 end]]]
            return ""
        }
        delete { set state($path,entries) {}; return "" }
        index {
            set n [llength $state($path,entries)]
            if {[lindex $arglist 0] in {end last}} { return [expr {$n ? $n - 1 : "none"}] }
            return [lindex $arglist 0]
        }
        entrycget {
            set e [lindex $state($path,entries) [lindex $arglist 0]]
            if {[dict exists $e [lindex $arglist 1]]} { return [dict get $e [lindex $arglist 1]] }
            return ""
        }
        entryconfigure {
            set i [lindex $arglist 0]
            set e [lindex $state($path,entries) $i]
            foreach {k v} [lrange $arglist 1 end] { dict set e $k $v }
            lset state($path,entries) $i $e
            return ""
        }
        invoke {
            # radio and check entries set their variable first, as in Tk
            set e [lindex $state($path,entries) [lindex $arglist 0]]
            if {$e eq ""} { return "" }
            switch -- [dict get $e -type] {
                radiobutton {
                    if {[dict exists $e -variable]} {
                        varSet [dict get $e -variable] [expr {[dict exists $e -value] ? [dict get $e -value] : [dict get $e -label]}]
                    }
                }
                checkbutton {
                    if {[dict exists $e -variable]} {
                        set var [dict get $e -variable]
                        set on [expr {[dict exists $e -onvalue] ? [dict get $e -onvalue] : 1}]
                        set off [expr {[dict exists $e -offvalue] ? [dict get $e -offvalue] : 0}]
                        varSet $var [expr {[varExists $var] && [varGet $var] eq $on ? $off : $on}]
                    }
                }
            }
            if {[dict exists $e -command]} { return [runCommand [dict get $e -command]] }
            return ""
        }
        default { return "" }
    }
}

proc ::tkstandin::textCmd {path sub arglist} {
    variable state
    if {![info exists state($path,text)]} { set state($path,text) "" }
    switch -- $sub {
        insert { append state($path,text) [lindex $arglist 1]; return "" }
        delete { set state($path,text) ""; return "" }
        get    { return $state($path,text) }
        default { return "" }
    }
}

# ---------------------------------------------------------------------------
# Widget-creating commands

namespace eval ::tkstandin {
    variable widgetClasses {
        toplevel Toplevel  frame Frame  labelframe Labelframe  label Label
        message Message  button Button  checkbutton Checkbutton
        radiobutton Radiobutton  scale Scale  entry Entry  spinbox Spinbox
        listbox Listbox  text Text  canvas Canvas  scrollbar Scrollbar  menu Menu
        menubutton Menubutton  panedwindow Panedwindow
        ttk::frame TFrame  ttk::labelframe TLabelframe  ttk::label TLabel
        ttk::button TButton  ttk::checkbutton TCheckbutton
        ttk::radiobutton TRadiobutton  ttk::entry TEntry  ttk::combobox TCombobox
        ttk::spinbox TSpinbox  ttk::scale TScale  ttk::progressbar TProgressbar
        ttk::scrollbar TScrollbar  ttk::separator TSeparator  ttk::notebook TNotebook
        ttk::panedwindow TPanedwindow  ttk::menubutton TMenubutton
        ttk::treeview Treeview  ttk::sizegrip TSizegrip
    }
}
namespace eval ::ttk {}
foreach {cmd cls} $::tkstandin::widgetClasses {
    proc ::$cmd {path args} "::tkstandin::create $cls \$path \$args"
}
unset cmd cls

# ---------------------------------------------------------------------------
# Geometry managers: check the windows, remember the manager, draw nothing.

proc ::tkstandin::geometry {mgr arglist} {
    variable manager
    set sub [lindex $arglist 0]
    if {[string index $sub 0] eq "."} { set sub configure } else { set arglist [lrange $arglist 1 end] }
    switch -- $sub {
        configure {
            foreach w $arglist {
                if {[string index $w 0] eq "-"} { break }
                if {$w in {x ^ -}} { continue }
                checkPath $w
                set manager($w) $mgr
            }
            return ""
        }
        forget - remove {
            foreach w $arglist { unset -nocomplain manager($w) }
            return ""
        }
        slaves - content {
            set parent [lindex $arglist 0]
            set out {}
            foreach w [children $parent] {
                if {[info exists manager($w)] && $manager($w) eq $mgr} { lappend out $w }
            }
            return $out
        }
        info        { checkPath [lindex $arglist 0]; return [list -in [parentOf [lindex $arglist 0]]] }
        propagate   { return 1 }
        size        { return {0 0} }
        bbox        { return {0 0 0 0} }
        default     { return "" }
    }
}
proc ::pack  {args} { ::tkstandin::geometry pack  $args }
proc ::grid  {args} { ::tkstandin::geometry grid  $args }
proc ::place {args} { ::tkstandin::geometry place $args }

# ---------------------------------------------------------------------------
# destroy, winfo, wm

proc ::destroy {args} {
    foreach w $args {
        if {![::tkstandin::exists $w]} { continue }
        foreach c [::tkstandin::children $w] { ::destroy $c }
        ::tkstandin::runBinding $w <Destroy> {}
        if {$w eq "."} { continue }
        ::tkstandin::forget $w
        interp alias {} $w {}
    }
    return ""
}

proc ::winfo {sub args} {
    set w [lindex $args 0]
    switch -- $sub {
        exists    { return [::tkstandin::exists $w] }
        children  { ::tkstandin::checkPath $w; return [::tkstandin::children $w] }
        class     { ::tkstandin::checkPath $w; return $::tkstandin::class($w) }
        parent    { ::tkstandin::checkPath $w; return [expr {$w eq "." ? "" : [::tkstandin::parentOf $w]}] }
        name      { return [expr {$w eq "." ? [file rootname [file tail [info nameofexecutable]]] : [string range $w [expr {[string last . $w] + 1}] end]}] }
        pathname  { return $w }
        toplevel {
            ::tkstandin::checkPath $w
            while {$w ne "." && $::tkstandin::class($w) ne "Toplevel"} { set w [::tkstandin::parentOf $w] }
            return $w
        }
        manager   { return [expr {[info exists ::tkstandin::manager($w)] ? $::tkstandin::manager($w) : ""}] }
        ismapped - viewable { return 0 }
        width - height - reqwidth - reqheight { return 1 }
        x - y - rootx - rooty - vrootx - vrooty - pointerx - pointery { return 0 }
        pointerxy { return {0 0} }
        screenwidth - vrootwidth  { return 1024 }
        screenheight - vrootheight { return 768 }
        screenmmwidth  { return 270 }
        screenmmheight { return 203 }
        depth - screendepth { return 24 }
        geometry  { return 1x1+0+0 }
        id        { return 0x0 }
        pixels    { return [expr {int([::tkstandin::toPixels $w [lindex $args 1]])}] }
        fpixels   { return [::tkstandin::toPixels $w [lindex $args 1]] }
        rgb       { return {0 0 0} }
        server    { return "X11R0 tkstandin" }
        screen    { return :0.0 }
        interps   { return {} }
        containing { return "" }
        visual    { return truecolor }
        atom - atomname { return 0 }
        default   { return "" }
    }
}

proc ::tkstandin::toPixels {w spec} {
    if {[string is double -strict $spec]} { return [expr {double($spec)}] }
    set n [string range $spec 0 end-1]
    if {![string is double -strict $n]} { return 0.0 }
    switch -- [string index $spec end] {
        c { return [expr {$n * 37.8}] }
        m { return [expr {$n * 3.78}] }
        i { return [expr {$n * 96.0}] }
        p { return [expr {$n * 96.0 / 72.0}] }
    }
    return 0.0
}

proc ::wm {sub w args} {
    ::tkstandin::checkPath $w
    set key $w,$sub
    switch -- $sub {
        state {
            if {[llength $args]} { set ::tkstandin::wm($key) [lindex $args 0]; return "" }
            return [expr {[info exists ::tkstandin::wm($key)] ? $::tkstandin::wm($key) : "normal"}]
        }
        withdraw  { set ::tkstandin::wm($w,state) withdrawn; return "" }
        deiconify { set ::tkstandin::wm($w,state) normal; return "" }
        iconify   { set ::tkstandin::wm($w,state) iconic; return "" }
        protocol {
            if {[llength $args] == 2} { set ::tkstandin::wm($w,protocol,[lindex $args 0]) [lindex $args 1] }
            return ""
        }
        default {
            if {[llength $args]} {
                set ::tkstandin::wm($key) $args
                return ""
            }
            if {[info exists ::tkstandin::wm($key)]} { return [join $::tkstandin::wm($key)] }
            if {$sub eq "geometry"} { return 1x1+0+0 }
            if {$sub eq "title"} { return [winfo name $w] }
            return ""
        }
    }
}

# ---------------------------------------------------------------------------
# Bindings and events

proc ::bind {tag args} {
    switch -- [llength $args] {
        0 {
            set out {}
            foreach k [array names ::tkstandin::bindings $tag,*] {
                lappend out [string range $k [string length $tag,] end]
            }
            return $out
        }
        1 {
            set k $tag,[lindex $args 0]
            return [expr {[info exists ::tkstandin::bindings($k)] ? $::tkstandin::bindings($k) : ""}]
        }
        default {
            lassign $args seq script
            set k $tag,$seq
            if {$script eq ""} {
                unset -nocomplain ::tkstandin::bindings($k)
            } elseif {[string index $script 0] eq "+" && [info exists ::tkstandin::bindings($k)]} {
                append ::tkstandin::bindings($k) \n [string range $script 1 end]
            } else {
                set ::tkstandin::bindings($k) [string trimleft $script +]
            }
            return ""
        }
    }
}

proc ::bindtags {w args} {
    if {[llength $args]} { set ::tkstandin::state($w,bindtags) [lindex $args 0]; return "" }
    if {[info exists ::tkstandin::state($w,bindtags)]} { return $::tkstandin::state($w,bindtags) }
    set cls [expr {[::tkstandin::exists $w] ? $::tkstandin::class($w) : ""}]
    return [list $w $cls [winfo toplevel $w] all]
}

# Run the script bound to SEQ on the tags of W, with the usual % substitutions.
proc ::tkstandin::runBinding {w seq fields} {
    variable bindings
    if {![exists $w]} { return }
    foreach tag [::bindtags $w] {
        if {![info exists bindings($tag,$seq)]} { continue }
        set map [list %W $w %% %]
        foreach {k v} $fields { lappend map $k $v }
        foreach k {%x %y %X %Y %b %k %K %A %D %d %s %h %w} {
            if {$k ni $map} { lappend map $k 0 }
        }
        set code [catch {uplevel #0 [string map $map $bindings($tag,$seq)]} msg]
        if {$code == 3} { break }
        if {$code == 1} { return -code error $msg }
    }
}

proc ::event {sub args} {
    switch -- $sub {
        generate {
            set w [lindex $args 0]
            set seq [lindex $args 1]
            ::tkstandin::checkPath $w
            set fields {}
            foreach {k v} [lrange $args 2 end] {
                switch -- $k {
                    -x { lappend fields %x $v }
                    -y { lappend fields %y $v }
                    -rootx { lappend fields %X $v }
                    -rooty { lappend fields %Y $v }
                    -button { lappend fields %b $v }
                    -keysym { lappend fields %K $v }
                    -data { lappend fields %d $v }
                    -delta { lappend fields %D $v }
                }
            }
            ::tkstandin::runBinding $w $seq $fields
            return ""
        }
        default { return "" }
    }
}

# ---------------------------------------------------------------------------
# The rest of Tk's command set: accepted, inert, non-blocking.

proc ::focus {args} {
    if {[llength $args] == 1 && [string index [lindex $args 0] 0] eq "."} {
        set ::tkstandin::state(focus) [lindex $args 0]
        return ""
    }
    return [expr {[info exists ::tkstandin::state(focus)] ? $::tkstandin::state(focus) : ""}]
}
proc ::grab {args} {
    if {[lindex $args 0] in {current status}} { return "" }
    return ""
}
proc ::raise {w args} { ::tkstandin::checkPath $w; return "" }
proc ::lower {w args} { ::tkstandin::checkPath $w; return "" }
proc ::selection {args} { return "" }
proc ::clipboard {sub args} {
    switch -- $sub {
        clear  { set ::tkstandin::state(clipboard) ""; return "" }
        append { append ::tkstandin::state(clipboard) [lindex $args end]; return "" }
        get    { return [expr {[info exists ::tkstandin::state(clipboard)] ? $::tkstandin::state(clipboard) : ""}] }
    }
    return ""
}
proc ::option {args} { return "" }
proc ::send {args} { return "" }
proc ::bell {args} { return "" }
proc ::tk_bisque {} { return "" }
proc ::tk_setPalette {args} { return "" }
proc ::tk_popup {args} { return "" }
proc ::tk_messageBox {args} {
    if {[dict exists $args -default]} { return [dict get $args -default] }
    set type [expr {[dict exists $args -type] ? [dict get $args -type] : "ok"}]
    set first {ok ok okcancel ok yesno yes yesnocancel yes retrycancel retry abortretryignore abort}
    return [expr {[dict exists $first $type] ? [dict get $first $type] : "ok"}]
}
proc ::tk_dialog {w title text bitmap default args} { return $default }
proc ::tk_getOpenFile {args} { return "" }
proc ::tk_getSaveFile {args} { return "" }
proc ::tk_chooseDirectory {args} { return "" }
proc ::tk_chooseColor {args} {
    if {[dict exists $args -initialcolor]} { return [dict get $args -initialcolor] }
    return ""
}
# tk_optionMenu w var value...: a menubutton whose menu sets VAR; VAR gets the first
# value (as Tk does); returns the menu's path.
proc ::tk_optionMenu {w var first args} {
    menubutton $w -textvariable $var -menu $w.menu
    menu $w.menu -tearoff 0
    foreach v [concat [list $first] $args] {
        $w.menu add radiobutton -label $v -variable $var -value $v
    }
    uplevel #0 [list set $var $first]
    return $w.menu
}
proc ::tkwait {sub name} {
    # A stand-in can never receive the event a real tkwait waits for: return at once
    # rather than hang a headless run.
    return ""
}
proc ::image {sub args} {
    switch -- $sub {
        create {
            set type [lindex $args 0]
            set rest [lrange $args 1 end]
            if {[llength $rest] % 2} {
                set name [lindex $rest 0]
                set rest [lrange $rest 1 end]
            } else {
                set name image[incr ::tkstandin::counter]
            }
            set ::tkstandin::state(image,$name) [list $type $rest]
            interp alias {} ::$name {} ::tkstandin::imageCmd $name
            return $name
        }
        names  { return [lmap k [array names ::tkstandin::state image,*] {string range $k 6 end}] }
        delete {
            foreach n $args { unset -nocomplain ::tkstandin::state(image,$n); catch {interp alias {} ::$n {}} }
            return ""
        }
        type   { return [lindex $::tkstandin::state(image,[lindex $args 0]) 0] }
        width - height { return 0 }
        inuse  { return 0 }
        types  { return {bitmap photo} }
        default { return "" }
    }
}
proc ::tkstandin::imageCmd {name sub args} {
    set arglist $args
    switch -- $sub {
        cget {
            set opts [lindex $::tkstandin::state(image,$name) 1]
            set k [lindex $arglist 0]
            return [expr {[dict exists $opts $k] ? [dict get $opts $k] : ""}]
        }
        configure {
            set opts [lindex $::tkstandin::state(image,$name) 1]
            foreach {k v} $arglist { dict set opts $k $v }
            lset ::tkstandin::state(image,$name) 1 $opts
            return ""
        }
        width - height { return 0 }
        get { return {0 0 0} }
        data { return "" }
        default { return "" }
    }
}
proc ::font {sub args} {
    switch -- $sub {
        create {
            set name [expr {[llength $args] % 2 ? [lindex $args 0] : "font[incr ::tkstandin::counter]"}]
            set ::tkstandin::state(font,$name) [expr {[llength $args] % 2 ? [lrange $args 1 end] : $args}]
            return $name
        }
        names    { return [lmap k [array names ::tkstandin::state font,*] {string range $k 5 end}] }
        delete   { foreach n $args { unset -nocomplain ::tkstandin::state(font,$n) }; return "" }
        measure  { return [expr {7 * [string length [lindex $args end]]}] }
        metrics {
            set m {-ascent 11 -descent 3 -linespace 14 -fixed 0}
            if {[llength $args] >= 2 && [dict exists $m [lindex $args end]]} { return [dict get $m [lindex $args end]] }
            return $m
        }
        actual   { return {-family Helvetica -size 10 -weight normal -slant roman -underline 0 -overstrike 0} }
        configure { return "" }
        families { return {Helvetica Courier Times} }
        default  { return "" }
    }
}
proc ::tk {sub args} {
    switch -- $sub {
        appname {
            if {[llength $args]} { set ::tkstandin::state(appname) [lindex $args 0] }
            return [expr {[info exists ::tkstandin::state(appname)] ? $::tkstandin::state(appname) : "slideview"}]
        }
        windowingsystem { return x11 }
        scaling { return [expr {[llength $args] ? "" : 1.0}] }
        inactive { return 0 }
        busy { return "" }
        caret { return "" }
        useinputmethods { return 0 }
        default { return "" }
    }
}
proc ::ttk::style {args} { return "" }
proc ::ttk::setTheme {args} { return "" }
proc ::ttk::themes {args} { return {default} }

# So scenes that `package require Tk` get the stand-ins instead of an error.
if {![info exists ::tk_version]} {
    set ::tk_version 8.6
    set ::tk_patchLevel 8.6.13
    set ::tk_library ""
    set ::tk_strictMotif 0
}
package provide Tk 8.6.13
package provide tkstandin 1.0

# Class bindings, so `event generate` drives widgets as a user would.
bind Scale <ButtonPress-1>   {::tkstandin::scalePress %W %x %y}
bind Scale <B1-Motion>       {::tkstandin::scaleMotion %W %x %y}
bind Scale <ButtonRelease-1> {::tkstandin::scaleRelease %W %x %y}
foreach ::tkstandin::c {Button Checkbutton Radiobutton} {
    bind $::tkstandin::c <ButtonPress-1> {set ::tkstandin::state(pressed) %W}
    bind $::tkstandin::c <ButtonRelease-1> {
        if {[info exists ::tkstandin::state(pressed)] && $::tkstandin::state(pressed) eq "%W"} {
            unset ::tkstandin::state(pressed)
            %W invoke
        }
    }
}
unset ::tkstandin::c

# The root window and the viewer's panel toplevels.
set ::tkstandin::class(.) Toplevel
set ::tkstandin::serial(.) 0
foreach {k v} $::tkstandin::defaults(Toplevel) { set ::tkstandin::options(.,$k) $v }
interp alias {} . {} ::tkstandin::widget .
foreach ::tkstandin::w {.slfWindow .slfWINDOW} {
    if {![::tkstandin::exists $::tkstandin::w]} {
        toplevel $::tkstandin::w
        wm withdraw $::tkstandin::w
    }
}
unset ::tkstandin::w
