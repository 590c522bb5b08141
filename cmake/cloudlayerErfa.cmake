# The imported target cloudlayer::Erfa: ERFA (Essential Routines for Fundamental Astronomy, the
# BSD-licensed SOFA), used for the sun and moon ephemeris.
include("${CMAKE_CURRENT_LIST_DIR}/cloudlayerImportedLibrary.cmake")
cloudlayer_import_library(cloudlayer::Erfa erfa erfa.h liberfa-dev)
