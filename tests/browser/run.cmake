# cmake -DNODE=<node> -DSCRIPT_DIR=<tests/browser> -DREPORT=<report dir> -P run.cmake
# Opens in Chromium the report of every built-in scenario at 3 runs per campaign that the installed and
# moved tree wrote (tests/downstream/check.cmake: every section, table and figure of the default report;
# the campaigns' own claims are the verify tests').
foreach(var NODE SCRIPT_DIR REPORT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "${var} is required")
  endif()
endforeach()
if(NOT EXISTS ${SCRIPT_DIR}/node_modules/playwright-core)
  message(FATAL_ERROR "playwright-core is not installed in ${SCRIPT_DIR}: run `bash scripts/deps.sh` (npm ci there)")
endif()
if(NOT EXISTS /usr/bin/chromium AND NOT DEFINED ENV{CHROMIUM})
  message(FATAL_ERROR "no /usr/bin/chromium: run `bash scripts/deps.sh` (Debian's chromium package)")
endif()
if(NOT EXISTS ${REPORT}/index.html)
  message(FATAL_ERROR "no report at ${REPORT}: the install test (install_moved_tree_and_downstream_project) writes it")
endif()
execute_process(COMMAND ${NODE} ${SCRIPT_DIR}/report_in_browser.mjs ${REPORT} RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "the report failed in the browser (exit ${code})")
endif()
