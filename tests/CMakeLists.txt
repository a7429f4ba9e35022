find_package(GTest REQUIRED)
include(GoogleTest)

# One test program for the whole tree; its sources mirror src/ and export/.
file(GLOB_RECURSE INKLINE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER INKLINE_TEST_SOURCES EXCLUDE REGEX "/tests/(bench|fuzz|tools)/")
add_executable(inkline_tests ${INKLINE_TEST_SOURCES})
target_include_directories(inkline_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(inkline_tests PRIVATE inkline_cli GTest::gtest_main
  CGAL::CGAL pugixml::pugixml PkgConfig::CAIRO)
target_compile_definitions(inkline_tests PRIVATE
  INKLINE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  INKLINE_BINARY="$<TARGET_FILE:inkline>")
add_dependencies(inkline_tests inkline)
# dash-crawl: the crawl of a dashed animation, from its SVG files (docs/accuracy.md).
add_executable(dash-crawl tools/dash_crawl.cpp support/dash_crawl.cpp)
target_include_directories(dash-crawl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dash-crawl PRIVATE inkline_export pugixml::pugixml)
add_dependencies(inkline_tests dash-crawl)

gtest_discover_tests(inkline_tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60)

if(INKLINE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB INKLINE_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  if(INKLINE_BENCH_SOURCES)
    add_executable(inkline_bench ${INKLINE_BENCH_SOURCES})
    target_include_directories(inkline_bench PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(inkline_bench PRIVATE inkline_core benchmark::benchmark)
    target_compile_definitions(inkline_bench PRIVATE INKLINE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  endif()
endif()
