# Cross-module and end-to-end tests (docs/testing.md) and benchmarks (programs; bench_all has a --quick smoke test).
add_subdirectory(bench)
# slurm/: a real single-node Slurm runs an array of shards and the merge (docs/cluster.md)
add_subdirectory(slurm)
# fuzz/: a fuzz target per input the tool reads; libFuzzer programs in a clang sanitizer build
# (scripts/sanitize.sh), and in every build the replay of the inputs the fuzzers found
add_subdirectory(fuzz)

# report/: `vsgrasp report` on a bench folder from real runs, its page checked in headless Chromium
add_subdirectory(report)

# architecture/: the include check passes on this tree, and fails on a small tree with an upward include
# and a simulator header in a module that must not see one
add_test(NAME Architecture.IncludesFollowTheRoomsAndModules COMMAND ${VSGRASP_INCLUDE_CHECK})
set(bad_tree ${CMAKE_CURRENT_SOURCE_DIR}/architecture/bad_tree)
add_test(NAME Architecture.IncludeCheckRefusesAnUpwardInclude
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${bad_tree} -DRULES=${bad_tree}/rules.txt -P ${VSGRASP_INCLUDE_CHECK_SCRIPT})
set_tests_properties(Architecture.IncludesFollowTheRoomsAndModules PROPERTIES LABELS fast)
set_tests_properties(Architecture.IncludeCheckRefusesAnUpwardInclude PROPERTIES LABELS fast PASS_REGULAR_EXPRESSION
  "runs/low/low.h: includes \"runs/high/high.h\" of runs/high, but runs/low may include only runs/low, common")
add_test(NAME Architecture.IncludeCheckRefusesAForbiddenSystemHeader
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${bad_tree} -DRULES=${bad_tree}/rules.txt -P ${VSGRASP_INCLUDE_CHECK_SCRIPT})
set_tests_properties(Architecture.IncludeCheckRefusesAForbiddenSystemHeader PROPERTIES LABELS fast PASS_REGULAR_EXPRESSION
  "common/maths.h: includes <btBulletDynamicsCommon.h>, which common must not include")

# urdfdom's own checker accepts the robot description (liburdfdom-tools, installed by scripts/setup.sh)
find_program(CHECK_URDF check_urdf REQUIRED)
add_test(NAME Urdf.CheckUrdfAcceptsRvm2 COMMAND ${CHECK_URDF} ${CMAKE_SOURCE_DIR}/assets/rvm2/rvm2.urdf)
set_tests_properties(Urdf.CheckUrdfAcceptsRvm2 PROPERTIES PASS_REGULAR_EXPRESSION "Successfully Parsed XML" LABELS fast)

# Test names start with their group, so `ctest -R '^Cross'`, `-R '^Cli'` and `-R '^Golden'` run one group.
if(TARGET vsgrasp_cli AND TARGET vsgrasp_program)
  # cross/: independent formulations against each other (kinematics vs Bullet, projection vs renderer+detector)
  vsgrasp_add_unit_tests(cross_tests LIBS vsgrasp_episode vsgrasp_control vsgrasp_sim vsgrasp_render
                         vsgrasp_perception vsgrasp_bench_accuracy SOURCES
    cross/kinematics_cross_test.cpp
    cross/projection_cross_test.cpp
    cross/corner_accuracy_test.cpp)

  # mutation/: seeded mutants of the shipped URDF, scenarios and rule base through their loaders
  vsgrasp_add_unit_tests(mutation_tests LIBS vsgrasp_scenario vsgrasp_sim vsgrasp_learning vsgrasp_cli_test_support
                         SOURCES mutation/mutation_test.cpp)

  # cli/ and golden/: the real vsgrasp binary in scratch folders
  add_library(vsgrasp_cli_test_support STATIC support/cli_runner.cpp support/background_run.cpp)
  target_include_directories(vsgrasp_cli_test_support PUBLIC ${CMAKE_SOURCE_DIR})
  target_link_libraries(vsgrasp_cli_test_support PUBLIC GTest::gtest)
  # an injected fault (LD_PRELOAD): the first process to initialise EGL fails to
  add_library(vsgrasp_egl_fails_in_one_process MODULE support/egl_fails_in_one_process.cpp)
  target_link_libraries(vsgrasp_egl_fails_in_one_process PRIVATE ${CMAKE_DL_LIBS})
  if(VSGRASP_SANITIZE OR VSGRASP_FUZZ)  # preloaded into any program: no sanitizer runtime of its own
    target_compile_options(vsgrasp_egl_fails_in_one_process PRIVATE -fno-sanitize=all)
    target_link_options(vsgrasp_egl_fails_in_one_process PRIVATE -fno-sanitize=all)
  endif()
  target_compile_definitions(vsgrasp_cli_test_support PRIVATE VSGRASP_CLI="$<TARGET_FILE:vsgrasp_program>")

  # slow: the tests over 8 s here (whole batches, trainings, kills and resumes, the 100-case bad-input table)
  set(slow_cli_tests
      "CliFirl.TrainIsReproducibleAndResumesAfterKillToTheSameWeights:CliFirl.TrainResumeStartsANewTrainingAndLeavesAFinishedOneAlone"
      ":CliRunBadInput.EachCaseExitsTwoNamingTheProblemAndChangesNothing:CliDeterminism.*:CliOracle.*"
      ":*CliClosedLoopDeterminism.*:CliParallelRuns.ShardsMergedEqualTheUnshardedRun"
      ":CliParallelRuns.TwoJobsWriteTheBytesOfOneJob:CliSweep.*:CliRunOutputLock.AFolderAnotherProcessWritesIsLeftAlone"
      ":CliIbvs.DefaultLookLitWithShadowsAndTheModelDetectorGrasps:*CliFaults.*:*CliWorkerFaults.*:*CliSignalFaults.*"
      ":CliBench.*:CliBenchBadInput.ResumingAFolderOfAnotherSuite:CliBenchBadInput.AReportOverRunFoldersOfTwoSuites"
      ":CliBenchBadInput.Joining*")
  string(REPLACE ";" "" slow_cli_tests "${slow_cli_tests}")
  vsgrasp_add_unit_tests(cli_tests SLOW "${slow_cli_tests}" LIBS vsgrasp_cli_test_support nlohmann_json::nlohmann_json SOURCES
    cli/determinism_test.cpp
    cli/input_errors_test.cpp
    cli/critic_test.cpp
    cli/oracle_test.cpp
    cli/ibvs_test.cpp
    cli/parallel_runs_test.cpp
    cli/run_input_errors_test.cpp
    cli/firl_test.cpp
    cli/video_test.cpp
    cli/config_test.cpp
    cli/still_test.cpp
    cli/faults_test.cpp
    cli/bench_test.cpp)
  add_dependencies(cli_tests vsgrasp_program vsgrasp_egl_fails_in_one_process)
  target_compile_definitions(cli_tests PRIVATE
                             VSGRASP_EGL_FAULT_LIBRARY="$<TARGET_FILE:vsgrasp_egl_fails_in_one_process>"
                             VSGRASP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

  vsgrasp_add_unit_tests(golden_tests LIBS vsgrasp_cli_test_support vsgrasp_scenario SOURCES
                         golden/trajectory_golden_test.cpp golden/golden_table.cpp)
  target_compile_definitions(golden_tests PRIVATE VSGRASP_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
                             VSGRASP_GOLDEN_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
  add_dependencies(golden_tests vsgrasp_program)

  # docs/: the key reference of docs/scenarios.md is what the scenario key table generates (rewrite it with
  # scripts/generate_scenario_docs.sh), and the check refuses a stale block
  set(docs_check -DVSGRASP=$<TARGET_FILE:vsgrasp_program> -DASSETS=${CMAKE_SOURCE_DIR}/assets
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_scenario_docs.cmake)
  add_test(NAME Docs.ScenarioKeyReferenceIsTheTables
           COMMAND ${CMAKE_COMMAND} -DDOC=${CMAKE_SOURCE_DIR}/docs/scenarios.md
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/docs_check ${docs_check})
  add_test(NAME Docs.ScenarioKeyCheckRefusesAStaleReference
           COMMAND ${CMAKE_COMMAND} -DDOC=${CMAKE_CURRENT_SOURCE_DIR}/docs/stale_scenarios.md
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/docs_check_stale ${docs_check})
  set_tests_properties(Docs.ScenarioKeyReferenceIsTheTables PROPERTIES LABELS fast)
  set_tests_properties(Docs.ScenarioKeyCheckRefusesAStaleReference PROPERTIES LABELS fast PASS_REGULAR_EXPRESSION
    "controller.firl.n_units.*5, 300.*scripts/generate_scenario_docs.sh")
endif()

# package/: cmake --install into a fresh prefix, examples/cpp_servo built against it with
# find_package(vsgrasp), and its servo run for one episode from the installed assets
if(TARGET vsgrasp)
  add_test(NAME Package.ExampleBuildsAndRunsAgainstTheInstalledPrefix
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/install_and_build_example.sh ${CMAKE_BINARY_DIR}
                   ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/package_test)
  set_tests_properties(Package.ExampleBuildsAndRunsAgainstTheInstalledPrefix PROPERTIES LABELS slow TIMEOUT 600)
endif()
