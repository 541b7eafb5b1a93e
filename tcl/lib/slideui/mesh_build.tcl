# mesh_build.tcl - small polygon-mesh toolkit in pure Tcl for the geometry generators.
#
# A mesh here is two lists: PTS, points {x y z}, and FACES, loops of point indices,
# counter-clockwise seen from outside (the right-hand normal points out). Everything
# is computed here and only the final mesh goes to `slide create`, so a generator
# makes one point per distinct position and one face per facet, and the faces of a
# closed generator share edges exactly: every directed edge once, its reverse once.

namespace eval ::slideui::mesh {}

proc ::slideui::mesh::sub {a b} {
    lassign $a ax ay az; lassign $b bx by bz
    return [list [expr {$ax - $bx}] [expr {$ay - $by}] [expr {$az - $bz}]]
}
proc ::slideui::mesh::add {a b} {
    lassign $a ax ay az; lassign $b bx by bz
    return [list [expr {$ax + $bx}] [expr {$ay + $by}] [expr {$az + $bz}]]
}
proc ::slideui::mesh::mul {s a} {
    lassign $a ax ay az
    return [list [expr {$s * $ax}] [expr {$s * $ay}] [expr {$s * $az}]]
}
proc ::slideui::mesh::dot {a b} {
    lassign $a ax ay az; lassign $b bx by bz
    return [expr {$ax * $bx + $ay * $by + $az * $bz}]
}
proc ::slideui::mesh::cross {a b} {
    lassign $a ax ay az; lassign $b bx by bz
    return [list [expr {$ay * $bz - $az * $by}] [expr {$az * $bx - $ax * $bz}] \
                 [expr {$ax * $by - $ay * $bx}]]
}
proc ::slideui::mesh::length {a} { return [expr {sqrt([dot $a $a])}] }
proc ::slideui::mesh::unit {a} {
    set l [length $a]
    if {$l == 0} { return {0.0 0.0 0.0} }
    return [mul [expr {1.0 / $l}] $a]
}
# a + t (b - a)
proc ::slideui::mesh::lerp {a b t} { return [add $a [mul $t [sub $b $a]]] }

proc ::slideui::mesh::centroid {pts face} {
    set c {0.0 0.0 0.0}
    foreach i $face { set c [add $c [lindex $pts $i]] }
    return [mul [expr {1.0 / [llength $face]}] $c]
}

# Newell's normal of a loop (unit length): robust for non-planar quads too.
proc ::slideui::mesh::faceNormal {pts face} {
    set n {0.0 0.0 0.0}
    set k [llength $face]
    for {set i 0} {$i < $k} {incr i} {
        set a [lindex $pts [lindex $face $i]]
        set b [lindex $pts [lindex $face [expr {($i + 1) % $k}]]]
        set n [add $n [cross $a $b]]
    }
    return [unit $n]
}

# Merge points at the same position (to 1e-9) and drop repeated indices in a loop.
# Returns {pts faces}.
proc ::slideui::mesh::weld {pts faces} {
    set out {}
    set remap {}
    array set seen {}
    foreach p $pts {
        set key [lmap c $p {format %.9f [expr {abs($c) < 5e-10 ? 0.0 : $c}]}]
        if {![info exists seen($key)]} {
            set seen($key) [llength $out]
            lappend out $p
        }
        lappend remap $seen($key)
    }
    set newFaces {}
    foreach f $faces {
        set loop {}
        foreach i $f {
            set j [lindex $remap $i]
            if {[llength $loop] == 0 || [lindex $loop end] != $j} { lappend loop $j }
        }
        if {[llength $loop] > 1 && [lindex $loop 0] == [lindex $loop end]} {
            set loop [lrange $loop 0 end-1]
        }
        if {[llength $loop] >= 3} { lappend newFaces $loop }
    }
    return [list $out $newFaces]
}

# The faces of the convex hull of PTS when every point is a vertex of it (the
# uniform polyhedra): each plane through three points with all points on one side
# is a face; its coplanar points are ordered counter-clockwise about the outward
# normal. Brute force, O(n^4) in the worst case but fine for the 30 points of the
# largest polyhedron here, and it derives the face tables instead of typing them.
proc ::slideui::mesh::convexFaces {pts} {
    set n [llength $pts]
    set scale 0.0
    foreach p $pts { set scale [expr {max($scale, [length $p])}] }
    set eps [expr {1e-9 * max(1.0, $scale * $scale)}]
    set faces {}
    array set done {}
    for {set i 0} {$i < $n} {incr i} {
        set pi [lindex $pts $i]
        for {set j [expr {$i + 1}]} {$j < $n} {incr j} {
            set eij [sub [lindex $pts $j] $pi]
            for {set k [expr {$j + 1}]} {$k < $n} {incr k} {
                if {[info exists done($i,$j,$k)]} { continue }
                set nrm [cross $eij [sub [lindex $pts $k] $pi]]
                if {[length $nrm] < $eps} { continue }
                set d [dot $nrm $pi]
                set pos 0; set neg 0; set on {}
                for {set m 0} {$m < $n} {incr m} {
                    set s [expr {[dot $nrm [lindex $pts $m]] - $d}]
                    if {$s > $eps} { set pos 1 } elseif {$s < -$eps} { set neg 1 } else { lappend on $m }
                    if {$pos && $neg} { break }
                }
                if {$pos && $neg} { continue }
                if {$pos} { set nrm [mul -1.0 $nrm] }
                foreach a $on { foreach b $on { foreach c $on {
                    if {$a < $b && $b < $c} { set done($a,$b,$c) 1 }
                }}}
                lappend faces [orderLoop $pts $on $nrm]
            }
        }
    }
    return $faces
}

# Sort the coplanar points IDX counter-clockwise about the normal NRM.
proc ::slideui::mesh::orderLoop {pts idx nrm} {
    set c [centroid $pts $idx]
    set u [unit [sub [lindex $pts [lindex $idx 0]] $c]]
    set v [cross [unit $nrm] $u]
    set keyed {}
    foreach i $idx {
        set r [sub [lindex $pts $i] $c]
        lappend keyed [list [expr {atan2([dot $r $v], [dot $r $u])}] $i]
    }
    return [lmap e [lsort -real -index 0 $keyed] {lindex $e 1}]
}

# Each face becomes a fan of triangles around its centroid (a new point).
proc ::slideui::mesh::triangulate {pts faces} {
    set out {}
    foreach f $faces {
        set c [llength $pts]
        lappend pts [centroid $pts $f]
        set k [llength $f]
        for {set i 0} {$i < $k} {incr i} {
            lappend out [list [lindex $f $i] [lindex $f [expr {($i + 1) % $k}]] $c]
        }
    }
    return [list $pts $out]
}

# Each k-gon becomes k quads: corner, next edge midpoint, centroid, previous edge
# midpoint (one Catmull-Clark topology step without moving points). Edge midpoints
# are shared by the two faces of an edge.
proc ::slideui::mesh::quadrangulate {pts faces} {
    set out {}
    array set mid {}
    foreach f $faces {
        set k [llength $f]
        set m {}
        for {set i 0} {$i < $k} {incr i} {
            set a [lindex $f $i]
            set b [lindex $f [expr {($i + 1) % $k}]]
            set key [expr {min($a, $b)}],[expr {max($a, $b)}]
            if {![info exists mid($key)]} {
                set mid($key) [llength $pts]
                lappend pts [lerp [lindex $pts $a] [lindex $pts $b] 0.5]
            }
            lappend m $mid($key)
        }
        set c [llength $pts]
        lappend pts [centroid $pts $f]
        for {set i 0} {$i < $k} {incr i} {
            lappend out [list [lindex $f $i] [lindex $m $i] $c \
                             [lindex $m [expr {($i + $k - 1) % $k}]]]
        }
    }
    return [list $pts $out]
}

# Replace each face by a pyramid whose apex is where the planes of the neighbouring
# faces meet (the classic stellation: octahedron -> stella octangula, dodecahedron
# -> small stellated dodecahedron). PTS must be centred on the origin.
proc ::slideui::mesh::stellate {pts faces} {
    array set faceOfEdge {}
    set fi 0
    foreach f $faces {
        set k [llength $f]
        for {set i 0} {$i < $k} {incr i} {
            set faceOfEdge([lindex $f $i],[lindex $f [expr {($i + 1) % $k}]]) $fi
        }
        incr fi
    }
    set out {}
    foreach f $faces {
        set nf [faceNormal $pts $f]
        set d [dot $nf [centroid $pts $f]]
        set g [lindex $faces $faceOfEdge([lindex $f 1],[lindex $f 0])]
        set cosine [dot $nf [faceNormal $pts $g]]
        if {$cosine < 1e-6} {
            return -code error "stellate: neighbouring face planes do not meet above the face"
        }
        set apex [llength $pts]
        lappend pts [mul [expr {$d / $cosine}] $nf]
        set k [llength $f]
        for {set i 0} {$i < $k} {incr i} {
            lappend out [list [lindex $f $i] [lindex $f [expr {($i + 1) % $k}]] $apex]
        }
    }
    return [list $pts $out]
}

# A closed lattice ("frame") of the polyhedron PTS/FACES, all quads: each face keeps
# a rim of beams along its edges around a hole; the hole is a tunnel to a smaller
# copy of the surface (scaled by 1 - W/2 about the origin) facing inwards. The hole
# corners are the face corners moved the fraction W towards the face centre, so
# 0 < W < 1. With CORNERS the rims are also split near each vertex (a square corner
# piece plus a beam per edge), which keeps the corners crisp under subdivision.
# The result has genus (number of faces - 1) when the input is a sphere.
proc ::slideui::mesh::frame {pts faces w corners} {
    if {![string is double -strict $w] || $w <= 0 || $w >= 1} {
        return -code error "frame width must be a number between 0 and 1 (exclusive), got \"$w\""
    }
    set s [expr {1.0 - 0.5 * $w}]
    set out {}
    set newPts {}
    # index of point KEY in newPts, created from POSITION on first use
    set id {{key pos} {
        upvar 1 index index newPts newPts
        if {![info exists index($key)]} {
            set index($key) [llength $newPts]
            lappend newPts $pos
        }
        return $index($key)
    }}
    array set index {}
    foreach f $faces {
        set k [llength $f]
        set c [centroid $pts $f]
        for {set i 0} {$i < $k} {incr i} {
            set a [lindex $f $i]
            set b [lindex $f [expr {($i + 1) % $k}]]
            set pa [lindex $pts $a]
            set pb [lindex $pts $b]
            foreach shell {o i} sc [list 1.0 $s] {
                set Pa [apply $id $shell,P,$a [mul $sc $pa]]
                set Pb [apply $id $shell,P,$b [mul $sc $pb]]
                set Oa [apply $id $shell,O,$f,$a [mul $sc [lerp $pa $c $w]]]
                set Ob [apply $id $shell,O,$f,$b [mul $sc [lerp $pb $c $w]]]
                if {$corners} {
                    # corner piece at a: P_a, E_ab, O_a, E_a,prev
                    set prev [lindex $f [expr {($i + $k - 1) % $k}]]
                    set pp [lindex $pts $prev]
                    set Eab [apply $id $shell,E,$a,$b [mul $sc [lerp $pa $pb [expr {0.5 * $w}]]]]
                    set Eba [apply $id $shell,E,$b,$a [mul $sc [lerp $pb $pa [expr {0.5 * $w}]]]]
                    set Eap [apply $id $shell,E,$a,$prev [mul $sc [lerp $pa $pp [expr {0.5 * $w}]]]]
                    set cornerQuad [list $Pa $Eab $Oa $Eap]
                    set beamQuad [list $Eab $Eba $Ob $Oa]
                    set quads [list $cornerQuad $beamQuad]
                } else {
                    set quads [list [list $Pa $Pb $Ob $Oa]]
                }
                foreach q $quads {
                    # the inner shell faces the hollow inside: reversed loops
                    if {$shell eq "i"} { set q [lreverse $q] }
                    lappend out $q
                }
            }
            # tunnel wall between the outer and the inner hole edge
            set Oa [apply $id o,O,$f,$a {}]
            set Ob [apply $id o,O,$f,$b {}]
            set Ia [apply $id i,O,$f,$a {}]
            set Ib [apply $id i,O,$f,$b {}]
            lappend out [list $Oa $Ob $Ib $Ia]
        }
    }
    return [list $newPts $out]
}

# Send a mesh to the viewer: points p<N>_<i>, faces f<N>_<j>, object o<N>.
# Returns the object id.
proc ::slideui::mesh::emit {N pts faces} {
    set i 0
    foreach p $pts {
        slide create point p${N}_$i $p
        incr i
    }
    set ids {}
    set j 0
    foreach f $faces {
        slide create face f${N}_$j [lmap v $f {set v p${N}_$v}]
        lappend ids f${N}_$j
        incr j
    }
    slide create object o$N $ids
    return o$N
}

# Group g<N> holding one instance (i<N>) of the object OBJ. Returns the group id.
proc ::slideui::mesh::wrapInGroup {N obj} {
    slide create group g$N
    slide create instance i$N g$N $obj
    return g$N
}
