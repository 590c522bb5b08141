# cloudlayer_vtk (cloudlayer::vtk): VTK glue — headless render contexts, and (later issues)
# the cloud pass, splat renderer, impostor pool and GPU shading.
add_library(cloudlayer_vtk STATIC
  src/GpuForwardScattering.cxx
  src/ImageIO.cxx
  src/RenderContext.cxx
  src/SkyBackground.cxx
  src/XDisplayProbe.cxx
  src/vtkCloudlayerHeadlessRenderWindow.cxx
  src/vtkCloudSplatPass.cxx
  src/vtkCloudLayerPass.cxx
  src/SplatDrawer.cxx
  src/PassState.cxx
  src/vtkDepthPartitionPass.cxx
  src/SoftDepthTexture.cxx
  src/SplitImpostors.cxx
  src/SheetFog.cxx
  src/FarFieldDrawer.cxx
)
add_library(cloudlayer::vtk ALIAS cloudlayer_vtk)

# Shaders live in glsl/ as files and are embedded at build time (a generated header each).
set(CLOUDLAYER_EMBED ${PROJECT_SOURCE_DIR}/sim_demo/embed_text.cmake)
set(CLOUDLAYER_VTK_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(CLOUD_SPLAT_SHADERS)
foreach(shader IN ITEMS VS FS)
  set(source ${CMAKE_CURRENT_SOURCE_DIR}/glsl/vtkCloudSplat${shader}.glsl)
  set(header ${CLOUDLAYER_VTK_GENERATED}/CloudSplat${shader}.h)
  add_custom_command(OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${source} -DOUTPUT=${header} -DNAME=CLOUD_SPLAT_${shader}
      -P ${CLOUDLAYER_EMBED}
    DEPENDS ${source} ${CLOUDLAYER_EMBED}
    COMMENT "Embedding vtkCloudSplat${shader}.glsl")
  list(APPEND CLOUD_SPLAT_SHADERS ${header})
endforeach()
foreach(shader IN ITEMS VS FS)
  set(source ${CMAKE_CURRENT_SOURCE_DIR}/glsl/vtkCloudImpostor${shader}.glsl)
  set(header ${CLOUDLAYER_VTK_GENERATED}/CloudImpostor${shader}.h)
  add_custom_command(OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${source} -DOUTPUT=${header} -DNAME=CLOUD_IMPOSTOR_${shader}
      -P ${CLOUDLAYER_EMBED}
    DEPENDS ${source} ${CLOUDLAYER_EMBED}
    COMMENT "Embedding vtkCloudImpostor${shader}.glsl")
  list(APPEND CLOUD_SPLAT_SHADERS ${header})
endforeach()
# The sheets' in-cloud fog (SheetFog.cxx).
add_custom_command(OUTPUT ${CLOUDLAYER_VTK_GENERATED}/CloudSheetFogFS.h
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/glsl/vtkCloudSheetFogFS.glsl
    -DOUTPUT=${CLOUDLAYER_VTK_GENERATED}/CloudSheetFogFS.h -DNAME=CLOUD_SHEET_FOG_FS
    -P ${CLOUDLAYER_EMBED}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/glsl/vtkCloudSheetFogFS.glsl ${CLOUDLAYER_EMBED}
  COMMENT "Embedding vtkCloudSheetFogFS.glsl")
list(APPEND CLOUD_SPLAT_SHADERS ${CLOUDLAYER_VTK_GENERATED}/CloudSheetFogFS.h)
# The soft depth's functions, shared by the splat and impostor fragment shaders (withSoftDepth).
add_custom_command(OUTPUT ${CLOUDLAYER_VTK_GENERATED}/CloudSoftDepth.h
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/glsl/vtkCloudSoftDepth.glsl
    -DOUTPUT=${CLOUDLAYER_VTK_GENERATED}/CloudSoftDepth.h -DNAME=CLOUD_SOFT_DEPTH_GLSL
    -P ${CLOUDLAYER_EMBED}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/glsl/vtkCloudSoftDepth.glsl ${CLOUDLAYER_EMBED}
  COMMENT "Embedding vtkCloudSoftDepth.glsl")
list(APPEND CLOUD_SPLAT_SHADERS ${CLOUDLAYER_VTK_GENERATED}/CloudSoftDepth.h)
target_sources(cloudlayer_vtk PRIVATE ${CLOUD_SPLAT_SHADERS})
target_include_directories(cloudlayer_vtk PRIVATE ${CLOUDLAYER_VTK_GENERATED})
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
