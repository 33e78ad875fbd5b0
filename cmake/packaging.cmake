# The Debian package: `cpack -G DEB` in a build directory (scripts/package.sh
# does it from the release build) gives aerod_VERSION_ARCH.deb of everything
# `cmake --install` installs (bin/aerod, the man page, the bash completion,
# the core's libraries, headers and aero.pc) under /usr. The version is the
# project's (project(aerod VERSION ...)).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME aerod)
set(CPACK_PACKAGE_VENDOR "The aerod authors")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "rocket aerodynamics (Barrowman, ESDU-based extension, drag, stability) as an HTTP/JSON daemon")
set(CPACK_PACKAGE_DESCRIPTION
    "aerod computes the aerodynamics of fin-stabilised rockets: Barrowman's normal-force
slope and centre of pressure, the ESDU-based extended method against Mach number and
angle of attack, drag and a stability verdict for CI (aerod check), from JSON requests
or OpenRocket and RockSim designs, on the command line or over HTTP (aerod serve).")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)   # aerod_0.1.0_amd64.deb
set(AEROD_DEB_MAINTAINER "The aerod authors" CACHE STRING
    "The .deb's Maintainer field (Name <address> for a published package)")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${AEROD_DEB_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Depends from the binaries' shared libraries (dpkg-shlibdeps, dpkg-dev);
# without it, scripts/deps.sh's runtime libraries of Debian 12.
find_program(AEROD_DPKG_SHLIBDEPS dpkg-shlibdeps)
if(AEROD_DPKG_SHLIBDEPS)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
else()
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "libc6, libmicrohttpd12, libcjson1, libzip4, zlib1g, libxml2")
endif()
# libaero.so.0's shlibs file; CPack adds the ldconfig calls for /usr/lib.
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS_POLICY ">=")
include(CPack)
