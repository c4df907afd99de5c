# api: the public interface (vsgrasp.h): a user's controllers registered at run time, the stepping
# environment, and the library's batches and trainings (runs/study).
vsgrasp_room(api
  SOURCES action_controller.cpp env.cpp servo_stepper.cpp user_controllers.cpp
  ROOMS bench study batch episode controllers report scenario)

vsgrasp_add_unit_tests(api_tests LIBS vsgrasp_api SOURCES test/api_test.cpp test/env_test.cpp)
