# sim: Bullet world, URDF loader, joints, tray/cube, contacts (sim.cmake); EGL renderer (render/).
add_subdirectory(render)
include(${CMAKE_CURRENT_SOURCE_DIR}/sim.cmake)
