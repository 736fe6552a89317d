# packaging/: what `cmake --install` puts where (GNUInstallDirs), the desktop integration
# (desktop entry, MIME types, icons, AppStream metainfo), the man pages and bash completion
# generated from the programs' own help, and the .deb (CPack, scripts/package.sh).
#
# The installed programs find their resources at <bindir>/../share/facecloner
# (core/mesh/builtin_avatars.cpp: resourceDir()), so the two folders must keep that shape.
if(NOT CMAKE_INSTALL_BINDIR STREQUAL "bin" OR NOT CMAKE_INSTALL_DATADIR STREQUAL "share")
  message(FATAL_ERROR "packaging: CMAKE_INSTALL_BINDIR must be 'bin' and CMAKE_INSTALL_DATADIR 'share' "
                      "(the programs look for <bin>/../share/facecloner)")
endif()
set(FC_INSTALL_RESOURCE_DIR "${CMAKE_INSTALL_DATADIR}/facecloner")
set(FC_INSTALL_DOC_DIR "${CMAKE_INSTALL_DATADIR}/doc/facecloner")
set(FC_APP_ID org.facecloner.Studio)
# The public home of the project; the metainfo's screenshot is <url>/raw/main/docs/images/...
set(FC_HOMEPAGE_URL "https://github.com/facecloner/facecloner-studio" CACHE STRING "Project homepage (AppStream, .deb)")

# --- programs and resources --------------------------------------------------------------
install(TARGETS facecloner RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET facecloner-studio)
  install(TARGETS facecloner-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
# Avatars and detector models, each folder with the SOURCE.md (and licence texts) of what
# it holds. The studio's translations are compiled into it (qt_add_translations), so there
# are no .qm files to install.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/ DESTINATION ${FC_INSTALL_RESOURCE_DIR})
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${FC_INSTALL_DOC_DIR})
install(FILES copyright DESTINATION ${FC_INSTALL_DOC_DIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${FC_INSTALL_DOC_DIR}/docs)

# --- desktop integration (the studio only) -----------------------------------------------
if(TARGET facecloner-studio)
  install(FILES ${FC_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES facecloner-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages RENAME facecloner.xml)
  configure_file(${FC_APP_ID}.metainfo.xml.in ${CMAKE_CURRENT_BINARY_DIR}/${FC_APP_ID}.metainfo.xml @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${FC_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
  install(FILES icons/${FC_APP_ID}.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
  foreach(size 16 24 32 48 64 128 256 512)
    install(FILES icons/${size}x${size}/${FC_APP_ID}.png DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
  endforeach()
endif()

# --- man pages and bash completion, generated from the programs' --help --------------------
set(FC_GENERATED_DOCS ${CMAKE_CURRENT_BINARY_DIR}/man/facecloner.1 ${CMAKE_CURRENT_BINARY_DIR}/completion/facecloner)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/man/facecloner.1
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gen-manpage.sh cli $<TARGET_FILE:facecloner> ${PROJECT_VERSION}
          ${CMAKE_CURRENT_BINARY_DIR}/man/facecloner.1
  DEPENDS facecloner ${CMAKE_CURRENT_SOURCE_DIR}/gen-manpage.sh
  COMMENT "man page of facecloner from its --help" VERBATIM)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/completion/facecloner
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gen-completion.sh $<TARGET_FILE:facecloner> ${CMAKE_CURRENT_BINARY_DIR}/completion/facecloner
  DEPENDS facecloner ${CMAKE_CURRENT_SOURCE_DIR}/gen-completion.sh
  COMMENT "bash completion of facecloner from its --help" VERBATIM)
if(TARGET facecloner-studio)
  list(APPEND FC_GENERATED_DOCS ${CMAKE_CURRENT_BINARY_DIR}/man/facecloner-studio.1)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/man/facecloner-studio.1
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gen-manpage.sh studio $<TARGET_FILE:facecloner-studio> ${PROJECT_VERSION}
            ${CMAKE_CURRENT_BINARY_DIR}/man/facecloner-studio.1
    DEPENDS facecloner-studio ${CMAKE_CURRENT_SOURCE_DIR}/gen-manpage.sh
    COMMENT "man page of facecloner-studio from its --help" VERBATIM)
endif()
add_custom_target(fc_man_pages ALL DEPENDS ${FC_GENERATED_DOCS})
install(DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/man/ DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/completion/facecloner DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)

# --- the Debian package (scripts/package.sh runs cpack) ------------------------------------
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME facecloner)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "The Face Cloner Studio developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "rig a 3D avatar and drive it with your own face")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "The Face Cloner Studio developers <facecloner@users.invalid>")
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE ${FC_HOMEPAGE_URL})
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "rig a 3D avatar and drive it with your own face
 Face Cloner Studio clones facial expressions from a camera, a video or an
 image folder onto a 3D avatar: head pose by a cylindrical head model, twelve
 MPEG-4 feature points by optical flow, and Gaussian RBF deformation with one
 width per vertex cluster. The package holds the Qt 6 studio
 (facecloner-studio), the command line (facecloner), the built-in avatars and
 the face detector models.")
# Library dependencies are computed by dpkg-shlibdeps from the binaries; what they load by
# name at run time is added by hand: Qt's xcb platform plugin and OpenCV's Haar cascades
# (`facecloner detect --detector cascade`, the eye cascade).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins, opencv-data")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libgl1-mesa-dri")
include(CPack)
