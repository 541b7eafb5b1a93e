# MATH.tcl - slideview's compatible version of the legacy SLIDE math helpers.
# Scenes `source MATH.tcl` and call these from tclinit/tclupdate code and from
# dynamic values such as {expr [DegToRad $angle]}.

if {![info exists ::SLF_PI]} { set ::SLF_PI [expr {acos(-1.0)}] }

# Degrees to radians.
proc DegToRad { deg } {
    return [expr {double($deg) * $::SLF_PI / 180.0}]
}

# Radians to degrees.
proc RadToDeg { rad } {
    return [expr {double($rad) * 180.0 / $::SLF_PI}]
}

# Smaller / larger of two numbers (numeric comparison; the first wins a tie).
proc Min { a b } {
    if {$b < $a} { return $b }
    return $a
}
proc Max { a b } {
    if {$b > $a} { return $b }
    return $a
}

# Oscillate ?period?: a value that swings smoothly between 0 and 1 with SLF_TIME,
# 0.5 - 0.5 cos(2 pi t / period), so it is 0 at t = 0, 1 at half a period. The period
# defaults to 1 second (the legacy file's use: a 0..1 cosine of SLF_TIME).
proc Oscillate { {period 1.0} } {
    if {![info exists ::SLF_TIME]} { set ::SLF_TIME 0 }
    if {$period == 0} { return 0.0 }
    return [expr {0.5 - 0.5 * cos(2.0 * $::SLF_PI * double($::SLF_TIME) / double($period))}]
}
