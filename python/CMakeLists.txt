# python: the vsgrasp Python package (docs/api.md). bindings/ is the extension module _vsgrasp (pybind11)
# over libvsgrasp.so; vsgrasp/ the pure-Python layer (Env, spaces, run, load_results). The build puts both
# in build/python/vsgrasp: PYTHONPATH=build/python makes `import vsgrasp` work.
if(NOT VSGRASP_PYTHON)
  return()
endif()
vsgrasp_include_rule(python ALLOWED runs/api runs/study runs/batch runs/episode runs/controllers runs/report
                     runs/scenario ${VSGRASP_MODULES})

pybind11_add_module(_vsgrasp MODULE NO_EXTRAS bindings/module.cpp bindings/convert.cpp bindings/py_controllers.cpp
                    bindings/py_env.cpp bindings/py_run.cpp)
target_link_libraries(_vsgrasp PRIVATE vsgrasp)
target_include_directories(_vsgrasp PRIVATE ${CMAKE_SOURCE_DIR})
set(package_dir ${CMAKE_BINARY_DIR}/python/vsgrasp)
set_target_properties(_vsgrasp PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir}
                      INSTALL_RPATH "$ORIGIN/../../..")

# the sources and py.typed (PEP 561: the package ships its type hints)
file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vsgrasp/*.py)
list(APPEND python_sources ${CMAKE_CURRENT_SOURCE_DIR}/vsgrasp/py.typed ${CMAKE_CURRENT_SOURCE_DIR}/vsgrasp/_vsgrasp.pyi)
set(copied "")
foreach(source IN LISTS python_sources)
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${package_dir}/${name} DEPENDS ${source}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${package_dir}/${name} VERBATIM)
  list(APPEND copied ${package_dir}/${name})
endforeach()
add_custom_target(python_package ALL DEPENDS ${copied} _vsgrasp)

# pytest over python/test and the examples (fast: the unit checks; slow: the batch runs)
set(python_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "VSGRASP_CLI=$<TARGET_FILE:vsgrasp_program>"
    "VSGRASP_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
add_test(NAME Python.fast COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider -m "not slow"
                                  ${CMAKE_CURRENT_SOURCE_DIR}/test WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
add_test(NAME Python.slow COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider -m slow
                                  ${CMAKE_CURRENT_SOURCE_DIR}/test WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
# the public API's type hints hold (mypy, Debian's package; py.typed tells users' checkers to read them)
add_test(NAME Python.types COMMAND ${Python_EXECUTABLE} -m mypy --disallow-untyped-defs --disallow-incomplete-defs
                                   --ignore-missing-imports --cache-dir=${CMAKE_BINARY_DIR}/.mypy_cache -p vsgrasp
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/python)
set_tests_properties(Python.types PROPERTIES LABELS fast)
set_tests_properties(Python.fast PROPERTIES LABELS fast ENVIRONMENT "${python_env}")
set_tests_properties(Python.slow PROPERTIES LABELS slow ENVIRONMENT "${python_env}")

# installed beside Debian's own modules: <prefix>/lib/python3/dist-packages/vsgrasp
set(VSGRASP_PYTHON_INSTALL_DIR lib/python3/dist-packages/vsgrasp)
install(TARGETS _vsgrasp LIBRARY DESTINATION ${VSGRASP_PYTHON_INSTALL_DIR})
install(FILES ${python_sources} DESTINATION ${VSGRASP_PYTHON_INSTALL_DIR})

# the benchmark of the Python servo-law path (docs/performance.md), a short run as a smoke test
add_test(NAME Bench.PythonServoOverheadQuick
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench/servo_overhead.py --rounds 1 --episodes 1)
set_tests_properties(Bench.PythonServoOverheadQuick PROPERTIES LABELS bench ENVIRONMENT "${python_env}"
                     PASS_REGULAR_EXPRESSION "Python servo-law overhead")
