# grader-reference --regenerate into a fresh folder: every image and the
# manifest are written, the grader accepts them, and the scene definitions
# are the ones of the committed manifest (the committed images are not
# compared byte for byte: a teacher regenerates them on purpose only).
#   PROGRAM TARGET COMMITTED
cmake_minimum_required(VERSION 3.25)  # string(JSON), IN_LIST
file(REMOVE_RECURSE ${TARGET})
execute_process(COMMAND ${PROGRAM} --regenerate --references ${TARGET}
  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "--regenerate failed (${code}):\n${out}${err}")
endif()
foreach(scene example1 example2 example3 example4 example5 main)
  if(NOT EXISTS ${TARGET}/${scene}.png OR EXISTS ${TARGET}/${scene}.png.new)
    message(FATAL_ERROR "${scene}.png was not written (or its temporary file was left)")
  endif()
endforeach()
file(STRINGS ${TARGET}/manifest.txt fresh REGEX "^image ")
file(STRINGS ${COMMITTED}/manifest.txt committed REGEX "^image ")
foreach(line IN LISTS fresh)
  string(REGEX MATCH "^image ([A-Za-z0-9_-]+) .* scene=([0-9a-f]+)" found "${line}")
  set(scene ${CMAKE_MATCH_1})
  set(digest ${CMAKE_MATCH_2})
  if(NOT committed MATCHES "image ${scene} [^;]* scene=${digest}")
    message(FATAL_ERROR "the scene ${scene} differs from the committed manifest: regenerate the references")
  endif()
endforeach()
execute_process(COMMAND ${PROGRAM} --references ${TARGET} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "the grader does not accept the regenerated images:\n${out}${err}")
endif()
# Again into the same folder: nothing changed, so no image may be called "changed".
execute_process(COMMAND ${PROGRAM} --regenerate --references ${TARGET}
  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR out MATCHES ": changed")
  message(FATAL_ERROR "a second --regenerate calls an image changed:\n${out}${err}")
endif()
# And from the committed images: their pixels are what the code renders.
file(REMOVE_RECURSE ${TARGET})
file(COPY ${COMMITTED}/ DESTINATION ${TARGET})
execute_process(COMMAND ${PROGRAM} --regenerate --references ${TARGET}
  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR out MATCHES ": changed")
  message(FATAL_ERROR "--regenerate over the committed images calls one changed:\n${out}${err}")
endif()
message(STATUS "ok: regenerated and accepted")
