# inkline_base: the plain types of src/core/ (glm and std only). export/ links this alone.
file(GLOB INKLINE_BASE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_library(inkline_base STATIC ${INKLINE_BASE_SOURCES})
target_include_directories(inkline_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(inkline_base PUBLIC glm::glm Threads::Threads)

# inkline_core: every stage of the frame pipeline. No Cairo here (docs/design.md).
file(GLOB_RECURSE INKLINE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER INKLINE_CORE_SOURCES EXCLUDE REGEX "/src/(cli|core)/")
add_library(inkline_core STATIC ${INKLINE_CORE_SOURCES})
target_link_libraries(inkline_core
  PUBLIC inkline_base OpenMeshCore
  PRIVATE CGAL::CGAL pugixml::pugixml ${CMAKE_DL_LIBS})
# OSMesa's headers only: libOSMesa is loaded at run time when a scene draws an OpenGL image
# (src/raster/gl_api.h), so that no other command pays for loading it and LLVM.
target_include_directories(inkline_core PRIVATE ${OSMESA_INCLUDE_DIRS})
