# generalface benchmark: ours vs CGAL CDT, Boost.Polygon and CGAL SDG (not a ctest test).
# The CGAL peers are the test oracles' translation unit, so CGAL is compiled once more only.
add_executable(bench_generalface
  bench_generalface.cpp
  ${PROJECT_SOURCE_DIR}/tests/unit/generalface/cgal_oracles.cpp)
target_include_directories(bench_generalface PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/generalface)
target_link_libraries(bench_generalface PRIVATE slv_generalface CGAL::CGAL Boost::headers)
target_compile_options(bench_generalface PRIVATE ${SLV_THIRD_PARTY_WARNINGS_OFF})
