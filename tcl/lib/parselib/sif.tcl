# sif.tcl - a tolerant reader for SIF, the Berkeley Solid Interchange Format (the
# CyberCut / SIF_SFF s-expressions), e.g.
#
#   (SIF_SFF (version 1 0) (units mm)
#     (lump
#       (vertices (v 0 0 0) (v 1 0 0) (v 0 1 0) (v 0 0 1))
#       (shell (triangles (t 0 2 1) (t 0 1 3) (t 0 3 2) (t 1 2 3)))))
#
# What it accepts, so files from different SIF writers load:
#   - vertices as (v x y z) / (vertex x y z) / (vert x y z), anywhere; a vertex
#     list's head (vertices, verts, vertex_list, ...) does not matter;
#   - facets as (t i j k) / (tri ...) / (triangle ...) / (f ...) / (face ...) /
#     (facet ...) / (q ...) / (quad ...) / (poly ...) / (polygon ...) with three or
#     more indices;
#   - indices are local to the enclosing (lump ...), or to a shell that has a vertex
#     list of its own (the whole file when there is neither); they are 0-based, or
#     1-based when a scope's indices run 1..N;
#   - comments from ';' to the end of a line; any other (key ...) form is skipped;
#   - keywords are case-insensitive.
# Errors name the file and what is wrong (unbalanced parentheses, a bad number, an
# index out of range, no facets); nothing is created before the file parsed.

namespace eval ::parselib::sif {
    variable vertexHeads {v vertex vert}
    variable facetHeads  {t tri triangle f face facet q quad poly polygon}
}

# Text -> nested Tcl lists (one per parenthesised form).
proc ::parselib::sif::readForms {text file} {
    regsub -all -line {;.*$} $text "" text
    set stack [list {}]
    foreach tok [regexp -all -inline {\(|\)|[^\s()]+} $text] {
        if {$tok eq "("} {
            lappend stack {}
        } elseif {$tok eq ")"} {
            if {[llength $stack] < 2} {
                return -code error "CreateSIFObject: $file: unbalanced parentheses (an extra ')')"
            }
            set form [lindex $stack end]
            set stack [lrange $stack 0 end-1]
            set top [lindex $stack end]
            lappend top [list form $form]
            lset stack end $top
        } else {
            set top [lindex $stack end]
            lappend top [list atom $tok]
            lset stack end $top
        }
    }
    if {[llength $stack] != 1} {
        return -code error "CreateSIFObject: $file: unbalanced parentheses ([expr {[llength $stack] - 1}] '(' not closed)"
    }
    return [lindex $stack 0]
}

# Parse TEXT; returns {points faces} with face indices into points (global, 0-based).
proc ::parselib::sif::parse {text file} {
    set forms [readForms $text $file]
    set scope [dict create verts {} faces {}]
    set lumps {}
    walk $forms scope lumps $file
    lappend lumps $scope
    set pts {}
    set faces {}
    set lumpNo 0
    foreach lump $lumps {
        set verts [dict get $lump verts]
        set lfaces [dict get $lump faces]
        incr lumpNo
        if {[llength $lfaces] == 0} { continue }
        set n [llength $verts]
        set lo Inf; set hi -Inf
        foreach f $lfaces { foreach i $f { set lo [expr {min($lo, $i)}]; set hi [expr {max($hi, $i)}] } }
        set base [expr {($lo >= 1 && $hi == $n) ? 1 : 0}]
        set offset [llength $pts]
        lappend pts {*}$verts
        set k 0
        foreach f $lfaces {
            incr k
            set loop {}
            foreach i $f {
                set j [expr {$i - $base}]
                if {$j < 0 || $j >= $n} {
                    return -code error "CreateSIFObject: $file: facet $k of lump $lumpNo uses vertex $i, but the lump has $n vertices"
                }
                lappend loop [expr {$j + $offset}]
            }
            if {[llength [lsort -unique $loop]] < 3} {
                return -code error "CreateSIFObject: $file: facet $k of lump $lumpNo is degenerate ($f)"
            }
            lappend faces $loop
        }
    }
    if {[llength $faces] == 0} {
        return -code error "CreateSIFObject: $file: no facets found (expected (t i j k) or (f i j k ...) forms)"
    }
    # keep only the vertices the facets use, in order of first use
    array set used {}
    set outPts {}
    set outFaces {}
    foreach f $faces {
        set loop {}
        foreach i $f {
            if {![info exists used($i)]} {
                set used($i) [llength $outPts]
                lappend outPts [lindex $pts $i]
            }
            lappend loop $used($i)
        }
        lappend outFaces $loop
    }
    return [list $outPts $outFaces]
}

# True when one of FORMS is a list of vertex forms: such a form (a lump, or a shell
# with vertices of its own) opens a fresh index scope.
proc ::parselib::sif::hasVertexList {forms} {
    variable vertexHeads
    foreach item $forms {
        lassign $item kind body
        if {$kind ne "form"} { continue }
        foreach child [lrange $body 1 end] {
            lassign $child ck cbody
            if {$ck eq "form" && [lindex $cbody 0 0] eq "atom"
                    && [string tolower [lindex $cbody 0 1]] in $vertexHeads} {
                return 1
            }
        }
    }
    return 0
}

# Visit FORMS, adding vertices and facets to the scope variable SCOPEVAR; a lump
# opens a fresh scope, appended to LUMPSVAR when it closes.
proc ::parselib::sif::walk {forms scopeVar lumpsVar file} {
    variable vertexHeads
    variable facetHeads
    upvar 1 $scopeVar scope $lumpsVar lumps
    foreach item $forms {
        lassign $item kind body
        if {$kind ne "form" || [llength $body] == 0} { continue }
        lassign [lindex $body 0] hk head
        set head [string tolower $head]
        set rest [lrange $body 1 end]
        set atoms [lmap e $rest {expr {[lindex $e 0] eq "atom" ? [lindex $e 1] : [continue]}}]
        if {$hk eq "atom" && $head in $vertexHeads && [llength $atoms] >= 3 && [llength $atoms] == [llength $rest]} {
            set xyz [lrange $atoms end-2 end]
            foreach c $xyz {
                if {![string is double -strict $c]} {
                    return -code error "CreateSIFObject: $file: vertex coordinate \"$c\" is not a number"
                }
            }
            dict lappend scope verts $xyz
        } elseif {$hk eq "atom" && $head in $facetHeads && [llength $atoms] >= 3 && [llength $atoms] == [llength $rest]} {
            foreach i $atoms {
                if {![string is integer -strict $i]} {
                    return -code error "CreateSIFObject: $file: facet index \"$i\" is not an integer"
                }
            }
            dict lappend scope faces $atoms
        } elseif {$hk eq "atom" && ($head eq "lump" || [hasVertexList $rest])} {
            set outer $scope
            set scope [dict create verts {} faces {}]
            walk $rest scope lumps $file
            lappend lumps $scope
            set scope $outer
        } else {
            walk [expr {$hk eq "form" ? $body : $rest}] scope lumps $file
        }
    }
}
