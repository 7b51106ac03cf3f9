# Shared helpers: warnings, sanitizers, and one function to add a gtest.

function(marionette_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                           -Wno-missing-field-initializers
                                           -Wno-restrict)  # GCC 12 false positives in std::string
  if(MARIONETTE_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
  endif()
endfunction()

# marionette_add_test(NAME name SOURCES a.cc b.cc LIBS lib... [LABELS l...])
function(marionette_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  marionette_target_defaults(${T_NAME})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${T_NAME} PRIVATE
    MARIONETTE_TEST_DATA_DIR="${MARIONETTE_DATA_DIR}"
    MARIONETTE_TEST_SHARED_DIR="${MARIONETTE_SHARED_DIR}")
  add_test(NAME ${T_NAME} COMMAND ${T_NAME})
  if(T_LABELS)
    set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}")
  else()
    set_tests_properties(${T_NAME} PROPERTIES LABELS "unit")
  endif()
endfunction()
