# Heart-valve specifics: geometry generator, clinical measures (need the solver).
file(GLOB VALVE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER VALVE_SOURCES EXCLUDE REGEX "/circulation[^/]*\\.cpp$")
if(NOT VALVE_SOURCES)
  set(VALVE_SOURCES ${PROJECT_SOURCE_DIR}/cmake/empty.cpp)
endif()
add_library(valsalva_valve STATIC ${VALVE_SOURCES})
target_include_directories(valsalva_valve PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(valsalva_valve PUBLIC valsalva_core valsalva_solver valsalva_circulation fmt::fmt)
# No fused multiply-add contraction in the generator: the mesh (and the committed decks, which a
# test compares byte for byte) must not depend on the build's instruction set.
target_compile_options(valsalva_valve PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)

# Lumped-parameter circulation model that makes the physiological pressure waveforms (standalone).
file(GLOB CIRCULATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/circulation*.cpp)
if(NOT CIRCULATION_SOURCES)
  set(CIRCULATION_SOURCES ${PROJECT_SOURCE_DIR}/cmake/empty.cpp)
endif()
add_library(valsalva_circulation STATIC ${CIRCULATION_SOURCES})
target_include_directories(valsalva_circulation PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(valsalva_circulation PUBLIC fmt::fmt)

# valsalva_waveforms: writes the thesis cases' pressure waveforms (decks/valve/waveforms).
add_executable(valsalva_waveforms tools/make_waveforms.cpp)
target_link_libraries(valsalva_waveforms PRIVATE valsalva_circulation fmt::fmt)
