find_package(GTest REQUIRED)
include(GoogleTest)

# One test program for the whole tree; its sources mirror src/ and export/.
file(GLOB_RECURSE INKLINE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER INKLINE_TEST_SOURCES EXCLUDE REGEX "/tests/(bench|fuzz|tools)/")
# With the program's allocator (src/cli/memory.cpp), where it has one.
add_executable(inkline_tests ${INKLINE_TEST_SOURCES} ${INKLINE_MEMORY_SOURCE})
target_include_directories(inkline_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(inkline_tests PRIVATE inkline_cli GTest::gtest_main
  CGAL::CGAL pugixml::pugixml PkgConfig::CAIRO)
target_compile_definitions(inkline_tests PRIVATE
  INKLINE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  INKLINE_BINARY="$<TARGET_FILE:inkline>"
  INKLINE_PROGRAM_ALLOCATOR=$<BOOL:${INKLINE_MEMORY_SOURCE}>)
add_dependencies(inkline_tests inkline)
# Measures on the SVG files of an animation (docs/accuracy.md): dash-crawl, the crawl of a
# dashed one; hatch-carry, the hatch strokes a hatched one draws again.
foreach(tool dash_crawl hatch_carry)
  string(REPLACE "_" "-" name ${tool})
  add_executable(${name} tools/${tool}.cpp support/${tool}.cpp support/svg_paths.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(${name} PRIVATE inkline_export pugixml::pugixml)
  add_dependencies(inkline_tests ${name})
endforeach()
# exact-reference: an SVG of a bare mesh against an independent exact reference of its lines.
add_executable(exact-reference tools/exact_reference.cpp support/reference_visibility.cpp
  support/svg_paths.cpp)
target_include_directories(exact-reference PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(exact-reference PRIVATE inkline_core inkline_export pugixml::pugixml)
add_dependencies(inkline_tests exact-reference)

# make-mesh: a closed test mesh of about N triangles as OFF, binary PLY and binary STL (the
# loading benchmarks and docs/performance.md "Loading large meshes"; files go to build/).
add_executable(make-mesh tools/make_mesh.cpp)

gtest_discover_tests(inkline_tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60)

if(INKLINE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB INKLINE_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  if(INKLINE_BENCH_SOURCES)
    add_executable(inkline_bench ${INKLINE_BENCH_SOURCES} ${INKLINE_MEMORY_SOURCE})
    target_include_directories(inkline_bench PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(inkline_bench PRIVATE inkline_core benchmark::benchmark)
    target_compile_definitions(inkline_bench PRIVATE INKLINE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  endif()
endif()
add_subdirectory(distributed)
