# tkstandin: inert Tk stand-ins for runs without a display (see tkstandin.tcl).
# Only `package require tkstandin` loads it; it never answers `package require Tk`
# by itself, so a real Tk is always preferred.
package ifneeded tkstandin 1.0 [list source [file join $dir tkstandin.tcl]]
