# Tests of apps/common (plotting) and of the crack-analysis app (sedrock-cracks).
find_package(PNG REQUIRED)
sedrock_add_test(NAME test_apps_plot LABEL unit SOURCES test_plot.cpp LIBS sedrock_appcommon PNG::PNG)
