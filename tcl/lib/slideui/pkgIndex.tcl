# slideui: slideview's SLIDE UI package (panels bound to node arrays, geometry
# generators). See docs/tcl-libraries.md.
package ifneeded slideui 1.0 [list source [file join $dir slideui.tcl]]
