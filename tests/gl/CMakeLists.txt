# GL tests (label gl): a small VTK scene through EGL and through OSMesa, forced to Mesa's
# software renderer, checked against a stored baseline and against each other.
add_library(gl_test_images STATIC GLTestImages.cxx)
target_link_libraries(gl_test_images PUBLIC cloudlayer::vtk GTest::gtest PRIVATE cloudlayer_warnings)
# Golden images live beside the scene baseline; CLOUDLAYER_UPDATE_GOLDENS=1 rewrites them.
target_compile_definitions(gl_test_images PRIVATE
  CLOUDLAYER_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/baselines")

add_executable(gl_scene_test GLSceneTest.cxx)
target_link_libraries(gl_scene_test PRIVATE cloudlayer::vtk gl_test_images GTest::gtest
  VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2 cloudlayer_warnings)
vtk_module_autoinit(TARGETS gl_scene_test MODULES VTK::RenderingOpenGL2)

add_executable(gl_agree_test GLAgreeTest.cxx)
target_link_libraries(gl_agree_test PRIVATE gl_test_images GTest::gtest cloudlayer_warnings)

set(GL_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${GL_OUT})
set(BASELINE ${PROJECT_SOURCE_DIR}/tests/baselines/gl_scene.png)
foreach(backend egl osmesa)
  add_test(NAME gl_scene_${backend}
    COMMAND gl_scene_test --backend ${backend} --out ${GL_OUT}/gl_scene_${backend}.png
      --baseline ${BASELINE})
  set_tests_properties(gl_scene_${backend} PROPERTIES LABELS gl FIXTURES_SETUP gl_scene_${backend}_image
    ENVIRONMENT "CLOUDLAYER_BACKEND=")
endforeach()
add_test(NAME gl_backends_agree
  COMMAND gl_agree_test ${GL_OUT}/gl_scene_egl.png ${GL_OUT}/gl_scene_osmesa.png)
set_tests_properties(gl_backends_agree PROPERTIES LABELS gl
  FIXTURES_REQUIRED "gl_scene_egl_image;gl_scene_osmesa_image")

# Pass 1 by read-back on the GPU against the CPU path (float and 8-bit targets, paper mode).
add_executable(gpu_forward_scattering_test GpuForwardScatteringTest.cxx)
target_link_libraries(gpu_forward_scattering_test PRIVATE cloudlayer::vtk GTest::gtest VTK::glew
  VTK::RenderingOpenGL2 cloudlayer_warnings)
vtk_module_autoinit(TARGETS gpu_forward_scattering_test MODULES VTK::RenderingOpenGL2)
foreach(backend egl osmesa)
  add_test(NAME gl_gpu_forward_scattering_${backend}
    COMMAND gpu_forward_scattering_test --backend ${backend})
  set_tests_properties(gl_gpu_forward_scattering_${backend} PROPERTIES LABELS gl
    ENVIRONMENT "CLOUDLAYER_BACKEND=")
endforeach()

# The cloud splat pass (vtkCloudSplatPass) against the CPU reference, depth and GL state.
add_executable(gl_cloud_splat_test GLCloudSplatTest.cxx)
target_link_libraries(gl_cloud_splat_test PRIVATE cloudlayer::vtk gl_test_images GTest::gtest
  VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2 VTK::glew cloudlayer_warnings)
vtk_module_autoinit(TARGETS gl_cloud_splat_test MODULES VTK::RenderingOpenGL2)
foreach(backend egl osmesa)
  add_test(NAME gl_cloud_splat_${backend}
    COMMAND gl_cloud_splat_test --backend ${backend} --out ${GL_OUT}/cloud_splat_${backend})
  set_tests_properties(gl_cloud_splat_${backend} PROPERTIES LABELS gl ENVIRONMENT "CLOUDLAYER_BACKEND=")
endforeach()

# The sky behind the scene (SkyBackground: SkyDome's cube map through vtkSkybox).
add_executable(gl_sky_background_test GLSkyBackgroundTest.cxx)
target_link_libraries(gl_sky_background_test PRIVATE cloudlayer::vtk gl_test_images GTest::gtest
  VTK::RenderingCore VTK::RenderingOpenGL2 cloudlayer_warnings)
vtk_module_autoinit(TARGETS gl_sky_background_test MODULES VTK::RenderingOpenGL2)
foreach(backend egl osmesa)
  add_test(NAME gl_sky_background_${backend}
    COMMAND gl_sky_background_test --backend ${backend})
  set_tests_properties(gl_sky_background_${backend} PROPERTIES LABELS gl ENVIRONMENT "CLOUDLAYER_BACKEND=")
endforeach()

# The cloud layer pass (vtkCloudLayerPass): impostors against splats, keep / regenerate, budget
# and pool, GL state, the fly-through switch, depth.
add_executable(gl_cloud_layer_test GLCloudLayerTest.cxx)
target_link_libraries(gl_cloud_layer_test PRIVATE cloudlayer::vtk gl_test_images GTest::gtest
  VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2 VTK::glew cloudlayer_warnings)
vtk_module_autoinit(TARGETS gl_cloud_layer_test MODULES VTK::RenderingOpenGL2)
foreach(backend egl osmesa)
  add_test(NAME gl_cloud_layer_${backend}
    COMMAND gl_cloud_layer_test --backend ${backend} --out ${GL_OUT}/cloud_layer_${backend}
      --gtest_filter=-CloudLayerPassSlow.*)
  set_tests_properties(gl_cloud_layer_${backend} PROPERTIES LABELS gl ENVIRONMENT "CLOUDLAYER_BACKEND=")
  # 5,000 frames: no growth in GL textures or memory (slow tier).
  add_test(NAME gl_cloud_layer_soak_${backend}
    COMMAND gl_cloud_layer_test --backend ${backend} --gtest_filter=CloudLayerPassSlow.*)
  set_tests_properties(gl_cloud_layer_soak_${backend} PROPERTIES LABELS "gl;slow"
    ENVIRONMENT "CLOUDLAYER_BACKEND=")
endforeach()

# Not a test: figures for vtkCloudLayerPass (frame time impostors vs splats, PSNR, captures).
add_executable(cloud_layer_measure CloudLayerMeasure.cxx)
target_link_libraries(cloud_layer_measure PRIVATE cloudlayer::vtk VTK::RenderingCore
  VTK::RenderingOpenGL2 cloudlayer_warnings)
vtk_module_autoinit(TARGETS cloud_layer_measure MODULES VTK::RenderingOpenGL2)

# Issue #8 part 3: the effect plan's decisions as zero / non-zero counters of vtkCloudLayerPass.
add_executable(gl_cloud_layer_effects_test GLCloudLayerEffectsTest.cxx)
target_link_libraries(gl_cloud_layer_effects_test PRIVATE cloudlayer::vtk gl_test_images
  GTest::gtest VTK::RenderingCore VTK::RenderingOpenGL2 cloudlayer_warnings)
vtk_module_autoinit(TARGETS gl_cloud_layer_effects_test MODULES VTK::RenderingOpenGL2)
foreach(backend egl osmesa)
  add_test(NAME gl_cloud_layer_effects_${backend}
    COMMAND gl_cloud_layer_effects_test --backend ${backend})
  set_tests_properties(gl_cloud_layer_effects_${backend} PROPERTIES LABELS gl
    ENVIRONMENT "CLOUDLAYER_BACKEND=")
endforeach()

# Issue #7 item 6: depth partitions (vtkDepthPartitionPass) order clouds 100 km away against
# terrain with a 1 m near plane; a golden of clouds over terrain.
add_executable(gl_depth_partition_test GLDepthPartitionTest.cxx)
target_link_libraries(gl_depth_partition_test PRIVATE cloudlayer::vtk gl_test_images
  GTest::gtest VTK::FiltersCore VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2
  cloudlayer_warnings)
vtk_module_autoinit(TARGETS gl_depth_partition_test MODULES VTK::RenderingOpenGL2)
foreach(backend egl osmesa)
  add_test(NAME gl_depth_partition_${backend}
    COMMAND gl_depth_partition_test --backend ${backend} --out ${GL_OUT}/depth_partition_${backend})
  set_tests_properties(gl_depth_partition_${backend} PROPERTIES LABELS gl
    ENVIRONMENT "CLOUDLAYER_BACKEND=")
endforeach()

# Issue #7 item 2: soft depth against terrain (SoftDepth.h in the cloud shaders).
add_executable(gl_soft_depth_test GLSoftDepthTest.cxx)
target_link_libraries(gl_soft_depth_test PRIVATE cloudlayer::vtk gl_test_images
  GTest::gtest VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2 cloudlayer_warnings)
vtk_module_autoinit(TARGETS gl_soft_depth_test MODULES VTK::RenderingOpenGL2)
foreach(backend egl osmesa)
  add_test(NAME gl_soft_depth_${backend}
    COMMAND gl_soft_depth_test --backend ${backend} --out ${GL_OUT}/soft_depth_${backend})
  set_tests_properties(gl_soft_depth_${backend} PROPERTIES LABELS gl
    ENVIRONMENT "CLOUDLAYER_BACKEND=")
endforeach()

# Split impostors (issue #7 item 4): an aircraft inside, behind and in front of an impostor cloud.
add_executable(gl_split_impostors_test GLSplitImpostorsTest.cxx)
target_link_libraries(gl_split_impostors_test PRIVATE cloudlayer::vtk gl_test_images GTest::gtest
  VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2 VTK::glew cloudlayer_warnings)
vtk_module_autoinit(TARGETS gl_split_impostors_test MODULES VTK::RenderingOpenGL2)
foreach(backend egl osmesa)
  add_test(NAME gl_split_impostors_${backend}
    COMMAND gl_split_impostors_test --backend ${backend} --out ${GL_OUT}/split_impostors_${backend})
  set_tests_properties(gl_split_impostors_${backend} PROPERTIES LABELS gl
    ENVIRONMENT "CLOUDLAYER_BACKEND=")
endforeach()

# Sheets in the cloud layer pass (AddSheet): tiles switching tile by tile, the in-cloud fog at
# the layer's visibility, goldens inside and above a stratus layer.
add_executable(gl_cloud_sheet_test GLCloudSheetTest.cxx)
target_link_libraries(gl_cloud_sheet_test PRIVATE cloudlayer::vtk gl_test_images GTest::gtest
  VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2 cloudlayer_warnings)
vtk_module_autoinit(TARGETS gl_cloud_sheet_test MODULES VTK::RenderingOpenGL2)
foreach(backend egl osmesa)
  add_test(NAME gl_cloud_sheet_${backend}
    COMMAND gl_cloud_sheet_test --backend ${backend} --out ${GL_OUT}/cloud_sheet_${backend})
  set_tests_properties(gl_cloud_sheet_${backend} PROPERTIES LABELS gl ENVIRONMENT "CLOUDLAYER_BACKEND=")
endforeach()

# The cloud pass's far field (issue #7 item 5): golden, agreement with per-cloud impostors and
# splats, sector captures on the first frame and none for a static eye.
add_executable(gl_far_field_test GLFarFieldTest.cxx)
target_link_libraries(gl_far_field_test PRIVATE cloudlayer::vtk gl_test_images GTest::gtest
  VTK::RenderingCore VTK::RenderingOpenGL2 cloudlayer_warnings)
vtk_module_autoinit(TARGETS gl_far_field_test MODULES VTK::RenderingOpenGL2)
foreach(backend egl osmesa)
  add_test(NAME gl_far_field_${backend}
    COMMAND gl_far_field_test --backend ${backend} --out ${GL_OUT}/far_field_${backend})
  set_tests_properties(gl_far_field_${backend} PROPERTIES LABELS gl ENVIRONMENT "CLOUDLAYER_BACKEND=")
endforeach()
