# The aero core: pure C11, no I/O. Built static and shared from one object set.
# Every file of src/ is part of the core (one concern per file).
file(GLOB_RECURSE AERO_CORE_SOURCES CONFIGURE_DEPENDS src/*.c)

add_library(aero_core_objects OBJECT ${AERO_CORE_SOURCES})
# Only the declarations marked AERO_API (aero/export.h) leave the library.
set_target_properties(aero_core_objects PROPERTIES POSITION_INDEPENDENT_CODE ON
  C_VISIBILITY_PRESET hidden)
target_include_directories(aero_core_objects PRIVATE src)
target_include_directories(aero_core_objects PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(aero_core_objects PRIVATE aerod_warnings)

find_library(MATH_LIBRARY m REQUIRED)

add_library(aero_core_static STATIC $<TARGET_OBJECTS:aero_core_objects>)
add_library(aero_core_shared SHARED $<TARGET_OBJECTS:aero_core_objects>)
foreach(t aero_core_static aero_core_shared)
  set_target_properties(${t} PROPERTIES OUTPUT_NAME aero)
  target_include_directories(${t} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${t} PUBLIC ${MATH_LIBRARY})
endforeach()
set_target_properties(aero_core_shared PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
if(AEROD_SANITIZE)
  target_link_libraries(aero_core_shared PRIVATE aerod_warnings)
endif()

# White-box unit tests of the internal modules: the static library with the
# internal headers (core/src). Nothing installed uses it.
add_library(aero_core_internal INTERFACE)
target_link_libraries(aero_core_internal INTERFACE aero_core_static)
target_include_directories(aero_core_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)

install(TARGETS aero_core_static aero_core_shared
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/aero DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# aero.pc is written when installing, with the prefix of the installation
# (`cmake --install --prefix DIR`, or /usr in CPack's package), not the one
# configured.
install(CODE "
  set(CMAKE_INSTALL_LIBDIR \"${CMAKE_INSTALL_LIBDIR}\")
  set(CMAKE_INSTALL_INCLUDEDIR \"${CMAKE_INSTALL_INCLUDEDIR}\")
  set(PROJECT_VERSION \"${PROJECT_VERSION}\")
  configure_file(\"${CMAKE_CURRENT_SOURCE_DIR}/aero.pc.in\" \"${CMAKE_CURRENT_BINARY_DIR}/install/aero.pc\" @ONLY)
  file(INSTALL DESTINATION \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig\" TYPE FILE
       FILES \"${CMAKE_CURRENT_BINARY_DIR}/install/aero.pc\")")
