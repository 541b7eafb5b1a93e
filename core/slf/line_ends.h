// Line ends as SLIDE files have them: LF (Unix), CR LF (Windows), CR alone (classic
// Mac OS) and CR CR LF (a Windows file converted to CR LF a second time, as some
// transfer tools do). Each of these is one line end.
//
// The lexer counts lines with line_end_length, and the Tcl text of tclinit/tclupdate
// blocks and dynamic values is normalised with normalize_line_ends, so the two agree
// line for line: a Tcl error's line within a block maps back to the right file line.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace slv::slf {

// The number of bytes of the line end starting at text[pos]: 3 for CR CR LF, 2 for
// CR LF, 1 for LF or a CR that none of those continues, 0 when no line end starts
// there (or pos is past the end). A CR CR CR LF is a lone CR followed by CR CR LF.
std::size_t line_end_length(std::string_view text, std::size_t pos);

// `text` with every line end made a single LF (so a backslash before any of them is
// Tcl's backslash-newline); the text is returned unchanged when it has no CR.
std::string normalize_line_ends(std::string_view text);

}  // namespace slv::slf
