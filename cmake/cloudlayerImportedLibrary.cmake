# cloudlayer_import_library(TARGET LIBRARY HEADER PACKAGE)
# Defines the imported target TARGET for a system library found by its name and one of its
# headers. Debian ships GeographicLib with a Find module only and ERFA with a pkg-config file
# only; their variables would bake absolute paths into our exported targets, so the build and
# find_package(cloudlayer) both make targets this way instead. PACKAGE names the Debian package
# in the error message.
function(cloudlayer_import_library target library header package)
  if(TARGET ${target})
    return()
  endif()
  string(MAKE_C_IDENTIFIER "${target}" id)
  string(TOUPPER "${id}" id)
  find_library(${id}_LIBRARY NAMES ${library})
  find_path(${id}_INCLUDE_DIR ${header})
  if(NOT ${id}_LIBRARY OR NOT ${id}_INCLUDE_DIR)
    message(FATAL_ERROR "${library} not found (Debian: apt-get install ${package}, "
      "or run scripts/install-deps.sh)")
  endif()
  add_library(${target} UNKNOWN IMPORTED)
  set_target_properties(${target} PROPERTIES
    IMPORTED_LOCATION "${${id}_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${${id}_INCLUDE_DIR}")
endfunction()
