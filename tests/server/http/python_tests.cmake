# The HTTP port tested as a user meets it, with real processes (included from
# tests/CMakeLists.txt), so both are tier system: a replay read over the WebSocket with
# /metrics parsed by the Prometheus client library, and the page in headless Chromium.
# They exit 77 (skipped, saying why) when Debian's python3-websocket,
# python3-prometheus-client or chromium is missing: scripts/install-deps.sh has them.
# Debian's interpreter, where those packages are installed (not a pyenv python3 on PATH).
find_program(PSOLOC_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT PSOLOC_DEBIAN_PYTHON)
  find_program(PSOLOC_DEBIAN_PYTHON python3)
endif()
set(http_tests_dir ${CMAKE_CURRENT_LIST_DIR})
add_test(NAME server_http_replay_stream_and_metrics
         COMMAND ${PSOLOC_DEBIAN_PYTHON} ${http_tests_dir}/test_http_replay.py ${PROJECT_BINARY_DIR})
add_test(NAME server_http_browser_page
         COMMAND ${PSOLOC_DEBIAN_PYTHON} ${http_tests_dir}/test_http_browser.py ${PROJECT_BINARY_DIR})
set_tests_properties(server_http_replay_stream_and_metrics PROPERTIES
  LABELS system SKIP_RETURN_CODE 77 TIMEOUT 180)
set_tests_properties(server_http_browser_page PROPERTIES
  LABELS system SKIP_RETURN_CODE 77 TIMEOUT 240 RUN_SERIAL TRUE  # a browser is heavy
  ENVIRONMENT "PSOLOC_SCREENSHOT=${PROJECT_BINARY_DIR}/operator-view.png")
