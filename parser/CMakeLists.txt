# Deck text -> Deck (plain data). Knows nothing about forces.
file(GLOB PARSER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT PARSER_SOURCES)
  set(PARSER_SOURCES ${PROJECT_SOURCE_DIR}/cmake/empty.cpp)
endif()
add_library(valsalva_parser STATIC ${PARSER_SOURCES})
target_include_directories(valsalva_parser PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(valsalva_parser PUBLIC valsalva_core fmt::fmt)

# ANSYS archive (CDB) reader and its translation into a Deck.
file(GLOB CDB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cdb/*.cpp)
if(CDB_SOURCES)
  add_library(valsalva_cdb STATIC ${CDB_SOURCES})
  target_include_directories(valsalva_cdb PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(valsalva_cdb PUBLIC valsalva_parser fmt::fmt)
endif()
