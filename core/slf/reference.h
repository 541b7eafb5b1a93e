// The statement reference of docs/language.md (section 6), written from the
// declarations: every statement kind with its form, and for each field its arguments,
// its default and what a change of it does. tests/unit/slf's `language_reference`
// test fails when the page and the declarations disagree; `slf_reference --write
// docs/language.md` brings the page up to date.
#pragma once

#include <string>

namespace slv::slf {

// The Markdown of the reference, from its "## 6. Statement reference" heading on.
std::string statement_reference();

}  // namespace slv::slf
