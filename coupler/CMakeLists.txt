# coupler/: the coupler library (scene settings, transport session, participants, coupling
# schemes, convergence checks, result file) and the coupler process.

add_library(hydrofrac_coupler
  src/run_settings.cpp
  src/process_launcher.cpp
  src/session.cpp
  src/participant.cpp
  src/topology_order.cpp
  src/coupling_scheme.cpp
  src/serial_explicit_scheme.cpp
  src/parallel_explicit_scheme.cpp
  src/serial_implicit_scheme.cpp
  src/parallel_implicit_scheme.cpp
  src/explicit_stability_watch.cpp
  src/coupling_iteration.cpp
  src/interface_vector.cpp
  src/acceleration.cpp
  src/constant_relaxation.cpp
  src/aitken_relaxation.cpp
  src/iqn_ils.cpp
  src/load_relaxation.cpp
  src/convergence_monitor.cpp
  src/run_file.cpp
  src/wall_snapshots.cpp
  src/restart_points.cpp
  src/progress_meter.cpp
  src/coupled_run.cpp)
target_include_directories(hydrofrac_coupler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${HDF5_INCLUDE_DIRS})
target_link_libraries(hydrofrac_coupler PUBLIC hydrofrac_messages hydrofrac_output Eigen3::Eigen ${HDF5_C_LIBRARIES})

add_executable(hydrofrac-coupler src/main.cpp)
target_link_libraries(hydrofrac-coupler PRIVATE hydrofrac_coupler CLI11::CLI11)

add_executable(hydrofrac-keygen src/keygen_main.cpp)
target_link_libraries(hydrofrac-keygen PRIVATE hydrofrac_messages CLI11::CLI11)
