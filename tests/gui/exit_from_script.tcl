# --script for test_exit.sh, case 1: `exit 3` straight from the script after frames.
slide frames 3
exit 3
puts stderr "FAIL: exit returned and the script went on"
