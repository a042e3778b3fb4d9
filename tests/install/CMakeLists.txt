# A project outside react_c that finds an installed react_c with find_package (see consumer.c;
# scripts/test_install.sh configures it with CMAKE_PREFIX_PATH set to the install prefix).
cmake_minimum_required(VERSION 3.16)
project(react_c_consumer LANGUAGES C)
find_package(react_c 0.1 REQUIRED)
add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE react_c::react_c)
if(NOT WIN32)
  target_link_libraries(consumer PRIVATE m)
endif()
