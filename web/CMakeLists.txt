# The studio's page: `vite build` of web/ into ${CMAKE_BINARY_DIR}/studio-web (beside build/mnemo, where
# `mnemo studio` serves it from), rebuilt when a source of the page or the lock file changes. Offline:
# node_modules come from `npm ci`, run by scripts/install-deps.sh; nothing is fetched here.
set(MNEMO_STUDIO_WEB_DIR "${CMAKE_BINARY_DIR}/studio-web" CACHE INTERNAL "The built page of mnemo studio")

find_program(MNEMO_NPX npx)
if(NOT MNEMO_NPX OR NOT EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/node_modules/.bin/vite")
  message(WARNING "studio page not built: npx or web/node_modules missing (run scripts/install-deps.sh)")
  return()
endif()

file(GLOB_RECURSE web_sources CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/src/*.js" "${CMAKE_CURRENT_SOURCE_DIR}/src/*.css")
add_custom_command(
  OUTPUT "${MNEMO_STUDIO_WEB_DIR}/index.html"
  COMMAND ${CMAKE_COMMAND} -E env "MNEMO_WEB_OUT=${MNEMO_STUDIO_WEB_DIR}"
          "${MNEMO_NPX}" --no-install vite build --logLevel warn
  WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
  DEPENDS ${web_sources} index.html vite.config.js package.json package-lock.json
  COMMENT "Building the studio's page into ${MNEMO_STUDIO_WEB_DIR}"
  VERBATIM)
add_custom_target(studio_web ALL DEPENDS "${MNEMO_STUDIO_WEB_DIR}/index.html")
