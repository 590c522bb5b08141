# sim_demo's command line: exit codes, one-line errors, backends, the smoke benchmark.
set(EXPECT ${CMAKE_CURRENT_LIST_DIR}/expect.cmake)
set(CLI_OUT ${CMAKE_CURRENT_BINARY_DIR}/cli_out)

# cli_test(NAME LABELS RC [ARGS...] ) with extra -D settings in CLI_DEFS (a list).
function(cli_test name labels rc)
  string(REPLACE ";" "|" command "$<TARGET_FILE:sim_demo>;${ARGN}")
  add_test(NAME cli_${name}
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${command}" -DEXPECT_RC=${rc} ${CLI_DEFS} -P ${EXPECT})
  set_tests_properties(cli_${name} PROPERTIES LABELS "${labels}")
endfunction()

set(CLI_DEFS "-DSTDOUT_REGEX=^sim_demo \\(cloudlayer\\) [0-9]+\\.[0-9]+\\.[0-9]+")
cli_test(version unit 0 --version)
foreach(command run bench shade sun weather explain accuracy view)
  set(CLI_DEFS "-DSTDOUT_REGEX=usage: sim_demo ${command}")
  cli_test(help_${command} unit 0 ${command} --help)
endforeach()

set(CLI_DEFS "-DSTDERR_REGEX=^error: sim_demo: unknown command 'rnu' \\(did you mean 'run'\\?\\)" -DSTDERR_LINES=1)
cli_test(unknown_command unit 2 rnu)
set(CLI_DEFS "-DSTDERR_REGEX=^error: sim_demo run: unknown option '--frams' \\(did you mean '--frames'\\?\\)" -DSTDERR_LINES=1)
cli_test(unknown_option unit 2 run --frams 3)
set(CLI_DEFS "-DSTDERR_REGEX=^error: sim_demo run: --frames: expected an integer in \\[1, 100000\\], found 'abc'" -DSTDERR_LINES=1)
cli_test(bad_integer unit 2 run --frames abc)
set(CLI_DEFS "-DSTDERR_REGEX=^error: sim_demo run: --size: expected WIDTHxHEIGHT" -DSTDERR_LINES=1)
cli_test(bad_size unit 2 run --size 640by480)
set(CLI_DEFS "-DSTDERR_REGEX=^error: sim_demo bench: --suite: expected smoke or standard, found 'huge'" -DSTDERR_LINES=1)
cli_test(bad_suite unit 2 bench --suite huge)
set(CLI_DEFS "-DSTDERR_REGEX=^error: scene 'no_such_scene': no such file \\(looked for config/scenes/no_such_scene.toml\\)" -DSTDERR_LINES=1)
cli_test(missing_scene unit 2 run no_such_scene)
# sim_demo accuracy (issue #8 part 1): bad options give one line and exit 2.
set(CLI_DEFS "-DSTDERR_REGEX=^error: sim_demo accuracy: unknown option '--quik' \\(did you mean '--quick'\\?\\)" -DSTDERR_LINES=1)
cli_test(accuracy_unknown_option unit 2 accuracy --quik)
set(CLI_DEFS "-DSTDERR_REGEX=^error: sim_demo accuracy: " -DSTDERR_LINES=1)
cli_test(accuracy_positional unit 2 accuracy extra)
set(CLI_DEFS "-DSTDERR_REGEX=^error: sim_demo accuracy: --out: expected DIR" -DSTDERR_LINES=1)
cli_test(accuracy_missing_value unit 2 accuracy --out)

# Backend selection (CONTRACTS.md §2): unknown names exit 2, a backend that cannot start exits 1.
set(CLI_DEFS "-DSTDERR_REGEX=^error: unknown backend 'vulkan' from --backend: expected one of egl, osmesa, x, auto" -DSTDERR_LINES=1)
cli_test(unknown_backend_flag unit 2 run --backend vulkan --frames 1)
set(CLI_DEFS "-DSTDERR_REGEX=^error: unknown backend 'metal' from CLOUDLAYER_BACKEND" -DSTDERR_LINES=1 -DENV=CLOUDLAYER_BACKEND=metal)
cli_test(unknown_backend_env unit 2 run --frames 1)
# The flag wins over the environment: a good flag with a bad environment value runs.
set(CLI_DEFS -DENV=CLOUDLAYER_BACKEND=metal "-DSTDOUT_REGEX=\\(egl\\)")
cli_test(flag_beats_env gl 0 run --backend egl --frames 2 --size 64x64 --out ${CLI_OUT}/flag_beats_env)
set(CLI_DEFS "-DSTDERR_REGEX=^error: backend x: DISPLAY is not set" -DSTDERR_LINES=1 -DUNSET_ENV=DISPLAY)
cli_test(x_without_display gl 1 run --backend x --frames 1)
set(CLI_DEFS "-DSTDERR_REGEX=^error: backend egl: " -DSTDERR_LINES=1
  -DENV=__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json)
cli_test(egl_unavailable gl 1 run --backend egl --frames 1 --size 64x64 --out ${CLI_OUT}/egl_unavailable)
# auto falls back to OSMesa when EGL cannot start.
set(CLI_DEFS -DENV=__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json "-DSTDOUT_REGEX=\\(osmesa\\)")
cli_test(auto_falls_back_to_osmesa gl 0 run --frames 2 --size 64x64 --out ${CLI_OUT}/auto_fallback)
foreach(backend egl osmesa)
  set(CLI_DEFS "-DSTDOUT_REGEX=\\(${backend}\\)" -DFILE_EXISTS=${CLI_OUT}/run_${backend}/report.md)
  cli_test(run_${backend} gl 0 run --backend ${backend} --frames 12 --size 160x90 --frame-every 6
    --out ${CLI_OUT}/run_${backend})
endforeach()
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME cli_run_x_under_xvfb
    COMMAND ${CMAKE_CURRENT_LIST_DIR}/xvfb_run.sh $<TARGET_FILE:sim_demo> run --backend x --frames 3 --size 160x90
      --out ${CLI_OUT}/run_x)
  set_tests_properties(cli_run_x_under_xvfb PROPERTIES LABELS gl PASS_REGULAR_EXPRESSION "\\(x\\)"
    RESOURCE_LOCK xvfb)
  add_test(NAME cli_view_under_xvfb
    COMMAND ${CMAKE_CURRENT_LIST_DIR}/xvfb_run.sh $<TARGET_FILE:sim_demo> view --frames 5
      --size 160x90 --particles 50 --max-clouds 4)
  set_tests_properties(cli_view_under_xvfb PROPERTIES LABELS gl
    PASS_REGULAR_EXPRESSION "sim_demo view: .*, 5 frames" RESOURCE_LOCK xvfb)
endif()
set(CLI_DEFS "-DSTDERR_REGEX=^error: sim_demo view: --backend egl: expected x" -DSTDERR_LINES=1)
cli_test(view_needs_x unit 2 view --backend egl)
set(CLI_DEFS "-DSTDERR_REGEX=^error: sim_demo view: CLOUDLAYER_BACKEND osmesa: expected x" -DSTDERR_LINES=1
  -DENV=CLOUDLAYER_BACKEND=osmesa)
cli_test(view_needs_x_env unit 2 view)
# sim_demo view: bad input is checked before any window (exit 2), no display is one line (exit 1).
set(CLI_DEFS "-DSTDERR_REGEX=^error: sim_demo view: no X display \\(DISPLAY is not set\\)" -DSTDERR_LINES=1
  -DUNSET_ENV=DISPLAY)
cli_test(view_without_display unit 1 view --frames 1)
set(CLI_DEFS "-DSTDERR_REGEX=^error: scene 'no_such_scene': no such file" -DSTDERR_LINES=1 -DUNSET_ENV=DISPLAY)
cli_test(view_missing_scene unit 2 view no_such_scene)
set(CLI_DEFS "-DSTDERR_REGEX=^error: sim_demo view: --keys: item 2 'x:3': expected a key of the key map" -DSTDERR_LINES=1 -DUNSET_ENV=DISPLAY)
cli_test(view_bad_keys unit 2 view --keys w:2,x:3)
set(CLI_DEFS "-DSTDOUT_REGEX=W +fly forward.*Up +nose down.*\\[ +time of day -30 min")
cli_test(view_help_key_map unit 0 view --help)
# Screenshots under Xvfb (skipped, exit 77, where xvfb-run is missing): clouds in them, and the
# counters key changes the image.
add_executable(cloudlayer_image_check ${CMAKE_CURRENT_LIST_DIR}/image_check.cxx)
target_link_libraries(cloudlayer_image_check PRIVATE cloudlayer::vtk cloudlayer_warnings)
add_test(NAME cli_view_screenshots
  COMMAND ${CMAKE_CURRENT_LIST_DIR}/view_screenshots.sh $<TARGET_FILE:sim_demo>
    $<TARGET_FILE:cloudlayer_image_check> ${CLI_OUT}/view_screenshots)
set_tests_properties(cli_view_screenshots PROPERTIES LABELS "gl;xvfb" SKIP_RETURN_CODE 77
  RESOURCE_LOCK xvfb TIMEOUT 120)
# Real X events (keys and a mouse drag, XSendEvent) through VTK's interactor to the key map.
add_executable(cloudlayer_x_send_input ${CMAKE_CURRENT_LIST_DIR}/x_send_input.cxx)
target_link_libraries(cloudlayer_x_send_input PRIVATE X11::X11 cloudlayer_warnings)
add_test(NAME cli_view_x_events
  COMMAND ${CMAKE_CURRENT_LIST_DIR}/view_x_events.sh $<TARGET_FILE:sim_demo>
    $<TARGET_FILE:cloudlayer_x_send_input> ${CLI_OUT}/view_x_events)
set_tests_properties(cli_view_x_events PROPERTIES LABELS "gl;xvfb" SKIP_RETURN_CODE 77
  RESOURCE_LOCK xvfb TIMEOUT 90)

# The smoke benchmark is part of the tests: it runs, and bench.json has the keys of §6.
add_test(NAME bench_smoke
  COMMAND $<TARGET_FILE:sim_demo> bench --suite smoke --out ${CLI_OUT}/bench_smoke)
set_tests_properties(bench_smoke PROPERTIES LABELS gl FIXTURES_SETUP bench_smoke_json TIMEOUT 120)
find_program(DEBIAN_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT DEBIAN_PYTHON3)
  find_program(DEBIAN_PYTHON3 NAMES python3 REQUIRED)
endif()
add_test(NAME bench_smoke_json_keys
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_LIST_DIR}/check_bench_json.py
    ${CLI_OUT}/bench_smoke/bench.json smoke)
set_tests_properties(bench_smoke_json_keys PROPERTIES LABELS gl FIXTURES_REQUIRED bench_smoke_json)

# The accuracy study's reduced set (seconds) runs, and accuracy.json has the keys of issue #8:
# setting, value, ms, rel_rmse or psnr_db, pareto (checked against the definition), a front point
# per group.
add_test(NAME accuracy_quick
  COMMAND $<TARGET_FILE:sim_demo> accuracy --quick --out ${CLI_OUT}/accuracy_quick)
set_tests_properties(accuracy_quick PROPERTIES LABELS gl FIXTURES_SETUP accuracy_quick_json TIMEOUT 120)
add_test(NAME accuracy_quick_json_keys
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_LIST_DIR}/check_accuracy_json.py
    ${CLI_OUT}/accuracy_quick/accuracy.json)
set_tests_properties(accuracy_quick_json_keys PROPERTIES LABELS gl FIXTURES_REQUIRED accuracy_quick_json)
# Without a GL context the study still runs; the GPU rows are listed as not measured, with why.
set(CLI_DEFS "-DSTDOUT_REGEX=GPU read-back rows skipped \\(no GL context: backend x: DISPLAY is not set"
  -DFILE_EXISTS=${CLI_OUT}/accuracy_no_gl/report.md -DUNSET_ENV=DISPLAY)
cli_test(accuracy_no_gl unit 0 accuracy --quick --backend x --out ${CLI_OUT}/accuracy_no_gl)
# ... and its accuracy.json passes the same checks: the cloud pass groups say why in "missing".
set_tests_properties(cli_accuracy_no_gl PROPERTIES FIXTURES_SETUP accuracy_no_gl_json)
add_test(NAME accuracy_no_gl_json_keys
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_LIST_DIR}/check_accuracy_json.py
    ${CLI_OUT}/accuracy_no_gl/accuracy.json)
set_tests_properties(accuracy_no_gl_json_keys PROPERTIES LABELS unit
  FIXTURES_REQUIRED accuracy_no_gl_json)

# sim_demo sun (CONTRACTS.md §5): the JSON keys in order on SPA's example (its values to SPA's
# 0.001 degrees), the defaults, a pole; bad input gives one line and exit 2.
set(SUN_ARGS sun --lat 39.742476 --lon -105.1786 --alt 1830.14 --utc 2003-10-17T19:30:30Z)
set(CLI_DEFS "-DSTDOUT_REGEX=^{[^\"]*\"azimuth_deg\": 194\\.340[0-9]*,[^\"]*\"elevation_deg\": 39\\.872[0-9]*,[^\"]*\"apparent_elevation_deg\": 39\\.888[0-9]*,[^\"]*\"enu\": \\[[^]]*\\],[^\"]*\"moon\": {[^\"]*\"azimuth_deg\": [0-9.]+,[^\"]*\"elevation_deg\": [-0-9.]+,[^\"]*\"apparent_elevation_deg\": [-0-9.]+,[^\"]*\"enu\": \\[[^]]*\\],[^\"]*\"illuminated_fraction\": 0\\.[0-9]+[^\"]*}")
cli_test(sun_json unit 0 ${SUN_ARGS} --delta-t 67 --pressure-hpa 820 --temperature-c 11)
set(CLI_DEFS "-DSTDOUT_REGEX=\"delta_t_s\": 64\\.184,.*\"pressure_hpa\": 81[0-9]\\.")
cli_test(sun_defaults unit 0 ${SUN_ARGS})
set(CLI_DEFS "-DSTDOUT_REGEX=\"elevation_deg\": 23\\.43[0-9]*,.*\"illuminated_fraction\"")
cli_test(sun_north_pole unit 0 sun --lat 90 --lon -180 --alt 0 --utc 2024-06-20T20:51:00.250Z)

# sun_bad(NAME STDERR_REGEX ARGS...): exit 2, one line `error: sim_demo sun: ...`.
function(sun_bad name regex)
  set(CLI_DEFS "-DSTDERR_REGEX=^error: sim_demo sun: ${regex}" -DSTDERR_LINES=1)
  cli_test(sun_${name} unit 2 sun ${ARGN})
endfunction()
set(SUN_TIME --utc 2024-01-01T00:00:00Z)
set(SUN_UTC_EXPECTED "--utc: expected an ISO 8601 UTC time YYYY-MM-DDTHH:MM:SS\\[\\.fff\\]Z, found")
sun_bad(lat_range "--lat: expected a number in \\[-90, 90\\], found '91'"
  --lat 91 --lon 0 --alt 0 ${SUN_TIME})
sun_bad(lon_range "--lon: expected a number in \\[-180, 180\\], found '200'"
  --lat 0 --lon 200 --alt 0 ${SUN_TIME})
sun_bad(not_a_number "--alt: expected a number in \\[-2000, 50000\\], found '12m'"
  --lat 0 --lon 0 --alt 12m ${SUN_TIME})
sun_bad(nan "--lat: expected a number in \\[-90, 90\\], found 'nan'"
  --lat nan --lon 0 --alt 0 ${SUN_TIME})
sun_bad(missing_lat "--lat: expected a number in \\[-90, 90\\], found nothing \\(--lat is required\\)"
  --lon 0 --alt 0 ${SUN_TIME})
sun_bad(missing_utc "${SUN_UTC_EXPECTED} nothing \\(--utc is required\\)" --lat 0 --lon 0 --alt 0)
sun_bad(missing_value "--utc: expected TIME, found the end of the command line"
  --lat 0 --lon 0 --alt 0 --utc)
sun_bad(malformed_time "${SUN_UTC_EXPECTED} '2024-01-01T00:00:00' \\(the time must end in Z"
  --lat 0 --lon 0 --alt 0 --utc 2024-01-01T00:00:00)
sun_bad(garbage_time "${SUN_UTC_EXPECTED} 'tomorrow'" --lat 0 --lon 0 --alt 0 --utc tomorrow)
sun_bad(month_13 "${SUN_UTC_EXPECTED} '2024-13-01T00:00:00Z' \\(month 13 is not in \\[1, 12\\]\\)"
  --lat 0 --lon 0 --alt 0 --utc 2024-13-01T00:00:00Z)
sun_bad(feb_30 "${SUN_UTC_EXPECTED} .*\\(day 30 is not in \\[1, 29\\] for 2024-02\\)"
  --lat 0 --lon 0 --alt 0 --utc 2024-02-30T00:00:00Z)
sun_bad(hour_25 "${SUN_UTC_EXPECTED} .*\\(hour 25 is not in \\[0, 23\\]\\)"
  --lat 0 --lon 0 --alt 0 --utc 2024-01-01T25:00:00Z)
sun_bad(year_range "${SUN_UTC_EXPECTED} .*\\(year 2300 is not in \\[1800, 2200\\]\\)"
  --lat 0 --lon 0 --alt 0 --utc 2300-01-01T00:00:00Z)
sun_bad(delta_t_range "--delta-t: expected a number in \\[-100, 1000\\], found '5000'"
  --lat 0 --lon 0 --alt 0 ${SUN_TIME} --delta-t 5000)
sun_bad(unknown_option "unknown option '--latitude'"
  --latitude 0 --lon 0 --alt 0 ${SUN_TIME})

# sim_demo shade (CONTRACTS.md §9): what exists so far, and its bad input.
# shade opens a GL context for the GPU read-back shadings (splats_gl_u8, splats_gl_f32): label gl.
set(CLI_DEFS "-DSTDOUT_REGEX=sim_demo shade: [0-9]+ particles.*montecarlo 4 spp.*splats_gl_u8 .*rel_rmse.*splats_gl_f32 .*rel_rmse"
  -DFILE_EXISTS=${CLI_OUT}/shade_type/montecarlo.pfm)
cli_test(shade_type gl 0 shade --type cumulus_humilis --seed 3 --size 64 --spp 4 --out ${CLI_OUT}/shade_type)
set(CLI_DEFS "-DSTDOUT_REGEX=Monte Carlo reference: skipped \\(--spp 0\\)")
cli_test(shade_no_montecarlo gl 0 shade --type cumulus_humilis --seed 3 --size 32 --spp 0 --out ${CLI_OUT}/shade_no_mc)
set(CLI_DEFS "-DSTDOUT_REGEX=sim_demo shade: [0-9]+ particles" -DFILE_EXISTS=${CLI_OUT}/shade_csv/shade.json)
cli_test(shade_csv gl 0 shade --particles ${CMAKE_CURRENT_LIST_DIR}/../data/particles/three.csv --size 32
  --sun-elev 10 --sun-az 200 --phase hg:0.85 --out ${CLI_OUT}/shade_csv)
# No GL context (X without a display, nothing opened): the CPU renderings still come out, the GL
# ones are listed as missing with the reason.
set(CLI_DEFS "-DSTDOUT_REGEX=GL read-back shadings skipped \\(no GL context: backend x: DISPLAY is not set"
  -DFILE_EXISTS=${CLI_OUT}/shade_no_gl/splats_cpu.pfm -DUNSET_ENV=DISPLAY)
cli_test(shade_no_gl unit 0 shade --particles ${CMAKE_CURRENT_LIST_DIR}/../data/particles/three.csv --size 16
  --backend x --out ${CLI_OUT}/shade_no_gl)
# --multiple-scattering adds splats_cpu_ms (the eye pass with the octaves, EyeScattering.h).
set(CLI_DEFS "-DSTDOUT_REGEX=splats_cpu_ms [0-9.]+ ms, rel_rmse against montecarlo [0-9.]+"
  -DFILE_EXISTS=${CLI_OUT}/shade_ms/splats_cpu_ms.pfm -DUNSET_ENV=DISPLAY)
cli_test(shade_multiple_scattering unit 0 shade --particles ${CMAKE_CURRENT_LIST_DIR}/../data/particles/three.csv
  --size 16 --spp 4 --backend x --multiple-scattering octaves_series --out ${CLI_OUT}/shade_ms)
set(CLI_DEFS "-DSTDERR_REGEX=^error: multiple scattering 'octaves:0.5:0.7:0.5:8': expected octaves" -DSTDERR_LINES=1)
cli_test(shade_bad_octaves unit 2 shade --type stratus --multiple-scattering octaves:0.5:0.7:0.5:8)
set(CLI_DEFS "-DSTDERR_REGEX=^error: sim_demo shade: --type: expected one of .*, found 'cumulus_mediocre' \\(did you mean 'cumulus_mediocris'\\?\\)" -DSTDERR_LINES=1)
cli_test(shade_bad_type unit 2 shade --type cumulus_mediocre --seed 1)
set(CLI_DEFS "-DSTDERR_REGEX=^error: sim_demo shade: expected either --type TYPE --seed N or --particles FILE" -DSTDERR_LINES=1)
cli_test(shade_no_cloud unit 2 shade)
set(CLI_DEFS "-DSTDERR_REGEX=^error: .*no_such.csv: cannot open particle file" -DSTDERR_LINES=1)
cli_test(shade_missing_file unit 2 shade --particles no_such.csv)
set(CLI_DEFS "-DSTDERR_REGEX=^error: sim_demo shade: --sun-dir: expected X,Y,Z \\(three finite numbers\\), found '1,2'" -DSTDERR_LINES=1)
cli_test(shade_bad_vector unit 2 shade --type stratus --sun-dir 1,2)
set(CLI_DEFS "-DSTDERR_REGEX=^error: phase function 'hg:2'" -DSTDERR_LINES=1)
cli_test(shade_bad_phase unit 2 shade --type stratus --phase hg:2)

# sim_demo weather (CONTRACTS.md §4): weather files, METAR reports, the bad-file corpus.
include(${CMAKE_CURRENT_LIST_DIR}/weather.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/explain.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/scenes.cmake)

# Floating origin: flights across a re-centre (at a short re-centre distance, so that a few
# frames cross one) give consecutive frames that differ no more than ordinary motion does
# (check_frame_continuity.py states the thresholds): over the pole above cirrus, and among
# trade cumulus across the antimeridian (clouds near the camera, impostors kept).
foreach(flight "polar_flight;60;79.8" "antimeridian_flight;20;30")
  list(GET flight 0 scene)
  list(GET flight 1 recentre)
  list(GET flight 2 start)
  add_test(NAME cli_recentre_${scene}
    COMMAND $<TARGET_FILE:sim_demo> run ${scene} --start-s ${start} --recentre-m ${recentre}
      --frames 12 --frame-every 1 --size 320x180 --no-video --out ${CLI_OUT}/recentre_${scene})
  set_tests_properties(cli_recentre_${scene} PROPERTIES LABELS gl
    FIXTURES_SETUP recentre_${scene} TIMEOUT 120)
  add_test(NAME cli_recentre_${scene}_continuity
    COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_LIST_DIR}/check_frame_continuity.py
      ${CLI_OUT}/recentre_${scene})
  set_tests_properties(cli_recentre_${scene}_continuity PROPERTIES LABELS gl
    FIXTURES_REQUIRED recentre_${scene} TIMEOUT 120)
endforeach()
