# Fails when DOC's generated key reference differs from what the key table (runs/scenario/scenario_keys.cpp)
# generates: runs `VSGRASP config --keys-markdown --doc DOC`, shows the difference and the command that fixes
# it. cmake -DVSGRASP=<vsgrasp> -DDOC=<docs/scenarios.md> -DASSETS=<assets> -DWORK=<scratch dir> -P this
foreach(var VSGRASP DOC ASSETS WORK)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_scenario_docs.cmake: -D${var}=... is required")
  endif()
endforeach()
file(MAKE_DIRECTORY ${WORK})
set(generated ${WORK}/scenarios.generated.md)
execute_process(COMMAND ${CMAKE_COMMAND} -E env VSGRASP_ASSETS=${ASSETS} ${VSGRASP} config --keys-markdown --doc ${DOC}
                OUTPUT_FILE ${generated} ERROR_VARIABLE error RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${VSGRASP} config --keys-markdown --doc ${DOC} failed (${rc}): ${error}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${DOC} ${generated} RESULT_VARIABLE differs)
if(differs)
  execute_process(COMMAND diff -u ${DOC} ${generated} OUTPUT_VARIABLE diff)
  message(FATAL_ERROR "${DOC} differs from what the scenario key table generates "
                      "(runs/scenario/scenario_keys.cpp):\n${diff}\n"
                      "Edit the table, not the generated blocks, then rewrite the doc: scripts/generate_scenario_docs.sh")
endif()
message(STATUS "${DOC}: the key reference is the table's")
