# The installed library works for an external CMake project (find_package(Fracas), Fracas::fracas).
add_test(NAME install_consumer
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_consumer.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${FRACAS_MPIEXEC})
set_tests_properties(install_consumer PROPERTIES LABELS install DEPENDS fracas_app)
