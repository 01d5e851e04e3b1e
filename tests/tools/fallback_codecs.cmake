# minav writes and reads a format other than PNG and JPEG (BMP) through OpenCV's imgcodecs, which
# it loads on first need: render a view to BMP, then register it to itself.
#   -DMINAV=<exe> -DWORLD=<mesh file> -DOUT=<folder>
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
execute_process(COMMAND ${MINAV} render ${WORLD} --pose 1,1.5,0 --width 160 --height 120
  --out ${OUT}/view.bmp RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT EXISTS "${OUT}/view.bmp")
  message(FATAL_ERROR "render to BMP: exit code ${code}\n${err}")
endif()
file(READ "${OUT}/view.bmp" head LIMIT 2 HEX)
if(NOT head STREQUAL "424d")  # "BM"
  message(FATAL_ERROR "view.bmp is not a BMP file")
endif()
execute_process(COMMAND ${MINAV} register ${OUT}/view.bmp ${OUT}/view.bmp
  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT out MATCHES "\"converged\": *true")
  message(FATAL_ERROR "register the BMP: exit code ${code}\n${out}\n${err}")
endif()
