# solid/: the solid participant. hydrofrac_solid is the FEM library (mesh, topology, T3
# elements, materials, PPR cohesive law, insertion, dynamic relaxation); reference/ holds the
# analytic reference solid used to test the coupler.

add_library(hydrofrac_solid
  src/crack_front.cpp
  src/crack_measures.cpp
  src/direct_tangent_solve.cpp
  src/dynamic_relaxation.cpp
  src/elastic_material.cpp
  src/facet_properties.cpp
  src/fracture_properties.cpp
  src/gmres.cpp
  src/gmsh_mesh.cpp
  src/image_materials.cpp
  src/insertion.cpp
  src/interface_element.cpp
  src/krylov_tangent_solve.cpp
  src/linear_static_solve.cpp
  src/mesh.cpp
  src/newton_solver.cpp
  src/ppr_law.cpp
  src/solid_model.cpp
  src/t3_element.cpp
  src/thinned_grid.cpp
  src/tip_force_traction.cpp
  src/topology.cpp)
target_include_directories(hydrofrac_solid PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hydrofrac_solid PUBLIC Eigen3::Eigen PRIVATE ${GMSH_LIBRARY})
# The bulk force loop runs over triangle colours on all cores (OMP_NUM_THREADS picks the count;
# the forces do not depend on it, bit for bit: solid_model.hpp).
target_link_libraries(hydrofrac_solid PRIVATE OpenMP::OpenMP_CXX)

# The solid as a protocol participant: scene reading, the Solver implementation, the process.
add_library(hydrofrac_solid_participant src/solid_scene.cpp src/solid_participant.cpp src/solid_fields.cpp)
target_link_libraries(hydrofrac_solid_participant PUBLIC hydrofrac_solid hydrofrac_messages hydrofrac_output)

add_executable(hydrofrac-solid src/solid_main.cpp)
target_link_libraries(hydrofrac-solid PRIVATE hydrofrac_solid_participant)

add_library(hydrofrac_reference_solid reference/compliant_slot.cpp)
target_include_directories(hydrofrac_reference_solid PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hydrofrac_reference_solid PUBLIC hydrofrac_messages)

add_executable(hydrofrac-compliant-slot reference/compliant_slot_main.cpp)
target_link_libraries(hydrofrac-compliant-slot PRIVATE hydrofrac_reference_solid)
