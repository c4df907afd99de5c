# sim: Bullet world, URDF loader, joints, tray/cube, contacts (sim.cmake); EGL renderer (render/); camera sensor (sensor/).
add_subdirectory(render)
add_subdirectory(sensor)
include(${CMAKE_CURRENT_SOURCE_DIR}/sim.cmake)
