# Diagnosis (issue 20): recordings, their noise, the mismatch by cardiac phase (above solver/valve, below app).
file(GLOB DIAGNOSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(valsalva_diagnosis STATIC ${DIAGNOSIS_SOURCES})
target_include_directories(valsalva_diagnosis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(valsalva_diagnosis PUBLIC valsalva_core valsalva_valve valsalva_parser fmt::fmt)
