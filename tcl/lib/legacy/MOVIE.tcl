# MOVIE.tcl - slideview's compatible version of the legacy SLIDE movie player.
#
#   CreateMovieUI PARENT NAME MIN MAX WINX WINY
#       a panel (toplevel PARENT.slf_NAME at screen position +WINX+WINY) that drives
#       the global NAME_frame through MIN..MAX: a frame scale, Play / Stop / Rewind /
#       Step buttons and a "write RIB" check button (NAME_record). Scenes use
#       $NAME_frame in dynamic values and call MovieUpdate from a tclupdate block.
#   MovieUpdate          advance every playing movie by one frame (call per update)
#   PlayMovie ?NAME?     start playing (NAME: the last movie created by default)
#   StopMovie ?NAME?     stop
#   WriteRibFile ?NAME?  write the current frame as RIB: `slfwin handleWriteRIB`
#
# RIB writes lag one update behind the frame counter on purpose: the value set in
# update k is evaluated and rendered in frame k, so the RIB of that state can only be
# written in update k + 1, before the counter moves on (spec 5.1).

namespace eval ::slfmovie {
    variable movies {}
}
if {![info exists ::SLF_FULL]} {
    # (no `file normalize`: a safe interpreter does not allow it)
    source [file join [file dirname [info script]] SLFCONSTS.tcl]
}

proc CreateMovieUI {parent name min max winx winy} {
    foreach {what v} [list min $min max $max] {
        if {![string is integer -strict $v]} {
            return -code error "CreateMovieUI $name: $what must be an integer frame number, got \"$v\""
        }
    }
    if {$max < $min} { return -code error "CreateMovieUI $name: max $max is below min $min" }
    upvar #0 ${name}_frame frame ${name}_min fmin ${name}_max fmax \
             ${name}_play play ${name}_record record ${name}_pending pending
    set frame $min; set fmin $min; set fmax $max
    set play 0; set record 0; set pending 0
    if {$name ni $::slfmovie::movies} { lappend ::slfmovie::movies $name }

    if {$parent eq "" || $parent eq "."} { set root .slf_$name } else { set root $parent.slf_$name }
    toplevel $root
    wm title $root "Movie $name"
    wm geometry $root +$winx+$winy
    scale $root.frame -label "frame" -from $min -to $max -resolution 1 \
        -orient horizontal -length 300 -variable ${name}_frame
    frame $root.buttons
    button $root.buttons.play   -text "Play"   -command [list PlayMovie $name]
    button $root.buttons.stop   -text "Stop"   -command [list StopMovie $name]
    button $root.buttons.rewind -text "Rewind" -command [list ::slfmovie::rewind $name]
    button $root.buttons.step   -text "Step"   -command [list ::slfmovie::step $name]
    checkbutton $root.buttons.record -text "write RIB" -variable ${name}_record \
        -onvalue 1 -offvalue 0
    pack $root.buttons.play $root.buttons.stop $root.buttons.rewind $root.buttons.step \
        $root.buttons.record -side left
    pack $root.frame -side top -fill x
    pack $root.buttons -side top -fill x
    return $root
}

proc ::slfmovie::resolve {name} {
    if {$name ne ""} {
        if {$name ni $::slfmovie::movies} { return -code error "no movie \"$name\" (CreateMovieUI first)" }
        return $name
    }
    if {[llength $::slfmovie::movies] == 0} { return -code error "no movie (CreateMovieUI first)" }
    return [lindex $::slfmovie::movies end]
}

proc PlayMovie {{name ""}} {
    set name [::slfmovie::resolve $name]
    upvar #0 ${name}_play play ${name}_frame frame ${name}_max fmax ${name}_min fmin \
             ${name}_pending pending
    if {$frame >= $fmax} { set frame $fmin }
    set play 1
    # the current frame is already on screen: the next update may write its RIB
    set pending 1
    return $name
}

proc StopMovie {{name ""}} {
    set name [::slfmovie::resolve $name]
    set ::${name}_play 0
    set ::${name}_pending 0
    return $name
}

proc ::slfmovie::rewind {name} {
    StopMovie $name
    set ::${name}_frame [set ::${name}_min]
}

proc ::slfmovie::step {name} {
    upvar #0 ${name}_frame frame ${name}_max fmax
    if {$frame < $fmax} { incr frame }
}

proc WriteRibFile {{name ""}} {
    if {[info commands slfwin] eq ""} {
        return -code error "WriteRibFile: the viewer's slfwin command is not available"
    }
    return [slfwin handleWriteRIB]
}

proc MovieUpdate {} {
    foreach name $::slfmovie::movies {
        upvar #0 ${name}_play play ${name}_frame frame ${name}_max fmax \
                 ${name}_record record ${name}_pending pending
        if {!$play} { continue }
        if {$record && $pending} {
            if {[catch {WriteRibFile $name} msg]} {
                set record 0
                puts stderr "MOVIE.tcl: stopped writing RIB files: $msg"
            }
        }
        set pending 0
        if {$frame >= $fmax} {
            set play 0
            continue
        }
        incr frame
        set pending 1
    }
}
