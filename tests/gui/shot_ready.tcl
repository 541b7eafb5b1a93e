# --script for test_window_vs_headless.sh: draw two frames, save the window's
# framebuffer with slide screenshot, then tell the test (file 'ready') that the
# window shows the final picture and can be captured from the X server.
source [file join [file dirname [info script]] gui_lib.tcl]
slide frames 2
slide screenshot [::gui::path framebuffer.png]
slide frames 1
close [open [::gui::path ready] w]
