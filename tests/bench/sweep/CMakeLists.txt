# bench_sweep: a 32-gon swept along a 10^5-sample path: topology build, the twist
# slider (position-only update) and a moved path. No peer: it reports times
# (docs/bench/sweep.md).
add_executable(bench_sweep bench_sweep.cpp)
target_link_libraries(bench_sweep PRIVATE slv_sweep)
