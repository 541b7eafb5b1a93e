# scale_display_scenario.tcl - the start-up rule of tcl/lib/tkcompat/scale_display.tcl
# on one panel, run by test_scale_display.tcl under the stand-ins and under real Tk.
# Expects Tk (or the stand-ins) and scale_display.tcl loaded; leaves ::result, a dict
# of what the scales' commands logged at each point.
set ::log {}
proc rec {tag args} { lappend ::log [list $tag {*}$args] }
proc bgerror {msg} { rec bgerror $msg }

toplevel .p
set ::a 4
scale .p.a -from 3 -to 20 -variable a -command {rec a}
scale .p.b -from 0 -to 1 -resolution 0.01 -command {rec b}
scale .p.c -from 0 -to 10 -variable c
scale .p.d -from 0 -to 10 -command {rec d}
destroy .p.d
scale .p.e -from 0 -to 10 -variable e -command {rec e}
.p.e configure -command {rec e2}
scale .p.g -from 0 -to 10 -command {error boom}
pack .p.a .p.b .p.c .p.e .p.g
# Changed after the scale was made, before it is displayed: the command gets 6.
set ::a 6
# Tk 8.6 itself runs no -command here, even with the panel on screen.
update
dict set ::result beforeStartup $::log

::slv::scales::startup
dict set ::result atStartup $::log
set ::log {}
update
dict set ::result nextIdle $::log

# A scale made after start-up: its command waits for the next idle time, then runs once.
set ::fv 2
scale .p.f -from 0 -to 10 -resolution 1 -variable fv -command {rec f}
pack .p.f
dict set ::result afterCreate $::log
update
dict set ::result afterIdle $::log
set ::log {}
update
dict set ::result secondIdle $::log
