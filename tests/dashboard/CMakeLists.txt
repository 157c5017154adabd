# The dashboard in a real headless Chromium (Selenium), against the real device,
# server and dashboard started by scripts/lab.sh; screenshots into the build tree.
add_test(NAME dashboard_browser
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/dashboard_browser_test.py
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
# Generous: on a loaded 2-core machine it takes several times its 2 to 3 quiet minutes.
set_tests_properties(dashboard_browser PROPERTIES TIMEOUT 1800)

# Its access rules with the real server and dashboard: HTTPS with the test CA, viewers'
# tokens, the refusal of a non-loopback --http without TLS and tokens.
add_test(NAME dashboard_access
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/access_test.py ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR})
set_tests_properties(dashboard_access PROPERTIES TIMEOUT 300)
