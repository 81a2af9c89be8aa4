# output/: what the processes write for users to open: HDF5 arrays and XDMF descriptions of
# them (the coupler's crack snapshots, the solid's mesh fields, the fluid's lattice fields).

add_library(hydrofrac_output src/h5_arrays.cpp src/xdmf.cpp)
target_include_directories(hydrofrac_output PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${HDF5_INCLUDE_DIRS})
target_link_libraries(hydrofrac_output PUBLIC ${HDF5_C_LIBRARIES})
