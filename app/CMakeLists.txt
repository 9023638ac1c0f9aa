add_executable(fracas_app main.cpp)
set_target_properties(fracas_app PROPERTIES OUTPUT_NAME fracas)
target_link_libraries(fracas_app PRIVATE Fracas::fracas)
install(TARGETS fracas_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
