# libFuzzer targets (docs/reliability.md), one per reader of untrusted bytes. Built by the
# fuzz preset (clang, AddressSanitizer, UndefinedBehaviorSanitizer); ./setup.sh fuzz runs
# each on its seed corpus, corpus/NAME/. A target's input is one file's bytes, or for
# settings one value of one setting.
set(INKLINE_FUZZ_TARGETS scene settings)
foreach(name ${INKLINE_FUZZ_TARGETS})
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(fuzz_${name} PRIVATE inkline_cli -fsanitize=fuzzer)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()
