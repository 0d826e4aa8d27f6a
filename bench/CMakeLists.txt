add_executable(bench_properties bench_properties.cpp)
target_link_libraries(bench_properties PRIVATE handover::properties benchmark::benchmark)
