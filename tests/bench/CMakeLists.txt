# Benchmarks: built with the project, never run by ctest (machines are shared and noisy;
# timings are read by people, as medians, not asserted).
add_executable(dem_bench dem_bench.cpp)
target_link_libraries(dem_bench PRIVATE servodem_warnings)
target_compile_definitions(dem_bench PRIVATE SERVODEM_BINARY="$<TARGET_FILE:servodem>"
  SERVODEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(dem_bench servodem)
add_executable(mesh_floor_bench mesh_floor_bench.cpp)
target_link_libraries(mesh_floor_bench PRIVATE servodem_warnings)
target_compile_definitions(mesh_floor_bench PRIVATE SERVODEM_BINARY="$<TARGET_FILE:servodem>")
add_dependencies(mesh_floor_bench servodem)
