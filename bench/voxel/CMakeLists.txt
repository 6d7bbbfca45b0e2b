# Voxel benchmark (see docs/voxel.md): not a test; run bench/voxel/run.sh.
add_executable(bench_voxel bench_voxel.cpp ${PROJECT_SOURCE_DIR}/tests/voxel/synthetic_pack.cpp)
target_link_libraries(bench_voxel PRIVATE sedrock::voxel)
target_compile_options(bench_voxel PRIVATE -O2)
