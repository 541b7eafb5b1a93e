# scale_display.tcl - a classic scale runs its -command once when it is first
# displayed, as the Tk of SLIDE's era did.
#
# Tk 8.2 to 8.4 (what SLIDE ran on): ConfigureScale set the scale's value with the
# invoke-command flag on, and the scale's first redisplay ran -command with the value
# appended. Tk 8.6 runs -command only when the value changes, so a scene whose panel
# sets up the geometry through a scale's command starts wrong: CS284/Instancing.slf
# builds its star with 3 spikes in tclinit and relies on its "number of instances"
# scale (default 4, -command CreateStar) to rebuild it with 4 as the panel comes up.
#
# slideview's model of "first displayed", the same under real Tk and the stand-ins, in
# windows and headless runs (documented in docs/tcl-libraries.md, "Scales at start-up"):
#   - Scales created while the scene starts run their commands when slideview calls
#     ::slv::scales::startup: after every tclinit block and the --set values, before
#     --eval and --script and before the first frame is evaluated (the moment the event
#     loop would first go idle and Tk would draw the panels). They run in creation
#     order, so the first picture already shows what the panel says.
#   - A scale created later (by a callback, a tclupdate block, --eval) runs its command
#     at the next idle time of the event loop (`after idle`): between two frames.
#   - Once per scale. A scale destroyed by then, or whose -command is empty then, is
#     skipped. The value appended is `$w get` at that moment (the variable's value
#     rounded and formatted as the scale shows it); the command runs at global level,
#     and an error in it is a background error, as Tk reports errors of -command.
# Whether the scale is packed or its toplevel is shown does not matter: slideview's
# panel toplevels need not be shown (spec 11.5), and the picture must not depend on it.
# ttk::scale is left alone: it did not exist in Tk 8.4.
#
# Load after Tk or the stand-ins (it wraps ::scale). Loading it twice changes nothing.

namespace eval ::slv::scales {
    # Scales created and not yet displayed, in creation order.
    variable pending {}
    # Set by startup: from then on a new scale is displayed at the next idle time.
    variable started 0
    # An `after idle` is already waiting to display the pending scales.
    variable scheduled 0
}

if {[info commands ::slv::scales::tk_scale] eq "" && [info commands ::scale] ne ""} {
    rename ::scale ::slv::scales::tk_scale
    proc ::scale {args} {
        set w [uplevel 1 [list ::slv::scales::tk_scale {*}$args]]
        ::slv::scales::created $w
        return $w
    }
}

proc ::slv::scales::created {w} {
    variable pending
    variable started
    variable scheduled
    lappend pending $w
    if {$started && !$scheduled} {
        set scheduled 1
        after idle ::slv::scales::display
    }
}

# The start-up pass (called once by slideview; a second call only displays what is
# pending, like any idle time).
proc ::slv::scales::startup {} {
    variable started 1
    display
}

proc ::slv::scales::display {} {
    variable pending
    variable scheduled 0
    set scales $pending
    set pending {}
    set done [dict create]
    foreach w $scales {
        # The same path destroyed and made again before this pass: one display.
        if {[dict exists $done $w]} { continue }
        dict set done $w 1
        if {![winfo exists $w] || [winfo class $w] ne "Scale"} { continue }
        set cmd [$w cget -command]
        if {$cmd eq ""} { continue }
        if {[catch {uplevel #0 $cmd [list [$w get]]} msg opts]} {
            # `exit` in a command (slideview's exit unwinds with SLIDEVIEW EXIT): stop
            # here, as the viewer is going away.
            if {[lrange [dict get $opts -errorcode] 0 1] eq {SLIDEVIEW EXIT}} { return }
            backgroundError $msg $opts
        }
    }
}

proc ::slv::scales::backgroundError {msg opts} {
    if {[catch {set handler [interp bgerror {}]}]} { set handler ::bgerror }
    if {[catch {uplevel #0 [list {*}$handler $msg $opts]}]} {
        puts stderr "error in a scale's -command: $msg"
    }
}
