# The exercise sheets (exercises/en, exercises/de) checked against the code
# they describe: exercise numbers in both languages, links and pictures, every
# file, function, scene and render/grader command they name, the stubs'
# signatures, and the code and output they show; and one statement of sheet 4
# against a render of example2 (check_example2_light.py). Label: sheets.
#
# The checkers are Python 3 scripts (standard library only). Without python3
# the tests are reported as skipped, with the reason, instead of failing.

# The primer program of sheet 2, in each language, built exactly as the sheet
# tells students to build it (one file, the project folder as include path).
foreach(lang en de)
  add_executable(sheet_primer_${lang} primer_${lang}.cpp)
  target_include_directories(sheet_primer_${lang} PRIVATE ${PROJECT_SOURCE_DIR})
endforeach()

find_package(Python3 COMPONENTS Interpreter)

set(RT_SHEET_TESTS
  "sheets: the sheets match the code"
  "sheets: the figures are what tools/make_figures.py draws"
  "sheets: the checker catches broken sheets"
  "sheets: the light boundary of example2 on sheet 4 matches a render")

if(Python3_Interpreter_FOUND)
  add_test(NAME "sheets: the sheets match the code"
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_sheets.py --repo ${PROJECT_SOURCE_DIR}
      --run tests/sheets/primer_en.cpp=$<TARGET_FILE:sheet_primer_en>
      --run tests/sheets/primer_de.cpp=$<TARGET_FILE:sheet_primer_de>)
  add_test(NAME "sheets: the figures are what tools/make_figures.py draws"
    COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/make_figures.py --check)
  add_test(NAME "sheets: the checker catches broken sheets"
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_checker.py --repo ${PROJECT_SOURCE_DIR})
  # Sheet 4 says the lit part of example2 reaches below the disc's centre: render
  # it with the teacher's code and look (well under a second).
  add_test(NAME "sheets: the light boundary of example2 on sheet 4 matches a render"
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_example2_light.py
      --render $<TARGET_FILE:render-reference>)
  set_tests_properties(${RT_SHEET_TESTS} PROPERTIES LABELS sheets)
else()
  set(reason "python3 was not found, so the exercise sheets are not checked. Install Python 3 (Debian/Ubuntu: apt-get install python3; elsewhere python.org) and configure again.")
  message(WARNING "${reason}")
  foreach(name IN LISTS RT_SHEET_TESTS)
    add_test(NAME "${name}" COMMAND ${CMAKE_COMMAND} -E echo "skipped: ${reason}")
  endforeach()
  # The message itself marks the tests as skipped (CTest shows "Skipped").
  set_tests_properties(${RT_SHEET_TESTS} PROPERTIES LABELS sheets SKIP_REGULAR_EXPRESSION "python3 was not found")
endif()
