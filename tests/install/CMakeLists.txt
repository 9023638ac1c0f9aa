# The installation works: its fracas runs without LD_LIBRARY_PATH, its headers all lie under include/fracas/ and
# compile on their own, and an external CMake project (find_package(Fracas), Fracas::fracas) builds and runs a host
# module (test_consumer.sh says what is checked).
add_test(NAME install_consumer
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_consumer.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${FRACAS_MPIEXEC})
set_tests_properties(install_consumer PROPERTIES LABELS install DEPENDS fracas_app TIMEOUT 1800)
