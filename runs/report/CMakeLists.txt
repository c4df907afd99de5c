# report: how results look. The trajectory CSV schema and writer, PNG files, line charts, the episode plot,
# the learning curve and Fig. 6, the video encoder pipe, and statistics in JSON.
vsgrasp_room(report
  SOURCES csv_writer.cpp trajectory_schema.cpp png_file.cpp line_chart.cpp episode_plot.cpp learning_curve.cpp held_out_curve.cpp
          video_writer.cpp summary_statistics.cpp
  LIBS nlohmann_json::nlohmann_json vsgrasp_opencv vsgrasp_learning vsgrasp_common)
