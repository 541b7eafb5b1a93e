# Every scene of the shared corpus: --check and a headless render without X, no crash,
# no hang. The report feeds docs/compatibility.md (scripts/corpus-report).
if(TARGET slideview AND EXISTS "${SLV_SHARED_DIR}/slide_corpus")
  add_test(NAME corpus_scenes
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_corpus.sh $<TARGET_FILE:slideview>
                   ${CMAKE_CURRENT_BINARY_DIR}/corpus-report.tsv ${SLV_SHARED_DIR}/slide_corpus)
  set_tests_properties(corpus_scenes PROPERTIES LABELS corpus TIMEOUT 1500)
endif()
# readSTLuptile.slf renders blank (draws_nothing.txt: its camera looks away from the
# tile); the reason holds only while its STL object loads whole: 624 facets, closed.
if(TARGET slideview AND EXISTS "${SLV_SHARED_DIR}/slide_corpus/UI_SLIDE/reference_slf/CS284/readSTLuptile.slf")
  add_test(NAME corpus_stl_tile_loads
           COMMAND sh -c "env -u DISPLAY '$<TARGET_FILE:slideview>' --check --stats - '${SLV_SHARED_DIR}/slide_corpus/UI_SLIDE/reference_slf/CS284/readSTLuptile.slf' | grep -q '\"obrep\": {\"type\": \"object\", \"vertices\": 314, \"edges\": 936, \"facets\": 624, \"boundary_edges\": 0'")
  set_tests_properties(corpus_stl_tile_loads PROPERTIES LABELS corpus TIMEOUT 60)
endif()
# G2_3666quads.slf builds its surface from copies rotated by 120 and 180 degrees of
# points typed with 1.732 for sqrt 3: the default weld (spec 11.3) closes every seam
# (with 1e-6 of the diagonal, the old default, 72 boundary edges stayed).
if(TARGET slideview AND EXISTS "${SLV_SHARED_DIR}/slide_corpus/UI_SLIDE/reference_slf/CS284/G2_3666quads.slf")
  add_test(NAME corpus_g2_rotated_copies_weld
           COMMAND sh -c "env -u DISPLAY '$<TARGET_FILE:slideview>' --check --stats - '${SLV_SHARED_DIR}/slide_corpus/UI_SLIDE/reference_slf/CS284/G2_3666quads.slf' | grep -q '\"oSubdivSurf\": {\"type\": \"subdivision\", \"vertices\": 46, \"edges\": 96, \"facets\": 48, \"boundary_edges\": 0, \"genus\": 2'")
  set_tests_properties(corpus_g2_rotated_copies_weld PROPERTIES LABELS corpus TIMEOUT 60)
endif()
# Instancing.slf builds its star with 3 spikes in tclinit; its "number of instances"
# scale (4, -command CreateStar) rebuilds it with 4 as the panel comes up, as SLIDE's
# Tk ran a scale's command when first displayed (docs/tcl-libraries.md, "Scales at
# start-up"): n follows the scale, and the star object has 4 + 4 faces.
set(slv_instancing "${SLV_SHARED_DIR}/slide_corpus/UI_SLIDE/reference_slf/CS284/Instancing.slf")
if(TARGET slideview AND EXISTS "${slv_instancing}")
  add_test(NAME corpus_instancing_scale_startup
           COMMAND sh -c "env -u DISPLAY '$<TARGET_FILE:slideview>' --check --eval 'puts \"n=$n star_n=$star_n\"' '${slv_instancing}' | grep -qx 'n=4 star_n=4'")
  add_test(NAME corpus_instancing_star_faces
           COMMAND sh -c "env -u DISPLAY '$<TARGET_FILE:slideview>' --check --stats - '${slv_instancing}' | grep -q '\"star\": {\"type\": \"object\", \"vertices\": 9, \"edges\": 16, \"facets\": 8,'")
  set_tests_properties(corpus_instancing_scale_startup corpus_instancing_star_faces PROPERTIES LABELS corpus TIMEOUT 60)
endif()
