# Helpers for the GUI tests' --script files. They run inside slideview's scene
# interpreter with real Tk, after the scene's tclinit blocks.

namespace eval ::gui {
  variable failures 0
  # The tests set SLV_GUI_OUT to their work folder; by hand, files go to $TMPDIR or /tmp.
  variable out [expr {[info exists ::env(SLV_GUI_OUT)] ? $::env(SLV_GUI_OUT) :
                      [info exists ::env(TMPDIR)] ? $::env(TMPDIR) : "/tmp"}]
}

# A file in the test's work folder (slideview itself runs in the scene's folder).
proc ::gui::path {name} { return [file join $::gui::out $name] }

# check DESCRIPTION EXPR: records a failure (printed to stderr) when EXPR is false.
proc ::gui::check {what expr} {
  if {![uplevel 1 [list expr $expr]]} {
    puts stderr "FAIL: $what: [uplevel 1 [list subst $expr]]"
    incr ::gui::failures
  } else {
    puts "ok: $what"
  }
}

# Runs BODY at global level; a Tcl error in it is a failure that ends the viewer
# with 1 at once (otherwise the window would stay open until the test times out).
proc ::gui::main {body} {
  if {[catch {uplevel #0 $body} msg opts]} {
    if {[lindex [dict get $opts -errorcode] 0] eq "SLIDEVIEW"} { return }  ;# exit unwinding
    puts stderr "FAIL: Tcl error: $msg\n[dict get $opts -errorinfo]"
    exit 1
  }
}

# Ends the viewer with 0 when every check passed, else 1.
proc ::gui::finish {} {
  exit [expr {$::gui::failures == 0 ? 0 : 1}]
}

# Drags the classic Tk scale S to VALUE as a user would: press the mouse on the
# slider, move in two steps, release. The events go through Tk's own class bindings
# (tk::ScaleButtonDown, tk::ScaleDrag, tk::ScaleEndDrag), so the -variable and any
# -command are updated exactly as for a real mouse. Returns the scale's new value.
proc ::gui::drag_scale {s value} {
  update                                   ;# the scale must be mapped with a geometry
  if {![winfo viewable $s]} { error "scale $s is not on screen" }
  lassign [$s coords] x0 y0                ;# centre of the slider now
  lassign [$s coords $value] x1 y1         ;# centre of the slider at VALUE
  set xm [expr {($x0 + $x1) / 2}]
  set ym [expr {($y0 + $y1) / 2}]
  event generate $s <Enter> -x $x0 -y $y0
  event generate $s <ButtonPress-1> -x $x0 -y $y0 -button 1
  event generate $s <B1-Motion> -x $xm -y $ym -state 0x100
  event generate $s <B1-Motion> -x $x1 -y $y1 -state 0x100
  event generate $s <ButtonRelease-1> -x $x1 -y $y1 -button 1 -state 0x100
  update
  return [$s get]
}

# Vertices of an OBJ file as a list of {x y z}.
proc ::gui::obj_vertices {file} {
  set f [open $file]
  set vs {}
  foreach line [split [read $f] \n] {
    if {[regexp {^v\s+(\S+)\s+(\S+)\s+(\S+)} $line -> x y z]} { lappend vs [list $x $y $z] }
  }
  close $f
  return $vs
}

# The axis-aligned box {xmin ymin zmin xmax ymax zmax} of NODE's evaluated mesh,
# through `slide export` (slide stats has no bbox).
proc ::gui::bbox {node} {
  set file [::gui::path "$node-bbox.obj"]
  slide export $node $file
  set lo {1e300 1e300 1e300}
  set hi {-1e300 -1e300 -1e300}
  foreach v [::gui::obj_vertices $file] {
    foreach i {0 1 2} {
      set c [lindex $v $i]
      if {$c < [lindex $lo $i]} { lset lo $i $c }
      if {$c > [lindex $hi $i]} { lset hi $i $c }
    }
  }
  return [concat $lo $hi]
}

proc ::gui::near {a b {eps 1e-6}} { expr {abs($a - $b) <= $eps} }
