# parselib: read STL and SIF files into SLIDE objects. See docs/tcl-libraries.md.
package ifneeded parselib 1.0 [list source [file join $dir parselib.tcl]]
