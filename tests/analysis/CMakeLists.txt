sedrock_add_test(NAME test_analysis_unit LABEL unit SOURCES test_least_squares.cpp LIBS sedrock::analysis)
sedrock_add_test(NAME test_analysis_fits LABEL unit SOURCES test_fits.cpp LIBS sedrock::analysis)
sedrock_add_test(NAME test_analysis_root_solve LABEL unit SOURCES test_root_solve.cpp LIBS sedrock::analysis)
sedrock_add_test(NAME test_analysis_shear_band LABEL unit SOURCES test_shear_band.cpp LIBS sedrock::analysis)
