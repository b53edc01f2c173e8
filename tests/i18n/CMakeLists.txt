# Translations: the shipped .ts files are complete and consistent, the .qm files are compiled in,
# and (translations_current) the .ts files still cover every text in the sources.
handover_add_test(test_i18n SOURCES test_i18n.cpp LIBS handover_translations handover_task)
target_compile_definitions(test_i18n PRIVATE
  HANDOVER_TRANSLATIONS_DIR="${CMAKE_SOURCE_DIR}/translations")

string(REPLACE ";" "|" ts_arg "${HANDOVER_TS_FILES}")
string(REPLACE ";" "|" options_arg "${HANDOVER_LUPDATE_OPTIONS}")
add_test(NAME translations_current
  COMMAND ${CMAKE_COMMAND}
    -DLUPDATE=$<TARGET_FILE:Qt6::lupdate>
    -DLST=${HANDOVER_I18N_LST}
    -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
    -DTS_FILES=${ts_arg}
    -DOPTIONS=${options_arg}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/translations_current
    -DTEST_EXE=$<TARGET_FILE:test_i18n>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_translations_current.cmake)
set_tests_properties(translations_current PROPERTIES LABELS quick TIMEOUT 120
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
