# bench/: benchmark programs (not tests: they report speed, they assert nothing).
add_executable(hydrofrac-bench-exchange exchange_overhead.cpp)
target_link_libraries(hydrofrac-bench-exchange PRIVATE hydrofrac_coupler)

add_executable(hydrofrac-bench-solid solid_relaxation.cpp)
target_link_libraries(hydrofrac-bench-solid PRIVATE hydrofrac_solid)

add_executable(hydrofrac-bench-lattice lattice_mlups.cpp)
target_link_libraries(hydrofrac-bench-lattice PRIVATE hydrofrac_fluid OpenMP::OpenMP_CXX)

add_executable(hydrofrac-bench-geometry geometry_update.cpp)
target_link_libraries(hydrofrac-bench-geometry PRIVATE hydrofrac_fluid)

add_executable(hydrofrac-bench-crack-band crack_band.cpp)
target_link_libraries(hydrofrac-bench-crack-band PRIVATE hydrofrac_fluid OpenMP::OpenMP_CXX)
