# Everything but main() lives in the layer libraries so tests link them.
add_executable(servodem main.cpp)
target_link_libraries(servodem PRIVATE servodem_interp servodem_io servodem_script servodem_util
  CLI11::CLI11 spdlog::spdlog servodem_warnings)
