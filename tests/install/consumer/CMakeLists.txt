# An external project using an installed Fracas: find_package(Fracas) and link Fracas::fracas.
cmake_minimum_required(VERSION 3.18)
project(FracasConsumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(Fracas 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE Fracas::fracas)
