# Every scene of the shared corpus: --check and a headless render without X, no crash,
# no hang. The report feeds docs/compatibility.md (scripts/corpus-report).
if(TARGET slideview AND EXISTS "${SLV_SHARED_DIR}/slide_corpus")
  add_test(NAME corpus_scenes
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_corpus.sh $<TARGET_FILE:slideview>
                   ${CMAKE_CURRENT_BINARY_DIR}/corpus-report.tsv ${SLV_SHARED_DIR}/slide_corpus)
  set_tests_properties(corpus_scenes PROPERTIES LABELS corpus TIMEOUT 1500)
endif()
