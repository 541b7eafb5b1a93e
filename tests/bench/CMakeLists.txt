# Benchmarks: built with SLV_BUILD_BENCH, never registered as ctest tests.
# Each folder runs our code and the peer side by side and prints ratios.
if(SLV_BUILD_BENCH)
  slv_add_subdirectories(${CMAKE_CURRENT_SOURCE_DIR})
endif()
