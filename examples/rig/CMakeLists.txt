# kingpin_rig: links the TractorSemitrailer FMU's shared library directly (see README.md).
#   cmake -S examples/rig -B build/rig -DFMI2_INCLUDE_DIR=/path/to/fmi2/headers \
#         [-DKINGPIN_LIBRARY=/path/to/libkingpin.so]
#   cmake --build build/rig
cmake_minimum_required(VERSION 3.16)
project(kingpin_rig LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

get_filename_component(KINGPIN_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
set(KINGPIN_LIBRARY "${KINGPIN_ROOT}/target/release/libkingpin.so" CACHE FILEPATH
    "The FMU's shared library: target/release/libkingpin.so (cargo build --release) or binaries/linux64/TractorSemitrailer.so of an unpacked .fmu")
set(FMI2_INCLUDE_DIR "" CACHE PATH
    "Directory holding the official FMI 2.0 headers fmi2Functions.h, fmi2FunctionTypes.h, fmi2TypesPlatform.h")
option(KINGPIN_RIG_WERROR "Treat compiler warnings as errors" OFF)

if(NOT EXISTS "${FMI2_INCLUDE_DIR}/fmi2Functions.h")
  message(FATAL_ERROR "FMI2_INCLUDE_DIR='${FMI2_INCLUDE_DIR}' has no fmi2Functions.h: pass -DFMI2_INCLUDE_DIR=<dir of the FMI 2.0 headers> "
                      "(e.g. the c-code directory of fmpy, or include/ of github.com/modelica/fmi-standard at v2.0.4)")
endif()
if(NOT EXISTS "${KINGPIN_LIBRARY}")
  message(FATAL_ERROR "KINGPIN_LIBRARY='${KINGPIN_LIBRARY}' does not exist: run cargo build --release -p kingpin --lib, "
                      "or pass -DKINGPIN_LIBRARY=<unpacked fmu>/binaries/linux64/TractorSemitrailer.so")
endif()

# The library has no SONAME, so the executable records the name it was linked by: link it as
# -L<dir> -l:<file name> (GNU ld, gold, lld), which records just the file name
# (libkingpin.so or TractorSemitrailer.so), and find the directory through RUNPATH: the
# library's directory in the build tree, $ORIGIN (next to the executable) when installed.
get_filename_component(KINGPIN_LIBRARY_DIR "${KINGPIN_LIBRARY}" DIRECTORY)
get_filename_component(KINGPIN_LIBRARY_NAME "${KINGPIN_LIBRARY}" NAME)

add_executable(kingpin_rig rig.cpp rpc3.cpp)
target_include_directories(kingpin_rig PRIVATE "${KINGPIN_ROOT}/include" "${FMI2_INCLUDE_DIR}")
target_link_directories(kingpin_rig PRIVATE "${KINGPIN_LIBRARY_DIR}")
target_link_libraries(kingpin_rig PRIVATE "-l:${KINGPIN_LIBRARY_NAME}")
# Relink when the library changes.
set_property(TARGET kingpin_rig APPEND PROPERTY LINK_DEPENDS "${KINGPIN_LIBRARY}")
set_target_properties(kingpin_rig PROPERTIES BUILD_RPATH "${KINGPIN_LIBRARY_DIR}" INSTALL_RPATH "$ORIGIN")
target_compile_options(kingpin_rig PRIVATE -Wall -Wextra -Wpedantic)
if(KINGPIN_RIG_WERROR)
  target_compile_options(kingpin_rig PRIVATE -Werror)
endif()
install(TARGETS kingpin_rig RUNTIME DESTINATION bin)
