# translations_current: are the shipped .ts files what lupdate makes of today's sources?
# Runs lupdate (the options of update_translations) on copies of the .ts files, then
#  1. runs test_i18n's file checks on the copies: a text that is in a tr() but not yet in the
#     .ts comes out of lupdate unfinished, and the check names it;
#  2. compares the copies with the shipped files: any difference (a text removed or changed in
#     the sources) means update_translations has not been run.
# Inputs (-D): LUPDATE, LST, SOURCE_DIR, TS_FILES and OPTIONS ('|'-separated), WORK_DIR, TEST_EXE.
string(REPLACE "|" ";" ts_files "${TS_FILES}")
string(REPLACE "|" ";" options "${OPTIONS}")

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(copies)
foreach(ts ${ts_files})
  get_filename_component(name "${ts}" NAME)
  file(COPY "${ts}" DESTINATION "${WORK_DIR}")
  list(APPEND copies "${WORK_DIR}/${name}")
endforeach()

execute_process(
  COMMAND "${LUPDATE}" ${options} "-I${SOURCE_DIR}" "@${LST}" -ts ${copies}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "lupdate: ${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "lupdate failed (${rc}): ${err}")
endif()

execute_process(
  COMMAND "${CMAKE_COMMAND}" -E env "HANDOVER_TS_DIR=${WORK_DIR}"
          "${TEST_EXE}" shippedFilesAreComplete
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "The sources have texts the .ts files do not translate (listed above): "
    "run 'cmake --build build --target update_translations' and translate them.")
endif()

foreach(ts ${ts_files})
  get_filename_component(name "${ts}" NAME)
  file(SHA256 "${ts}" shipped)
  file(SHA256 "${WORK_DIR}/${name}" refreshed)
  if(NOT shipped STREQUAL refreshed)
    message(FATAL_ERROR "${name} is not what lupdate makes of the sources (see "
      "'diff ${ts} ${WORK_DIR}/${name}'): run 'cmake --build build --target update_translations'.")
  endif()
endforeach()
message(STATUS "translations current: ${ts_files}")
