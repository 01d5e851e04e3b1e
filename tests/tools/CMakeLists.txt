# Tests of the minav CLI (exit codes, JSON output).

# minav register: success on an image pair, exit 2 naming the file on unreadable or mismatched input.
set(_reg_data ${PROJECT_SOURCE_DIR}/tests/data)
add_test(NAME cli_register_ok COMMAND ${CMAKE_COMMAND} -DMINAV=$<TARGET_FILE:minav>
  -DA=${_reg_data}/photo_coffee.png -DB=${_reg_data}/photo_coffee.png -DEXPECT=0
  -P ${CMAKE_CURRENT_SOURCE_DIR}/register_cli.cmake)
add_test(NAME cli_register_unreadable COMMAND ${CMAKE_COMMAND} -DMINAV=$<TARGET_FILE:minav>
  -DA=${_reg_data}/photo_coffee.png -DB=${_reg_data}/missing.png -DEXPECT=2
  -P ${CMAKE_CURRENT_SOURCE_DIR}/register_cli.cmake)
add_test(NAME cli_register_size_mismatch COMMAND ${CMAKE_COMMAND} -DMINAV=$<TARGET_FILE:minav>
  -DA=${_reg_data}/photo_coffee.png -DB=${_reg_data}/small_coffee_64x48.png -DEXPECT=2
  -P ${CMAKE_CURRENT_SOURCE_DIR}/register_cli.cmake)
set_tests_properties(cli_register_ok cli_register_unreadable cli_register_size_mismatch
  PROPERTIES LABELS unit)

# minav map / minav localize on a folder of views cut from the navigation test panorama.
minav_add_test(cli_map_localize_test SOURCES map_localize_cli_test.cpp
  LIBS minav_navigation opencv_imgcodecs nlohmann_json::nlohmann_json)
add_dependencies(cli_map_localize_test minav)
