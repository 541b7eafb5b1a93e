# Fuzzing the SLIDE front end (core/slf).
#  - test_fuzz_replay: fuzz_parse.cpp built with the main compiler and a plain
#    driver, replaying the seed corpus (always built).
#  - fuzz_slf (binary slf_fuzzer): a libFuzzer binary built with clang++ directly (the main build may be
#    g++), with ASan+UBSan; the ctest test fuzz_slf_smoke runs it for 20 s on a copy
#    of the seed corpus. Skipped only when no clang++ with libFuzzer is installed.
set(SLF_DIR ${PROJECT_SOURCE_DIR}/core/slf)
set(SLF_FUZZ_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_parse.cpp
  ${SLF_DIR}/ast.cpp ${SLF_DIR}/lexer.cpp ${SLF_DIR}/line_ends.cpp ${SLF_DIR}/schema.cpp ${SLF_DIR}/flags.cpp ${SLF_DIR}/parser.cpp
  ${SLF_DIR}/command.cpp ${PROJECT_SOURCE_DIR}/core/util/diagnostics.cpp)
set(SLF_SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

add_executable(fuzz_slf_replay fuzz_parse.cpp replay_main.cpp)
target_link_libraries(fuzz_slf_replay PRIVATE slv_slf)
add_test(NAME test_fuzz_replay COMMAND fuzz_slf_replay ${SLF_SEEDS})

find_program(SLV_CLANGXX NAMES clang++ clang++-16 clang++-15 clang++-14)
if(SLV_CLANGXX)
  # Probe once that this clang really links -fsanitize=fuzzer.
  set(probe_dir ${CMAKE_CURRENT_BINARY_DIR}/probe)
  file(MAKE_DIRECTORY ${probe_dir})
  file(WRITE ${probe_dir}/p.cpp
       "#include <cstdint>\n#include <cstddef>\nextern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n")
  execute_process(COMMAND ${SLV_CLANGXX} -fsanitize=fuzzer ${probe_dir}/p.cpp -o ${probe_dir}/p
                  RESULT_VARIABLE probe_rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT probe_rc EQUAL 0)
    set(SLV_CLANGXX "")
  endif()
endif()

if(SLV_CLANGXX)
  set(fuzz_bin ${CMAKE_CURRENT_BINARY_DIR}/slf_fuzzer)
  add_custom_command(
    OUTPUT ${fuzz_bin}
    COMMAND ${SLV_CLANGXX} -std=c++20 -O1 -g -fno-omit-frame-pointer
            -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
            -I${PROJECT_SOURCE_DIR}/core ${SLF_FUZZ_SOURCES} -o ${fuzz_bin}
    DEPENDS ${SLF_FUZZ_SOURCES} ${SLF_DIR}/lexer.h ${SLF_DIR}/line_ends.h ${SLF_DIR}/schema.h ${SLF_DIR}/parser.h
            ${SLF_DIR}/command.h ${SLF_DIR}/ast.h ${PROJECT_SOURCE_DIR}/core/util/diagnostics.h
    COMMENT "Building the libFuzzer target fuzz_slf with ${SLV_CLANGXX}"
    VERBATIM)
  add_custom_target(fuzz_slf ALL DEPENDS ${fuzz_bin})
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus_work)
  file(MAKE_DIRECTORY ${work} ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
  # New inputs go to corpus_work (the build tree); the seeds are read only.
  add_test(NAME fuzz_slf_smoke
           COMMAND ${fuzz_bin} -max_total_time=20 -timeout=10 -rss_limit_mb=2048
                   -max_len=65536 -print_final_stats=1
                   -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/artifacts/
                   ${work} ${SLF_SEEDS}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(fuzz_slf_smoke PROPERTIES TIMEOUT 180 LABELS fuzz)
else()
  message(STATUS "clang++ with -fsanitize=fuzzer not found: fuzz_slf_smoke is skipped")
  add_test(NAME fuzz_slf_smoke COMMAND ${CMAKE_COMMAND} -E echo
           "skipped: no clang++ with libFuzzer on this machine")
  set_tests_properties(fuzz_slf_smoke PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:")
endif()
