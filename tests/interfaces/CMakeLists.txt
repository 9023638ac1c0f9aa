fracas_add_test(NAME test_cohesive_law SOURCES test_cohesive_law.cpp ${PROJECT_SOURCE_DIR}/tests/common/TestMain.cpp
                LABELS unit interfaces)
fracas_add_test(NAME test_damage_parameters SOURCES test_damage_parameters.cpp
                ${PROJECT_SOURCE_DIR}/tests/common/TestMain.cpp LABELS unit interfaces)
fracas_add_test(NAME test_zone_strength SOURCES test_zone_strength.cpp ${PROJECT_SOURCE_DIR}/tests/common/TestMain.cpp
                LABELS physics interfaces)
fracas_add_test(NAME test_cohesive_energy SOURCES test_cohesive_energy.cpp ${PROJECT_SOURCE_DIR}/tests/common/TestMain.cpp
                LABELS unit interfaces)
fracas_add_test(NAME test_friction_energy SOURCES test_friction_energy.cpp ${PROJECT_SOURCE_DIR}/tests/common/TestMain.cpp
                LABELS unit interfaces)
fracas_add_test(NAME test_interface_block SOURCES test_interface_block.cpp
                ${PROJECT_SOURCE_DIR}/tests/common/TestMain.cpp LABELS unit interfaces)
target_include_directories(test_interface_block PRIVATE ${PROJECT_SOURCE_DIR}/tests/portability)
target_link_libraries(test_interface_block PRIVATE fracas_avx2_kernels)
