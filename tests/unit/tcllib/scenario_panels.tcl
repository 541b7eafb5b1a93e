# scenario_panels.tcl - one panel-building script run twice by test_real_tk.tcl:
# once under real Tk and once under the stand-ins. It ends with the global `result`,
# a dict of every bound variable; the two runs must agree.
package require slideui
source [file join $::libDir legacy SLIDEUI.tcl]

toplevel .slfWindow.ui
CreateSLIDESubdivisionObject oSubdivision
set w [CreateSLIDESubdivisionUI .slfWindow.ui oSubdivision]
pack $w
toplevel .slfWindow.uiOffset
CreateSLIDEOffsetObject oOffset
pack [CreateSLIDEOffsetUI .slfWindow.uiOffset oOffset]

.slfWindow.ui.foSubdivision.scales.subdivisions set 3.6
.slfWindow.ui.foSubdivision.scales.tolerance set 0.0237
.slfWindow.ui.foSubdivision.scales.facetsmax set 1234
.slfWindow.ui.foSubdivision.flags.type.r3 invoke
.slfWindow.ui.foSubdivision.checks.drawcontrols invoke
.slfWindow.uiOffset.foOffset.scales.height set -7
.slfWindow.uiOffset.foOffset.flags.type.r2 invoke

CreateGroupUI .slfWindow gRoot
set root .slfWindow.slf_f
toplevel $root
set ::cmdCalls {}
proc recordCall {v} { lappend ::cmdCalls $v }
pack [CreateScale f $root wsr "width saddle ribbon" 0.2 0.05 0.5 0.01 1 horizontal] \
     [CreateScale f $root gon "rim N-gon" 8 3 12 1 1 horizontal] \
     [CreateScaleCmd f $root n "number" 4 3 20 1 1 horizontal recordCall] -side top -fill x
update
after 300
update
.slfWindow.slf_f.swsr set 0.333
.slfWindow.slf_f.sgon set 99
.slfWindow.slf_f.sn set 7
update
CreateCameraUI .slfWindow cam
.slfWindow.slf_cam.scales.dleft.sleft set 0.75
update

set preset 3.7
scale .slfWindow.ui.plain -from 0 -to 10 -variable preset
checkbutton .slfWindow.ui.cb -variable cbv -onvalue yes -offvalue no
radiobutton .slfWindow.ui.rb -variable rbv -value a
entry .slfWindow.ui.e -textvariable ev
.slfWindow.ui.e insert end hello

# widget rules beyond the panels
scale .slfWindow.ui.rev -from 10 -to 0 -resolution 0.5 -variable revv
.slfWindow.ui.rev set 3.3
set odd 0.123456
scale .slfWindow.ui.odd -from 0 -to 1 -resolution 0.001 -variable odd
set far 99
scale .slfWindow.ui.far -from 0 -to 10 -variable far
scale .slfWindow.ui.neg -from -1 -to 2 -resolution 0.05 -variable negv
.slfWindow.ui.neg set 0.52
set negGet [.slfWindow.ui.neg get]
checkbutton .slfWindow.ui.cb2
.slfWindow.ui.cb2 invoke
set cb2after $cb2
.slfWindow.ui.cb2 toggle
set rv2 b
radiobutton .slfWindow.ui.ra -variable rv2 -value a
radiobutton .slfWindow.ui.rbb -variable rv2 -value b
.slfWindow.ui.rbb deselect
set rv2afterDeselect $rv2
.slfWindow.ui.ra select
entry .slfWindow.ui.e2 -textvariable ev2
.slfWindow.ui.e2 insert 0 "hello world"
.slfWindow.ui.e2 delete 0 6
.slfWindow.ui.e2 insert end "!"
listbox .slfWindow.ui.lb
.slfWindow.ui.lb insert end a b c
.slfWindow.ui.lb insert 1 x
.slfWindow.ui.lb delete 0
set lbItems [.slfWindow.ui.lb get 0 end]
set lbSize [.slfWindow.ui.lb size]
set badPath [catch {frame .slfWindow.nope.x} badPathMsg]
set upper [catch {frame .slfWindow.Upper} upperMsg]
set dup [catch {toplevel .slfWindow.ui} dupMsg]
set result {}
foreach name [lsort [array names oSubdivision]] { dict set result oSubdivision($name) $oSubdivision($name) }
foreach name [lsort [array names oOffset]] { dict set result oOffset($name) $oOffset($name) }
foreach v {gRoot_lod gRoot_shading f_wsr f_gon f_n cam_left cam_right cam_projection
           preset cbv rbv ev revv odd far negv negGet cb2after cb2 rv2afterDeselect rv2
           ev2 lbItems lbSize badPath badPathMsg upper upperMsg dup dupMsg} {
    dict set result $v [set $v]
}
dict set result cmdCalls $::cmdCalls
dict set result children [winfo children .slfWindow.slf_f]
dict set result class [winfo class .slfWindow.slf_f.swsr]
