# nodes.tcl - CreateSLIDE<Kind>Object NAME and CreateSLIDE<Kind>UI PARENT NAME.
#
# CreateSLIDE<Kind>Object NAME makes the global array NAME with one element per field
# of that node, holding the seed's default (spec 000 "Mesh Nodes", spec 11.1). Scene
# files then write `type {expr $NAME(type)}`, so every value is the raw number of the
# SLF_ constant.
# CreateSLIDE<Kind>UI PARENT NAME builds a labelled frame PARENT.fNAME with widgets
# bound to those elements (radio buttons for flags, check buttons for on/off, scales
# for numbers; -resolution 1 for integers) and returns its path, unpacked. Missing
# elements are filled with defaults first, so the UI also works without the Object
# call. A field the viewer only parses and keeps (`slide implemented KIND FIELD` is 0:
# subdivision's errormetric, facetsmax, tolerance, ...) gets no control: a control
# that changes nothing is not shown. Its array element stays, for scenes that bind it.
#
# Kinds: Mesh ConvexHull Terrain GeneralFace Subdivision Offset Dual Mirror Object
# Group.

namespace eval ::slideui {
    # Flag families: the SLF_ names a radio group lists (spec 4.1, 11.1).
    variable lodNames     {SLF_OFF SLF_BOUND SLF_EDGES SLF_FULL}
    variable shadingNames {SLF_INHERIT SLF_WIRE SLF_FLAT SLF_GOURAUD SLF_PHONG}
    variable solidNames   {SLF_SOLID SLF_HOLLOW}
    # The implemented subdivision schemes; the 2015 extras (values >= 100) are
    # accepted by the viewer but would make the panel unreadably long.
    variable subdivisionNames {
        SLF_SUBDIVISION_TRIANGLE_TESSELATE SLF_SUBDIVISION_TRIANGLE_BUTTERFLY
        SLF_SUBDIVISION_TRIANGLE_ZORIN SLF_SUBDIVISION_TRIANGLE_LOOP
        SLF_SUBDIVISION_DOO_SABIN SLF_SUBDIVISION_CATMULL_CLARK SLF_SUBDIVISION_SQRT_3
    }
    variable errorMetricNames {SLF_ERROR_METRIC_BEST_FIT_PLANE SLF_ERROR_METRIC_LIMIT_DISTANCE}
    variable offsetNames  {SLF_OFFSET_ANGULAR SLF_OFFSET_ROUNDED SLF_OFFSET_PERFORATED}
    variable delaunayNames {
        SLF_TERRAIN_DELAUNAY_INCREMENTAL SLF_TERRAIN_DELAUNAY_INCREMENTAL_SLOW
        SLF_TERRAIN_DELAUNAY_INCREMENTAL_NO_BOUND SLF_TERRAIN_DELAUNAY_DIVIDE_AND_CONQUER
        SLF_TERRAIN_DELAUNAY_DIVIDE_AND_CONQUER_ALTERNATING SLF_TERRAIN_DELAUNAY_CONVEX_HULL
    }
    variable voronoiNames {
        SLF_VORONOI_OFF SLF_VORONOI_DELAUNAY SLF_VORONOI_DIVIDE_AND_CONQUER
        SLF_VORONOI_DIVIDE_AND_CONQUER_ALTERNATING SLF_VORONOI_CONES SLF_VORONOI_PLANES
    }
    # A generalface's sites are points and segments: SLF_VORONOI_PLANES (planes tangent
    # to the lifting paraboloid) exists for point sites only, and the node draws cones
    # for it (with a warning), so its panel does not offer it: the same picture twice.
    variable faceVoronoiNames [lsearch -all -inline -not -exact $voronoiNames SLF_VORONOI_PLANES]
    variable accuracyNames {SLF_FLOAT_NAIVE SLF_FLOAT SLF_EXACT}

    # Field tables. Each entry: field kind default ?details?
    #   flag  DEFAULT_NAME  NAME_LIST_VARIABLE
    #   onoff DEFAULT_NAME
    #   int   DEFAULT MIN MAX ?RESOLUTION?
    #   float DEFAULT MIN MAX RESOLUTION
    variable common {
        {lod     flag SLF_FULL    lodNames}
        {shading flag SLF_INHERIT shadingNames}
        {solid   flag SLF_SOLID   solidNames}
    }
    variable fields
    array set fields {}
    set fields(Mesh)       $common
    set fields(ConvexHull) $common
    set fields(Object)     $common
    set fields(Group) {
        {lod     flag SLF_FULL    lodNames}
        {shading flag SLF_INHERIT shadingNames}
    }
    # The terrain's default type is the alternating divide and conquer (spec 11.1); a
    # generalface panel starts from the plain one (its node's own default, without a
    # type, is the seed's y-monotone sweep).
    set terrainCommon {
        {accuracy flag SLF_FLOAT accuracyNames}
        {random   onoff SLF_OFF}
    }
    set fields(Terrain) [concat $common {
        {type     flag SLF_TERRAIN_DELAUNAY_DIVIDE_AND_CONQUER_ALTERNATING delaunayNames}
        {voronoi  flag SLF_VORONOI_OFF voronoiNames}
    } $terrainCommon {
        {drawdelaunay onoff SLF_ON}
        {drawvertices onoff SLF_OFF}
    }]
    set fields(GeneralFace) [concat $common {
        {type     flag SLF_TERRAIN_DELAUNAY_DIVIDE_AND_CONQUER delaunayNames}
        {voronoi  flag SLF_VORONOI_OFF faceVoronoiNames}
    } $terrainCommon {
        {offsets      int   0   0 20}
        {offsetmin    float 0.0 -2.0 2.0 0.01}
        {offsetmax    float 0.0 -2.0 2.0 0.01}
        {drawcontours onoff SLF_OFF}
        {drawvertices onoff SLF_OFF}
        {drawCDT      onoff SLF_ON}
        {drawoffset   onoff SLF_OFF}
    }]
    set fields(Subdivision) [concat $common {
        {type          flag SLF_SUBDIVISION_CATMULL_CLARK subdivisionNames}
        {errormetric   flag SLF_ERROR_METRIC_BEST_FIT_PLANE errorMetricNames}
        {subdivisions  int   0     0 6}
        {drawcontrols  onoff SLF_OFF}
        {drawvertices  onoff SLF_OFF}
        {drawcurrent   onoff SLF_OFF}
        {weightededges onoff SLF_OFF}
        {weight        float 1.0   0.0 10.0 0.05}
        {tolerance     float 0.01  0.0 1.0  0.001}
        {facetsmax     int   10000 0 100000 100}
        {a             float 0.0   0.0 1.0  0.01}
        {b             float 0.0   0.0 1.0  0.01}
    }]
    set fields(Offset) [concat $common {
        {type         flag SLF_OFFSET_ANGULAR offsetNames}
        {height       float 0.0 -2.0 2.0 0.01}
        {width        float 0.0 0.0 2.0 0.01}
        {drawcontrols onoff SLF_OFF}
    }]
    set fields(Dual)   [concat $common {{drawcontrols onoff SLF_OFF}}]
    set fields(Mirror) [concat $common {{drawcontrols onoff SLF_OFF}}]
    unset terrainCommon
}

# The default value of one field-table entry.
proc ::slideui::defaultOf {entry} {
    lassign $entry field kind default
    if {$kind in {flag onoff}} { return [constValue $default] }
    return $default
}

# Fill NAME(field) with defaults. With FORCE 0 only missing elements are set.
proc ::slideui::makeObject {kind name force} {
    variable fields
    if {[uplevel #0 [list info exists $name]] && ![uplevel #0 [list array exists $name]]} {
        return -code error "CreateSLIDE${kind}Object: \"$name\" is a scalar variable, not an array"
    }
    upvar #0 $name arr
    foreach entry $fields($kind) {
        set field [lindex $entry 0]
        if {$force || ![info exists arr($field)]} { set arr($field) [defaultOf $entry] }
    }
    return $name
}

# Build the panel: the radio groups flow left to right into rows no wider than
# panelWidth pixels (a terrain's six families in one row made a 1500 px panel, wider
# than a 1366 screen), the check buttons likewise, the scales stacked under them.
# Returns the frame, unpacked. Every widget keeps the path $root.flags.FIELD,
# $root.checks.FIELD or $root.scales.FIELD whatever row it lands in: the rows are
# frames of their own (rowN), and the widgets are packed into them with -in.
namespace eval ::slideui { variable panelWidth 540 }
proc ::slideui::makeUI {kind parent name} {
    variable fields
    makeObject $kind $name 0
    set root [childPath $parent f$name]
    if {[winfo exists $root]} {
        return -code error "CreateSLIDE${kind}UI: $root already exists (one panel per array)"
    }
    labelframe $root -text "$kind $name" -padx 4 -pady 4
    frame $root.flags
    frame $root.checks
    frame $root.scales
    set flags {}; set checks {}; set nScales 0
    foreach entry $fields($kind) {
        set rest [lassign $entry field type default]
        set var ${name}($field)
        # (Without the viewer's `slide` command, as in the library's own tests, all show.)
        if {![catch {slide implemented [string tolower $kind] $field} acts] && [string is false -strict $acts]} continue
        switch -- $type {
            flag {
                lassign $rest namesVar
                variable $namesVar
                set w [RadioFrame $root.flags $field $var $field [set $namesVar]]
                lappend flags $w [radioFrameWidth $field [set $namesVar]]
            }
            onoff {
                set w [CheckButton $root.checks $field $var $field]
                lappend checks $w [textWidth $field 32]
            }
            int - float {
                lassign $rest min max resolution
                if {$resolution eq ""} { set resolution 1 }
                set w [::slideui::CreateScale $root.scales $field $var $field $min $max $resolution]
                pack $w -side top -fill x
                incr nScales
            }
        }
    }
    flowRows $root.flags $flags -fill y
    flowRows $root.checks $checks
    foreach {f n} [list flags [llength $flags] checks [llength $checks] scales $nScales] {
        if {$n} { pack $root.$f -side top -fill x -anchor w } else { destroy $root.$f }
    }
    return $root
}

# Packs the widgets of ITEMS ({widget width ...}, children of CONTAINER) left to right
# into row frames CONTAINER.row0, row1, ..., starting a new row when the next widget
# would take the row past panelWidth. PACKOPTS go to each widget's pack.
proc ::slideui::flowRows {container items args} {
    variable panelWidth
    set row -1
    set used $panelWidth
    foreach {w width} $items {
        if {$used > 0 && $used + $width > $panelWidth} {
            frame $container.row[incr row]
            pack $container.row$row -side top -anchor w -fill x
            set used 0
        }
        pack $w -in $container.row$row -side left -anchor n -padx 2 {*}$args
        # The row frame was made after W: without this it would hide W (stacking order).
        raise $w
        incr used [expr {$width + 4}]
    }
}

# The public procs, two per kind.
foreach ::slideui::kind {Mesh ConvexHull Terrain GeneralFace Subdivision Offset Dual
                         Mirror Object Group} {
    proc ::CreateSLIDE${::slideui::kind}Object {name} \
        "::slideui::makeObject $::slideui::kind \$name 1"
    proc ::CreateSLIDE${::slideui::kind}UI {parent name} \
        "::slideui::makeUI $::slideui::kind \$parent \$name"
}
unset ::slideui::kind
