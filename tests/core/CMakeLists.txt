fracas_add_test(NAME test_discretization SOURCES test_discretization.cpp ${PROJECT_SOURCE_DIR}/tests/common/TestMain.cpp
                LABELS unit RANKS 1 2)
fracas_add_test(NAME test_nucleation_weights SOURCES test_nucleation_weights.cpp ${PROJECT_SOURCE_DIR}/tests/common/TestMain.cpp
                LABELS unit faults)
fracas_add_test(NAME test_record_schedule SOURCES test_record_schedule.cpp ${PROJECT_SOURCE_DIR}/tests/common/TestMain.cpp
                LABELS unit output)
fracas_add_test(NAME test_time_step_choice SOURCES test_time_step_choice.cpp ${PROJECT_SOURCE_DIR}/tests/common/TestMain.cpp
                LABELS unit)
fracas_add_test(NAME test_slot_gather SOURCES test_slot_gather.cpp ${PROJECT_SOURCE_DIR}/tests/common/TestMain.cpp
                LABELS unit)
fracas_add_test(NAME test_verlet_updates SOURCES test_verlet_updates.cpp ${PROJECT_SOURCE_DIR}/tests/common/TestMain.cpp
                LABELS unit)
fracas_add_test(NAME test_loop_batch SOURCES test_loop_batch.cpp ${PROJECT_SOURCE_DIR}/tests/common/TestMain.cpp
                LABELS unit)
