find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)

# One program per bench_*.cpp. KDL is linked before OMPL (see docs/puma560-kinematics.md, link-order trap).
file(GLOB PUMA_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${PUMA_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE ${PUMA_WARNINGS})
  target_include_directories(${name} SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(${name} PRIVATE ${orocos_kdl_LIBRARIES} puma_blocks_core urdfdom::urdfdom_model
    fcl benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE PUMA_BLOCKS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# Figure programs (figure*.cpp): plain executables that write the CSVs behind benchmarks/RESULTS.md's figures
# (run by benchmarks/run_all).
file(GLOB PUMA_FIGURE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/figure*.cpp)
foreach(src ${PUMA_FIGURE_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE ${PUMA_WARNINGS})
  target_link_libraries(${name} PRIVATE puma_blocks_core)
endforeach()
