# Every call the corpus makes to a Create* procedure of our helper libraries (slideui,
# parselib, the legacy SLIDEUI/MATH/MOVIE files) passes a number of words the procedure
# takes: the argument forms the originals accepted (issue #18). Scenes that define a
# procedure of the same name themselves are not counted for it; _history copies are
# left out (the same scenes again). A call's words are counted as Tcl would split its
# line up to a `]` or `;` (calls spanning lines are rare and counted by their first).
source [file join [file dirname [file normalize [info script]]] testlib.tcl]

set corpus [expr {[info exists ::env(SLV_CORPUS_DIR)] ? $::env(SLV_CORPUS_DIR)
                  : [file normalize [file join $::testDir .. .. .. .. shared slide_corpus]]}]
if {![file isdirectory $corpus]} {
    puts "SKIP: no corpus at $corpus"
    exit 77
}
set lib [file normalize [file join $::testDir .. .. .. tcl lib]]

proc read_file {path} { set f [open $path]; set t [read $f]; close $f; return $t }
proc files_under {dir patterns} {
    set out {}
    foreach p $patterns { lappend out {*}[glob -nocomplain -directory $dir -type f $p] }
    foreach sub [glob -nocomplain -directory $dir -type d *] {
        if {[file tail $sub] ne "_history"} { lappend out {*}[files_under $sub $patterns] }
    }
    return [lsort $out]
}

# name -> {min max}: required arguments, and all of them (args: any number more).
array set arity {}
foreach f [files_under $lib {*.tcl}] {
    foreach {- name argl} [regexp -all -inline {\nproc (Create[A-Za-z_]*) \{([^\}]*(?:\{[^\}]*\}[^\}]*)*)\}} [read_file $f]] {
        if {[catch {llength $argl}]} continue
        set min 0; set max 0
        foreach a $argl {
            if {$a eq "args"} { set max 1000; continue }
            if {[llength $a] == 1} { incr min }
            incr max
        }
        set arity($name) [list $min $max]
    }
}

set calls 0
set mismatches {}
foreach f [files_under $corpus {*.slf *.tcl}] {
    set text [read_file $f]
    set own [regexp -all -inline {\nproc (Create[A-Za-z_]*)} $text]
    foreach line [split $text \n] {
        if {[regexp {^\s*#} $line]} continue
        foreach name [array names arity] {
            if {![regexp "(^|\\\[|\\s)$name\\s" $line] || [lsearch -exact $own $name] >= 0} continue
            set cmd [string range $line [string first $name $line] end]
            set j [string first "\]" $cmd]
            if {$j > 0} { set cmd [string range $cmd 0 [expr {$j - 1}]] }
            set cmd [regsub {;.*} $cmd ""]
            if {[catch {llength $cmd} n]} continue
            incr calls
            lassign $arity($name) min max
            if {$n - 1 < $min || $n - 1 > $max} {
                lappend mismatches "[file tail $f]: $name takes $min..$max arguments, given [expr {$n - 1}]"
            }
        }
    }
}

test arity-procs "our libraries define the Create* procedures the corpus calls" -body {
    expr {[array size arity] >= 25}
} -result 1
test arity-calls "the corpus calls them hundreds of times" -body { expr {$calls > 500} } -result 1
test arity-match "every call passes a number of words its procedure takes" -body {
    join $mismatches \n
} -result ""
finishTests
