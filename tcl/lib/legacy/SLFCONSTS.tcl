# SLFCONSTS.tcl - slideview's compatible version of the legacy SLIDE constants file.
#
# The original file let the Tcl UI code run under a plain `wish`: it set every SLF_
# enum variable that the viewer normally exports. slideview exports them itself, so
# sourcing this file must be harmless: a variable that already exists is left alone
# (the viewer's value wins), and only missing ones are set. Values follow
# spec/slide-language.md sections 4.1 and 11.1 exactly, because slideui arrays and the
# legacy radio buttons store the raw numbers and scene code may compare them.

namespace eval ::slfconsts {
    variable values {
        SLF_OFF 0  SLF_ON 1
        SLF_SOLID 0  SLF_HOLLOW 1
        SLF_INHERIT 0  SLF_WIRE 1  SLF_FLAT 2  SLF_GOURAUD 3  SLF_PHONG 4
        SLF_BOUND 1  SLF_EDGES 2  SLF_FULL 3
        SLF_PARALLEL 0  SLF_PERSPECTIVE 1
        SLF_AMBIENT 0  SLF_DIRECTIONAL 1  SLF_POINT 2  SLF_SPOT 3
        SLF_NULL ""  SLF_INFINITY 1e30
        SLF_TEXMAP 1  SLF_ENVMAP 2
        SLF_VERTEX_SMOOTH 0  SLF_VERTEX_CORNER 1
        SLF_SUBDIVISION_TRIANGLE_TESSELATE 0  SLF_TRIANGLE 0
        SLF_SUBDIVISION_TRIANGLE_BUTTERFLY 1  SLF_BUTTERFLY 1
        SLF_SUBDIVISION_TRIANGLE_ZORIN 2  SLF_ZORIN 2
        SLF_SUBDIVISION_TRIANGLE_LOOP 3  SLF_LOOP 3
        SLF_SUBDIVISION_DOO_SABIN 4  SLF_DOO_SABIN 4
        SLF_SUBDIVISION_CATMULL_CLARK 5  SLF_CATMULL_CLARK 5
        SLF_SUBDIVISION_SHARP_CATMULL_CLARK 5
        SLF_SUBDIVISION_SQRT_3 6
        SLF_ERROR_METRIC_BEST_FIT_PLANE 0  SLF_ERROR_METRIC_LIMIT_DISTANCE 1
        SLF_OFFSET_ANGULAR 0  SLF_OFFSET_ROUNDED 1  SLF_OFFSET_PERFORATED 2
        SLF_TERRAIN_DELAUNAY_INCREMENTAL 0
        SLF_TERRAIN_DELAUNAY_INCREMENTAL_SLOW 1
        SLF_TERRAIN_DELAUNAY_INCREMENTAL_NO_BOUND 2
        SLF_TERRAIN_DELAUNAY_DIVIDE_AND_CONQUER 3
        SLF_TERRAIN_DELAUNAY_DIVIDE_AND_CONQUER_ALTERNATING 4
        SLF_TERRAIN_DELAUNAY_CONVEX_HULL 5
        SLF_VORONOI_OFF 0  SLF_VORONOI_DELAUNAY 1  SLF_VORONOI_DIVIDE_AND_CONQUER 2
        SLF_VORONOI_DIVIDE_AND_CONQUER_ALTERNATING 3  SLF_VORONOI_CONES 4
        SLF_VORONOI_PLANES 5
        SLF_FLOAT_NAIVE 0  SLF_FLOAT 1  SLF_EXACT 2
        SLF_TRIANGLES 0  SLF_QUADRILATERALS 1
        SLF_LINEAR 0  SLF_EXP 1  SLF_EXP2 2
    }
    # The other 2015 subdivision names (spec 11.1): distinct values from 100 up, in
    # the order the spec lists them.
    variable extraSubdivisionNames {
        DOO_SABIN_SELECTIVE DOO_SABIN_SELECTIVE_LIMIT CATMULL_CLARK_TESSELATE
        CATMULL_CLARK_INTERPOLATE CATMULL_CLARK_C2 CATMULL_CLARK_SELECTIVE
        CATMULL_CLARK_OLD CORNER_CUTTING CORNER_ROUNDING CORNER_ROUNDING_TESSELATE
        CORNER_ROUNDING_LOOP CORNER_ROUNDING_SHARP_LOOP CORNER_ROUNDING_BUTTERFLY
        CORNER_ROUNDING_ZORIN CORNER_ROUNDING_SELECTIVE CORNER_ROUNDING_SELECTIVE_LIMIT
        CORNER_ROUNDING_SHARP_SELECTIVE_LIMIT CORNER_ROUNDING_FACET_SHARP_SELECTIVE_LIMIT
        TRIANGLE_LOOP_EDGE_RULE TRIANGLE_SPHERE SQRT_3_SPHERE_BARYCENTER
        SQRT_3_SPHERE_CENTER SQRT_3_SPHERE_RADIUS SQRT_3_SPHERE_CAP_AREA
        SQRT_3_SPHERE_TRIANGLE_AREA SQRT_3_SPHERE_TANGENT SQRT_3_SELECTIVE
        SQRT_3_SELECTIVE_FACET SQRT_4 SQRT_4_SELECTIVE PROGRESSIVE HETEROGENEOUS
        HETEROGENEOUS_STAM_LOOP HETEROGENEOUS_OLD HETEROGENEOUS_TESSELATE PENTAGON
        PENTAGON_TESSELATE GEOMETRIC GEOMETRIC_TESSELATE
    }
}

apply {{} {
    foreach {name value} $::slfconsts::values {
        if {![info exists ::$name]} { set ::$name $value }
    }
    set v 100
    foreach suffix $::slfconsts::extraSubdivisionNames {
        if {![info exists ::SLF_SUBDIVISION_$suffix]} { set ::SLF_SUBDIVISION_$suffix $v }
        incr v
    }
    if {![info exists ::SLF_PI]} { set ::SLF_PI [expr {acos(-1.0)}] }
    # Time-dependent variables the viewer updates every frame; under plain wish they
    # start at 0 so `expr $SLF_TIME` in a scene does not fail.
    foreach name {SLF_TIME SLF_FRAME} {
        if {![info exists ::$name]} { set ::$name 0 }
    }
}}
