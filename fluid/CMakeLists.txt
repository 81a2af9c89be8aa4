# fluid/: fluid participants. hydrofrac_fluid is the D2Q9 lattice Boltzmann library (He-Luo
# pressure form, BGK, partially saturated cells); reference/ holds the analytic reference
# fluid used to test the coupler.

add_library(hydrofrac_fluid
  src/lattice.cpp
  src/auto_time_step.cpp
  src/fluid_diagnostics.cpp
  src/fluid_participant.cpp
  src/injection_cells.cpp
  src/lattice_fields.cpp
  src/lattice_units.cpp
  src/lattice_walls.cpp
  src/wall_rasterizer.cpp
  src/wellbore_pressure.cpp)
target_include_directories(hydrofrac_fluid PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The row kernels select between computed values (bounce-back or pulled population, partially
# saturated or fluid update); GCC vectorises such selects only when floating-point operations
# may not trap. The values do not change (no reassociation, no other rounding; nothing here
# reads the floating-point exception flags) — the bit-for-bit kernel tests check it.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(src/lattice.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
endif()
target_link_libraries(hydrofrac_fluid PUBLIC hydrofrac_messages hydrofrac_output)
# Threads over rows / active cells; OMP_NUM_THREADS picks the count (results do not depend on it).
target_link_libraries(hydrofrac_fluid PRIVATE OpenMP::OpenMP_CXX)

add_executable(hydrofrac-fluid src/fluid_main.cpp)
target_link_libraries(hydrofrac-fluid PRIVATE hydrofrac_fluid)

add_library(hydrofrac_reference_fluid reference/compressible_reservoir.cpp reference/incompressible_reservoir.cpp)
target_include_directories(hydrofrac_reference_fluid PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hydrofrac_reference_fluid PUBLIC hydrofrac_messages)

add_executable(hydrofrac-compressible-reservoir reference/compressible_reservoir_main.cpp)
target_link_libraries(hydrofrac-compressible-reservoir PRIVATE hydrofrac_reference_fluid)

add_executable(hydrofrac-incompressible-reservoir reference/incompressible_reservoir_main.cpp)
target_link_libraries(hydrofrac-incompressible-reservoir PRIVATE hydrofrac_reference_fluid)

# lubrication/: the second fluid, cubic-law flow on the crack network (DESIGN §12).
add_library(hydrofrac_lubrication lubrication/crack_compliance.cpp lubrication/crack_network.cpp lubrication/cubic_law_flow.cpp
  lubrication/lubrication_fluid.cpp)
target_include_directories(hydrofrac_lubrication PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hydrofrac_lubrication PUBLIC hydrofrac_messages)

add_executable(hydrofrac-lubrication lubrication/lubrication_main.cpp)
target_link_libraries(hydrofrac-lubrication PRIVATE hydrofrac_lubrication)
