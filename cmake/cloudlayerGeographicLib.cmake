# The imported target cloudlayer::GeographicLib (geodesy: WGS84, ECEF, local frames).
include("${CMAKE_CURRENT_LIST_DIR}/cloudlayerImportedLibrary.cmake")
cloudlayer_import_library(cloudlayer::GeographicLib GeographicLib GeographicLib/Config.h
  libgeographiclib-dev)
