# libFuzzer targets (configure with clang: -DCMAKE_CXX_COMPILER=clang++ -DVALSALVA_FUZZ=ON).
add_executable(fuzz_deck fuzz_deck.cpp)
target_compile_options(fuzz_deck PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_deck PRIVATE -fsanitize=fuzzer)
target_link_libraries(fuzz_deck PRIVATE valsalva_parser)

# The whole path: read, build the model, a few cycles (fuzz/run_input.hpp).
add_executable(fuzz_run fuzz_run.cpp)
target_compile_options(fuzz_run PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_run PRIVATE -fsanitize=fuzzer)
target_include_directories(fuzz_run PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzz_run PRIVATE valsalva_solver valsalva_parser)
