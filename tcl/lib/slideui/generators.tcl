# generators.tcl - geometry generators that build nodes through `slide create`.
#
#   CreateSLIDEGrid N nx ny              object oN: nx by ny quads on [-1,1]^2, z = 0,
#                                        facing +z (scenes place six of them with
#                                        translate (0 0 1) and rotations into a cube)
#   CreateSLIDECubeGrid N n              group gN: closed cube [-1,1]^3, n x n quads a side
#   CreateSLIDETetrahedralFrame N w      group gN: closed quad lattice of a tetrahedron
#   CreateSLIDECubeFrame N w             group gN: ... of a cube
#   CreateSLIDECubeFrameWithCorners N w  group gN: cube lattice with corner pieces
#   CreateSLIDEOctahedronFrame N w       group gN: ... of an octahedron
#   CreateSLIDEOctaStar N                group gN: stella octangula (24 triangles)
#   CreateSLIDEDodecaStar N              group gN: small stellated dodecahedron (60)
# Every group gN holds one instance iN of the object oN; points are pN_<i> and faces
# fN_<j>. Closed results are consistently oriented: counter-clockwise seen from
# outside. Each proc returns the id it made (oN or gN).

proc ::slideui::checkCount {what value {min 1}} {
    if {![string is integer -strict $value] || $value < $min} {
        return -code error "$what must be an integer >= $min, got \"$value\""
    }
}

# nx by ny quads over [-1,1]^2 in the plane z = 0, normal +z. Returns {pts faces}.
proc ::slideui::gridMesh {nx ny} {
    set pts {}
    for {set j 0} {$j <= $ny} {incr j} {
        for {set i 0} {$i <= $nx} {incr i} {
            lappend pts [list [expr {-1.0 + 2.0 * $i / $nx}] [expr {-1.0 + 2.0 * $j / $ny}] 0.0]
        }
    }
    set faces {}
    set row [expr {$nx + 1}]
    for {set j 0} {$j < $ny} {incr j} {
        for {set i 0} {$i < $nx} {incr i} {
            set a [expr {$j * $row + $i}]
            lappend faces [list $a [expr {$a + 1}] [expr {$a + 1 + $row}] [expr {$a + $row}]]
        }
    }
    return [list $pts $faces]
}

proc CreateSLIDEGrid {N nx ny} {
    ::slideui::checkCount "CreateSLIDEGrid $N: nx" $nx
    ::slideui::checkCount "CreateSLIDEGrid $N: ny" $ny
    lassign [::slideui::gridMesh $nx $ny] pts faces
    return [::slideui::mesh::emit $N $pts $faces]
}

# The cube [-1,1]^3 with n x n quads per side, welded into one closed mesh.
proc ::slideui::cubeGridMesh {n} {
    lassign [gridMesh $n $n] gpts gfaces
    # For each side: how a grid point (s, t) maps into space. The grid's u x v is
    # the outward normal, so the grid's counter-clockwise quads stay outward.
    set sides {
        {$s $t 1.0}   {$t $s -1.0}
        {1.0 $s $t}   {-1.0 $t $s}
        {$t 1.0 $s}   {$s -1.0 $t}
    }
    set pts {}
    set faces {}
    foreach side $sides {
        set base [llength $pts]
        foreach p $gpts {
            lassign $p s t
            lappend pts [subst $side]
        }
        foreach f $gfaces { lappend faces [lmap v $f {expr {$v + $base}}] }
    }
    return [mesh::weld $pts $faces]
}

proc CreateSLIDECubeGrid {N n} {
    ::slideui::checkCount "CreateSLIDECubeGrid $N: n" $n
    lassign [::slideui::cubeGridMesh $n] pts faces
    return [::slideui::mesh::wrapInGroup $N [::slideui::mesh::emit $N $pts $faces]]
}

proc ::slideui::frameGroup {N solid w corners} {
    lassign [polyhedronMesh $solid] pts faces
    lassign [mesh::frame $pts $faces $w $corners] pts faces
    return [mesh::wrapInGroup $N [mesh::emit $N $pts $faces]]
}

proc CreateSLIDETetrahedralFrame {N w} { return [::slideui::frameGroup $N Tetrahedron $w 0] }
proc CreateSLIDECubeFrame {N w} { return [::slideui::frameGroup $N Cube $w 0] }
proc CreateSLIDECubeFrameWithCorners {N w} { return [::slideui::frameGroup $N Cube $w 1] }
proc CreateSLIDEOctahedronFrame {N w} { return [::slideui::frameGroup $N Octahedron $w 0] }

proc ::slideui::starGroup {N solid} {
    lassign [polyhedronMesh $solid] pts faces
    lassign [mesh::stellate $pts $faces] pts faces
    return [mesh::wrapInGroup $N [mesh::emit $N $pts $faces]]
}

proc CreateSLIDEOctaStar {N} { return [::slideui::starGroup $N Octahedron] }
proc CreateSLIDEDodecaStar {N} { return [::slideui::starGroup $N Dodecahedron] }
