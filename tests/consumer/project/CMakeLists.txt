# A minimal project that uses an installed cloudlayer through find_package.
# Configure with -DCMAKE_PREFIX_PATH=<cloudlayer install prefix>.
cmake_minimum_required(VERSION 3.25)
project(cloudlayer_consumer LANGUAGES C CXX)

find_package(cloudlayer 0.4 REQUIRED)
# For this program's own use of VTK (cloudlayer::vtk brings in what it needs itself).
find_package(VTK REQUIRED COMPONENTS RenderingCore RenderingOpenGL2)

add_executable(consumer main.cxx)
target_link_libraries(consumer PRIVATE cloudlayer::vtk cloudlayer::cloudlayer
  VTK::RenderingCore VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS consumer MODULES VTK::RenderingOpenGL2)
