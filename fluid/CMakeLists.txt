# fluid/: fluid participants. reference/ holds the analytic reference fluid used to test the
# coupler; the D2Q9 lattice Boltzmann solver joins here.

add_library(hydrofrac_reference_fluid reference/compressible_reservoir.cpp)
target_include_directories(hydrofrac_reference_fluid PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hydrofrac_reference_fluid PUBLIC hydrofrac_messages)

add_executable(hydrofrac-compressible-reservoir reference/compressible_reservoir_main.cpp)
target_link_libraries(hydrofrac-compressible-reservoir PRIVATE hydrofrac_reference_fluid)
