slv_add_gtest(NAME test_slf
  SOURCES lexer_test.cpp parser_test.cpp bad_input_test.cpp command_test.cpp
  schema_roundtrip_test.cpp line_ends_test.cpp
  LIBS slv_slf)
target_compile_definitions(test_slf PRIVATE
  SLF_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

slv_add_gtest(NAME test_slf_corpus SOURCES corpus_test.cpp LIBS slv_slf)
target_compile_definitions(test_slf_corpus PRIVATE SLV_SHARED_DIR="${SLV_SHARED_DIR}")

# docs/language.md's statement reference is written from the declarations: this fails
# when they disagree (slf_reference --write docs/language.md brings the page up to date).
add_executable(slf_reference slf_reference_main.cpp)
target_link_libraries(slf_reference PRIVATE slv_slf)
add_test(NAME language_reference COMMAND slf_reference --check ${PROJECT_SOURCE_DIR}/docs/language.md)
set_tests_properties(language_reference PROPERTIES LABELS unit)
