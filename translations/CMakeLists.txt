# German and Russian translations of the window, the speech and the phase names, compiled into
# every binary that links handover_translations as :/i18n/handover_<lang>.qm.
#
# handover_translations is a STATIC library; Qt 6 puts the resource of a static library into an
# object library that is propagated to whatever links it, so the .qm files reach the executables
# (handover-console, handover-run, the tests) without Q_INIT_RESOURCE.
add_library(handover_translations STATIC translations.cpp translations.h)
target_include_directories(handover_translations PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(handover_translations PUBLIC Qt6::Core)

# What lupdate reads: every file with a tr(), a translate() or a QT_TRANSLATE_NOOP for the user.
# CONFIGURE_DEPENDS: a new file under gui/ or voice/ is picked up without touching this list.
file(GLOB_RECURSE HANDOVER_I18N_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/gui/*.cpp ${CMAKE_SOURCE_DIR}/gui/*.h
  ${CMAKE_SOURCE_DIR}/voice/*.cpp ${CMAKE_SOURCE_DIR}/voice/*.h)
list(APPEND HANDOVER_I18N_SOURCES
  ${CMAKE_SOURCE_DIR}/engine/task/announcements.cpp ${CMAKE_SOURCE_DIR}/engine/task/announcements.h
  ${CMAKE_SOURCE_DIR}/engine/task/phase_names.cpp ${CMAKE_SOURCE_DIR}/engine/task/phase_names.h)
list(SORT HANDOVER_I18N_SOURCES)

set(HANDOVER_TS_FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/handover_de.ts
  ${CMAKE_CURRENT_SOURCE_DIR}/handover_ru.ts)
# -no-obsolete: a text gone from the sources leaves the files (the i18n test rejects vanished
# messages); -locations none: file and line of each text would change the .ts with every edit.
set(HANDOVER_LUPDATE_OPTIONS -no-obsolete -locations none -source-language en)

# update_translations (global) / handover_translations_lupdate: refresh both .ts files from the
# sources, keeping every existing translation; the build runs lrelease and embeds the .qm files.
qt_add_translations(handover_translations
  TS_FILES ${HANDOVER_TS_FILES}
  SOURCES ${HANDOVER_I18N_SOURCES}
  INCLUDE_DIRECTORIES ${CMAKE_SOURCE_DIR}
  LUPDATE_OPTIONS ${HANDOVER_LUPDATE_OPTIONS}
  RESOURCE_PREFIX /i18n)

# For tests/i18n: the same lupdate run on a copy (translations_current) and the shipped files.
set(HANDOVER_I18N_LST ${CMAKE_CURRENT_BINARY_DIR}/i18n_sources.lst)
list(JOIN HANDOVER_I18N_SOURCES "\n" lst_content)
file(CONFIGURE OUTPUT ${HANDOVER_I18N_LST} CONTENT "${lst_content}\n" @ONLY)
set(HANDOVER_I18N_LST ${HANDOVER_I18N_LST} PARENT_SCOPE)
set(HANDOVER_TS_FILES ${HANDOVER_TS_FILES} PARENT_SCOPE)
set(HANDOVER_LUPDATE_OPTIONS ${HANDOVER_LUPDATE_OPTIONS} PARENT_SCOPE)
