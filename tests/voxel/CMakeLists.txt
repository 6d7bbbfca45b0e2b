# voxel tests (owned by the voxel work)
find_package(TIFF REQUIRED)
add_library(sedrock_voxel_testpack STATIC synthetic_pack.cpp)
target_link_libraries(sedrock_voxel_testpack PUBLIC sedrock::voxel)
target_compile_options(sedrock_voxel_testpack PRIVATE -O2)

# The *Unit suites of these two files (errors, storage, estimators and cells on hand-made input)
# are unit tier; the *Verification suites check against exact values.
sedrock_add_test(NAME voxel_rasterize_test LABEL verification SOURCES test_rasterize.cpp LIBS sedrock::voxel
                 SPLIT_LABEL unit SPLIT_FILTER "*Unit.*")
sedrock_add_test(NAME voxel_power_cells_test LABEL verification SOURCES test_power_cells.cpp LIBS sedrock::voxel
                 SPLIT_LABEL unit SPLIT_FILTER "*Unit.*")
sedrock_add_test(NAME voxel_cement_golden_test LABEL golden SOURCES test_cement_golden.cpp
                 LIBS sedrock_voxel_testpack)
target_compile_options(voxel_power_cells_test PRIVATE -O2)
sedrock_add_test(NAME voxel_measures_test LABEL verification SOURCES test_measures.cpp LIBS sedrock::voxel)
target_compile_options(voxel_measures_test PRIVATE -O2)
sedrock_add_test(NAME voxel_images_test LABEL unit SOURCES test_images.cpp LIBS sedrock::voxel TIFF::TIFF)
sedrock_add_test(NAME voxel_clay_test LABEL unit SOURCES test_clay.cpp LIBS sedrock::voxel sedrock_voxel_testpack)
add_executable(voxel_make_synthetic_pack make_synthetic_pack.cpp)
target_link_libraries(voxel_make_synthetic_pack PRIVATE sedrock_voxel_testpack)
if(TARGET sedrock-diagenesis)
  add_test(NAME voxel_diagenesis_app COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/diagenesis_app_test.sh
           $<TARGET_FILE:sedrock-diagenesis> $<TARGET_FILE:voxel_make_synthetic_pack>
           ${CMAKE_CURRENT_BINARY_DIR}/app_test)
  set_tests_properties(voxel_diagenesis_app PROPERTIES LABELS verification TIMEOUT ${SEDROCK_T300})
endif()
find_package(OpenVDB REQUIRED)
sedrock_add_test(NAME voxel_vdb_transform_test LABEL unit SOURCES test_vdb_transform.cpp
                 LIBS sedrock::voxel OpenVDB::openvdb)
sedrock_add_test(NAME voxel_crack_box_count_test LABEL unit SOURCES test_crack_box_count.cpp LIBS sedrock::voxel)
sedrock_add_test(NAME voxel_crack_fractals_test LABEL verification SOURCES test_crack_fractals.cpp
                 LIBS sedrock::voxel sedrock::analysis)
sedrock_add_test(NAME voxel_necks_test LABEL verification SOURCES test_necks.cpp LIBS sedrock::voxel
                 SPLIT_LABEL unit SPLIT_FILTER "*Unit.*")
# The closed-form transport study (docs/transport.md, scripts/transport-closed-forms.sh).
add_executable(voxel_transport_study transport_study.cpp)
target_link_libraries(voxel_transport_study PRIVATE sedrock::voxel)
sedrock_add_test(NAME voxel_transport_test LABEL verification SOURCES test_transport.cpp LIBS sedrock::voxel
                 SPLIT_LABEL unit SPLIT_FILTER "TransportUnit.*")
sedrock_add_test(NAME voxel_tiles_test LABEL unit SOURCES test_tiles.cpp LIBS sedrock::voxel)
sedrock_add_test(NAME voxel_nrrd_test LABEL unit SOURCES test_nrrd.cpp LIBS sedrock::voxel)
