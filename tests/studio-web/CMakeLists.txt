# The studio's page in a real browser (Debian's chromium driven by playwright-core from web/): each
# file starts `mnemo studio` over a temporary copy of examples/ and stops it. One browser at a time
# (RESOURCE_LOCK) on the 2 cores CI has; screenshots and figures go to <build>/studio-screenshots.
# Not under ASan (label browser, not sanitize): the server's own tests run there.
find_program(MNEMO_NODE node)
if(NOT TARGET studio_web OR NOT MNEMO_NODE)
  message(STATUS "studio browser tests left out: the page is not built here (node or web/node_modules missing)")
  return()
endif()

foreach(name first_screen editor run regions tasks robot repair guard waiting)
  add_test(NAME studio_web_${name}
           COMMAND "${MNEMO_NODE}" --test --test-reporter=spec "${CMAKE_CURRENT_SOURCE_DIR}/${name}.test.mjs")
  set_tests_properties(studio_web_${name} PROPERTIES
    LABELS browser
    TIMEOUT 240
    RESOURCE_LOCK studio_browser
    ENVIRONMENT "MNEMO_BINARY=$<TARGET_FILE:mnemo>;MNEMO_SOURCE_DIR=${CMAKE_SOURCE_DIR};MNEMO_SCREENSHOTS=${CMAKE_BINARY_DIR}/studio-screenshots")
endforeach()

# The page's own logic that needs no browser (the settings written into the text): seconds.
add_test(NAME studio_web_spec_text
         COMMAND "${MNEMO_NODE}" --test --test-reporter=spec "${CMAKE_CURRENT_SOURCE_DIR}/spec_text.test.mjs")
set_tests_properties(studio_web_spec_text PROPERTIES LABELS web TIMEOUT 60)
