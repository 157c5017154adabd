# The documentation: no reference to a file outside the repository, docs/cli.md as the
# --help texts make it, and every documented example command runs.
add_test(NAME docs_no_outside_references
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/no_outside_references.py
                 ${PROJECT_SOURCE_DIR})
add_test(NAME docs_cli_up_to_date
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/make_cli_docs.py
                 $<TARGET_FILE:microdex> ${PROJECT_SOURCE_DIR}/docs/cli.md --check)
add_test(NAME docs_examples
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_documented_examples.py
                 $<TARGET_FILE:microdex> ${PROJECT_SOURCE_DIR} $<TARGET_FILE:microdex-server>)
set_tests_properties(docs_examples PROPERTIES TIMEOUT 900)
