# slv_geom: geometric predicates (three accuracies) and small geometry helpers.
# predicates_cgal.cpp is the only CGAL translation unit (slow to compile: keep it so).
add_library(slv_geom STATIC predicates.cpp predicates_cgal.cpp)
target_include_directories(slv_geom PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(slv_geom PUBLIC glm::glm PRIVATE CGAL::CGAL)
set_source_files_properties(predicates_cgal.cpp PROPERTIES COMPILE_OPTIONS
                            "${SLV_THIRD_PARTY_WARNINGS_OFF}")
