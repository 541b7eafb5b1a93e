# --script for test_scale_startup.sh: in the window (real Tk), the panel's scale must
# have run its -command once before the first frame (BuildStar 3 from tclinit, then 5
# from the scale); then save the framebuffer and tell the test the window is ready.
source [file join [file dirname [info script]] gui_lib.tcl]
::gui::main {
  ::gui::check "BuildStar ran for tclinit (3), then once for the scale (5)" {$::calls eq {3 5}}
  ::gui::check "the star has the scale's 5 spikes" {$::built == 5 && [.slfWindow.star.n get] == 5}
  if {$::gui::failures} { ::gui::finish }
  slide frames 2
  slide screenshot [::gui::path framebuffer.png]
  slide frames 1
  ::gui::check "no further call while frames ran" {$::calls eq {3 5}}
  if {$::gui::failures} { ::gui::finish }
  close [open [::gui::path ready] w]
}
