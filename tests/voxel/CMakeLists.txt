# voxel tests (owned by the voxel work)
sedrock_add_test(NAME voxel_rasterize_test LABEL verification SOURCES test_rasterize.cpp LIBS sedrock::voxel)
