# sinew-studio, the interactive app (SPEC §5): GLFW + OpenGL 3.3 core + Dear ImGui.
#
# sinew_studio_core: the document, actions, camera, scene, input bindings, scripts and
# scenarios. No window, no OpenGL, no ImGui: the tests link it directly.
find_package(OpenGL REQUIRED)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_library(sinew_studio_core STATIC
  activations.cpp background_run.cpp bone_mesh.cpp bone_meshes.cpp camera.cpp chart_rows.cpp document.cpp editor.cpp interaction.cpp joint_loads.cpp line_path.cpp ranges_worker.cpp
  playback.cpp scenario.cpp scene.cpp script.cpp tubes.cpp)
target_include_directories(sinew_studio_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(sinew_studio_core PUBLIC sinew_engine PRIVATE yaml-cpp PkgConfig::TINYXML2)
# The bone meshes and their licence (studio/assets); the app finds them here.
target_compile_definitions(sinew_studio_core PUBLIC SINEW_STUDIO_ASSETS="${CMAKE_CURRENT_SOURCE_DIR}/assets")

# The converter that made studio/assets/bones/*.mesh from the DAS4 .vtp files.
add_executable(sinew-mesh-convert tools/convert_meshes.cpp)
target_link_libraries(sinew-mesh-convert PRIVATE sinew_studio_core yaml-cpp CLI11::CLI11)

# Dear ImGui's GLFW and OpenGL 3 backends ship as sources with Debian's libimgui-dev.
set(imgui_backends /usr/share/doc/libimgui-dev/examples/backends)
add_library(sinew_imgui_backends STATIC
  ${imgui_backends}/imgui_impl_glfw.cpp ${imgui_backends}/imgui_impl_opengl3.cpp)
target_include_directories(sinew_imgui_backends PUBLIC /usr/include/imgui/backends)
target_link_libraries(sinew_imgui_backends PUBLIC PkgConfig::IMGUI PkgConfig::GLFW OpenGL::GL ${CMAKE_DL_LIBS})
target_compile_options(sinew_imgui_backends PRIVATE -w)  # not our code: its warnings are not ours to fix

add_executable(sinew-studio main.cpp app.cpp renderer.cpp ui_charts.cpp ui_panels.cpp ui_timeline.cpp)
target_link_libraries(sinew-studio PRIVATE sinew_studio_core sinew_imgui_backends PkgConfig::STB CLI11::CLI11)

# The studio tests (tests/studio) use the core library and run the app under Xvfb.
# tests/ is configured after this directory, so the wiring waits until the end.
function(sinew_studio_wire_tests)
  if(TARGET test_studio)
    target_link_libraries(test_studio PRIVATE sinew_studio_core PkgConfig::STB)
    # Playback's per-frame work is checked to allocate nothing with the counting operator new.
    target_sources(test_studio PRIVATE "${PROJECT_SOURCE_DIR}/tests/wrapping/counting_new.cpp")
    target_compile_definitions(test_studio PRIVATE SINEW_STUDIO="$<TARGET_FILE:sinew-studio>")
    add_dependencies(test_studio sinew-studio)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL sinew_studio_wire_tests)
