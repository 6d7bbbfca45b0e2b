# Flow benchmarks (docs/benchmarks.md, FLOW1): the kernel rate of the Stokes solver, and the
# STREAM-like triad that gives this machine's memory bandwidth. Not tests.
add_executable(bench_flow bench_flow.cpp)
target_link_libraries(bench_flow PRIVATE sedrock::voxel)
add_executable(stream_triad stream_triad.cpp)
target_link_libraries(stream_triad PRIVATE OpenMP::OpenMP_CXX)
target_compile_options(stream_triad PRIVATE -O3)
