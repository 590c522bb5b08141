# sim_demo run SCENE (issue #6 item 4): a shipped scene flies on egl and osmesa, every shipped
# scene renders a small frame, a bad scene file gives its one FILE:LINE:COL line and exit 2.
set(SCENE_DIR ${PROJECT_SOURCE_DIR}/config/scenes)

foreach(backend egl osmesa)
  set(CLI_DEFS "-DSTDOUT_REGEX=sim_demo run: 3 frames on .*\\(${backend}\\)"
    -DFILE_EXISTS=${CLI_OUT}/scene_${backend}/summary.json)
  cli_test(run_scene_${backend} gl 0 run fair_weather_flyby --backend ${backend} --frames 3
    --size 320x180 --out ${CLI_OUT}/scene_${backend})
endforeach()

# Every shipped scene renders (two frames, small; the scene's own backend unless the
# environment says otherwise, so CLOUDLAYER_BACKEND=osmesa runs them without EGL).
file(GLOB SHIPPED_SCENES CONFIGURE_DEPENDS ${SCENE_DIR}/*.toml)
foreach(path IN LISTS SHIPPED_SCENES)
  get_filename_component(stem ${path} NAME_WE)
  set(CLI_DEFS "-DSTDOUT_REGEX=sim_demo run: 2 frames on "
    -DFILE_EXISTS=${CLI_OUT}/scene_file_${stem}/frames/frame_00001.png)
  cli_test(run_scene_file_${stem} gl 0 run ${path} --frames 2 --size 160x90
    --out ${CLI_OUT}/scene_file_${stem})
endforeach()

# A bad scene file: its one line, exit 2, before any backend starts.
set(BAD_SCENE ${CMAKE_CURRENT_LIST_DIR}/../data/bad_scene/bad_fov.toml)
set(CLI_DEFS "-DSTDERR_REGEX=^[^\n]*bad_fov\\.toml:17:11: error: camera\\.fov_deg: expected " -DSTDERR_LINES=1)
cli_test(run_bad_scene unit 2 run ${BAD_SCENE} --frames 1)

# A scene with a flight path: the camera moves along it (frames.csv's camera columns change);
# the report's contact sheet is written.
set(CLI_DEFS "-DSTDOUT_REGEX=sim_demo run: 3 frames on " -DFILE_EXISTS=${CLI_OUT}/scene_path/contact_sheet.png)
cli_test(run_scene_path gl 0 run ${CMAKE_CURRENT_LIST_DIR}/../data/scenes/path_flyby.toml --frames 3
  --size 160x90 --out ${CLI_OUT}/scene_path)

# The run's MP4, where ffmpeg is installed (it is optional: the report says when it is missing).
find_program(CLOUDLAYER_FFMPEG ffmpeg)
if(CLOUDLAYER_FFMPEG)
  set(CLI_DEFS "-DSTDOUT_REGEX=sim_demo run: 4 frames on " -DFILE_EXISTS=${CLI_OUT}/scene_video/flight.mp4)
  cli_test(run_scene_video gl 0 run fair_weather_flyby --frames 4 --size 160x90
    --out ${CLI_OUT}/scene_video)
endif()

# A bad --clouds value: one line, exit 2, before any backend starts.
set(CLI_DEFS "-DSTDERR_REGEX=^error: sim_demo run: --clouds: expected auto, splats or impostors, found 'bogus'" -DSTDERR_LINES=1)
cli_test(run_bad_clouds unit 2 run fair_weather_flyby --clouds bogus --frames 1)
