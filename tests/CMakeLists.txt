# QtTest suites, one executable each, registered with CTest and run offscreen.
# Labels: `quick` runs in seconds; `slow` are scenario-length runs. `ctest -L quick` is the fast loop.
function(handover_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE Qt6::Test ${T_LIBS})
  add_test(NAME ${name} COMMAND ${name})
  if(NOT T_LABELS)
    set(T_LABELS quick)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES
    LABELS "${T_LABELS}"
    TIMEOUT ${T_TIMEOUT}
    # QtTest aborts a test function after 5 min by default; a whole scenario under ASan takes longer.
    ENVIRONMENT "QTEST_FUNCTION_TIMEOUT=1800000;QT_QPA_PLATFORM=offscreen;HANDOVER_RESOURCES=${CMAKE_SOURCE_DIR}/resources;LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/tests/lsan.supp")
endfunction()

add_subdirectory(render)
add_subdirectory(scenario)
add_subdirectory(physics)
add_subdirectory(world)
add_subdirectory(vision)
add_subdirectory(runner)
add_subdirectory(population)
foreach(part control safety perception engine console voice i18n)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
