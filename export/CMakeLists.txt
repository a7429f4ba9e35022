# inkline_export: drawing a Frame with Cairo and writing SVG / PDF / PNG; SVG
# post-processing with pugixml. Sees only the plain types of src/core/ (docs/design.md).
file(GLOB_RECURSE INKLINE_EXPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(inkline_export STATIC ${INKLINE_EXPORT_SOURCES})
target_include_directories(inkline_export PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(inkline_export PUBLIC inkline_base PRIVATE PkgConfig::CAIRO pugixml::pugixml)
