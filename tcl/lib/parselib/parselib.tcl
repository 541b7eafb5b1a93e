# parselib.tcl - the `parselib` package: mesh files into SLIDE objects.
#
#   CreateSTLObject NAME FILE   ASCII or binary STL -> object oNAME (returns "oNAME")
#   CreateSIFObject NAME FILE   SIF (Berkeley Solid Interchange Format) -> oNAME
#
# Relative FILE names are looked up in the current directory, then in the directory
# named by the global SLF_SCENE_DIR when the viewer sets it (the scene's folder), so
# `CreateSTLObject SURF uptile.stl` finds the STL next to the scene.
# STL goes through the viewer's C++ readers (`slide import object ID FILE`); SIF is
# parsed here, in Tcl (sif.tcl), and built with `slide create`.

namespace eval ::parselib {
    # normalized when allowed; a safe interpreter forbids `file normalize`
    variable dir [file dirname [expr {[catch {file normalize [info script]} p] ? [info script] : $p}]]
}
source [file join $::parselib::dir sif.tcl]

# The scene's folder as the viewer exports it (slideview sets slv_scene_dir; the
# documented name is SLF_SCENE_DIR), or "".
proc ::parselib::sceneDir {} {
    foreach v {::SLF_SCENE_DIR ::slv_scene_dir} {
        if {[info exists $v] && [set $v] ne ""} { return [set $v] }
    }
    return ""
}

proc ::parselib::locate {caller file} {
    if {[catch {file readable $file} readable]} {
        # a safe interpreter cannot look at files: let the viewer's reader resolve it
        return $file
    }
    if {$readable} { return [file normalize $file] }
    set dir [sceneDir]
    if {[file pathtype $file] ne "absolute" && $dir ne ""} {
        set candidate [file join $dir $file]
        if {[file readable $candidate]} { return [file normalize $candidate] }
    }
    return -code error "$caller: cannot read \"$file\" (looked in [pwd][expr {$dir ne "" ? " and $dir" : ""}])"
}

proc ::parselib::checkName {caller name} {
    if {$name eq "" || [regexp {[\s{}\[\]$\\"]} $name]} {
        return -code error "$caller: \"$name\" is not usable as a node name"
    }
}

proc CreateSTLObject {name file} {
    ::parselib::checkName CreateSTLObject $name
    set path [::parselib::locate CreateSTLObject $file]
    slide import object o$name $path
    return o$name
}

proc CreateSIFObject {name file} {
    ::parselib::checkName CreateSIFObject $name
    set path [::parselib::locate CreateSIFObject $file]
    set f [open $path r]
    set text [read $f]
    close $f
    lassign [::parselib::sif::parse $text $path] pts faces
    set i 0
    foreach p $pts {
        slide create point p${name}_$i $p
        incr i
    }
    set ids {}
    set j 0
    foreach face $faces {
        slide create face f${name}_$j [lmap v $face {set v p${name}_$v}]
        lappend ids f${name}_$j
        incr j
    }
    slide create object o$name $ids
    return o$name
}

package provide parselib 1.0
