find_package(benchmark REQUIRED)
# One benchmark program per stage: bench/<stage>.cpp -> bench_<stage>. mujoco_peer.cpp times
# sinew beside MuJoCo and is built only where the MuJoCo peer library is (peer/).
file(GLOB SINEW_BENCH_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(src ${SINEW_BENCH_SOURCES})
  get_filename_component(stage "${src}" NAME_WE)
  if(stage STREQUAL "mujoco_peer")
    continue()
  endif()
  add_executable(bench_${stage} "${src}")
  target_link_libraries(bench_${stage} PRIVATE sinew_engine benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(bench_${stage} PRIVATE SINEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             SINEW_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
endforeach()
if(TARGET sinew_mujoco_peer)
  # Its own main: it takes --model and --myoarm before Google Benchmark's flags.
  add_executable(bench_mujoco_peer mujoco_peer.cpp)
  target_link_libraries(bench_mujoco_peer PRIVATE sinew_mujoco_peer sinew_engine benchmark::benchmark)
  target_compile_definitions(bench_mujoco_peer PRIVATE SINEW_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
endif()
