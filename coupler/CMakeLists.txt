# coupler/: the coupler library (scene settings, transport session, participants, coupling
# schemes, convergence checks, result file) and the coupler process.

add_library(hydrofrac_coupler
  src/run_settings.cpp
  src/process_launcher.cpp
  src/session.cpp
  src/participant.cpp
  src/serial_explicit_scheme.cpp
  src/load_relaxation.cpp
  src/convergence_monitor.cpp
  src/run_file.cpp
  src/wall_snapshots.cpp
  src/progress_meter.cpp
  src/coupled_run.cpp)
target_include_directories(hydrofrac_coupler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${HDF5_INCLUDE_DIRS})
target_link_libraries(hydrofrac_coupler PUBLIC hydrofrac_messages hydrofrac_output ${HDF5_C_LIBRARIES})

add_executable(hydrofrac-coupler src/main.cpp)
target_link_libraries(hydrofrac-coupler PRIVATE hydrofrac_coupler CLI11::CLI11)
