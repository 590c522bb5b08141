# sim_demo: the command-line program (scripted flights, benchmarks, reports, queries).

set(PLOT_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/plot_report.py)
set(PLOT_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/PlotScript.h)
add_custom_command(OUTPUT ${PLOT_HEADER}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${PLOT_SCRIPT} -DOUTPUT=${PLOT_HEADER} -DNAME=PLOT_REPORT_PY
    -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  DEPENDS ${PLOT_SCRIPT} ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  COMMENT "Embedding plot_report.py")

# Every *.cxx here is part of sim_demo (one command or concept per file).
file(GLOB SIM_DEMO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cxx)
add_executable(sim_demo ${SIM_DEMO_SOURCES} ${PLOT_HEADER})
target_include_directories(sim_demo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(sim_demo PRIVATE cloudlayer::vtk cloudlayer::cloudlayer cloudlayer_warnings
  nlohmann_json::nlohmann_json
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersSources VTK::IOImage
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingUI
  VTK::RenderingFreeType X11::X11)
vtk_module_autoinit(TARGETS sim_demo MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle
  VTK::RenderingUI VTK::RenderingFreeType)
install(TARGETS sim_demo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
target_compile_definitions(sim_demo PRIVATE CLOUDLAYER_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
