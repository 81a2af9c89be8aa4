# libFuzzer harnesses (configure with clang and -DHYDROFRAC_FUZZ=ON; scripts/fuzz.sh does it).
# Everything in that build is compiled with coverage for the fuzzer and ASan + UBSan; the
# harnesses link libFuzzer's main.
foreach(target decode scene rasterizer state)
  add_executable(hydrofrac-fuzz-${target} ${target}_fuzz.cpp)
  target_link_options(hydrofrac-fuzz-${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(hydrofrac-fuzz-decode PRIVATE hydrofrac_messages)
target_link_libraries(hydrofrac-fuzz-scene PRIVATE hydrofrac_coupler)
target_link_libraries(hydrofrac-fuzz-rasterizer PRIVATE hydrofrac_fluid)
target_link_libraries(hydrofrac-fuzz-state PRIVATE hydrofrac_messages)
add_executable(hydrofrac-fuzz-seeds write_seeds.cpp)
target_link_libraries(hydrofrac-fuzz-seeds PRIVATE hydrofrac_messages)
