# corpus_tclinit.tcl SCENE.slf - run every tclinit block of a SLIDE scene, in file
# order, in this interpreter, the way slideview does after parsing: with the SLF_
# constants set, the Tk stand-ins, a recording fake `slide`, and `source` of the
# legacy helper files falling back to tcl/lib/legacy when the scene has no copy.
# Prints "ok BLOCKS" or the first Tcl error; exit code 0 / 1.
set scene [file normalize [lindex $argv 0]]   ;# then optional -interact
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
            if {$type eq "instance"} {
                set key instance,[lindex $args 2]/$id
                if {[info exists nodes($key)]} { return -code error "slide create instance $id: id in use in [lindex $args 2]" }
                set nodes($key) [lrange $args 3 end]
                return $id
            }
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
            # deleting a node deletes the instances of it (spec 5.2) and, for a group,
            # the instances inside it
            foreach k [array names nodes instance,*] {
                lassign [split [string range $k 9 end] /] parent
                if {[lindex $nodes($k) 0] eq $id || ($type eq "group" && $parent eq $id)} { unset nodes($k) }
            }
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
proc blocksOf {keyword text} {
set blocks {}
foreach m [regexp -all -inline -indices -line "^\[ \t\]*$keyword\[ \t\]*\\\{" $text] {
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
return $blocks
}
set blocks [blocksOf tclinit $text]
set updates [blocksOf tclupdate $text]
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
# a few frames: the tclupdate blocks, in file order
for {set frame 1} {$frame <= 3} {incr frame} {
    set SLF_FRAME $frame
    set SLF_TIME [expr {$frame / 30.0}]
    set k 0
    foreach b $updates {
        incr k
        if {[catch {uplevel #0 $b} msg opts]} {
            puts "error in tclupdate block $k (frame $frame): $msg"
            puts [dict get $opts -errorinfo]
            exit 1
        }
    }
}

# a user at the panels (with -interact): every scale moved one step, every button
# pressed, so the scenes' callbacks run too
proc allWidgets {w} {
    set out {}
    foreach c [winfo children $w] { lappend out $c {*}[allWidgets $c] }
    return $out
}
set moved 0
if {"-interact" in $argv} {
    foreach w [allWidgets .] {
        set code 0
        switch -- [winfo class $w] {
            Scale {
                set res [$w cget -resolution]
                set v [$w get]
                set target [expr {$v + ($res > 0 ? $res : 1)}]
                if {$target > max([$w cget -from], [$w cget -to])} { set target [expr {$v - ($res > 0 ? $res : 1)}] }
                set code [catch {$w set $target} msg opts]
                incr moved
            }
            Button - Checkbutton - Radiobutton {
                set code [catch {$w invoke} msg opts]
                incr moved
            }
        }
        if {$code} {
            puts "error moving $w: $msg"
            puts [dict get $opts -errorinfo]
            exit 1
        }
    }
}

# let idle callbacks run (not with `update`: pa1.slf redefines it as a proc)
after idle {set ::drained 1}
vwait ::drained
puts "ok [llength $blocks] blocks, [array size nodes] nodes"
if {"-interact" in $argv} { puts "moved $moved widgets" }
exit 0
