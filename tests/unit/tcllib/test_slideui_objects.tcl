# CreateSLIDE<Kind>Object: the global arrays and their defaults (seed + spec 11.1).
source [file join [file dirname [file normalize [info script]]] testlib.tcl]
source [file join $::libDir tkstandin tkstandin.tcl]
package require slideui

# Expected defaults, written out by hand from the seed's default tables and spec
# 11.1 (numbers, as the arrays store them).
set common {lod 3 shading 0 solid 0}
set expected [dict create \
    Mesh $common ConvexHull $common Object $common \
    Group {lod 3 shading 0} \
    Terrain [dict merge $common {type 3 voronoi 0 accuracy 1 random 0 drawdelaunay 1 drawvertices 0}] \
    GeneralFace [dict merge $common {type 3 voronoi 0 accuracy 1 random 0 offsets 0
        offsetmin 0.0 offsetmax 0.0 drawcontours 0 drawvertices 0 drawCDT 1 drawoffset 0}] \
    Subdivision [dict merge $common {type 5 subdivisions 0 drawcontrols 0 drawvertices 0
        drawcurrent 0 errormetric 0 weightededges 0 weight 1.0 tolerance 0.01
        facetsmax 10000 a 0.0 b 0.0}] \
    Offset [dict merge $common {type 0 height 0.0 width 0.0 drawcontrols 0}] \
    Dual [dict merge $common {drawcontrols 0}] \
    Mirror [dict merge $common {drawcontrols 0}]]

dict for {kind fields} $expected {
    test defaults-$kind "CreateSLIDE${kind}Object makes the array with the seed's defaults" -body {
        CreateSLIDE${kind}Object a$kind
        set got [lsort -stride 2 [array get a$kind]]
        set want [lsort -stride 2 $fields]
        expr {$got eq $want ? "ok" : "got $got, want $want"}
    } -result ok
}

test defaults-are-the-SLF-constants "flag defaults equal the SLF_ globals" -body {
    CreateSLIDESubdivisionObject s
    CreateSLIDEOffsetObject o
    CreateSLIDETerrainObject t
    list [expr {$s(type) == $SLF_SUBDIVISION_CATMULL_CLARK}] [expr {$s(lod) == $SLF_FULL}] \
         [expr {$o(type) == $SLF_OFFSET_ANGULAR}] \
         [expr {$t(type) == $SLF_TERRAIN_DELAUNAY_DIVIDE_AND_CONQUER}] \
         [expr {$t(drawdelaunay) == $SLF_ON}] [expr {$t(accuracy) == $SLF_FLOAT}]
} -result {1 1 1 1 1 1}

test object-resets "calling Object again restores the defaults" -body {
    CreateSLIDESubdivisionObject r
    set r(subdivisions) 4
    set r(type) 0
    CreateSLIDESubdivisionObject r
    list $r(subdivisions) $r(type)
} -result {0 5}

test object-returns-name "the Object proc returns the array name" -body {
    CreateSLIDEDualObject myDual
} -result myDual

test object-scalar-conflict "a scalar of that name is a clear error" -body {
    set scalarThing 1
    CreateSLIDEMirrorObject scalarThing
} -returnCodes error -match glob -result {*"scalarThing" is a scalar variable*}

test object-inside-proc "arrays are global even when made inside a proc" -body {
    proc makeIt {} { CreateSLIDEOffsetObject inProc }
    makeIt
    info exists ::inProc(height)
} -result 1

test consts-loaded "slideui works without the viewer's constants (SLFCONSTS fallback)" -body {
    list $SLF_CATMULL_CLARK $SLF_SUBDIVISION_SQRT_3 $SLF_OFFSET_PERFORATED $SLF_EXACT
} -result {5 6 2 2}

finishTests
