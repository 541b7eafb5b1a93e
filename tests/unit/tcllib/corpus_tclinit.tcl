# corpus_tclinit.tcl SCENE.slf - run every tclinit block of a SLIDE scene, in file
# order, in this interpreter, the way slideview does after parsing: with the SLF_
# constants set, the Tk stand-ins, a recording fake `slide`, and `source` of the
# legacy helper files falling back to tcl/lib/legacy when the scene has no copy.
# Prints "ok BLOCKS" or the first Tcl error; exit code 0 / 1.
set scene [file normalize [lindex $argv 0]]
set libDir [file normalize [file join [file dirname [file normalize [info script]]] .. .. .. tcl lib]]
lappend auto_path $libDir
source [file join $libDir legacy SLFCONSTS.tcl]
source [file join $libDir tkstandin tkstandin.tcl]

# the viewer's fallback for the legacy helper files
rename source ::tcl_source
proc source {args} {
    set file [lindex $args end]
    if {[file tail $file] in {SLIDEUI.tcl MATH.tcl MOVIE.tcl SLFCONSTS.tcl} && ![file exists $file]} {
        return [uplevel 1 [list ::tcl_source [file join $::libDir legacy [file tail $file]]]]
    }
    return [uplevel 1 [list ::tcl_source {*}$args]]
}

array set nodes {}
proc slide {sub args} {
    global nodes
    switch -- $sub {
        create {
            lassign $args type id
            # instance ids are names inside their parent group
            if {$type eq "instance"} { set id [lindex $args 2]/$id }
            if {[info exists nodes($type,$id)]} { return -code error "slide create $type $id: id in use" }
            set nodes($type,$id) [lrange $args 2 end]
            return $id
        }
        delete {
            lassign $args type id
            if {$type eq "instance" && [llength $args] > 2} { set id [lindex $args 2]/$id }
            if {$type eq "instance" && ![info exists nodes($type,$id)]} {
                # by id alone: delete every instance of that name
                set hits [array names nodes instance,*/$id]
                foreach h $hits { unset nodes($h) }
                if {[llength $hits]} { return }
            }
            if {![info exists nodes($type,$id)]} { return -code error "slide delete $type $id: no such node" }
            unset nodes($type,$id)
        }
        import { set nodes([lindex $args 0],[lindex $args 1]) [lindex $args 2]; return [lindex $args 1] }
        default { return "" }
    }
}
proc slfwin {args} { return "" }

# Extract tclinit blocks: the keyword at the start of a line (not in a comment, not
# inside a (* *) comment), then a braced Tcl body.
set f [open $scene]
set text [read $f]
close $f
regsub -all {\(\*.*?\*\)} $text "" text
set blocks {}
foreach m [regexp -all -inline -indices -line {^[ \t]*tclinit[ \t]*\{} $text] {
    set start [expr {[lindex $m 1] + 1}]
    set depth 1
    set n [string length $text]
    for {set i $start} {$i < $n && $depth > 0} {incr i} {
        set c [string index $text $i]
        if {$c eq "\\"} { incr i; continue }
        if {$c eq "\{"} { incr depth } elseif {$c eq "\}"} { incr depth -1 }
    }
    lappend blocks [string range $text $start [expr {$i - 2}]]
}
cd [file dirname $scene]
set k 0
foreach b $blocks {
    incr k
    if {[catch {uplevel #0 $b} msg opts]} {
        puts "error in tclinit block $k: $msg"
        puts [dict get $opts -errorinfo]
        exit 1
    }
}
# let idle callbacks run (not with `update`: pa1.slf redefines it as a proc)
after idle {set ::drained 1}
vwait ::drained
puts "ok [llength $blocks] blocks, [array size nodes] nodes"
exit 0
