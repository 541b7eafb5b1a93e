# testlib.tcl - shared helpers for the tcllib tests (plain tclsh + tcltest).
#
#  - puts tcl/lib on auto_path, as slideview does;
#  - a FAKE `slide` command in Tcl that records every create/delete into the array
#    ::fake::nodes(TYPE,ID) (value: the arguments) and checks references the way the
#    viewer would (a face's points exist, an object's faces exist, an instance's
#    group exists, no duplicate ids);
#  - mesh checks over what the fake recorded: closed and consistently oriented
#    (every directed edge exactly once, its reverse exactly once), Euler numbers.

package require tcltest 2
namespace import ::tcltest::*

set ::testDir [file dirname [file normalize [info script]]]
set ::libDir [file normalize [file join $::testDir .. .. .. tcl lib]]
if {$::libDir ni $::auto_path} { lappend ::auto_path $::libDir }

namespace eval ::fake {
    variable nodes
    array set nodes {}
    variable log {}
}

proc ::fake::reset {} {
    variable nodes
    variable log
    array unset nodes
    array set nodes {}
    set log {}
}

proc slide {sub args} {
    upvar #0 ::fake::nodes nodes
    switch -- $sub {
        create {
            set args [lassign $args type id]
            if {[info exists nodes($type,$id)]} {
                return -code error "slide create $type $id: the id is already in use"
            }
            switch -- $type {
                point {
                    set xyz [lindex $args 0]
                    if {[llength $xyz] != 3} {
                        return -code error "slide create point $id: expected {x y z}, got \"$xyz\""
                    }
                    foreach c $xyz {
                        if {![string is double -strict $c]} {
                            return -code error "slide create point $id: \"$c\" is not a number"
                        }
                    }
                }
                face {
                    set pts [lindex $args 0]
                    if {[llength $pts] < 3} { return -code error "slide create face $id: fewer than 3 points" }
                    foreach p $pts {
                        if {![info exists nodes(point,$p)]} { return -code error "slide create face $id: no point $p" }
                    }
                }
                object {
                    foreach f [lindex $args 0] {
                        if {![info exists nodes(face,$f)]} { return -code error "slide create object $id: no face $f" }
                    }
                }
                instance {
                    lassign $args group target
                    if {![info exists nodes(group,$group)]} {
                        return -code error "slide create instance $id: no group $group"
                    }
                }
            }
            set nodes($type,$id) $args
            lappend ::fake::log [list create $type $id]
            return $id
        }
        delete {
            lassign $args type id
            if {![info exists nodes($type,$id)]} { return -code error "slide delete $type $id: no such node" }
            unset nodes($type,$id)
            lappend ::fake::log [list delete $type $id]
            return ""
        }
        import {
            lassign $args type id file
            if {![file readable $file]} { return -code error "slide import: cannot read \"$file\"" }
            set nodes($type,$id) [list -file $file]
            lappend ::fake::log [list import $type $id $file]
            return $id
        }
        list {
            set type [lindex $args 0]
            set out {}
            foreach k [lsort [array names nodes ${type}*]] { lappend out [lindex [split $k ,] 1] }
            return $out
        }
        default { return -code error "fake slide: unknown subcommand $sub" }
    }
}

proc ::fake::count {type} {
    variable nodes
    return [llength [array names nodes $type,*]]
}

# The faces of object OBJ as lists of point coordinates' ids.
proc ::fake::objectFaces {obj} {
    variable nodes
    set out {}
    foreach f [lindex $nodes(object,$obj) 0] { lappend out [lindex $nodes(face,$f) 0] }
    return $out
}

# "ok" when every directed edge of OBJ appears exactly once and its reverse exactly
# once (closed, manifold along edges, consistently oriented); else the first problem.
proc ::fake::closedOriented {obj} {
    array set e {}
    foreach loop [objectFaces $obj] {
        set k [llength $loop]
        for {set i 0} {$i < $k} {incr i} {
            set a [lindex $loop $i]
            set b [lindex $loop [expr {($i + 1) % $k}]]
            if {$a eq $b} { return "degenerate edge $a-$b" }
            if {[info exists e($a,$b)]} { return "directed edge $a->$b used twice" }
            set e($a,$b) 1
        }
    }
    foreach k [array names e] {
        lassign [split $k ,] a b
        if {![info exists e($b,$a)]} { return "edge $a->$b has no reverse (boundary)" }
    }
    return ok
}

# V - E + F of OBJ counting only the points its faces use.
proc ::fake::euler {obj} {
    array set v {}
    array set e {}
    set F 0
    foreach loop [objectFaces $obj] {
        incr F
        set k [llength $loop]
        for {set i 0} {$i < $k} {incr i} {
            set a [lindex $loop $i]
            set b [lindex $loop [expr {($i + 1) % $k}]]
            set v($a) 1
            set e([lsort [list $a $b]]) 1
        }
    }
    return [expr {[array size v] - [array size e] + $F}]
}

# Number of distinct points the faces of OBJ use.
proc ::fake::vertexCount {obj} {
    set used {}
    foreach loop [objectFaces $obj] { lappend used {*}$loop }
    return [llength [lsort -unique $used]]
}

proc ::fake::point {id} {
    variable nodes
    return [lindex $nodes(point,$id) 0]
}

# Signed volume of a closed object (divergence theorem over fans): positive when the
# faces are counter-clockwise seen from outside.
proc ::fake::volume {obj} {
    set vol 0.0
    foreach loop [objectFaces $obj] {
        lassign [point [lindex $loop 0]] ax ay az
        for {set i 1} {$i < [llength $loop] - 1} {incr i} {
            lassign [point [lindex $loop $i]] bx by bz
            lassign [point [lindex $loop [expr {$i + 1}]]] cx cy cz
            set vol [expr {$vol + ($ax * ($by * $cz - $bz * $cy) - $ay * ($bx * $cz - $bz * $cx)
                                   + $az * ($bx * $cy - $by * $cx)) / 6.0}]
        }
    }
    return $vol
}

# Face-size histogram of OBJ: dict {k count}.
proc ::fake::faceSizes {obj} {
    set d {}
    foreach loop [objectFaces $obj] { dict incr d [llength $loop] }
    return [lsort -stride 2 -integer $d]
}

# Finish a test file: print the summary and exit non-zero when anything failed, so
# ctest sees the failure.
proc finishTests {} {
    set failed $::tcltest::numTests(Failed)
    set total $::tcltest::numTests(Total)
    cleanupTests
    if {$total == 0} { puts stderr "no tests ran"; exit 1 }
    exit [expr {$failed > 0}]
}
