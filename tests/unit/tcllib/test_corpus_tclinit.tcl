# Every tclinit block of every corpus scene runs without a Tcl error under the Tk
# stand-ins, with our slideui/parselib packages and our legacy helper files standing
# in for the missing originals; then three frames of its tclupdate blocks, and every
# scale, button, check and radio button of its panels is moved or pressed once, so
# the scenes' own callbacks (CreateStar, UpdateGear, ...) run against our helpers
# too (corpus_tclinit.tcl, one fresh tclsh per scene).
# The corpus is read from ../shared at test time (SLV_CORPUS_DIR overrides); the
# test is skipped (exit 77) when it is not there.
source [file join [file dirname [file normalize [info script]]] testlib.tcl]

set corpus [expr {[info exists ::env(SLV_CORPUS_DIR)] ? $::env(SLV_CORPUS_DIR)
                  : [file normalize [file join $::testDir .. .. .. .. shared slide_corpus]]}]
if {![file isdirectory $corpus]} {
    puts "SKIP: no corpus at $corpus"
    exit 77
}

proc scenes {dir} {
    set out [lsort [glob -nocomplain -directory $dir -type f *.slf]]
    foreach sub [lsort [glob -nocomplain -directory $dir -type d *]] { lappend out {*}[scenes $sub] }
    return $out
}

set all [scenes $corpus]
test corpus-found "the corpus has its scenes" -body { expr {[llength $all] >= 40} } -result 1

set usesHelpers 0
foreach scene $all {
    set f [open $scene]; set text [read $f]; close $f
    if {[regexp {package require slideui|package require parselib|source [A-Z]+\.tcl} $text]} { incr usesHelpers }
    set rel [string range $scene [string length $corpus/] end]
    test scene-$rel "tclinit, three frames of tclupdate, and every widget moved once: no Tcl error in $rel" -body {
        set rc [catch {exec [info nameofexecutable] [file join $::testDir corpus_tclinit.tcl] $scene -interact 2>@1} out]
        set out [join [lsearch -all -inline -not [split $out \n] "moved *"] \n]
        set last [lindex [split [string trim $out] \n] end]
        expr {$rc == 0 && [string match "ok *" $last] ? "ok" : $out}
    } -result ok
}
test corpus-uses-helpers "most scenes exercise the helper libraries" -body {
    expr {$usesHelpers >= 30}
} -result 1

finishTests
