# Defines the imported target cloudlayer::Erfa: ERFA (Essential Routines for Fundamental
# Astronomy, the BSD-licensed SOFA), used for the sun and moon ephemeris. Debian ships it with a
# pkg-config file only; like cloudlayerGeographicLib.cmake, this small finder gives a target that
# bakes no absolute path into our exported targets, for the build and find_package(cloudlayer).
if(NOT TARGET cloudlayer::Erfa)
  find_library(CLOUDLAYER_ERFA_LIBRARY NAMES erfa)
  find_path(CLOUDLAYER_ERFA_INCLUDE_DIR erfa.h)
  if(NOT CLOUDLAYER_ERFA_LIBRARY OR NOT CLOUDLAYER_ERFA_INCLUDE_DIR)
    message(FATAL_ERROR "ERFA not found (Debian: apt-get install liberfa-dev, "
      "or run scripts/install-deps.sh)")
  endif()
  add_library(cloudlayer::Erfa UNKNOWN IMPORTED)
  set_target_properties(cloudlayer::Erfa PROPERTIES
    IMPORTED_LOCATION "${CLOUDLAYER_ERFA_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${CLOUDLAYER_ERFA_INCLUDE_DIR}")
endif()
