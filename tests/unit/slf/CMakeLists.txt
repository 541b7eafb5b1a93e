slv_add_gtest(NAME test_slf
  SOURCES lexer_test.cpp parser_test.cpp bad_input_test.cpp command_test.cpp
  schema_roundtrip_test.cpp
  LIBS slv_slf)
target_compile_definitions(test_slf PRIVATE
  SLF_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

slv_add_gtest(NAME test_slf_corpus SOURCES corpus_test.cpp LIBS slv_slf)
target_compile_definitions(test_slf_corpus PRIVATE SLV_SHARED_DIR="${SLV_SHARED_DIR}")
