# polyhedra.tcl - the regular and semi-regular solids, and CreateSLIDEPolyhedrons.
#
# CreateSLIDEPolyhedrons (no arguments) makes, for each solid S, the object oS and
# the group gS (one instance iS), and numbered variants:
#   S1  every face split into a fan of triangles about its centre (all triangles,
#       for the triangle-only subdivision schemes)
#   S2  every face split into quads through its centre and edge midpoints (all quads)
# Groups: gTetrahedron gTetrahedron1 gTetrahedron2 gCube gCube1 gCube2 gOctahedron
# gOctahedron1 gCubeOctahedron gCubeOctahedron1 gDodecahedron gDodecahedron1
# gDodecahedron2 gIcosahedron gIcosahedron1 gDodecahedronIcosahedron
# gDodecahedronIcosahedron1 (the names real scenes instance).
# The solids are centred on the origin; faces come from the convex hull of the
# vertices, so they are exact and counter-clockwise seen from outside.

namespace eval ::slideui {
    variable polyhedronCache
    array set polyhedronCache {}
}

proc ::slideui::polyhedronVertices {solid} {
    set phi [expr {(1.0 + sqrt(5.0)) / 2.0}]
    set iphi [expr {1.0 / $phi}]
    set pts {}
    switch -- $solid {
        Tetrahedron { return {{1 1 1} {1 -1 -1} {-1 1 -1} {-1 -1 1}} }
        Cube {
            foreach x {-1 1} { foreach y {-1 1} { foreach z {-1 1} { lappend pts [list $x $y $z] } } }
        }
        Octahedron { return {{1 0 0} {-1 0 0} {0 1 0} {0 -1 0} {0 0 1} {0 0 -1}} }
        CubeOctahedron {
            foreach a {-1 1} { foreach b {-1 1} {
                lappend pts [list $a $b 0] [list $a 0 $b] [list 0 $a $b]
            } }
        }
        Dodecahedron {
            foreach x {-1 1} { foreach y {-1 1} { foreach z {-1 1} { lappend pts [list $x $y $z] } } }
            foreach a {-1 1} { foreach b {-1 1} {
                lappend pts [list 0 [expr {$a * $iphi}] [expr {$b * $phi}]] \
                            [list [expr {$a * $iphi}] [expr {$b * $phi}] 0] \
                            [list [expr {$a * $phi}] 0 [expr {$b * $iphi}]]
            } }
        }
        Icosahedron {
            foreach a {-1 1} { foreach b {-1 1} {
                lappend pts [list 0 $a [expr {$b * $phi}]] \
                            [list $a [expr {$b * $phi}] 0] \
                            [list [expr {$a * $phi}] 0 $b]
            } }
        }
        DodecahedronIcosahedron {
            # the icosidodecahedron: 30 vertices, 20 triangles and 12 pentagons
            foreach a {-1 1} {
                set v [expr {$a * $phi}]
                lappend pts [list 0 0 $v] [list 0 $v 0] [list $v 0 0]
            }
            foreach a {-1 1} { foreach b {-1 1} { foreach c {-1 1} {
                set x [expr {$a * 0.5}]
                set y [expr {$b * $phi / 2.0}]
                set z [expr {$c * $phi * $phi / 2.0}]
                lappend pts [list $x $y $z] [list $z $x $y] [list $y $z $x]
            } } }
        }
        default { return -code error "unknown polyhedron \"$solid\"" }
    }
    return $pts
}

# {pts faces} of a solid; the hull is computed once per solid and cached.
proc ::slideui::polyhedronMesh {solid} {
    variable polyhedronCache
    if {![info exists polyhedronCache($solid)]} {
        set pts [polyhedronVertices $solid]
        set polyhedronCache($solid) [list $pts [mesh::convexFaces $pts]]
    }
    return $polyhedronCache($solid)
}

proc ::slideui::makePolyhedron {solid variant} {
    lassign [polyhedronMesh $solid] pts faces
    switch -- $variant {
        ""  {}
        1   { lassign [mesh::triangulate $pts $faces] pts faces }
        2   { lassign [mesh::quadrangulate $pts $faces] pts faces }
    }
    set N $solid$variant
    return [mesh::wrapInGroup $N [mesh::emit $N $pts $faces]]
}

proc CreateSLIDEPolyhedrons {} {
    set made {}
    foreach {solid variants} {
        Tetrahedron {"" 1 2}  Cube {"" 1 2}  Octahedron {"" 1}  CubeOctahedron {"" 1}
        Dodecahedron {"" 1 2}  Icosahedron {"" 1}  DodecahedronIcosahedron {"" 1}
    } {
        foreach v $variants { lappend made [::slideui::makePolyhedron $solid $v] }
    }
    return $made
}
