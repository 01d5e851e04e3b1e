# Tests of the minav CLI (exit codes, JSON output).
minav_add_test(tools_render_command_test SOURCES render_command_test.cpp LIBS opencv_core
  opencv_imgcodecs)
add_dependencies(tools_render_command_test minav)
