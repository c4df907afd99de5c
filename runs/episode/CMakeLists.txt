# episode: one episode end to end. The episode loop, the camera rig, the judge, the episode result, and the
# frame overlays (exported frames, video frames, Fig. 7).
vsgrasp_room(episode
  SOURCES camera_rig.cpp judge.cpp episode_result.cpp episode_runner.cpp frame_export.cpp fig7.cpp
    servo_record.cpp
  ROOMS controllers report scenario
  LIBS vsgrasp_sim vsgrasp_render vsgrasp_sensor vsgrasp_perception vsgrasp_control vsgrasp_opencv)
