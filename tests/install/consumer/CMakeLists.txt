# An external project using an installed Fracas: find_package(Fracas) and link Fracas::fracas.
# It builds the host application (consumer.cpp) and, as a check of the installed headers, one object file per
# header under <prefix>/include/fracas that includes that header alone: each must compile on its own, with
# only what Fracas::fracas carries on the include path.
cmake_minimum_required(VERSION 3.18)
project(FracasConsumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(Fracas 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE Fracas::fracas)

file(GLOB_RECURSE installed_headers RELATIVE "${Fracas_INCLUDE_DIR}" "${Fracas_INCLUDE_DIR}/fracas/*.hpp")
list(LENGTH installed_headers header_count)
if(header_count EQUAL 0)
  message(FATAL_ERROR "no headers under ${Fracas_INCLUDE_DIR}/fracas")
endif()
set(header_sources "")
foreach(header IN LISTS installed_headers)
  string(REGEX REPLACE "[/.]" "_" stem "${header}")
  set(source "${CMAKE_CURRENT_BINARY_DIR}/headers/${stem}.cpp")
  file(CONFIGURE OUTPUT "${source}" CONTENT "#include <${header}>\n" @ONLY)  # rewritten only when it changes
  list(APPEND header_sources "${source}")
endforeach()
add_library(installed_headers OBJECT ${header_sources})
target_link_libraries(installed_headers PRIVATE Fracas::fracas)
message(STATUS "compiling each of the ${header_count} installed headers on its own")
