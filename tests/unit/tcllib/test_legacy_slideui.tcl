# The legacy SLIDEUI.tcl (sourced, NAME_FIELD globals), under the Tk stand-ins, used
# the way the corpus scenes use it.
source [file join [file dirname [file normalize [info script]]] testlib.tcl]
source [file join $::libDir tkstandin tkstandin.tcl]
source [file join $::libDir legacy SLIDEUI.tcl]

set winName .slfWindow

test loads-consts-and-math "sourcing SLIDEUI.tcl alone brings SLFCONSTS and MATH" -body {
    list [info exists SLF_FULL] [llength [info commands DegToRad]]
} -result {1 1}

test group-ui "CreateGroupUI .slfWindow gRoot: toplevel .slfWindow.slf_gRoot, gRoot_lod/shading" -body {
    set root [CreateGroupUI $winName gRoot]
    list $root [winfo class $root] $gRoot_lod $gRoot_shading [expr {$gRoot_lod == $SLF_FULL}]
} -result {.slfWindow.slf_gRoot Toplevel 3 0 1}

test group-ui-radio "the shading radio buttons set gRoot_shading to the SLF_ value" -body {
    foreach b [winfo children .slfWindow.slf_gRoot.rshading] {
        if {[winfo class $b] eq "Radiobutton" && [$b cget -text] eq "SLF_GOURAUD"} { $b invoke }
    }
    set gRoot_shading
} -result 3

# The corpus pattern: a proc that builds a toplevel and ten-argument CreateScales.
proc CreateFunUI {parent name} {
    set root $parent.slf_$name
    toplevel $root
    set wsr  [CreateScale $name $root wsr  "width saddle ribbon" 0.2 0.05 0.5 0.01 1 horizontal]
    set gon  [CreateScale $name $root rimgon "rim N-gon" 8 3 12 1 1 horizontal]
    set tw   [CreateScale $name $root twist "rim-twist" 0 -90 90 1 1 horizontal]
    pack $wsr $gon $tw -side top -fill x
    return [list $wsr $gon $tw]
}

test createscale-legacy "CreateScale NAME PARENT THIS ... sets NAME_THIS to DEFAULT, returns the scale" -body {
    lassign [CreateFunUI $winName f] wsr gon tw
    list $f_wsr $f_rimgon $f_twist [winfo class $wsr] [$wsr cget -variable] [$gon cget -resolution] \
         [$wsr cget -label] [winfo manager $wsr]
} -result {0.2 8 0 Scale f_wsr 1 {width saddle ribbon} pack}

test createscale-legacy-moves "moving a legacy scale changes the NAME_THIS global" -body {
    .slfWindow.slf_f.swsr set 0.37
    .slfWindow.slf_f.srimgon set 5.4
    list $f_wsr $f_rimgon
} -result {0.37 5}

test createscale-tick-readable "tick intervals giving 2..11 labels are kept, others dropped" -body {
    list [.slfWindow.slf_f.stwist cget -tickinterval] [.slfWindow.slf_f.swsr cget -tickinterval] \
         [[CreateScale q $winName t "t" 0 0 10 1 5 vertical] cget -tickinterval] \
         [[CreateScale q $winName t2 "t2" 0 0 1 1 1 horizontal] cget -tickinterval]
} -result {0 0 5 1}

test createscale-both-orders "after package require slideui the 10-arg form still works, and vice versa" -body {
    package require slideui
    set a [CreateScale g $winName ten "ten" 4 0 9 1 1 horizontal]
    frame .slfWindow.fs
    set b [CreateScale .slfWindow.fs seven sv(x) "seven" 0 9 1]
    source [file join $::libDir legacy SLIDEUI.tcl]
    set c [CreateScale .slfWindow.fs seven2 sv(y) "seven" 1 9 1]
    set d [CreateScale g $winName ten2 "ten" 6 0 9 1 1 horizontal]
    list $g_ten $sv(x) $sv(y) $g_ten2
} -result {4 0 1 6}

test createscalecmd "CreateScaleCmd runs its command with the value on a change" -body {
    set ::calls {}
    proc update_geometry {value} { lappend ::calls $value }
    set s [CreateScaleCmd bez $winName dist "distance" 0.25 -1 2 0.05 1 horizontal update_geometry]
    $s set 0.5
    $s set 0.5
    list $bez_dist $::calls
} -result {0.50 0.50}

test createscalecmd-not-initial "like Tk 8.6, the command is not run at creation or idle, only on a move" -body {
    set ::stars {}
    proc CreateStar {n} { lappend ::stars $n }
    set s [CreateScaleCmd star $winName n "number of instances" 4 3 20 1 1 horizontal CreateStar]
    update
    set before $::stars
    $s set 6
    list $before $::stars $star_n
} -result {{} 6 6}

test enumlist "CreateSLIDEEnumList reads the globals" -body {
    CreateSLIDEEnumList {SLF_OFF SLF_FULL SLF_PHONG}
} -result {{SLF_OFF 0} {SLF_FULL 3} {SLF_PHONG 4}}

test enumlist-unknown "an unknown name is a clear error" -body {
    CreateSLIDEEnumList {SLF_NOPE}
} -returnCodes error -result {CreateSLIDEEnumList: SLF_NOPE is not a defined SLF constant}

test radiobuttonframe "CreateRadioButtonFrame NAME PARENT THIS TEXT DEFAULT ENUMLIST" -body {
    set fr [CreateRadioButtonFrame obj $winName solid "Solid" $SLF_HOLLOW \
                [CreateSLIDEEnumList {SLF_SOLID SLF_HOLLOW}]]
    set texts [lmap b [winfo children $fr] {expr {[winfo class $b] eq "Radiobutton" ? [$b cget -text] : [continue]}}]
    set before $obj_solid
    [lindex [winfo children $fr] 1] invoke
    list $before $texts $obj_solid
} -result {1 {SLF_SOLID SLF_HOLLOW} 0}

test frames-defaults "the Create*Frame procs and their defaults" -body {
    frame .slfWindow.ff
    foreach p {CreateLODFrame CreateShadingFrame CreateSolidFrame CreateProjectionFrame CreateLightTypeFrame} {
        $p x .slfWindow.ff
    }
    list $x_lod $x_shading $x_solid $x_projection $x_type
} -result {3 0 0 1 0}

test shading-frame-instancing "Instancing.slf's CreateShadingUI pattern" -body {
    set root $winName.slf_inst
    toplevel $root
    wm geometry $root +180+230
    set shadingFrame [CreateShadingFrame inst $root]
    pack $shadingFrame -side left -fill y
    list $shadingFrame $inst_shading
} -result {.slfWindow.slf_inst.rshading 0}

test object-ui "CreateObjectUI: lod + shading + solid" -body {
    CreateObjectUI $winName cubeObj
    list $cubeObj_lod $cubeObj_shading $cubeObj_solid [llength [winfo children .slfWindow.slf_cubeObj]]
} -result {3 0 0 3}

test instance-ui "CreateInstanceUI: lod + shading" -body {
    CreateInstanceUI $winName inst1
    list $inst1_lod $inst1_shading [info exists inst1_solid]
} -result {3 0 0}

test camera-ui "CreateCameraUI: projection and three linked pairs with the legacy defaults" -body {
    CreateCameraUI $winName cam
    list $cam_projection $cam_left $cam_right $cam_bottom $cam_top $cam_back $cam_front
} -result {1 -0.5 0.5 -0.5 0.5 -2 -0.01}

test double-scale-linked "moving left past right pushes right along (left <= right)" -body {
    .slfWindow.slf_cam.scales.dleft.sleft set 2
    set a [list $cam_left $cam_right]
    .slfWindow.slf_cam.scales.dleft.sright set -3
    lappend a $cam_left $cam_right
} -result {2.00 2.00 -3.00 -3.00}

test light-ui "CreateLightUI: type, colour button (light_color_r/g/b = 0.5), d0 n1 n2" -body {
    CreateLightUI $winName light
    list $light_type $light_color_r $light_color_g $light_color_b $light_d0 $light_n1 $light_n2
} -result {0 0.5 0.5 0.5 0.1 1 1}

test light-color-button "the colour button opens a panel whose scales drive light_color_*" -body {
    .slfWindow.slf_light.scales.bcolor invoke
    set top .slfWindow.slf_light.scales.slf_light_color
    $top.ccolor.scolor_g set 0.25
    list [winfo exists $top] $light_color_g $light_color_r
} -result {1 0.25 0.5}

test surface-ui "CreateSurfaceUI: color, kAmb kDiff kSpec 1.0, nPhong and f 1..100" -body {
    CreateSurfaceUI $winName surf
    set s .slfWindow.slf_surf.sf
    list $surf_color_r $surf_kAmb $surf_kDiff $surf_kSpec $surf_nPhong $surf_f [$s cget -from] [$s cget -to]
} -result {0.5 1.0 1.0 1.0 1 1 1 100}

test rgb-ui "CreateRGBColorUI NAME PARENT THIS keeps existing values" -body {
    set bg_sky_r 0.1
    set f [CreateRGBColorUI bg $winName sky]
    list $bg_sky_r $bg_sky_g [llength [winfo children $f]]
} -result {0.1 0.5 4}

test bad-default "a non-numeric DEFAULT is a clear error" -body {
    CreateScale f $winName bad "bad" abc 0 1 0.1 1 horizontal
} -returnCodes error -result {CreateScale f bad: default must be a number, got "abc"}

finishTests
