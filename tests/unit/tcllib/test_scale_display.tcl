# A classic scale's -command runs once at start-up, as in SLIDE's Tk 8.2-8.4
# (tcl/lib/tkcompat/scale_display.tcl): exact order and values under the stand-ins,
# and the same log under real Tk when there is a display.
source [file join [file dirname [file normalize [info script]]] testlib.tcl]

proc runScenario {withRealTk} {
    set i [interp create]
    $i eval [list set ::auto_path $::auto_path]
    if {$withRealTk} {
        $i eval {package require Tk; wm withdraw .}
    } else {
        $i eval [list source [file join $::libDir tkstandin tkstandin.tcl]]
    }
    $i eval [list source [file join $::libDir tkcompat scale_display.tcl]]
    # Loading it twice must not wrap `scale` twice (each scale would be displayed twice).
    $i eval [list source [file join $::libDir tkcompat scale_display.tcl]]
    $i eval [list source [file join $::testDir scale_display_scenario.tcl]]
    set result [$i eval {set ::result}]
    interp delete $i
    return $result
}

set ::standin [runScenario 0]

test nothing-before-startup "no command runs before the start-up pass" -body {
    dict get $::standin beforeStartup
} -result {}

test startup-order-and-values "each scale's command runs once, in creation order, with its value" -body {
    dict get $::standin atStartup
} -result {{a 6} {b 0.00} {e2 0} {bgerror boom}}

test startup-once "the start-up commands do not run again at the next idle time" -body {
    dict get $::standin nextIdle
} -result {}

test later-scale-waits "a scale made after start-up waits for the idle time" -body {
    dict get $::standin afterCreate
} -result {}

test later-scale-runs-once "... then runs its command once, with its value" -body {
    list [dict get $::standin afterIdle] [dict get $::standin secondIdle]
} -result {{{f 2}} {}}

test wrapper-keeps-errors "scale with a bad path still fails as in Tk" -body {
    set i [interp create]
    $i eval [list source [file join $::libDir tkstandin tkstandin.tcl]]
    $i eval [list source [file join $::libDir tkcompat scale_display.tcl]]
    set r [$i eval {list [catch {scale .nowhere.s} msg] $msg [llength $::slv::scales::pending]}]
    interp delete $i
    set r
} -result {1 {bad window path name ".nowhere"} 0}

testConstraint display [expr {[info exists ::env(DISPLAY)] && $::env(DISPLAY) ne ""}]

test real-tk-agrees "real Tk 8.6 with the rule gives the same log" -constraints display -body {
    set real [runScenario 1]
    set diffs {}
    dict for {k v} $::standin {
        if {[dict get $real $k] ne $v} { lappend diffs "$k: Tk {[dict get $real $k]} stand-in {$v}" }
    }
    expr {$diffs eq {} ? "agree" : $diffs}
} -result agree

cleanupTests
