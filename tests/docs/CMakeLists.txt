# README.md stays true: its keyword table is the registry's.
add_test(NAME readme_keywords
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/readme_keywords.py $<TARGET_FILE:valsalva>
                 ${PROJECT_SOURCE_DIR}/README.md)
set_tests_properties(readme_keywords PROPERTIES LABELS docs)

# Every ```sh block of the README runs (readme_commands.py; runs on one thread, the valve run cut
# to 1 ms of its beat), and the Quick start runs again with an installed binary from a folder outside the
# trees.
add_test(NAME readme_commands
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/readme_commands.py ${PROJECT_SOURCE_DIR}/README.md
                 --exe $<TARGET_FILE:valsalva> --cap out/peri.k=0.001)
add_test(NAME install_quickstart
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/readme_commands.py ${PROJECT_SOURCE_DIR}/README.md
                 --install ${CMAKE_BINARY_DIR} --section "Quick start" --cap out/peri.k=0.001)
set_tests_properties(readme_commands install_quickstart PROPERTIES LABELS docs TIMEOUT 300)
