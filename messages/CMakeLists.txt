# messages/: the participant protocol (FlatBuffers schemas and codec), the ZeroMQ transport,
# the participant runtime every solver process uses, and the scene-table reader.

set(HYDROFRAC_SCHEMAS
  ${CMAKE_CURRENT_SOURCE_DIR}/schema/interface.fbs
  ${CMAKE_CURRENT_SOURCE_DIR}/schema/protocol.fbs)
set(generated_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(generated_headers ${generated_dir}/interface_generated.h ${generated_dir}/protocol_generated.h)

# Generated code lives in the build tree only.
add_custom_command(
  OUTPUT ${generated_headers}
  COMMAND flatbuffers::flatc --cpp -o ${generated_dir} ${HYDROFRAC_SCHEMAS}
  DEPENDS ${HYDROFRAC_SCHEMAS} flatbuffers::flatc
  COMMENT "Generating FlatBuffers code for the hydrofrac protocol"
  VERBATIM)
add_custom_target(hydrofrac_schemas DEPENDS ${generated_headers})

add_library(hydrofrac_messages
  src/allocator_tuning.cpp
  src/codec.cpp
  src/message_validation.cpp
  src/channel.cpp
  src/curve_keys.cpp
  src/participant_runtime.cpp
  src/scene_table.cpp
  src/state_file.cpp
  src/wall_geometry.cpp)
add_dependencies(hydrofrac_messages hydrofrac_schemas)
target_include_directories(hydrofrac_messages
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${generated_dir})
target_link_libraries(hydrofrac_messages
  PUBLIC cppzmq tomlplusplus::tomlplusplus Eigen3::Eigen
  PRIVATE flatbuffers::flatbuffers CLI11::CLI11 Threads::Threads)
