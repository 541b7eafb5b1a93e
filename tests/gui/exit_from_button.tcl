# --script for test_exit.sh, case 2: a Tk button whose command calls `exit 4`, pressed
# with the mouse (event generate) from an `after` callback, i.e. from the viewer's
# main loop and not from the script itself.
toplevel .slfWindow.quit
wm geometry .slfWindow.quit +0+0
pack [button .slfWindow.quit.b -text Quit -command {exit 4}]
update
after 300 {
  set b .slfWindow.quit.b
  event generate $b <Enter>
  event generate $b <ButtonPress-1> -x 5 -y 5 -button 1
  event generate $b <ButtonRelease-1> -x 5 -y 5 -button 1
}
