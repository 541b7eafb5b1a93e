# The slideui geometry generators, through a fake `slide`: node counts, closedness,
# orientation (every directed edge once, its reverse once), Euler characteristic,
# positive enclosed volume (faces counter-clockwise seen from outside), positions.
source [file join [file dirname [file normalize [info script]]] testlib.tcl]
source [file join $::libDir tkstandin tkstandin.tcl]
package require slideui

proc near {a b {eps 1e-6}} { expr {abs($a - $b) < $eps} }

test grid-counts "CreateSLIDEGrid N 3 2: 12 points, 6 quads, object oN, no group" -setup ::fake::reset -body {
    set id [CreateSLIDEGrid G 3 2]
    list $id [::fake::count point] [::fake::count face] [::fake::count object] \
         [::fake::count group] [::fake::faceSizes oG]
} -result {oG 12 6 1 0 {4 6}}

test grid-geometry "the grid spans -1..1 in x and y at z = 0 and faces +z" -setup ::fake::reset -body {
    CreateSLIDEGrid G 4 4
    set bad {}
    foreach k [array names ::fake::nodes point,*] {
        lassign [lindex $::fake::nodes($k) 0] x y z
        if {$x < -1 - 1e-12 || $x > 1 + 1e-12 || $y < -1 - 1e-12 || $y > 1 + 1e-12 || $z != 0} { lappend bad $k }
    }
    # every quad's signed area in the xy plane is +(2/4)^2
    foreach loop [::fake::objectFaces oG] {
        set area 0.0
        set n [llength $loop]
        for {set i 0} {$i < $n} {incr i} {
            lassign [::fake::point [lindex $loop $i]] x0 y0
            lassign [::fake::point [lindex $loop [expr {($i + 1) % $n}]]] x1 y1
            set area [expr {$area + 0.5 * ($x0 * $y1 - $x1 * $y0)}]
        }
        if {![near $area 0.25]} { lappend bad "area $area" }
    }
    list $bad [::fake::euler oG]
} -result {{} 1}

test grid-boundary "an open grid is not closed (the checker sees the boundary)" -setup ::fake::reset -body {
    CreateSLIDEGrid G 1 1
    string match "*no reverse*" [::fake::closedOriented oG]
} -result 1

test grid-bad-args "nx = 0 or a non-integer is a clear error" -setup ::fake::reset -body {
    list [catch {CreateSLIDEGrid G 0 2} m1] $m1 [catch {CreateSLIDEGrid G 2 x} m2] [::fake::count point]
} -result {1 {CreateSLIDEGrid G: nx must be an integer >= 1, got "0"} 1 0}

foreach n {1 2 4} {
    test cubegrid-$n "CreateSLIDECubeGrid N $n: closed welded cube" -setup ::fake::reset -body {
        set id [CreateSLIDECubeGrid CG $n]
        set V [expr {6 * $n * $n + 2}]
        list $id [expr {[::fake::count point] == $V}] [expr {[::fake::count face] == 6 * $n * $n}] \
             [::fake::closedOriented oCG] [::fake::euler oCG] [near [::fake::volume oCG] 8.0] \
             [lindex $::fake::nodes(instance,iCG) 0] [lindex $::fake::nodes(instance,iCG) 1]
    } -result {gCG 1 1 ok 2 1 gCG oCG}
}

# frames: F faces of the solid -> genus F-1, chi = 2 - 2(F-1); all quads
foreach {proc solid F quadsPerEdge} {
    CreateSLIDETetrahedralFrame Tetrahedron 4 3
    CreateSLIDECubeFrame Cube 6 3
    CreateSLIDEOctahedronFrame Octahedron 8 3
    CreateSLIDECubeFrameWithCorners Cube 6 5
} {
    test frame-$proc "$proc N 0.5: closed, oriented, genus F-1, all quads" -setup ::fake::reset -body {
        set id [$proc Fr 0.5]
        set edges [expr {$F == 4 ? 6 : ($F == 6 ? 12 : 12)}]
        set sizes [::fake::faceSizes oFr]
        list $id [::fake::closedOriented oFr] [::fake::euler oFr] [expr {2 - 2 * ($F - 1)}] \
             [lindex $sizes 0] [expr {[lindex $sizes 1] == 2 * $edges * $quadsPerEdge}] \
             [expr {[::fake::volume oFr] > 0}]
    } -result [list gFr ok [expr {2 - 2 * ($F - 1)}] [expr {2 - 2 * ($F - 1)}] 4 1 1]
}

test frame-volume "a thinner frame encloses less material" -setup ::fake::reset -body {
    CreateSLIDECubeFrame A 0.2
    CreateSLIDECubeFrame B 0.6
    expr {[::fake::volume oA] < [::fake::volume oB] && [::fake::volume oB] < 8.0}
} -result 1

test frame-bad-width "w outside (0,1) is a clear error and creates nothing" -setup ::fake::reset -body {
    list [catch {CreateSLIDECubeFrame X 1.5} m] $m [::fake::count point]
} -result {1 {frame width must be a number between 0 and 1 (exclusive), got "1.5"} 0}

test octastar "CreateSLIDEOctaStar: the stella octangula, 24 triangles, apexes at (+-1,+-1,+-1)" -setup ::fake::reset -body {
    set id [CreateSLIDEOctaStar OS]
    set apex 0
    foreach k [array names ::fake::nodes point,*] {
        lassign [lindex $::fake::nodes($k) 0] x y z
        if {[near [expr {abs($x)}] 1] && [near [expr {abs($y)}] 1] && [near [expr {abs($z)}] 1]} { incr apex }
    }
    list $id [::fake::closedOriented oOS] [::fake::euler oOS] [::fake::faceSizes oOS] $apex \
         [near [::fake::volume oOS] 4.0]
} -result {gOS ok 2 {3 24} 8 1}

test dodecastar "CreateSLIDEDodecaStar: small stellated dodecahedron, 60 triangles" -setup ::fake::reset -body {
    set id [CreateSLIDEDodecaStar DS]
    # apexes: 12 points at one radius, larger than the dodecahedron's sqrt(3)
    set radii {}
    foreach k [array names ::fake::nodes point,*] {
        lassign [lindex $::fake::nodes($k) 0] x y z
        set r [expr {sqrt($x * $x + $y * $y + $z * $z)}]
        if {$r > 1.8} { lappend radii [format %.6f $r] }
    }
    list $id [::fake::closedOriented oDS] [::fake::euler oDS] [::fake::faceSizes oDS] \
         [llength $radii] [llength [lsort -unique $radii]] [::fake::count point]
} -result {gDS ok 2 {3 60} 12 1 32}

# CreateSLIDEPolyhedrons: the groups real scenes instance, with V/E/F of each solid
set polyTable {
    Tetrahedron 4 4 {3 4}  Tetrahedron1 8 12 {3 12}  Tetrahedron2 14 12 {4 12}
    Cube 8 6 {4 6}  Cube1 14 24 {3 24}  Cube2 26 24 {4 24}
    Octahedron 6 8 {3 8}  Octahedron1 14 24 {3 24}
    CubeOctahedron 12 14 {3 8 4 6}  CubeOctahedron1 26 48 {3 48}
    Dodecahedron 20 12 {5 12}  Dodecahedron1 32 60 {3 60}  Dodecahedron2 62 60 {4 60}
    Icosahedron 12 20 {3 20}  Icosahedron1 32 60 {3 60}
    DodecahedronIcosahedron 30 32 {3 20 5 12}  DodecahedronIcosahedron1 62 120 {3 120}
}
::fake::reset
set made [CreateSLIDEPolyhedrons]
test polyhedrons-groups "CreateSLIDEPolyhedrons makes exactly the spec's 17 groups" -body {
    set want [lmap {n v f s} $polyTable {set n g$n}]
    list [expr {[lsort $made] eq [lsort $want]}] [lsort [slide list group]] eq [lsort $want]
} -result [list 1 [lsort [lmap {n v f s} $polyTable {set n g$n}]] eq [lsort [lmap {n v f s} $polyTable {set n g$n}]]]

foreach {name V F sizes} $polyTable {
    test poly-$name "$name: V=$V F=$F, closed, oriented, chi 2, positive volume" -body {
        set out [list [::fake::vertexCount o$name] [llength [::fake::objectFaces o$name]] [::fake::faceSizes o$name] \
                     [::fake::closedOriented o$name] [::fake::euler o$name] \
                     [expr {[::fake::volume o$name] > 0}]]
        set out
    } -result [list $V $F $sizes ok 2 1]
}

test poly-regular "regular solids: all edges of equal length, all points on one sphere" -body {
    set bad {}
    foreach name {Tetrahedron Cube Octahedron Dodecahedron Icosahedron CubeOctahedron DodecahedronIcosahedron} {
        set lens {}; set radii {}
        foreach loop [::fake::objectFaces o$name] {
            set n [llength $loop]
            for {set i 0} {$i < $n} {incr i} {
                lassign [::fake::point [lindex $loop $i]] ax ay az
                lassign [::fake::point [lindex $loop [expr {($i + 1) % $n}]]] bx by bz
                lappend lens [format %.6f [expr {sqrt(($ax-$bx)**2 + ($ay-$by)**2 + ($az-$bz)**2)}]]
                lappend radii [format %.6f [expr {sqrt($ax**2 + $ay**2 + $az**2)}]]
            }
        }
        if {[llength [lsort -unique $lens]] != 1 || [llength [lsort -unique $radii]] != 1} { lappend bad $name }
    }
    set bad
} -result {}

test poly-variants-same-volume "the triangulated and quad variants enclose the same volume" -body {
    list [near [::fake::volume oCube1] 8.0] [near [::fake::volume oCube2] 8.0] \
         [near [::fake::volume oDodecahedron1] [::fake::volume oDodecahedron]] \
         [near [::fake::volume oDodecahedron2] [::fake::volume oDodecahedron]]
} -result {1 1 1 1}

test poly-twice "calling a generator twice with the same name is the viewer's duplicate-id error" -body {
    CreateSLIDEPolyhedrons
} -returnCodes error -match glob -result {*already in use*}

finishTests
