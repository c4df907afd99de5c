# render: EGL offscreen renderer (docs/design.md §6). Core GL entry points come straight from GLVND's
# libOpenGL (GL_GLEXT_PROTOTYPES), no loader library.
add_library(vsgrasp_render STATIC projection.cpp meshes.cpp egl_context.cpp lighting.cpp shaders.cpp renderer.cpp)
target_include_directories(vsgrasp_render PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(vsgrasp_render PUBLIC Eigen3::Eigen vsgrasp_common PRIVATE OpenGL::EGL OpenGL::OpenGL)

add_executable(render_probe render_probe.cpp)
target_link_libraries(render_probe PRIVATE vsgrasp_render)

vsgrasp_add_unit_tests(render_tests LIBS vsgrasp_render
  SOURCES test/projection_test.cpp test/renderer_test.cpp test/no_egl_test.cpp test/lit_renderer_test.cpp)
target_compile_definitions(render_tests PRIVATE VSGRASP_RENDER_PROBE="$<TARGET_FILE:render_probe>")
add_dependencies(render_tests render_probe)
