pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)

# One cmocka executable per file of tests/unit, each a ctest test.
foreach(name nose geometry barrowman validate json_in jw)
  add_executable(test_${name} unit/test_${name}.c)
  target_link_libraries(test_${name} PRIVATE aerod_api aero_core_static PkgConfig::CMOCKA
                        aerod_warnings)
  add_test(NAME unit_${name} COMMAND test_${name})
endforeach()

# The command line against the example vehicles.
add_test(NAME cli_analyze
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.py $<TARGET_FILE:aerod>
          ${CMAKE_CURRENT_SOURCE_DIR}/data)
