# Install rules and CPack configuration (docs/install.md).
#
# Installed tree (under any prefix; the Debian package uses /usr):
#   bin/graspbox, bin/graspbox-cli
#   share/graspbox/                       robots, objects, scenes, scenarios (from resources/)
#   share/applications/                   desktop entries
#   share/icons/hicolor/<N>x<N>/apps/     the icon as PNG, and scalable/apps/ as SVG
#   share/metainfo/                       AppStream metadata
#   share/mime/packages/                  file types (scene, object, hand file, URDF)
#   share/man/man1/                       man pages
#   share/bash-completion/completions/    bash completion of graspbox-cli
#
# The executables find their resources at <dir of the executable>/../share/graspbox
# (core/util/Paths.cpp), so bin/ and share/graspbox/ are fixed relative to each other here and do
# not follow CMAKE_INSTALL_BINDIR / CMAKE_INSTALL_DATADIR.

# Date of the release of PROJECT_VERSION (AppStream wants one); change it with the version.
set(GRASPBOX_RELEASE_DATE "2026-12-13")
set(GRASPBOX_APP_ID io.github.graspbox.Graspbox)
set(GRASPBOX_PACKAGE_MAINTAINER "The Graspbox developers <graspbox@example.org>"
  CACHE STRING "Maintainer field of the Debian package (Name <email>)")

set(_pkg ${CMAKE_CURRENT_SOURCE_DIR})

# --- programs and their data -------------------------------------------------------------------
install(TARGETS graspbox-cli RUNTIME DESTINATION bin COMPONENT cli)
if(TARGET graspbox)
  install(TARGETS graspbox RUNTIME DESTINATION bin COMPONENT gui)
endif()
install(DIRECTORY ${CMAKE_SOURCE_DIR}/resources/ DESTINATION share/graspbox COMPONENT data)

# --- desktop integration -----------------------------------------------------------------------
configure_file(${_pkg}/metainfo/${GRASPBOX_APP_ID}.metainfo.xml.in
  ${CMAKE_CURRENT_BINARY_DIR}/${GRASPBOX_APP_ID}.metainfo.xml @ONLY)
if(TARGET graspbox)
  install(FILES
      ${_pkg}/desktop/${GRASPBOX_APP_ID}.desktop
      ${_pkg}/desktop/${GRASPBOX_APP_ID}.OpenScene.desktop
      ${_pkg}/desktop/${GRASPBOX_APP_ID}.OpenObject.desktop
    DESTINATION ${CMAKE_INSTALL_DATADIR}/applications COMPONENT desktop)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${GRASPBOX_APP_ID}.metainfo.xml
    DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo COMPONENT desktop)
  foreach(size 16 32 48 64 128 256)
    install(FILES ${_pkg}/icons/hicolor/${size}x${size}/apps/${GRASPBOX_APP_ID}.png
      DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps COMPONENT desktop)
  endforeach()
  install(FILES ${_pkg}/icons/graspbox.svg RENAME ${GRASPBOX_APP_ID}.svg
    DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps COMPONENT desktop)
endif()
install(FILES ${_pkg}/mime/graspbox.xml
  DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages COMPONENT desktop)

# --- documentation -----------------------------------------------------------------------------
# The man pages carry @PROJECT_VERSION@ in their title line.
foreach(page graspbox-cli graspbox)
  configure_file(${_pkg}/man/${page}.1 ${CMAKE_CURRENT_BINARY_DIR}/man/${page}.1 @ONLY)
endforeach()
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/man/graspbox-cli.1
  DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT doc)
if(TARGET graspbox)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/man/graspbox.1
    DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT doc)
endif()
install(FILES ${_pkg}/completion/graspbox-cli.bash RENAME graspbox-cli
  DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions COMPONENT doc)

# --- development files (component dev): the public headers, the static library, the CMake package
install(TARGETS graspbox_core EXPORT GraspboxTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
install(DIRECTORY ${CMAKE_BINARY_DIR}/include/graspbox DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  COMPONENT dev)
set(GRASPBOX_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Graspbox)
install(EXPORT GraspboxTargets NAMESPACE graspbox:: DESTINATION ${GRASPBOX_CMAKE_DIR}
  COMPONENT dev)
include(CMakePackageConfigHelpers)
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/GraspboxConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/GraspboxConfig.cmake INSTALL_DESTINATION ${GRASPBOX_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/GraspboxConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/GraspboxConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/GraspboxConfigVersion.cmake
  DESTINATION ${GRASPBOX_CMAKE_DIR} COMPONENT dev)

# --- CPack: one Debian package "graspbox" (and a .tar.gz of the same tree) --------------------
set(CPACK_GENERATOR "DEB;TGZ")
set(CPACK_PACKAGE_NAME graspbox)
set(CPACK_PACKAGE_VENDOR "The Graspbox developers")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_DESCRIPTION
  "Graspbox plans grasps for a multi-fingered hand on a robot arm with the method of Harada,
Kaneko and Kanehiro (ICRA 2008): grasp styles with a rectangular convex on the palm, objects
covered by convex polygons, style selection, random sampling of palm and fingertip positions,
finger closing, and force-closure tests by ellipsoidal friction cones and wrench hulls.

The package holds the Qt/VTK application graspbox (with a headless screenshot mode), the
command-line tool graspbox-cli, a built-in arm with a four-fingered hand, a table and sample
objects.")
set(CPACK_PACKAGE_CONTACT "${GRASPBOX_PACKAGE_MAINTAINER}")
set(CPACK_STRIP_FILES ON)
set(CPACK_VERBATIM_VARIABLES ON)
set(CPACK_PACKAGE_CHECKSUM SHA256)

set(CPACK_DEBIAN_PACKAGE_NAME graspbox)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)   # graspbox_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${GRASPBOX_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Depends: computed from the executables' shared libraries by dpkg-shlibdeps (package dpkg-dev).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The headless mode starts Xvfb when there is no display; Mesa's drivers render there.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "xvfb, xauth, libgl1-mesa-dri, python3-numpy, python3-distributed")

set(CPACK_SOURCE_GENERATOR TGZ)
# Regular expressions on full paths: anchored at the source folder so that a clone inside some
# ".../build/..." folder still packs.
set(CPACK_SOURCE_IGNORE_FILES "^${CMAKE_SOURCE_DIR}/\\.git/" "^${CMAKE_SOURCE_DIR}/build[^/]*/")

include(CPack)

# --- tests of the installed tree and of the package (tests/install/) ---------------------------
if(GRASPBOX_BUILD_TESTS)
  add_subdirectory(${CMAKE_SOURCE_DIR}/tests/install ${CMAKE_BINARY_DIR}/tests/install)
endif()
