# Off-screen rendering of recorded runs (OSMesa: no display, no GPU): frames, Fig. 19-style
# sequences, PNG via lodepng (and libdeflate if found). Optional: without OSMesa or lodepng everything else builds and
# `eodbench render` says how it was built. Users of bench_render see EODBENCH_HAVE_RENDER.
option(EODBENCH_WITH_RENDER "Build off-screen rendering (needs OSMesa and lodepng)" ON)
if(NOT EODBENCH_WITH_RENDER)
  return()
endif()

find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
endif()
if(OSMESA_FOUND)
  set(eodbench_osmesa PkgConfig::OSMESA)
else()
  find_library(OSMESA_LIBRARY OSMesa)
  find_path(OSMESA_INCLUDE_DIR GL/osmesa.h)
  if(OSMESA_LIBRARY AND OSMESA_INCLUDE_DIR)
    add_library(eodbench_osmesa INTERFACE)
    target_link_libraries(eodbench_osmesa INTERFACE ${OSMESA_LIBRARY})
    target_include_directories(eodbench_osmesa INTERFACE ${OSMESA_INCLUDE_DIR})
    set(eodbench_osmesa eodbench_osmesa)
  endif()
endif()
find_library(LODEPNG_LIBRARY lodepng)
find_path(LODEPNG_INCLUDE_DIR lodepng.h)
if(NOT eodbench_osmesa OR NOT LODEPNG_LIBRARY OR NOT LODEPNG_INCLUDE_DIR)
  message(WARNING "eodbench: OSMesa (libosmesa6-dev) or lodepng (liblodepng-dev) not found: "
                  "building without `eodbench render`")
  return()
endif()
# Optional: libdeflate (libdeflate-dev) deflates frames ~10x faster than lodepng's own encoder.
if(PkgConfig_FOUND)
  pkg_check_modules(LIBDEFLATE QUIET IMPORTED_TARGET libdeflate)
endif()

add_library(bench_render
  arm_renderer.cc
  ghost_overlay.cc
  frame_schedule.cc
  image.cc
  job_queue.cc
  mujoco_render.cc
  osmesa_context.cc
  png_queue.cc
  run_pictures.cc
  video.cc
)
target_link_libraries(bench_render PUBLIC bench PRIVATE ${eodbench_osmesa} ${LODEPNG_LIBRARY})
target_include_directories(bench_render PRIVATE ${LODEPNG_INCLUDE_DIR})
target_compile_definitions(bench_render PUBLIC EODBENCH_HAVE_RENDER=1)
# Its own, not bench's: GCC refuses a precompiled header made with macros (bench's private
# TINYXML2_IMPORT) that the unit using it does not define.
target_precompile_headers(bench_render PRIVATE
  <nlohmann/json.hpp> <mujoco/mujoco.h> <algorithm> <cmath> <filesystem> <string> <vector>)
if(LIBDEFLATE_FOUND)
  target_link_libraries(bench_render PRIVATE PkgConfig::LIBDEFLATE)
  target_compile_definitions(bench_render PRIVATE EODBENCH_PNG_LIBDEFLATE=1)
else()
  message(STATUS "eodbench: libdeflate (libdeflate-dev) not found: PNG frames use lodepng's "
                 "slower deflate")
endif()
