// The `slide` Tcl command (spec 5.2 and 11.6):
//   slide create TYPE ID ...        slide delete TYPE ID
//   slide set TYPE ID -opt v ...    slide get TYPE ID -opt
//   slide list ?TYPE?               slide stats ID
//   slide export ID FILE            slide import object ID FILE
//   slide screenshot FILE           slide frames N
// Errors are Tcl errors naming the node and the field.
#pragma once

namespace slv::tcl {

class Session;
void install_slide_command(Session& session);

}  // namespace slv::tcl
