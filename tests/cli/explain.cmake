# sim_demo explain SCENE [--json] (CONTRACTS.md §1; cloudlayer/EffectPlan.h): every shipped
# scene, a bare name, and test scenes (tests/data/explain/) where each rule turns its effect
# off (or on), checked line by line in the plan's order.
set(EXPLAIN_DATA ${CMAKE_CURRENT_LIST_DIR}/../data/explain)
set(EXPLAIN_EFFECTS multiple_forward_scattering eye_phase_anisotropy reshading impostors
  fly_through_splats split_impostors sheet_fog far_field_impostors inter_cloud_shadows moonlight
  sky_ambient wind_motion)

# Every shipped scene: exit 0, the twelve effects in order, each on or off with a reason; and
# the same as JSON.
set(ALL_EFFECTS_REGEX "")
set(ALL_JSON_REGEX "")
foreach(effect IN LISTS EXPLAIN_EFFECTS)
  string(APPEND ALL_EFFECTS_REGEX "\n${effect} +o[nf]+ +[^ \n][^\n]*")
  string(APPEND ALL_JSON_REGEX "\"name\": \"${effect}\",[^}]*\"on\": [tf][a-z]+,[^}]*\"reason\": \"[^\"]+\".*")
endforeach()
file(GLOB SHIPPED_SCENES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/config/scenes/*.toml)
foreach(path IN LISTS SHIPPED_SCENES)
  get_filename_component(stem ${path} NAME_WE)
  set(CLI_DEFS "-DSTDOUT_REGEX=${ALL_EFFECTS_REGEX}\n$" -DSTDERR_LINES=0)
  cli_test(explain_${stem} unit 0 explain ${path})
  set(CLI_DEFS "-DSTDOUT_REGEX=^{[^\"]*\"scene\": [^,]+,[^\"]*\"effects\": \\[.*${ALL_JSON_REGEX}")
  cli_test(explain_json_${stem} unit 0 explain ${path} --json)
endforeach()

# A bare name resolves to config/scenes/NAME.toml (from the source folder).
set(CLI_DEFS "-DSTDOUT_REGEX=^effect plan for config/scenes/fair_weather_flyby.toml\n")
cli_test(explain_bare_name unit 0 explain fair_weather_flyby)
set_tests_properties(cli_explain_bare_name PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# explain_expect(NAME SCENE EFFECT STATE [REASON_FRAGMENT] ...): each EFFECT in plan order,
# STATE on|off, a fragment of its reason (a regex; "-" for none).
function(explain_expect name scene)
  set(regex "")
  set(args ${ARGN})
  while(args)
    list(POP_FRONT args effect state fragment)
    if(fragment STREQUAL "-")
      set(fragment "")
    endif()
    string(APPEND regex "\n${effect} +${state} +[^\n]*${fragment}.*")
  endwhile()
  set(CLI_DEFS "-DSTDOUT_REGEX=${regex}")
  cli_test(explain_${name} unit 0 explain ${EXPLAIN_DATA}/${scene})
endfunction()

explain_expect(night_moon night_moon.toml
  multiple_forward_scattering off "the sun reaches none of the 1 layer"
  reshading off "below the 0.50 deg re-shade threshold"
  impostors on -
  fly_through_splats off "outside the 200 m switch distance"
  split_impostors off "no object"
  sheet_fog off "no stratus, stratocumulus or overcast layer"
  far_field_impostors off "the visibility is 5000 m, within the 20.0 km far-field distance"
  inter_cloud_shadows off "one layer of coverage 0.300, not above the 0.50"
  moonlight on "the sun is down and the moon up"
  sky_ambient off "below the -18 deg end of twilight"
  wind_motion off "no layer has wind")
explain_expect(stratus_inside stratus_inside.toml
  multiple_forward_scattering on "the sun reaches 1 of 1 layer"
  reshading on "above the 0.50 deg re-shade threshold"
  fly_through_splats on "inside the 200 m switch distance"
  split_impostors on "object 'radio mast'"
  sheet_fog on "the camera enters layer 0 \\(stratus"
  inter_cloud_shadows on "coverage 1.000, above"
  moonlight off -
  sky_ambient on -
  wind_motion on "9.3 m/s")
explain_expect(switches_off switches_off.toml
  multiple_forward_scattering off "disabled by the scene"
  impostors off "disabled by the scene"
  split_impostors off "disabled by the scene"
  far_field_impostors off "disabled by the scene")
set(clear_args)
foreach(effect IN LISTS EXPLAIN_EFFECTS)
  list(APPEND clear_args ${effect} off "the sky is clear")
endforeach()
explain_expect(clear_sky clear_sky.toml ${clear_args})
explain_expect(unknown_track path_scene.toml
  impostors on "unread_path.toml and this build reads no flight paths yet.*conservative"
  fly_through_splats on "camera track is unknown..the effect stays on \\(conservative\\)"
  sheet_fog on "camera track is unknown")

# Bad input: the scene reader's one line, exit 2.
set(CLI_DEFS "-DSTDERR_REGEX=^${EXPLAIN_DATA}/bad_rate.toml:[0-9]+:[0-9]+: error: time.rate: expected" -DSTDERR_LINES=1)
cli_test(explain_bad_scene unit 2 explain ${EXPLAIN_DATA}/bad_rate.toml)
set(CLI_DEFS "-DSTDERR_REGEX=^error: scene 'no_such_scene': no such file \\(looked for config/scenes/no_such_scene.toml\\)" -DSTDERR_LINES=1)
cli_test(explain_missing_scene unit 2 explain no_such_scene)
set(CLI_DEFS "-DSTDERR_REGEX=^error: sim_demo explain: expected a SCENE, found nothing" -DSTDERR_LINES=1)
cli_test(explain_no_scene unit 2 explain)
