# slv_slf: the SLIDE language front end (lexer, statement table, parser, and the
# `slide create` command form). No Tcl library: the Tcl side calls into this.
add_library(slv_slf STATIC
  ast.cpp
  lexer.cpp
  line_ends.cpp
  schema.cpp
  flags.cpp
  reference.cpp
  parser.cpp
  command.cpp
)
# schema.cpp names the algorithms' enums (header-only): a flag field declares what it reads as.
target_link_libraries(slv_slf PUBLIC slv_util glm::glm)
