# Bench.AllRunsQuick: runs `bench_all --quick --out <tmp>/bench.json` and checks that bench.json parses and
# holds every key bench_all promises, figures with a floor a numeric floor and ratio, the others null, and
# the render floor as many triangles as the renderer, and the --jobs figure "jobs2" (2 episodes, 1 round)
# with its three set-ups, ratios and byte-identical results. Timings are not judged (a shared machine is
# noisy); identical results are (a correctness property, not a timing).
#   cmake -DBENCH_ALL=path/to/bench_all -P check_bench_json.cmake
cmake_minimum_required(VERSION 3.25)  # string(JSON), IN_LIST
if(DEFINED ENV{TMPDIR} AND NOT "$ENV{TMPDIR}" STREQUAL "")
  set(tmp_root "$ENV{TMPDIR}")
else()
  set(tmp_root "/tmp")
endif()
string(RANDOM LENGTH 8 suffix)
set(dir "${tmp_root}/bench_smoke_${suffix}")
file(MAKE_DIRECTORY "${dir}")
set(out "${dir}/bench.json")

# stops the test with `text`, removing the scratch folder first
function(fail text)
  file(REMOVE_RECURSE "${dir}")
  message(FATAL_ERROR "${text}")
endfunction()

execute_process(COMMAND "${BENCH_ALL}" --quick --out "${out}" RESULT_VARIABLE rc OUTPUT_VARIABLE stdout
                ERROR_VARIABLE stderr)
message("${stdout}")
if(NOT rc EQUAL 0)
  fail("bench_all --quick exited with ${rc}:\n${stderr}")
endif()
file(READ "${out}" json)

# fails naming the key unless json[path...] exists with one of the `types`
function(expect_type types)
  string(JSON type ERROR_VARIABLE err TYPE "${json}" ${ARGN})
  if(err OR NOT type IN_LIST types)
    string(REPLACE ";" "." path "${ARGN}")
    fail("bench.json: '${path}' should be ${types}, got '${type}' ${err}")
  endif()
endfunction()

foreach(key command clock jobs2_note)
  expect_type(STRING ${key})
endforeach()
expect_type(BOOLEAN quick)
expect_type(ARRAY sections)
foreach(key cpu_model LP_NUM_THREADS load_average_start load_average_end egl_display egl_vendor gl_vendor
            gl_renderer gl_version floor_gl_renderer)
  expect_type(STRING machine ${key})
endforeach()
expect_type(NUMBER machine cpus_online)
expect_type(NUMBER machine pinned_cpu)

set(with_floor physics_step kalman_update rtrl_step render_lit_640x480 render_lit_shadows_640x480
               corner_extraction_shading_640x480)
set(without_floor fuzzy_critic sensor_noise_640x480 sensor_blur_noise_640x480)
foreach(size 320x240 640x480)
  list(APPEND with_floor render_${size} render_clear_readback_${size} corner_extraction_${size}
       closed_loop_frame_${size})
  list(APPEND without_floor rtf_${size})
endforeach()
foreach(figure ${with_floor} ${without_floor})
  foreach(key name unit repetition floor_note)
    expect_type(STRING figures ${figure} ${key})
  endforeach()
  expect_type(NUMBER figures ${figure} value)
  expect_type(NUMBER figures ${figure} repetitions)
endforeach()
foreach(figure ${with_floor})
  expect_type(NUMBER figures ${figure} floor)
  expect_type(NUMBER figures ${figure} ratio)
endforeach()
foreach(figure ${without_floor})
  expect_type(NULL figures ${figure} floor)
  expect_type(NULL figures ${figure} ratio)
endforeach()
foreach(size 320x240 640x480)
  expect_type(OBJECT figures closed_loop_frame_${size} parts_ms)
  expect_type(OBJECT figures closed_loop_frame_${size} floors_ms)
  string(JSON renderer GET "${json}" figures render_${size} triangles_renderer)
  string(JSON floor GET "${json}" figures render_${size} triangles_floor)
  if(NOT renderer GREATER 0 OR NOT renderer EQUAL floor)
    fail("bench.json: render_${size} triangles: renderer ${renderer}, floor ${floor}")
  endif()
endforeach()

# jobs2: three set-ups of the same `vsgrasp run`, their medians and the two-jobs ratios
foreach(key episodes repetitions ratio_two_jobs_vs_pinned ratio_two_jobs_vs_unpinned goal
            timing_ratio_two_jobs_vs_pinned timing_ratio_two_jobs_vs_unpinned)
  expect_type(NUMBER jobs2 ${key})
endforeach()
foreach(key order ratio_note load_average_start load_average_end)
  expect_type(STRING jobs2 ${key})
endforeach()
foreach(key goal_met identical_results)
  expect_type(BOOLEAN jobs2 ${key})
endforeach()
foreach(key per_round_ratio_two_jobs_vs_pinned per_round_ratio_two_jobs_vs_unpinned compared)
  expect_type(ARRAY jobs2 ${key})
endforeach()
foreach(setup pinned_one_job unpinned_one_job two_jobs)
  foreach(key command cpus LP_NUM_THREADS)
    expect_type(STRING jobs2 ${setup} ${key})
  endforeach()
  foreach(key jobs episodes_per_s wall_s timing_wall_s timing_episodes_per_s real_time_factor
              real_time_factor_measured_wall)
    expect_type(NUMBER jobs2 ${setup} ${key})
  endforeach()
  expect_type(ARRAY jobs2 ${setup} wall_s_runs)
endforeach()
string(JSON episodes GET "${json}" jobs2 episodes)
string(JSON rounds GET "${json}" jobs2 repetitions)
string(JSON jobs GET "${json}" jobs2 two_jobs jobs)
if(NOT episodes EQUAL 2 OR NOT rounds EQUAL 1 OR NOT jobs EQUAL 2)
  fail("bench.json: jobs2 should be --quick's 2 episodes, 1 round, --jobs 2: "
       "got ${episodes}, ${rounds}, ${jobs}")
endif()
string(JSON identical GET "${json}" jobs2 identical_results)
if(NOT identical)
  fail("bench.json: jobs2.identical_results is false: --jobs 1 and --jobs 2 wrote different results.jsonl or "
       "summary.json")
endif()

file(REMOVE_RECURSE "${dir}")
message("bench.json has every key")
