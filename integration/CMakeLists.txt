# cloudlayer_vtk (cloudlayer::vtk): VTK glue — headless render contexts, and (later issues)
# the cloud pass, splat renderer, impostor pool and GPU shading.
add_library(cloudlayer_vtk STATIC
  src/GpuForwardScattering.cxx
  src/ImageIO.cxx
  src/RenderContext.cxx
  src/XDisplayProbe.cxx
  src/vtkCloudlayerHeadlessRenderWindow.cxx
)
add_library(cloudlayer::vtk ALIAS cloudlayer_vtk)
set_target_properties(cloudlayer_vtk PROPERTIES EXPORT_NAME vtk)
target_include_directories(cloudlayer_vtk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Only glvnd is linked (never libOSMesa): EGL and X work on any driver; OSMesa is preloaded by
# a re-exec (RenderContext.cxx). The executable must export the glXGetProcAddress shim.
target_link_libraries(cloudlayer_vtk
  PUBLIC cloudlayer::cloudlayer
    VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2
  PRIVATE VTK::IOImage
    OpenGL::EGL X11::X11 VTK::glew ${CMAKE_DL_LIBS}
    $<BUILD_INTERFACE:cloudlayer_warnings>)
target_link_options(cloudlayer_vtk INTERFACE
  "LINKER:--export-dynamic-symbol=glXGetProcAddressARB"
  "LINKER:--export-dynamic-symbol=glXGetProcAddress")
vtk_module_autoinit(TARGETS cloudlayer_vtk MODULES VTK::RenderingOpenGL2)

install(TARGETS cloudlayer_vtk EXPORT cloudlayerTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/cloudlayer DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h")
