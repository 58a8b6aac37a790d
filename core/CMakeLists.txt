# Small utilities every folder may use (text case, atomic file writes); depends on nothing of ours.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(valsalva_core STATIC ${CORE_SOURCES})
target_include_directories(valsalva_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(valsalva_core PUBLIC fmt::fmt)
