# voxel tests (owned by the voxel work)
