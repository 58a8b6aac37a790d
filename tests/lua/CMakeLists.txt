# Script tests of the Lua layer: valsalva.map over MPI ranks (only in a -DVALSALVA_MPI=ON build).
if(VALSALVA_MPI)
  add_test(NAME lua_mpi_map
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi/check_mpi_map.py $<TARGET_FILE:valsalva>
                   ${MPIEXEC_EXECUTABLE} ${PROJECT_SOURCE_DIR}/decks/default.k ${CMAKE_CURRENT_BINARY_DIR}/mpi_work)
  set_tests_properties(lua_mpi_map PROPERTIES LABELS "lua;mpi" TIMEOUT 600)
endif()
