# Fuzz targets (docs/testing.md, "Fuzzing"): one per input the tool reads. A target's contract: the input is
# accepted or refused with a UserInputError; a crash, a sanitizer report, a leak, another exception, or
# more than 1 s for an input of at most 64 KiB is a finding.
# - every build: replay_NAME runs the target on files, and FuzzRegression.NAME (label fast) replays the
#   inputs the fuzzers found (regressions/NAME/) and the seeds through it;
# - with -DVSGRASP_FUZZ=ON (clang; scripts/sanitize.sh): fuzz_NAME is the libFuzzer program, and Fuzz.NAME
#   (label fuzz) a smoke run of VSGRASP_FUZZ_SMOKE_S seconds; scripts/fuzz.sh runs one for longer.
add_library(vsgrasp_fuzz_support STATIC fuzz_support.cpp)
target_include_directories(vsgrasp_fuzz_support PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(vsgrasp_fuzz_support PUBLIC vsgrasp_common)

set(VSGRASP_FUZZ_SMOKE_S 30 CACHE STRING "seconds of each fuzz target's smoke test")
function(vsgrasp_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "LIBS;SEEDS;SOURCES" ${ARGN})
  set(inputs ${ARG_SEEDS})
  foreach(kind seeds regressions)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/${name})
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/${name})
    endif()
  endforeach()
  if(VSGRASP_FUZZ)
    add_executable(fuzz_${name} ${name}_fuzz.cpp ${ARG_SOURCES})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set(program fuzz_${name})
    set(replay_flags -runs=0 -timeout=3)  # run the folders' inputs once, fuzz nothing (3 s: sanitizers, shared cores)
    add_test(NAME Fuzz.${name}
             COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/fuzz.sh ${name} ${VSGRASP_FUZZ_SMOKE_S} --build ${CMAKE_BINARY_DIR})
    # 3 s per input: two sanitizer processes share a CI machine's cores (the long runs hold to 1 s)
    set_tests_properties(Fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 600 ENVIRONMENT VSGRASP_FUZZ_TIMEOUT_S=3)
  else()
    add_executable(replay_${name} ${name}_fuzz.cpp ${ARG_SOURCES} replay_main.cpp)
    set(program replay_${name})
    set(replay_flags "")
  endif()
  target_link_libraries(${program} PRIVATE vsgrasp_fuzz_support ${ARG_LIBS})
  if(inputs)  # the targets whose seeds the target makes have none here until a finding is kept
    add_test(NAME FuzzRegression.${name} COMMAND ${program} ${replay_flags} ${inputs})
    set_tests_properties(FuzzRegression.${name} PROPERTIES LABELS fast)
  endif()
endfunction()

set(assets ${CMAKE_SOURCE_DIR}/assets)
vsgrasp_fuzz_target(scenario_yaml LIBS vsgrasp_controllers SEEDS ${assets}/scenarios)
vsgrasp_fuzz_target(set_overrides LIBS vsgrasp_controllers)
vsgrasp_fuzz_target(urdf LIBS vsgrasp_sim SEEDS ${assets}/rvm2)
vsgrasp_fuzz_target(weights LIBS vsgrasp_controllers SEEDS ${assets}/firl SOURCES paper_learner.cpp)
vsgrasp_fuzz_target(checkpoint LIBS vsgrasp_controllers SOURCES paper_learner.cpp)
vsgrasp_fuzz_target(critic_fll LIBS vsgrasp_learning SEEDS ${assets}/critic)
vsgrasp_fuzz_target(resume LIBS vsgrasp_batch)
vsgrasp_fuzz_target(train_state LIBS vsgrasp_batch)
vsgrasp_fuzz_target(merge LIBS vsgrasp_study)
