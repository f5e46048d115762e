# The Python reader (python/eodbench, python/README.md) and where `cmake --install` puts it.
#
# Where: -DEODBENCH_PYTHON_DIR=DIR (relative to the install prefix, or absolute) if given; else,
# decided at install time from the prefix, so that `cmake --install build --prefix P` works too:
#   /usr        lib/python3/dist-packages         (on Debian's python3's path)
#   /usr/local  lib/python3.X/dist-packages       (on Debian's python3's path)
#   anything else  lib/python3.X/site-packages    (the user site when P is ~/.local; otherwise
#                                                  PYTHONPATH=P/lib/python3.X/site-packages)
# with 3.X the version of the one Python (scripts/python.sh: EODBENCH_PYTHON, else
# /usr/bin/python3), asked once at configure time.
set(EODBENCH_PYTHON_DIR "" CACHE STRING
    "Where cmake --install puts the eodbench Python package (default: from the prefix)")
execute_process(
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/python.sh -c
          "import sys; print('%d.%d' % sys.version_info[:2])"
  OUTPUT_VARIABLE eodbench_python_version OUTPUT_STRIP_TRAILING_WHITESPACE
  RESULT_VARIABLE eodbench_python_result ERROR_QUIET)
if(NOT eodbench_python_result EQUAL 0 OR eodbench_python_version STREQUAL "")
  set(eodbench_python_version 3)
  message(STATUS "eodbench: no Python found (scripts/python.sh); the Python package goes to "
                 "lib/python3/... unless EODBENCH_PYTHON_DIR says where")
endif()
install(CODE "
  set(eodbench_python_dir \"${EODBENCH_PYTHON_DIR}\")
  if(eodbench_python_dir STREQUAL \"\")
    if(CMAKE_INSTALL_PREFIX STREQUAL \"/usr\")
      set(eodbench_python_dir lib/python3/dist-packages)
    elseif(CMAKE_INSTALL_PREFIX STREQUAL \"/usr/local\")
      set(eodbench_python_dir lib/python${eodbench_python_version}/dist-packages)
    else()
      set(eodbench_python_dir lib/python${eodbench_python_version}/site-packages)
    endif()
  endif()
  if(NOT IS_ABSOLUTE \"\${eodbench_python_dir}\")
    set(eodbench_python_dir \"\${CMAKE_INSTALL_PREFIX}/\${eodbench_python_dir}\")
  endif()
  file(INSTALL DESTINATION \"\${eodbench_python_dir}\" TYPE DIRECTORY
       FILES \"${CMAKE_CURRENT_SOURCE_DIR}/python/eodbench\"
       FILES_MATCHING PATTERN \"*.py\" PATTERN \"__pycache__\" EXCLUDE)
")
