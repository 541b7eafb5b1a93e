# Subdivision tests: exact counts, OpenSubdiv and CGAL oracles, interpolating-scheme
# properties, sharpness and incremental updates.
add_library(slv_subdivision_test_shapes STATIC shapes.cpp)
target_link_libraries(slv_subdivision_test_shapes PUBLIC slv_quadedge glm::glm)

set(_subdiv_tests test_child_mesh.cpp test_counts.cpp test_face_surfaces.cpp test_interpolating.cpp test_incremental.cpp test_sharp_features.cpp
    test_bad_input.cpp)
set(_subdiv_libs slv_subdivision slv_subdivision_test_shapes)
if(TARGET slv::opensubdiv)
  list(APPEND _subdiv_tests osd_oracle.cpp test_vs_opensubdiv.cpp test_limit_normals.cpp)
  list(APPEND _subdiv_libs slv::opensubdiv)
endif()
list(APPEND _subdiv_tests test_vs_cgal.cpp)  # the one CGAL translation unit
list(APPEND _subdiv_libs CGAL::CGAL)
slv_add_gtest(NAME test_subdivision SOURCES ${_subdiv_tests} LIBS ${_subdiv_libs} LABELS unit)
target_compile_options(test_subdivision PRIVATE -Wall -Wextra)
