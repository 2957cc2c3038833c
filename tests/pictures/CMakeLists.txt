# The committed pictures rendered by the teacher's code (exercises/pictures/,
# the rendered figures in exercises/figures/) must be what render-reference
# renders today: the test runs tools/make-pictures into a scratch folder and
# compares every pixel. Label: pictures.
add_executable(rt-same-pixels same_pixels.cpp)
target_link_libraries(rt-same-pixels PRIVATE rt_core)

find_program(RT_SH sh)
if(RT_SH AND TARGET render-reference)
  add_test(NAME "pictures: the committed pictures are what render-reference renders"
    COMMAND ${CMAKE_COMMAND} "-DSH=${RT_SH}" "-DREPO=${PROJECT_SOURCE_DIR}" "-DBUILD=${CMAKE_BINARY_DIR}"
      "-DSAME=$<TARGET_FILE:rt-same-pixels>" "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/made"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_current.cmake)
  set_tests_properties("pictures: the committed pictures are what render-reference renders" PROPERTIES
    LABELS pictures)
endif()
add_test(NAME "pictures: rt-same-pixels tells different pictures apart"
  COMMAND ${CMAKE_COMMAND} "-DSAME=$<TARGET_FILE:rt-same-pixels>" "-DREPO=${PROJECT_SOURCE_DIR}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_same_pixels.cmake)
set_tests_properties("pictures: rt-same-pixels tells different pictures apart" PROPERTIES LABELS pictures)
