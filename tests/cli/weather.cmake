# sim_demo weather FILE | --metar "REPORT" (CONTRACTS.md §4): the JSON keys in order, every
# shipped weather file, and bad input: one line, exit 2, the exact message of each file in the
# bad-file corpus tests/data/bad_config/ (one file per failure).
set(WEATHER_DIR ${PROJECT_SOURCE_DIR}/config/weather)
set(BAD_CONFIG ${CMAKE_CURRENT_LIST_DIR}/../data/bad_config)

# The §4 layer keys in order, on one layer.
set(LAYER_KEYS_REGEX "\"cover\": \"FEW\",[^}]*\"oktas_min\": 1,[^}]*\"oktas_max\": 2,[^}]*\"coverage\": 0\\.1875,[^}]*\"base_agl_ft\": 3400,[^}]*\"base_agl_m\": 1036\\.3,[^}]*\"base_msl_m\": 1040\\.3,[^}]*\"top_msl_m\": null,[^}]*\"type\": \"cumulus_mediocris\",[^}]*\"convective\": null")
set(CLI_DEFS "-DSTDOUT_REGEX=^{[^\"]*\"station\": \"KJFK\",[^\"]*\"sky\": \"clouds\",[^\"]*\"layers\": \\[[^\"]*{[^\"]*${LAYER_KEYS_REGEX}")
cli_test(weather_metar_json unit 0 weather --metar "KJFK 141751Z 27010KT 10SM FEW034 18/12 A3001 RMK AO2" --elevation-m 4)
# Without an elevation the MSL base is null; CB and TCU; the okta midpoints.
set(CLI_DEFS "-DSTDOUT_REGEX=\"coverage\": 0\\.75,[^}]*\"base_agl_ft\": 2500,[^}]*\"base_msl_m\": null,[^}]*\"type\": \"cumulonimbus\",[^}]*\"convective\": \"CB\".*\"coverage\": 0\\.4375,[^}]*\"type\": \"cumulus_congestus\",[^}]*\"convective\": \"TCU\".*\"coverage\": 1\\.0,[^}]*\"type\": \"altocumulus\"")
cli_test(weather_metar_convective unit 0 weather --metar "KMIA 141753Z 09012KT 10SM BKN025CB SCT030TCU OVC080 31/24 A2995")
set(CLI_DEFS "-DSTDOUT_REGEX=\"station\": \"LFPG\",[^\"]*\"sky\": \"clear\",[^\"]*\"layers\": \\[\\]")
cli_test(weather_metar_cavok unit 0 weather --metar "LFPG 141730Z 00000KT CAVOK M02/M05 Q1030 NOSIG")
set(CLI_DEFS "-DSTDOUT_REGEX=\"station\": null,[^\"]*\"sky\": \"obscured\",[^\"]*\"layers\": \\[[^]]*\"cover\": \"VV\",[^}]*\"oktas_min\": 8,[^}]*\"coverage\": 1\\.0,[^}]*\"base_agl_ft\": 100,")
cli_test(weather_metar_vv unit 0 weather --metar "VRB03KT 1/4SM FG VV001 M01/M01")
set(CLI_DEFS "-DSTDOUT_REGEX=\"base_agl_ft\": null,[^}]*\"base_agl_m\": null,[^}]*\"estimated_base_agl_m\": 1500\\.0")
cli_test(weather_metar_unknown_base unit 0 weather --metar "LEMD 141800Z 03005KT 9999 SCT/// 20/08 Q1020")

# Every shipped weather file validates and prints its layers; a file's layers carry top_msl_m.
file(GLOB SHIPPED_WEATHER CONFIGURE_DEPENDS ${WEATHER_DIR}/*.toml)
foreach(path IN LISTS SHIPPED_WEATHER)
  get_filename_component(stem ${path} NAME_WE)
  set(CLI_DEFS "-DSTDOUT_REGEX=^{[^\"]*\"station\": [^,]+,[^\"]*\"sky\": \"(clouds|clear)\",[^\"]*\"layers\": \\[")
  cli_test(weather_file_${stem} unit 0 weather ${path})
endforeach()
set(CLI_DEFS "-DSTDOUT_REGEX=\"cover\": \"SCT\",[^}]*\"base_agl_ft\": 2500,[^}]*\"base_agl_m\": 762\\.0,[^}]*\"base_msl_m\": 765\\.0,[^}]*\"top_msl_m\": 1831\\.8,[^}]*\"type\": \"cumulus_mediocris\"")
cli_test(weather_file_json unit 0 weather ${WEATHER_DIR}/towering_cumulus_cumulonimbus.toml)
# --elevation-m replaces the file's elevation: 4,500 ft AGL over 0 m instead of 453 m.
set(CLI_DEFS "-DSTDOUT_REGEX=\"cover\": \"BKN\",[^}]*\"base_agl_m\": 1371\\.6,[^}]*\"base_msl_m\": 1371\\.6,")
cli_test(weather_file_elevation unit 0 weather ${WEATHER_DIR}/broken_cumulus_metar.toml --elevation-m 0)

# weather_bad(NAME LINE ARGS...): exit 2 and stderr exactly LINE.
function(weather_bad name line)
  set(CLI_DEFS "-DSTDERR_EXACT=${line}")
  cli_test(weather_${name} unit 2 weather ${ARGN})
endfunction()
weather_bad(metar_garbled "error: METAR: expected a cloud group: FEW, SCT, BKN or OVC, the base in hundreds of feet (3 digits or ///), optionally CB or TCU (e.g. BKN030, SCT025CB), found 'BKN0X0' (word 5, column 27)"
  --metar "KJFK 141751Z 27010KT 10SM BKN0X0 18/12")
weather_bad(metar_empty "error: METAR: expected a METAR report (e.g. 'KJFK 141751Z 27010KT 10SM FEW040 18/12 A3001'), found nothing"
  --metar=)
string(ASCII 27 ESC)
weather_bad(metar_control_byte "error: METAR: expected a METAR group (station, DDHHMMZ, wind, visibility, weather, clouds, TT/DD, Qhhhh, or RMK/NOSIG/BECMG/TEMPO), found '\\x1b[31m' (word 2, column 6)"
  --metar "KJFK ${ESC}[31m")
weather_bad(no_input "error: sim_demo weather: expected a weather FILE or --metar \"REPORT\", found nothing (see sim_demo weather --help)")
weather_bad(file_and_metar "error: sim_demo weather: expected either FILE or --metar \"REPORT\", found both"
  ${WEATHER_DIR}/clear_sky.toml --metar "KJFK 141751Z 27010KT")
weather_bad(elevation_range "error: sim_demo weather: --elevation-m: expected a number in [-500, 9000], found '10000'"
  --metar "BKN030" --elevation-m 10000)
weather_bad(missing_file "error: ${BAD_CONFIG}/no_such_file.toml: no such file" ${BAD_CONFIG}/no_such_file.toml)
weather_bad(directory "error: ${BAD_CONFIG}: expected a file, found a directory" ${BAD_CONFIG})

# The bad-file corpus: one file per failure, each with its exact message after the path.
set(BAD_CASES)
function(bad_file file message)
  set(CLI_DEFS "-DSTDERR_EXACT=${BAD_CONFIG}/${file}${message}")
  get_filename_component(stem ${file} NAME_WE)
  cli_test(weather_bad_file_${stem} unit 2 weather ${BAD_CONFIG}/${file})
  set(BAD_CASES ${BAD_CASES} ${file} PARENT_SCOPE)
endfunction()
bad_file(syntax_error.toml ":2:10: error: invalid TOML (table header): expected ']', saw '\\n'")
bad_file(duplicate_key.toml ":2:8: error: invalid TOML (key-value pair): cannot redefine existing integer 'seed'")
bad_file(empty.toml ":1:1: error: expected KEY = VALUE lines (TOML), found an empty file")
bad_file(only_comments.toml ":1:1: error: expected KEY = VALUE lines (TOML), found no key (only comments)")
bad_file(non_utf8.toml ":1:19: error: expected UTF-8 text, found the byte \\xe9")
bad_file(wrong_type.toml ":3:12: error: layers[0].coverage: expected a number in (0, 1] (fraction of the sky), found the string \"half\"")
bad_file(oktas_not_integer.toml ":3:9: error: layers[0].oktas: expected an integer in [1, 8] (eighths of the sky), found 3.5")
bad_file(out_of_range.toml ":6:22: error: layers[0].region.lat_min: expected a number in [-90, 90] (degrees), found -95.0")
bad_file(wind_direction.toml ":6:21: error: layers[0].wind.from_deg: expected a number in [0, 360] (degrees, from true north), found 400.0")
bad_file(top_below_base.toml ":5:13: error: layers[0].top_agl_m: expected a top above the base (500 m AGL), found 400.0")
bad_file(unknown_key.toml ":6:1: error: layers[0].bsae_agl_ft: expected a known key (did you mean 'base_agl_ft'?), found unknown key 'bsae_agl_ft'")
bad_file(unknown_top_key.toml ":3:3: error: layer: expected a known key (did you mean 'layers'?), found unknown key 'layer'")
bad_file(unknown_type.toml ":2:8: error: layers[0].type: expected one of cumulus_humilis, cumulus_mediocris, cumulus_congestus, cumulonimbus, stratocumulus, stratus, altocumulus, cirrus or cumulus (did you mean 'cumulus_mediocris'?), found the string \"cumulus_mediocre\"")
bad_file(missing_type.toml ":1:1: error: layers[0].type: expected one of cumulus_humilis, cumulus_mediocris, cumulus_congestus, cumulonimbus, stratocumulus, stratus, altocumulus, cirrus or cumulus, found nothing (type is required)")
bad_file(missing_layers.toml ":1:1: error: expected one of metar or layers, found none of them")
bad_file(two_bases.toml ":5:1: error: layers[0].base_agl_ft: expected only one of base_msl_m, base_agl_m, base_msl_ft or base_agl_ft, found both base_msl_m and base_agl_ft")
bad_file(metar_and_layers.toml ":3:3: error: layers: expected only one of metar or layers, found both metar and layers")
bad_file(mixed_references.toml ":10:14: error: layers[1].base_msl_m: expected an elevation_m (or --elevation-m) to compare layer bases given MSL and AGL, found no elevation")
bad_file(bad_region.toml ":6:10: error: layers[0].region: expected \"everywhere\" or a table: a box (lat_min, lat_max, lon_west, lon_east) or a circle (centre_lat, centre_lon, radius_m), found the string \"everywhere-ish\"")
bad_file(bad_metar.toml ":2:9: error: metar: expected a METAR report: a cloud group: FEW, SCT, BKN or OVC, the base in hundreds of feet (3 digits or ///), optionally CB or TCU (e.g. BKN030, SCT025CB), found 'SCT03O' (word 5, column 27) of the report")

# A file added to the corpus without its expected message is a configuration error.
file(GLOB BAD_FILES RELATIVE ${BAD_CONFIG} ${BAD_CONFIG}/*)
list(SORT BAD_FILES)
list(SORT BAD_CASES)
if(NOT BAD_FILES STREQUAL BAD_CASES)
  message(FATAL_ERROR "tests/data/bad_config/ holds ${BAD_FILES}\nbut tests/cli/weather.cmake checks ${BAD_CASES}: give every file its expected message")
endif()
