# libFuzzer targets (docs/reliability.md), one per reader of untrusted bytes. Built by the
# fuzz preset (clang, AddressSanitizer, UndefinedBehaviorSanitizer); ./setup.sh fuzz runs
# each on its seed corpus, corpus/NAME/. A target's input is one file's bytes, or for
# settings one value of one setting.
function(inkline_fuzz_target name source)
  add_executable(fuzz_${name} ${source})
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(fuzz_${name} PRIVATE inkline_cli -fsanitize=fuzzer)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endfunction()

inkline_fuzz_target(scene scene_fuzz.cpp)
inkline_fuzz_target(settings settings_fuzz.cpp)
inkline_fuzz_target(svg svg_fuzz.cpp)
foreach(format off obj ply stl)  # one loader each, told apart by the file's extension
  inkline_fuzz_target(${format} mesh_fuzz.cpp)
  target_compile_definitions(fuzz_${format} PRIVATE INKLINE_FUZZ_EXTENSION=".${format}")
endforeach()
