# minav loads its renderer's library (OSMesa, and with it LLVM) only when it renders: the
# executable does not name them among the libraries loaded at start, and a command that renders
# still works (it loads OSMesa at run time).
#   -DMINAV=<exe> -DOBJDUMP=<objdump> -DWORLD=<mesh file> -DOUT=<folder>
execute_process(COMMAND ${OBJDUMP} -p ${MINAV} OUTPUT_VARIABLE dump RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "objdump -p ${MINAV}: exit code ${code}")
endif()
string(REGEX MATCHALL "NEEDED +[^\n]+" needed "${dump}")
if(NOT needed)
  message(FATAL_ERROR "objdump -p ${MINAV} lists no NEEDED library")
endif()
foreach(entry IN LISTS needed)
  if(entry MATCHES "OSMesa|LLVM|gallium")
    message(FATAL_ERROR "${MINAV} loads at start: ${entry}")
  endif()
endforeach()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
execute_process(COMMAND ${MINAV} render ${WORLD} --pose 1,1.5,0 --width 160 --height 120
  --out ${OUT}/view.png RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT EXISTS "${OUT}/view.png")
  message(FATAL_ERROR "render: exit code ${code}\n${err}")
endif()
