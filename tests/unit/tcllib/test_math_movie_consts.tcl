# MATH.tcl values, SLFCONSTS.tcl values and harmlessness, MOVIE.tcl's player.
source [file join [file dirname [file normalize [info script]]] testlib.tcl]

# SLFCONSTS must not override what the viewer already exported: set one on purpose.
set SLF_WIRE 1
set SLF_TIME 2.5
source [file join $::libDir legacy SLFCONSTS.tcl]
source [file join $::libDir legacy MATH.tcl]

proc near {a b {eps 1e-9}} { expr {abs($a - $b) < $eps} }

test consts-confirmed "the spec 4.1 values" -body {
    list $SLF_OFF $SLF_ON $SLF_SOLID $SLF_HOLLOW $SLF_INHERIT $SLF_WIRE $SLF_FLAT $SLF_GOURAUD \
         $SLF_PHONG $SLF_BOUND $SLF_EDGES $SLF_FULL $SLF_PARALLEL $SLF_PERSPECTIVE \
         $SLF_AMBIENT $SLF_DIRECTIONAL $SLF_POINT $SLF_SPOT
} -result {0 1 0 1 0 1 2 3 4 1 2 3 0 1 0 1 2 3}

test consts-11-1 "the spec 11.1 families and aliases" -body {
    list $SLF_SUBDIVISION_TRIANGLE_TESSELATE $SLF_TRIANGLE $SLF_BUTTERFLY $SLF_ZORIN $SLF_LOOP \
         $SLF_DOO_SABIN $SLF_CATMULL_CLARK $SLF_SUBDIVISION_CATMULL_CLARK \
         $SLF_SUBDIVISION_SHARP_CATMULL_CLARK $SLF_SUBDIVISION_SQRT_3 \
         $SLF_OFFSET_ANGULAR $SLF_OFFSET_ROUNDED $SLF_OFFSET_PERFORATED \
         $SLF_TERRAIN_DELAUNAY_DIVIDE_AND_CONQUER $SLF_TERRAIN_DELAUNAY_CONVEX_HULL \
         $SLF_VORONOI_OFF $SLF_VORONOI_PLANES $SLF_FLOAT_NAIVE $SLF_FLOAT $SLF_EXACT \
         $SLF_TRIANGLES $SLF_QUADRILATERALS $SLF_TEXMAP $SLF_ENVMAP $SLF_VERTEX_CORNER \
         $SLF_ERROR_METRIC_LIMIT_DISTANCE $SLF_LINEAR $SLF_EXP2 [string length $SLF_NULL] \
         [expr {$SLF_INFINITY >= 1e30}]
} -result {0 0 1 2 3 4 5 5 5 6 0 1 2 3 5 0 5 0 1 2 0 1 1 2 1 1 0 2 0 1}

test consts-2015-names "the other 2015 subdivision names are distinct, from 100 up" -body {
    set vals {}
    foreach v [info globals SLF_SUBDIVISION_*] {
        if {[set ::$v] >= 100} { lappend vals [set ::$v] }
    }
    list [llength $vals] [llength [lsort -unique $vals]] [tcl::mathfunc::min {*}$vals] \
         $SLF_SUBDIVISION_CORNER_ROUNDING_TESSELATE
} -result {39 39 100 109}

test consts-harmless "existing values are kept; sourcing twice changes nothing" -body {
    set SLF_FLAT 2
    set before [lsort [info globals SLF_*]]
    source [file join $::libDir legacy SLFCONSTS.tcl]
    list $SLF_WIRE $SLF_TIME [expr {[lsort [info globals SLF_*]] eq $before}]
} -result {1 2.5 1}

test math-deg-rad "DegToRad / RadToDeg" -body {
    list [near [DegToRad 180] $SLF_PI] [near [DegToRad 90] [expr {$SLF_PI / 2}]] \
         [near [RadToDeg $SLF_PI] 180] [near [RadToDeg [DegToRad 33.3]] 33.3] [DegToRad 0]
} -result {1 1 1 1 0.0}

test math-min-max "Min / Max compare numerically" -body {
    list [Min 3 10] [Max 3 10] [Min -2.5 -2.4] [Max 9 10.0] [Min 4 4]
} -result {3 10 -2.5 10.0 4}

test math-oscillate "Oscillate is 0 at t=0, 1 at half a period, always within 0..1" -body {
    set out {}
    set SLF_TIME 0;    lappend out [near [Oscillate] 0]
    set SLF_TIME 0.5;  lappend out [near [Oscillate] 1]
    set SLF_TIME 2.25; lappend out [near [Oscillate] 0.5]
    set SLF_TIME 3;    lappend out [near [Oscillate 4] 0.5]
    set ok 1
    foreach t {0.1 0.7 1.3 5.9 100.01} {
        set SLF_TIME $t
        set v [Oscillate]
        if {$v < 0 || $v > 1} { set ok 0 }
    }
    lappend out $ok
} -result {1 1 1 1 1}

test math-bad-arg "a non-number is a Tcl error, not a crash" -body {
    DegToRad abc
} -returnCodes error -match glob -result {*}

# MOVIE.tcl under the stand-ins, with a fake slfwin that counts RIB writes and
# records which frame each write saw.
source [file join $::libDir tkstandin tkstandin.tcl]
source [file join $::libDir legacy MOVIE.tcl]
set ::ribWrites {}
proc slfwin {sub args} {
    if {$sub ne "handleWriteRIB"} { return -code error "slfwin: unknown $sub" }
    lappend ::ribWrites $::rib_frame
}

test movie-ui "CreateMovieUI PARENT NAME MIN MAX WINX WINY (GearMovie.slf's call)" -body {
    set root [CreateMovieUI .slfWINDOW rib 0 5000 75 600]
    list $root $rib_frame $rib_play $rib_record [wm geometry $root] \
         [.slfWINDOW.slf_rib.frame cget -to] [winfo class .slfWINDOW.slf_rib.buttons.play]
} -result {.slfWINDOW.slf_rib 0 0 0 +75+600 5000 Button}

test movie-idle "MovieUpdate does nothing until Play" -body {
    MovieUpdate; MovieUpdate
    set rib_frame
} -result 0

test movie-play "Play advances one frame per update and stops at MAX" -body {
    CreateMovieUI .slfWINDOW short 3 6 0 0
    .slfWINDOW.slf_short.buttons.play invoke
    set seen {}
    for {set i 0} {$i < 6} {incr i} { MovieUpdate; lappend seen $short_frame }
    list $seen $short_play
} -result {{4 5 6 6 6 6} 0}

test movie-rib-delayed "with write RIB on, each frame's RIB is written one update later, every frame once" -body {
    set ::ribWrites {}
    set rib_frame 10
    set rib_max 13
    .slfWINDOW.slf_rib.buttons.record invoke
    PlayMovie rib
    for {set i 0} {$i < 6} {incr i} { MovieUpdate }
    list $::ribWrites $rib_frame $rib_play
} -result {{10 11 12 13} 13 0}

test movie-stop-rewind "Stop and Rewind" -body {
    set rib_max 5000
    PlayMovie rib
    MovieUpdate
    .slfWINDOW.slf_rib.buttons.stop invoke
    set f $rib_frame
    MovieUpdate
    .slfWINDOW.slf_rib.buttons.rewind invoke
    list $f $rib_frame $rib_play
} -result {14 0 0}

test movie-write-error "a failing RIB writer turns recording off with a message, the movie goes on" -body {
    rename slfwin {}
    set rib_record 1
    PlayMovie rib
    MovieUpdate
    MovieUpdate
    list $rib_record $rib_frame
} -result {0 2} -errorOutput "MOVIE.tcl: stopped writing RIB files: WriteRibFile: the viewer's slfwin command is not available\n"

test movie-unknown "PlayMovie of an unknown movie is a clear error" -body {
    PlayMovie nope
} -returnCodes error -result {no movie "nope" (CreateMovieUI first)}

test movie-bad-range "CreateMovieUI with max below min is a clear error" -body {
    CreateMovieUI .slfWINDOW bad 10 5 0 0
} -returnCodes error -result {CreateMovieUI bad: max 5 is below min 10}

finishTests
