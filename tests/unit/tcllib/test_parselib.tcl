# parselib: CreateSTLObject (through `slide import`) and the Tcl SIF reader.
source [file join [file dirname [file normalize [info script]]] testlib.tcl]
package require parselib

set fx [file join $::testDir fixtures]

test sif-tetra "a 0-based SIF tetrahedron: 4 points (unused dropped), 4 faces, closed, oriented; points numbered in order of first use" -setup ::fake::reset -body {
    set id [CreateSIFObject Tet [file join $fx tetra.sif]]
    list $id [::fake::count point] [::fake::count face] [::fake::closedOriented oTet] \
         [expr {[::fake::volume oTet] > 0}] [::fake::point pTet_1] [::fake::point pTet_2]
} -result {oTet 4 4 ok 1 {0 1 0} {1 0 0}}

test sif-cube-1based "1-based quads, upper-case keywords: a closed unit cube of volume 1" -setup ::fake::reset -body {
    CreateSIFObject Cube [file join $fx cube_quads.sif]
    list [::fake::count point] [::fake::faceSizes oCube] [::fake::closedOriented oCube] \
         [format %.6f [::fake::volume oCube]]
} -result {8 {4 6} ok 1.000000}

test sif-lumps "each lump indexes its own vertices" -setup ::fake::reset -body {
    CreateSIFObject Two [file join $fx two_lumps.sif]
    lmap f [lindex $::fake::nodes(object,oTwo) 0] {
        lmap p [lindex $::fake::nodes(face,$f) 0] {lindex [::fake::point $p] 0}
    }
} -result {{0 1 0} {5 6 5}}

test sif-shells "a shell with its own vertex list indexes it from 0" -setup ::fake::reset -body {
    CreateSIFObject Sh [file join $fx two_shells.sif]
    lmap f [lindex $::fake::nodes(object,oSh) 0] {
        lmap p [lindex $::fake::nodes(face,$f) 0] {lindex [::fake::point $p] 0}
    }
} -result {{0 1 0} {7 8 7}}

test sif-unbalanced "unbalanced parentheses: a clear error, nothing created" -setup ::fake::reset -body {
    list [catch {CreateSIFObject B [file join $fx bad_unbalanced.sif]} m] [string match "*unbalanced parentheses*not closed*" $m] [::fake::count point]
} -result {1 1 0}

test sif-bad-index "an index out of range names the facet" -setup ::fake::reset -body {
    list [catch {CreateSIFObject B [file join $fx bad_index.sif]} m] [string match "*facet 1 of lump 1 uses vertex 7, but the lump has 3 vertices" $m] [::fake::count point]
} -result {1 1 0}

test sif-bad-number "a non-numeric coordinate is a clear error" -setup ::fake::reset -body {
    catch {CreateSIFObject B [file join $fx bad_number.sif]} m
    string match {*vertex coordinate "zero" is not a number} $m
} -result 1

test sif-no-facets "a file without facets is a clear error" -setup ::fake::reset -body {
    catch {CreateSIFObject B [file join $fx no_facets.sif]} m
    string match "*no facets found*" $m
} -result 1

test sif-missing "a missing file is a clear error naming it" -setup ::fake::reset -body {
    catch {CreateSIFObject B nowhere.sif} m
    string match {CreateSIFObject: cannot read "nowhere.sif"*} $m
} -result 1

test sif-empty-text "empty and comment-only input" -body {
    catch {::parselib::sif::parse "; nothing\n" x.sif} m
    set m
} -result {CreateSIFObject: x.sif: no facets found (expected (t i j k) or (f i j k ...) forms)}

test stl-import "CreateSTLObject NAME FILE imports into oNAME through slide import and returns it" -setup ::fake::reset -body {
    set id [CreateSTLObject SURF [file join $fx triangle_ascii.stl]]
    list $id [lindex $::fake::log end 0] [lindex $::fake::log end 2] \
         [expr {[lindex $::fake::log end 3] eq [file normalize [file join $fx triangle_ascii.stl]]}]
} -result {oSURF import oSURF 1}

test stl-scene-dir "a relative name is found in SLF_SCENE_DIR (the scene's folder)" -setup ::fake::reset -body {
    set ::SLF_SCENE_DIR $fx
    set id [CreateSTLObject tile triangle_ascii.stl]
    unset ::SLF_SCENE_DIR
    set id
} -result otile

test stl-missing "a missing STL is a clear error, and nothing is imported" -setup ::fake::reset -body {
    list [catch {CreateSTLObject X missing.stl} m] [string match {CreateSTLObject: cannot read "missing.stl"*} $m] [llength $::fake::log]
} -result {1 1 0}

test stl-bad-name "a name that cannot be a node id is rejected" -body {
    CreateSTLObject "a b" [file join $fx triangle_ascii.stl]
} -returnCodes error -result {CreateSTLObject: "a b" is not usable as a node name}

finishTests
