# CreateSLIDE<Kind>UI and CreateScale under the Tk stand-ins: the widgets exist, are
# bound to the array, and moving them changes the array as it would under Tk.
source [file join [file dirname [file normalize [info script]]] testlib.tcl]
source [file join $::libDir tkstandin tkstandin.tcl]
package require slideui

toplevel .slfWindow.ui

# All widgets below W (depth first).
proc descendants {w} {
    set out {}
    foreach c [winfo children $w] { lappend out $c {*}[descendants $c] }
    return $out
}
# The widget of class CLASS under W bound to VAR (via -variable).
proc boundWidget {w class var} {
    foreach c [descendants $w] {
        if {[winfo class $c] eq $class && [$c cget -variable] eq $var} { return $c }
    }
    return ""
}

set kinds {Mesh ConvexHull Terrain GeneralFace Subdivision Offset Dual Mirror Object Group}
foreach kind $kinds {
    test ui-$kind "CreateSLIDE${kind}UI returns an unpacked frame inside PARENT with one widget set per field" -body {
        CreateSLIDE${kind}Object p$kind
        set w [CreateSLIDE${kind}UI .slfWindow.ui p$kind]
        set problems {}
        if {[winfo parent $w] ne ".slfWindow.ui"} { lappend problems "parent [winfo parent $w]" }
        if {[winfo manager $w] ne ""} { lappend problems "already managed" }
        foreach field [array names p$kind] {
            set var p${kind}($field)
            set bound 0
            foreach c [descendants $w] {
                if {[winfo class $c] in {Scale Radiobutton Checkbutton} && [$c cget -variable] eq $var} {
                    incr bound
                }
            }
            if {$bound == 0} { lappend problems "no widget for $field" }
        }
        expr {$problems eq {} ? "ok" : $problems}
    } -result ok
}

test every-scale-moves-its-field "in every panel, moving each scale to its maximum sets its array element" -body {
    set bad {}
    foreach kind $kinds {
        foreach c [descendants .slfWindow.ui.fp$kind] {
            if {[winfo class $c] ne "Scale"} { continue }
            set var [$c cget -variable]
            set to [$c cget -to]
            $c set $to
            if {[set ::$var] != $to} { lappend bad "$var=[set ::$var] not $to" }
        }
    }
    set bad
} -result {}

test every-radio-stores-its-value "in every panel, each radio button stores the value of the SLF_ name it shows" -body {
    set bad {}
    set n 0
    foreach kind $kinds {
        foreach c [descendants .slfWindow.ui.fp$kind] {
            if {[winfo class $c] ne "Radiobutton"} { continue }
            $c invoke
            incr n
            set var [$c cget -variable]
            set const $::slideui::radioConst($c)
            if {[set ::$var] != [set ::$const]} { lappend bad "$var vs $const" }
        }
    }
    list $bad [expr {$n > 60}]
} -result {{} 1}

test subdivision-scale-set "a simulated \$scale set 3 changes oSubdivision(subdivisions)" -body {
    CreateSLIDESubdivisionObject oSubdivision
    set w [CreateSLIDESubdivisionUI .slfWindow.ui oSubdivision]
    set s [boundWidget $w Scale oSubdivision(subdivisions)]
    $s set 3
    set oSubdivision(subdivisions)
} -result 3

test subdivision-scale-integer "subdivisions is an integer scale 0..6: values round and clamp" -body {
    set s [boundWidget .slfWindow.ui.foSubdivision Scale oSubdivision(subdivisions)]
    set out [list [$s cget -resolution] [$s cget -from] [$s cget -to]]
    $s set 2.6
    lappend out $oSubdivision(subdivisions)
    $s set 99
    lappend out $oSubdivision(subdivisions)
} -result {1 0 6 3 6}

test dragscale "::slideui::DragScale moves a scale as a user drag would (stand-ins)" -body {
    set s [boundWidget .slfWindow.ui.foSubdivision Scale oSubdivision(subdivisions)]
    set a [::slideui::DragScale $s 5]
    list $a $oSubdivision(subdivisions) [::slideui::DragScale $s 1] $oSubdivision(subdivisions)
} -result {5 5 1 1}

test subdivision-float-fields "float fields get fractional scales" -body {
    set s [boundWidget .slfWindow.ui.foSubdivision Scale oSubdivision(tolerance)]
    $s set 0.123
    list [expr {[$s cget -resolution] < 1}] $oSubdivision(tolerance)
} -result {1 0.123}

test subdivision-type-radios "the type radio buttons stand for the SLF_ names, show short labels and store their values" -body {
    set names {}
    set labels {}
    foreach c [descendants .slfWindow.ui.foSubdivision] {
        if {[winfo class $c] eq "Radiobutton" && [$c cget -variable] eq "oSubdivision(type)"} {
            lappend names $::slideui::radioConst($c)
            lappend labels [$c cget -text]
            if {[$c cget -text] eq "triangle loop"} { $c invoke }
        }
    }
    list [expr {"SLF_SUBDIVISION_CATMULL_CLARK" in $names}] [llength $names] $labels \
         $oSubdivision(type) [expr {$oSubdivision(type) == $SLF_SUBDIVISION_TRIANGLE_LOOP}]
} -result {1 7 {{triangle tesselate} {triangle butterfly} {triangle zorin} {triangle loop} {doo sabin} {catmull clark} {sqrt 3}} 3 1}

test short-labels "radio labels lose the prefix their names share, up to an underscore" -body {
    list [::slideui::shortLabels {SLF_OFF SLF_BOUND}] \
         [::slideui::shortLabels {SLF_TERRAIN_DELAUNAY_DIVIDE_AND_CONQUER SLF_TERRAIN_DELAUNAY_DIRECT}] \
         [::slideui::shortLabels {SLF_FLOAT_NAIVE SLF_FLOAT SLF_EXACT}] \
         [::slideui::shortLabels {SLF_SOLID}]
} -result {{off bound} {{divide and conquer} direct} {{float naive} float exact} solid}

test radio-columns "radio groups fill columns of at most four (five stay one column), balanced" -body {
    lmap n {1 4 5 6 7 9} { ::slideui::rowsFor $n }
} -result {1 4 5 3 4 3}

test flow-rows "a terrain panel's radio groups wrap into rows, every widget keeps its path" -body {
    CreateSLIDETerrainObject oFlow
    set w [CreateSLIDETerrainUI .slfWindow.ui oFlow]
    set rows [lsort [lmap c [winfo children $w.flags] {
        expr {[string match *.row* $c] ? [llength [pack slaves $c]] : [continue]}
    }]]
    list [expr {[llength $rows] >= 2}] [winfo exists $w.flags.type.r5] [winfo exists $w.checks.random]
} -result {1 1 1}

test subdivision-check "on/off fields are check buttons storing SLF_ON / SLF_OFF" -body {
    set c [boundWidget .slfWindow.ui.foSubdivision Checkbutton oSubdivision(drawcontrols)]
    $c invoke
    set a $oSubdivision(drawcontrols)
    $c invoke
    list $a $oSubdivision(drawcontrols) [$c cget -onvalue] [$c cget -offvalue]
} -result {1 0 1 0}

test offset-panel "offset height scale drives oOffset(height)" -body {
    CreateSLIDEOffsetObject oOffset
    toplevel .slfWindow.uiOffset
    set w [CreateSLIDEOffsetUI .slfWindow.uiOffset oOffset]
    pack $w
    [boundWidget $w Scale oOffset(height)] set 0.25
    set r [boundWidget $w Radiobutton oOffset(type)]
    list $oOffset(height) [winfo manager $w]
} -result {0.25 pack}

test offset-perforated "picking SLF_OFFSET_PERFORATED stores 2" -body {
    foreach c [descendants .slfWindow.ui.fpOffset] {
        if {[winfo class $c] eq "Radiobutton" && [$c cget -text] eq "perforated"} { $c invoke }
    }
    set pOffset(type)
} -result 2

test ui-without-object "a UI for an array that does not exist yet fills in the defaults" -body {
    set w [CreateSLIDEDualUI .slfWindow.ui fresh]
    list $fresh(drawcontrols) $fresh(lod)
} -result {0 3}

test ui-keeps-values "a UI does not reset values already in the array" -body {
    CreateSLIDEMirrorObject kept
    set kept(shading) 2
    CreateSLIDEMirrorUI .slfWindow.ui kept
    set kept(shading)
} -result 2

test ui-twice "a second panel for the same array under the same parent is a clear error" -body {
    CreateSLIDEMirrorUI .slfWindow.ui kept
} -returnCodes error -match glob -result {*already exists*}

test ui-bad-parent "a missing parent is Tk's bad window path error" -body {
    CreateSLIDEOffsetUI .nowhere oX
} -returnCodes error -match glob -result {bad window path name*}

test group-ui-from-object-array "CreateSLIDEObjectObject + CreateSLIDEGroupUI (READ_SURF.slf)" -body {
    toplevel .slfWindow.gRoot
    CreateSLIDEObjectObject gRoot
    set w [CreateSLIDEGroupUI .slfWindow.gRoot gRoot]
    pack $w
    [boundWidget $w Radiobutton gRoot(shading)] select
    list $w [expr {[boundWidget $w Radiobutton gRoot(solid)] eq ""}] [info exists gRoot(solid)]
} -result {.slfWindow.gRoot.fgRoot 1 1}

test createscale-7 "CreateScale PARENT WIDGET VAR LABEL MIN MAX RES returns a horizontal scale" -body {
    frame .slfWindow.ui.fScales
    set s [CreateScale .slfWindow.ui.fScales scalex rot(x) "x-rot" 0 90 0.1]
    $s set 58.34
    list $s [$s cget -orient] [$s cget -label] $rot(x) [$s cget -from] [$s cget -to]
} -result {.slfWindow.ui.fScales.scalex horizontal x-rot 58.3 0 90}

test createscale-initial "the variable starts at MIN when unset, keeps its value when set" -body {
    set preset 7
    CreateScale .slfWindow.ui.fScales s1 fresh7 "a" 2 9 1
    CreateScale .slfWindow.ui.fScales s2 preset "b" 2 9 1
    list $fresh7 $preset
} -result {2 7}

test createscale-bad-number "non-numeric bounds are a clear error" -body {
    CreateScale .slfWindow.ui.fScales s3 v "c" low 9 1
} -returnCodes error -result {CreateScale: minimum must be a number, got "low"}

test enumlist-in-slideui "CreateSLIDEEnumList is available with slideui alone" -body {
    CreateSLIDEEnumList {SLF_SOLID SLF_HOLLOW}
} -result {{SLF_SOLID 0} {SLF_HOLLOW 1}}

test createscale-wrong-args "a wrong argument count names both forms" -body {
    CreateScale a b c
} -returnCodes error -match glob -result {wrong # args*}

test docs-example "the panel example of docs/tcl-libraries.md runs (fixtures/panel_example.slf)" -body {
    set out [exec [info nameofexecutable] [file join $::testDir corpus_tclinit.tcl] \
                 [file join $::testDir fixtures panel_example.slf] 2>@1]
    lindex [split [string trim $out] \n] end
} -result {ok 2 blocks, 53 nodes}

finishTests
