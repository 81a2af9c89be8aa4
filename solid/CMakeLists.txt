# solid/: solid participants. reference/ holds the analytic reference solid used to test the
# coupler; the FEM/DR/PPR solver joins here.

add_library(hydrofrac_reference_solid reference/compliant_slot.cpp)
target_include_directories(hydrofrac_reference_solid PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hydrofrac_reference_solid PUBLIC hydrofrac_messages)

add_executable(hydrofrac-compliant-slot reference/compliant_slot_main.cpp)
target_link_libraries(hydrofrac-compliant-slot PRIVATE hydrofrac_reference_solid)
