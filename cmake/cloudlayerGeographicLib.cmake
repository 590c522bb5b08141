# Defines the imported target cloudlayer::GeographicLib. Debian 12 ships GeographicLib with a
# Find module only (no package config), and its variables would bake an absolute library path
# into our exported targets; this small finder gives a target instead, for the build and for
# find_package(cloudlayer) alike.
if(NOT TARGET cloudlayer::GeographicLib)
  find_library(CLOUDLAYER_GEOGRAPHICLIB_LIBRARY NAMES GeographicLib)
  find_path(CLOUDLAYER_GEOGRAPHICLIB_INCLUDE_DIR GeographicLib/Config.h)
  if(NOT CLOUDLAYER_GEOGRAPHICLIB_LIBRARY OR NOT CLOUDLAYER_GEOGRAPHICLIB_INCLUDE_DIR)
    message(FATAL_ERROR "GeographicLib not found (Debian: apt-get install libgeographiclib-dev, "
      "or run scripts/install-deps.sh)")
  endif()
  add_library(cloudlayer::GeographicLib UNKNOWN IMPORTED)
  set_target_properties(cloudlayer::GeographicLib PROPERTIES
    IMPORTED_LOCATION "${CLOUDLAYER_GEOGRAPHICLIB_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${CLOUDLAYER_GEOGRAPHICLIB_INCLUDE_DIR}")
endif()
