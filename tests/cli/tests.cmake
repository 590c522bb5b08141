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
set(CLI_DEFS "-DSTDERR_REGEX=^error: sim_demo sun: not implemented yet \\(issue #5\\)" -DSTDERR_LINES=1)
cli_test(pending_command unit 1 sun --lat 1)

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
    COMMAND ${CMAKE_CURRENT_LIST_DIR}/xvfb_run.sh $<TARGET_FILE:sim_demo> view --exit-after 5
      --size 160x90)
  set_tests_properties(cli_view_under_xvfb PROPERTIES LABELS gl
    PASS_REGULAR_EXPRESSION "sim_demo view: .*, 5 timed frames" RESOURCE_LOCK xvfb)
endif()
set(CLI_DEFS "-DSTDERR_REGEX=^error: sim_demo view: --backend egl: expected x" -DSTDERR_LINES=1)
cli_test(view_needs_x unit 2 view --backend egl)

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
