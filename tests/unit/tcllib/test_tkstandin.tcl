# The Tk stand-ins: Tk's path rules, stored options, bound variables, bindings and
# events, and that nothing blocks.
source [file join [file dirname [file normalize [info script]]] testlib.tcl]
source [file join $::libDir tkstandin tkstandin.tcl]

test roots "., .slfWindow and .slfWINDOW exist; package require Tk succeeds" -body {
    list [winfo exists .] [winfo exists .slfWindow] [winfo exists .slfWINDOW] \
         [wm state .slfWindow] [package require Tk] [info exists tk_version]
} -result {1 1 1 withdrawn 8.6.13 1}

test path-rules "Tk's path errors" -body {
    list [catch {frame .no.such} a] $a [catch {frame .Upper} b] $b \
         [catch {toplevel .slfWindow} c] $c [catch {frame noDot} d] $d
} -result {1 {bad window path name ".no"} 1 {window name starts with an upper-case letter: "Upper"} 1 {window name "slfWindow" already exists in parent} 1 {bad window path name "noDot"}}

test widget-command "a widget is a command; configure/cget keep options; abbreviations resolve" -body {
    label .slfWindow.l -text hello -fg red
    .slfWindow.l configure -text bye
    list [.slfWindow.l cget -text] [.slfWindow.l cget -fg] [.slfWindow.l cget -textvar] \
         [lindex [.slfWindow.l configure -text] 4] [catch {.slfWindow.l cget -nope} e] $e
} -result {bye red {} bye 1 {unknown option "-nope"}}

test odd-options "a missing option value is Tk's error and leaves no widget" -body {
    list [catch {button .slfWindow.b -text} e] $e [winfo exists .slfWindow.b]
} -result {1 {value for "-text" missing} 0}

test scale-initial "a scale's unset -variable starts at -from; a set one is kept (rounded)" -body {
    set kept 3.7
    scale .slfWindow.s1 -from 2 -to 9 -variable fresh
    scale .slfWindow.s2 -from 0 -to 9 -variable kept
    list $fresh $kept [.slfWindow.s2 get]
} -result {2 4 4}

test scale-set "set rounds to -resolution, clamps, writes the variable, runs -command on change" -body {
    set ::got {}
    scale .slfWindow.s3 -from -1 -to 2 -resolution 0.05 -variable v3 -command {lappend ::got}
    update
    set ::got {}
    .slfWindow.s3 set 0.52
    .slfWindow.s3 set 0.51
    .slfWindow.s3 set 7
    list $v3 $::got
} -result {2.00 {0.50 2.00}}

test scale-reversed "a scale with -from > -to clamps both ways" -body {
    scale .slfWindow.s4 -from 10 -to 0 -variable v4
    .slfWindow.s4 set -3
    set a $v4
    .slfWindow.s4 set 30
    list $a $v4
} -result {0 10}

test scale-follows-variable "get follows the variable when the scene sets it" -body {
    set v4 6
    .slfWindow.s4 get
} -result 6

test scale-bad-value "set with a non-number is an error" -body {
    .slfWindow.s4 set abc
} -returnCodes error -result {expected floating-point number but got "abc"}

test scale-disabled "a disabled scale ignores set" -body {
    .slfWindow.s4 configure -state disabled
    .slfWindow.s4 set 2
    set v4
} -result 6

test checkbutton "checkbutton: variable defaults to the name and starts at -offvalue; on/off values" -body {
    checkbutton .slfWindow.cb
    checkbutton .slfWindow.cb2 -variable c2 -onvalue yes -offvalue no -command {set ::ran 1}
    set a [list $cb $c2]
    .slfWindow.cb2 invoke
    lappend a $c2 $::ran
    .slfWindow.cb2 deselect
    lappend a $c2
    .slfWindow.cb2 toggle
    lappend a $c2
} -result {0 no yes 1 no yes}

test radiobutton "radiobutton: select, deselect, invoke runs -command" -body {
    set mode 1
    radiobutton .slfWindow.r1 -variable mode -value 1
    radiobutton .slfWindow.r2 -variable mode -value 2 -command {set ::picked $::mode}
    set a $mode
    .slfWindow.r2 invoke
    lappend a $mode $::picked
    .slfWindow.r1 select
    lappend a $mode
    .slfWindow.r2 deselect
    lappend a $mode
    .slfWindow.r1 deselect
    lappend a $mode
} -result {1 2 2 1 1 {}}

test radiobutton-creates "an unset radiobutton variable is created empty (like Tk)" -body {
    radiobutton .slfWindow.r3 -variable rnew -value x
    list [info exists rnew] $rnew
} -result {1 {}}

test entry "entry: -textvariable, insert, delete, get" -body {
    entry .slfWindow.e -textvariable etext
    .slfWindow.e insert end "hello world"
    .slfWindow.e delete 0 6
    .slfWindow.e insert 0 "big "
    list $etext [.slfWindow.e get]
} -result {{big world} {big world}}

test listbox "listbox: insert, get, size, selection" -body {
    listbox .slfWindow.lb
    .slfWindow.lb insert end a b c
    .slfWindow.lb insert 0 z
    .slfWindow.lb selection set 2
    list [.slfWindow.lb size] [.slfWindow.lb get 0 end] [.slfWindow.lb curselection] [.slfWindow.lb get 1]
} -result {4 {z a b c} 2 a}

test button "button invoke runs -command at global level" -body {
    button .slfWindow.bt -command {set ::pressed [info level]}
    proc press {} { .slfWindow.bt invoke }
    press
    set ::pressed
} -result 0

test pack-grid "pack/grid check windows and record the manager; slaves lists them" -body {
    frame .slfWindow.f
    label .slfWindow.f.a
    label .slfWindow.f.b
    pack .slfWindow.f.a .slfWindow.f.b -side top -fill x
    grid .slfWindow.l -row 0 -col 1 -sticky e,w
    list [pack slaves .slfWindow.f] [winfo manager .slfWindow.l] [catch {pack .slfWindow.nope} e] $e
} -result {{.slfWindow.f.a .slfWindow.f.b} grid 1 {bad window path name ".slfWindow.nope"}}

test winfo "winfo children (creation order), class, parent, toplevel" -body {
    list [winfo children .slfWindow.f] [winfo class .slfWindow.s1] [winfo parent .slfWindow.f.a] \
         [winfo toplevel .slfWindow.f.a] [winfo ismapped .slfWindow.f] [winfo screenwidth .]
} -result {{.slfWindow.f.a .slfWindow.f.b} Scale .slfWindow.f .slfWindow 0 1024}

test wm "wm stores title and geometry" -body {
    toplevel .slfWindow.t
    wm title .slfWindow.t "My panel"
    wm geometry .slfWindow.t +10+20
    list [wm title .slfWindow.t] [wm geometry .slfWindow.t]
} -result {{My panel} +10+20}

test destroy "destroy removes the widget, its children and their commands" -body {
    destroy .slfWindow.f
    list [winfo exists .slfWindow.f] [winfo exists .slfWindow.f.a] [llength [info commands .slfWindow.f.a]] \
         [catch {.slfWindow.f.a cget -text}]
} -result {0 0 0 1}

test bind-event "bind stores scripts; event generate runs them with %W; + appends" -body {
    set ::hits {}
    bind .slfWindow.s1 <<Moved>> {lappend ::hits %W}
    bind .slfWindow.s1 <<Moved>> {+lappend ::hits again}
    event generate .slfWindow.s1 <<Moved>>
    list $::hits [bind .slfWindow.s1] [llength [split [bind .slfWindow.s1 <<Moved>>] \n]]
} -result {{.slfWindow.s1 again} <<Moved>> 2}

test bind-class "class and all bindings run in bindtags order; break stops" -body {
    set ::hits {}
    bind Scale <<Poke>> {lappend ::hits class}
    bind all <<Poke>> {lappend ::hits all}
    event generate .slfWindow.s2 <<Poke>>
    bind Scale <<Poke>> {lappend ::hits class; break}
    event generate .slfWindow.s2 <<Poke>>
    set ::hits
} -result {class all class}

test event-fields "event generate passes -x/-y to %x/%y" -body {
    bind .slfWindow.s2 <ButtonPress-1> {set ::xy [list %x %y]}
    event generate .slfWindow.s2 <ButtonPress-1> -x 12 -y 7
    set ::xy
} -result {12 7}

test nonblocking "tkwait, dialogs and message boxes return at once" -body {
    set t [clock milliseconds]
    tkwait variable neverSet
    tkwait window .slfWindow
    set r [list [tk_messageBox -message hi -type yesno] [tk_messageBox -message hi -default no -type yesno] \
               [tk_getOpenFile] [tk_dialog .slfWindow.d T text {} 1 a b]]
    lappend r [expr {[clock milliseconds] - $t < 1000}]
} -result {yes no {} 1 1}

test optionmenu "tk_optionMenu sets the variable to the first value and returns the menu" -body {
    set m [tk_optionMenu .slfWindow.om choice red green blue]
    $m invoke 2
    list $m $choice
} -result {.slfWindow.om.menu blue}

test misc-commands "font, image, option, focus, raise, clipboard, tk exist and answer" -body {
    set img [image create photo -width 4]
    list [expr {[font measure TkDefaultFont abc] > 0}] [$img cget -width] [option add *foo bar] \
         [focus .slfWindow.s1] [focus] [raise .slfWindow] [tk windowingsystem] \
         [clipboard clear] [clipboard append x] [clipboard get] [winfo exists $img]
} -result {1 4 {} {} .slfWindow.s1 {} x11 {} {} x 0}

test ttk "ttk widgets exist; ttk::scale gives fractions" -body {
    ttk::frame .slfWindow.tf
    ttk::scale .slfWindow.tf.s -from 0 -to 1 -variable tv
    .slfWindow.tf.s set 0.3333
    ttk::checkbutton .slfWindow.tf.c -variable tc
    .slfWindow.tf.c invoke
    list $tv $tc [winfo class .slfWindow.tf.s]
} -result {0.3333 1 TScale}

test scale-drag "a simulated drag (event generate) moves a scale as under Tk" -body {
    set ::moved {}
    scale .slfWindow.drag -from 0 -to 6 -resolution 1 -orient horizontal -variable dv -command {lappend ::moved}
    lassign [.slfWindow.drag coords 0] x0 y0
    lassign [.slfWindow.drag coords 5] x5 y5
    event generate .slfWindow.drag <ButtonPress-1> -x $x0 -y $y0
    event generate .slfWindow.drag <B1-Motion> -x [lindex [.slfWindow.drag coords 3] 0] -y $y0
    event generate .slfWindow.drag <B1-Motion> -x $x5 -y $y5
    event generate .slfWindow.drag <ButtonRelease-1> -x $x5 -y $y5
    set a [list $dv $::moved]
    # after the release, motion does nothing; a click on the trough steps once
    event generate .slfWindow.drag <B1-Motion> -x $x0 -y $y0
    lassign [.slfWindow.drag coords 0] xl
    event generate .slfWindow.drag <ButtonPress-1> -x $xl -y $y0
    event generate .slfWindow.drag <ButtonRelease-1> -x $xl -y $y0
    lappend a $dv [.slfWindow.drag identify $x5 $y5] [.slfWindow.drag identify $xl $y0]
} -result {5 {3 5} 4 trough2 trough1}

test vertical-drag "vertical scales drag along y" -body {
    scale .slfWindow.vdrag -from 0 -to 1 -resolution 0.1 -variable vv
    lassign [.slfWindow.vdrag coords 0] x y
    lassign [.slfWindow.vdrag coords 0.7] x2 y2
    event generate .slfWindow.vdrag <ButtonPress-1> -x $x -y $y
    event generate .slfWindow.vdrag <B1-Motion> -x $x2 -y $y2
    list [expr {$x == $x2}] $vv
} -result {1 0.7}

test button-click "press + release on a radio button invokes it" -body {
    set mode 1
    event generate .slfWindow.r2 <ButtonPress-1>
    event generate .slfWindow.r2 <ButtonRelease-1>
    set mode
} -result 2

test update-safe "update runs idle callbacks and returns" -body {
    set ::idle 0
    after idle {set ::idle 1}
    update
    set ::idle
} -result 1

finishTests
