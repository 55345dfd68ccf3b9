cmake_minimum_required(VERSION 3.16)
project(PumaBlocks VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PUMA_BLOCKS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PUMA_BLOCKS_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# Shared by default: what `cmake --install` ships, so consumers need none of the private dependencies (FCL,
# urdfdom, yaml-cpp, nlohmann_json). OFF builds a static library; the package config then finds those too.
option(PUMA_BLOCKS_SHARED "Build the core library as a shared library" ON)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
# Installed data (URDF, config, scenarios, viewer), found at run time relative to the installed library.
set(PUMA_BLOCKS_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/puma-blocks)
set(PUMA_BLOCKS_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/PumaBlocks)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl 0.7 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(ompl REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(Threads REQUIRED)
# TinyXML (the SRDF reader) has no CMake config; liburdfdom-dev depends on libtinyxml-dev, so it is there.
find_path(TINYXML_INCLUDE_DIR tinyxml.h REQUIRED)
find_library(TINYXML_LIBRARY tinyxml REQUIRED)

# OMPL 1.5 ships no imported target; wrap it so its headers are SYSTEM (no -Wpedantic noise).
add_library(puma_ompl INTERFACE)
target_include_directories(puma_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(puma_ompl INTERFACE ${OMPL_LIBRARIES})

set(PUMA_WARNINGS -Wall -Wextra -Wpedantic)

# The core library: every part of the product lives here; the CLI is a thin layer on top.
file(GLOB_RECURSE PUMA_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER PUMA_CORE_SOURCES EXCLUDE REGEX "/src/cli/")
if(PUMA_BLOCKS_SHARED)
  add_library(puma_blocks_core SHARED ${PUMA_CORE_SOURCES})
else()
  add_library(puma_blocks_core STATIC ${PUMA_CORE_SOURCES})
endif()
add_library(PumaBlocks::core ALIAS puma_blocks_core)
set_target_properties(puma_blocks_core PROPERTIES EXPORT_NAME core
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(puma_blocks_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_compile_options(puma_blocks_core PRIVATE ${PUMA_WARNINGS})
# Calls between the library's own functions go straight to them, not through the PLT, and may be inlined
# within a file: the library relies on no function of its own being interposed. (Measured: the collision
# checker's calls into the narrow phase were PLT calls.)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-fno-semantic-interposition PUMA_HAS_NO_SEMANTIC_INTERPOSITION)
if(PUMA_HAS_NO_SEMANTIC_INTERPOSITION)
  target_compile_options(puma_blocks_core PRIVATE -fno-semantic-interposition)
endif()
# std::sqrt inline, without a branch to the library call that sets errno for a negative argument: the
# distance bounds take square roots in their inner loops, and nothing here reads errno.
target_compile_options(puma_blocks_core PRIVATE -fno-math-errno)
# The sphere kernel's instances (scalar, AVX2, AVX-512) must round alike, lane by lane: no product may be fused
# into a sum, which the AVX-512 instance (whose target has fused multiply-adds) would otherwise do.
set_source_files_properties(src/collision/sphere_checker.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
if(PUMA_BLOCKS_SHARED AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  target_link_options(puma_blocks_core PRIVATE -Wl,-Bsymbolic-functions)
endif()
# The source dir is the in-tree data root; consumers of the installed package never see it.
file(RELATIVE_PATH PUMA_BLOCKS_LIB_TO_DATA /prefix/${CMAKE_INSTALL_LIBDIR} /prefix/${PUMA_BLOCKS_INSTALL_DATADIR})
target_compile_definitions(puma_blocks_core
  PUBLIC $<BUILD_INTERFACE:PUMA_BLOCKS_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}">
  PRIVATE PUMA_BLOCKS_LIB_TO_DATA="${PUMA_BLOCKS_LIB_TO_DATA}"
          PUMA_BLOCKS_INSTALL_FULL_DATADIR="${CMAKE_INSTALL_FULL_DATADIR}/puma-blocks")
# OMPL has no imported target: in the build tree the wrapper above, in the installed package the one
# PumaBlocksConfig.cmake creates.
target_link_libraries(puma_blocks_core
  PUBLIC Eigen3::Eigen $<BUILD_INTERFACE:puma_ompl> $<INSTALL_INTERFACE:PumaBlocks::ompl> Threads::Threads
  PRIVATE fcl urdfdom::urdfdom_model yaml-cpp nlohmann_json::nlohmann_json ${TINYXML_LIBRARY} ${CMAKE_DL_LIBS})
target_include_directories(puma_blocks_core SYSTEM PRIVATE ${TINYXML_INCLUDE_DIR})

file(GLOB PUMA_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(puma-blocks ${PUMA_CLI_SOURCES})
target_compile_options(puma-blocks PRIVATE ${PUMA_WARNINGS})
# libfcl and libompl first in the program's own list of libraries: the dynamic loader looks each of their ~45,000
# references to their own symbols up library by library in load order, and now finds them at the second and third
# (`puma-blocks --help`, callgrind: 45.4 M to 37.1 M instructions; benchmarks/README.md, "Whole task").
# One flag, so that CMake keeps its place in the line.
list(GET OMPL_LIBRARIES 0 PUMA_OMPL_LIBRARY)
target_link_libraries(puma-blocks PRIVATE
  "-Wl,--push-state,--no-as-needed,$<TARGET_LINKER_FILE:fcl>,${PUMA_OMPL_LIBRARY},--pop-state"
  puma_blocks_core Boost::program_options nlohmann_json::nlohmann_json)
# One RUNPATH for the build tree and the install, relative to the program: with a build tree's own RUNPATH CMake
# pads it with a ':' for the install to edit in place, an empty entry, which the dynamic loader reads as the
# current directory, so `build/puma-blocks` looked for libc.so.6, libfcl and the rest in whatever directory it was
# run from (94 failed opens at each start, and a way to load a stranger's library).
set_target_properties(puma-blocks PROPERTIES BUILD_WITH_INSTALL_RPATH ON
  INSTALL_RPATH "$ORIGIN;$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# Install: library + headers + CMake package (PumaBlocks::core), the CLI, and the data files.
install(TARGETS puma_blocks_core EXPORT PumaBlocksTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS puma-blocks RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(EXPORT PumaBlocksTargets NAMESPACE PumaBlocks:: DESTINATION ${PUMA_BLOCKS_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/PumaBlocksConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/PumaBlocksConfig.cmake
  INSTALL_DESTINATION ${PUMA_BLOCKS_INSTALL_CMAKEDIR} PATH_VARS PUMA_BLOCKS_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/PumaBlocksConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/PumaBlocksConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/PumaBlocksConfigVersion.cmake
  DESTINATION ${PUMA_BLOCKS_INSTALL_CMAKEDIR})
install(FILES puma560/puma560.urdf puma560/README.md DESTINATION ${PUMA_BLOCKS_INSTALL_DATADIR}/puma560)
install(DIRECTORY config scenarios DESTINATION ${PUMA_BLOCKS_INSTALL_DATADIR})
install(FILES viewer/index.html viewer/app.js viewer/package.json viewer/README.md
  DESTINATION ${PUMA_BLOCKS_INSTALL_DATADIR}/viewer)
# three.js (inlined into the viewer pages) only where `npm ci` had fetched it when this was configured
# (scripts/setup runs before the configure); without it `view` reports how to get it.
set(three_dir viewer/node_modules/three)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${three_dir}/package.json)
  install(FILES ${three_dir}/package.json ${three_dir}/LICENSE DESTINATION ${PUMA_BLOCKS_INSTALL_DATADIR}/${three_dir})
  install(FILES ${three_dir}/build/three.core.js ${three_dir}/build/three.module.js
    DESTINATION ${PUMA_BLOCKS_INSTALL_DATADIR}/${three_dir}/build)
  install(FILES ${three_dir}/examples/jsm/controls/OrbitControls.js
    DESTINATION ${PUMA_BLOCKS_INSTALL_DATADIR}/${three_dir}/examples/jsm/controls)
endif()

if(PUMA_BLOCKS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  # Install into a temporary prefix, build examples/ against the installed package, run it.
  add_test(NAME install_package
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_install_package.sh ${CMAKE_COMMAND}
            ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_test)
  set_tests_properties(install_package PROPERTIES LABELS "install" TIMEOUT 300)
  # The API reference builds without a warning (docs/Doxyfile has WARN_AS_ERROR); output in the build dir.
  find_program(PUMA_DOXYGEN doxygen)
  if(PUMA_DOXYGEN)
    add_test(NAME api_docs
      COMMAND sh -c "{ cat docs/Doxyfile; echo \"OUTPUT_DIRECTORY = $1\"; } | \"$0\" -"
              ${PUMA_DOXYGEN} ${CMAKE_CURRENT_BINARY_DIR}/docs
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(api_docs PROPERTIES LABELS "docs" TIMEOUT 120)
  endif()
endif()
if(PUMA_BLOCKS_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
