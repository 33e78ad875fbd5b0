pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)

# One cmocka executable per tests/unit/test_*.c, each a ctest test.
file(GLOB AEROD_UNIT_TESTS CONFIGURE_DEPENDS unit/test_*.c)
foreach(file ${AEROD_UNIT_TESTS})
  get_filename_component(name ${file} NAME_WE)
  string(REPLACE "test_" "" name ${name})
  add_executable(test_${name} ${file})
  target_link_libraries(test_${name} PRIVATE aerod_api aero_core_static PkgConfig::CMOCKA
                        aerod_warnings)
  add_test(NAME unit_${name} COMMAND test_${name})
endforeach()

# The command line against the example vehicles.
add_test(NAME cli_analyze
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.py $<TARGET_FILE:aerod>
          ${CMAKE_CURRENT_SOURCE_DIR}/data)
