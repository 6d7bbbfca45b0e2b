sedrock_add_test(NAME test_dem_unit LABEL unit
  SOURCES test_pack_io.cpp test_contact_law.cpp test_generation.cpp test_neighbor_list.cpp test_pack_stats.cpp
          test_contact_batch.cpp
  LIBS sedrock::dem)
# Closed-form physics and restart checks; the input checks, the strength draws and the 2D neighbour
# list in these files are single pieces on hand-made input: unit tier.
sedrock_add_test(NAME test_dem_verification LABEL verification
  SOURCES test_collisions.cpp test_rest_and_fall.cpp test_scaling_restart.cpp test_walls.cpp test_protocols.cpp
          test_bonds.cpp test_cement_bonds.cpp test_lattice.cpp test_two_d.cpp test_periodic.cpp
          test_hertz_mindlin.cpp
  LIBS sedrock::dem
  SPLIT_LABEL unit
  SPLIT_FILTER "Verification.CheckpointRejectsGarbage:Walls.TimeStepLimitIsEnforced:Protocols.SedimentSetupRejectsImpossibleRequests:BondStrengths.DrawsHaveTheStatedMeanAndDeviationAndRepeat:CompressionTest.BadPlansAreRefused:System2D.GravityOutOfThePlaneIsAnError:TwoD.NeighbourListOfDisksMatchesBruteForceAndKeepsBonds:HertzMindlinLaw.ConstantsAndRefusals")
sedrock_add_test(NAME test_dem_crack_io LABEL unit SOURCES test_crack_io.cpp LIBS sedrock::dem)
sedrock_add_test(NAME test_dem_lammps_dump LABEL unit SOURCES test_lammps_dump.cpp LIBS sedrock::dem)
sedrock_add_test(NAME test_dem_fuzz_regressions LABEL unit SOURCES test_fuzz_regressions.cpp LIBS sedrock::dem)
target_compile_definitions(test_dem_fuzz_regressions PRIVATE SEDROCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
