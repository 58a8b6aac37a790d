# The corpus decks through the CLI, checked against the independently computed expectations.
add_test(NAME corpus_expectations
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/corpus_check.py $<TARGET_FILE:valsalva>
                 ${VALSALVA_SHARED_DIR})
set_tests_properties(corpus_expectations PROPERTIES LABELS parser SKIP_RETURN_CODE 77 TIMEOUT 600)
