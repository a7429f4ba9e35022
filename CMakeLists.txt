cmake_minimum_required(VERSION 3.25)
project(inkline VERSION 0.1.0 LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "inkline: in-source builds are not allowed; use a preset: cmake --preset release")
endif()

option(INKLINE_BUILD_TESTS "Build unit tests" ON)
option(INKLINE_BUILD_BENCHMARKS "Build Google Benchmark programs" ON)
option(INKLINE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(INKLINE_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; the fuzz preset)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# -Wno-restrict: GCC 12 warns falsely inside std::string's operator+ (GCC bug 105329).
# -Wno-maybe-uninitialized: GCC 12 at -O3 warns falsely inside std::map's header node when a
# struct holding one (Scene) is made and copied in an inlined function (GCC bug 107919).
add_compile_options(-Wall -Wextra $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
                    $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
if(INKLINE_SANITIZE)
  # -fno-sanitize=vptr: CGAL's Arrangement_2 (used by the 2D Boolean operations) downcasts
  # its base records in place, which the vptr check reports although it is by design.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()
if(INKLINE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "inkline: the fuzz targets need clang: cmake --preset fuzz")
  endif()
  # Everything instrumented for coverage and checked by the sanitizers; the targets add
  # libFuzzer's main (tests/fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize=vptr
                      -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()

find_package(OpenMesh REQUIRED)
find_package(CGAL REQUIRED)
find_package(pugixml REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-svg cairo-pdf cairo-png)
find_package(glm CONFIG QUIET)
if(NOT TARGET glm::glm)
  add_library(glm::glm INTERFACE IMPORTED)
endif()

add_subdirectory(src)
add_subdirectory(export)

# The command-line program: its parsing and subcommands in a library the tests link too.
add_library(inkline_cli STATIC src/cli/options.cpp src/cli/render_command.cpp src/cli/progress.cpp
  src/cli/diff_command.cpp src/cli/bench_accuracy.cpp src/cli/plan_command.cpp)
target_link_libraries(inkline_cli PUBLIC inkline_core inkline_export)
target_compile_definitions(inkline_cli PRIVATE INKLINE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The program's allocator (src/cli/memory.cpp: huge pages, freed memory kept), in the program,
# its tests and benchmarks; not under the sanitizers, whose run-times own malloc and new.
set(INKLINE_MEMORY_SOURCE)
if(NOT INKLINE_SANITIZE AND NOT INKLINE_FUZZ)
  set(INKLINE_MEMORY_SOURCE ${CMAKE_SOURCE_DIR}/src/cli/memory.cpp)
endif()
add_executable(inkline src/cli/main.cpp ${INKLINE_MEMORY_SOURCE})
target_link_libraries(inkline PRIVATE inkline_cli)
target_compile_definitions(inkline PRIVATE INKLINE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(inkline PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

if(INKLINE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(INKLINE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
